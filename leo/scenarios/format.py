"""Teaching scenarios: the TOML files of the DESIGN ("Scenario files"), checked before they run.

A scenario names its trials (the buttons on the table, what the teacher says, whether the automatic
teacher gives feedback, which of Leo's presses fail) and the teacher's ground-truth goal of each
task. :func:`load_scenario` takes a built-in name (the files in ``leo/scenarios/builtin/``) or a
path, and refuses a bad file with a :class:`ScenarioError` naming the file, the line, the field
and the reason.

Extensions to the stable format: top-level or per-trial ``fault_rate`` (seeded probability that a
full press fails to light) and ``speech_failure_rate`` (seeded rate of recognition failures), and
``heard`` in a ``say`` table: what the recogniser makes of the first attempt at the words, so a
mumbled or garbled utterance fails once and the teacher's repeat of ``text`` is understood.
"""

from __future__ import annotations

import bisect
import contextlib
import difflib
import re
import tomllib
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass
from importlib import resources
from os import PathLike
from pathlib import Path
from typing import Any, NoReturn

from learning.question import CONTRADICTION_QUERY, FEATURE_QUERY, LABEL_QUERY, Question
from leo.errors import LeoError
from leo.interaction.dialog import (
    COLORS,
    LOCATIONS,
    TASK_NAME,
    Answer,
    BeginTask,
    CanYou,
    DoTask,
    EndTask,
    ParseError,
    parse,
)

DEFAULT_SCENARIO = "fig2-buttons-on"
"""The scenario ``leo teach`` runs without an argument: the paper's Fig. 2."""
_BUILTIN = resources.files("leo.scenarios").joinpath("builtin")
"""The folder of the built-in scenarios."""

STATES: tuple[str, ...] = ("ON", "OFF")
FEEDBACK: tuple[str, ...] = ("auto",)
MIN_BUTTONS, MAX_BUTTONS = 2, 5
GOAL_FEATURES: tuple[str, ...] = ("type", "color", "location", "label")
OBJECT_TYPES: tuple[str, ...] = ("button",)

_TOP_KEYS = ("name", "description", "seed", "goals", "trials", "fault_rate", "speech_failure_rate")
_TRIAL_KEYS = ("buttons", "say", "answers", "feedback", "faults", "fault_rate",
               "speech_failure_rate")
_GOAL_KEYS = ("where", "state")
_FAULT_KEYS = ("fail_presses",)
_UTTERANCE_KEYS = ("text", "point", "heard")

FieldPath = tuple[str | int, ...]


class ScenarioError(LeoError):
    """A scenario that cannot be run: the file, the line (where known), the field and the reason."""

    def __init__(
        self,
        file: str,
        reason: str,
        *,
        line: int | None = None,
        column: int | None = None,
        field: str | None = None,
    ) -> None:
        self.file = file
        self.reason = reason
        self.line = line
        self.column = column
        self.field = field
        where = ":".join(str(part) for part in (file, line, column) if part is not None)
        super().__init__(f"{where}: {field}: {reason}" if field else f"{where}: {reason}")


@dataclass(frozen=True)
class ButtonSpec:
    """One button of a trial's table: its colour and its LED state at the start of the trial."""

    color: str
    state: str

    @property
    def on(self) -> bool:
        """Whether the button starts lit."""
        return self.state == "ON"


@dataclass(frozen=True)
class Utterance:
    """One thing the teacher says, optionally pointing at slot ``point`` while saying it.

    ``heard``, if set, is what the recogniser makes of the first attempt; the teacher's repeat of
    ``text`` after the hand-to-ear cue is heard as said.
    """

    text: str
    point: int | None = None
    heard: str | None = None


@dataclass(frozen=True)
class GoalSpec:
    """The teacher's ground truth of a task: every object matching ``where`` ends in ``state``."""

    where: Mapping[str, str]
    state: str

    def matches(self, belief: Mapping[str, str]) -> bool:
        """Whether an object (a feature dict) is one this goal is about."""
        return all(belief.get(key) == value for key, value in self.where.items())

    def remaining(self, beliefs: Sequence[Mapping[str, str]]) -> list[int]:
        """Indices of the objects the goal is about that are not yet in its state."""
        return [
            index
            for index, belief in enumerate(beliefs)
            if self.matches(belief) and belief.get("state") != self.state
        ]

    def selects(self, beliefs: Sequence[Mapping[str, str]]) -> bool:
        """Whether some object is one the goal is about (else it cannot be judged here)."""
        return any(self.matches(belief) for belief in beliefs)

    def achieved(self, beliefs: Sequence[Mapping[str, str]]) -> bool:
        """Whether every object the goal is about is in its state."""
        return not self.remaining(beliefs)

    def changed_wrongly(
        self, beliefs: Sequence[Mapping[str, str]], start: Sequence[str]
    ) -> list[int]:
        """Indices of the objects the goal is not about whose state is no longer ``start``'s
        (a button Leo should have left alone): the teacher leads Leo to undo them."""
        return [
            index
            for index, belief in enumerate(beliefs)
            if not self.matches(belief) and index < len(start)
            and belief.get("state") != start[index]
        ]

    def answer(self, question: Question, beliefs: Sequence[Mapping[str, str]]) -> str:
        """The ground truth's answer to one of Leo's questions, in words the dialog parses.

        "Should I press X?": yes if X is one the goal is about and not yet in its state;
        "Does the colour matter?": whether the goal names a colour; "Should I forget the
        earlier example?": yes if the latest example ended as the goal wants; "Can you show
        me?": yes (the teacher then leads).
        """
        if question.kind == LABEL_QUERY:
            subject = question.subject
            if self.matches(subject) and subject.get("state") != self.state:
                return "Yes"
            only = next((f for f in ("color", "location", "label") if f in self.where), None)
            return f"No, only the {self.where[only]} ones" if only == "color" else "No"
        if question.kind == FEATURE_QUERY:
            matters = question.feature in self.where
            words = {"color": "colour", "location": "place"}.get(question.feature,
                                                                 question.feature)
            return f"{'Yes' if matters else 'No'}, the {words} " + (
                "matters" if matters else "doesn't matter")
        if question.kind == CONTRADICTION_QUERY:
            end = [dict(features) for _, features in question.world]
            return "Yes" if self.achieved(end) else "No"
        return "Yes"


@dataclass(frozen=True)
class Trial:
    """One trial: the buttons (slots from Leo's left), the words, the feedback and the faults.

    ``index`` counts from 1, as in the report. ``fault_rate`` and ``speech_failure_rate`` are the
    trial's own or else the scenario's. ``fail_presses`` are 1-based indices of Leo's presses in
    this trial that do not light.
    """

    index: int
    buttons: tuple[ButtonSpec, ...]
    say: tuple[Utterance, ...]
    answers: tuple[str, ...] = ()
    """The scripted teacher's answers to Leo's questions, in order."""
    feedback: str | None = None
    fail_presses: tuple[int, ...] = ()
    fault_rate: float = 0.0
    speech_failure_rate: float = 0.0

    @property
    def task(self) -> str | None:
        """The trial's task: the first one its words name ("Let's learn X", "Do X", ...).

        Tasks named later, such as "Do buttons-on" while teaching on-then-off, are sub-tasks.
        """
        for utterance in self.say:
            try:
                act = parse(utterance.text)
            except ParseError:
                continue
            if isinstance(act, CanYou):
                act = act.act
            if isinstance(act, BeginTask | EndTask | DoTask):
                return act.task
        return None


@dataclass(frozen=True)
class Scenario:
    """A checked scenario file: its trials and the ground-truth goals of its tasks."""

    name: str
    description: str
    seed: int
    goals: Mapping[str, GoalSpec]
    trials: tuple[Trial, ...]
    fault_rate: float = 0.0
    speech_failure_rate: float = 0.0
    source: str = "<string>"

    def goal_of(self, trial: Trial) -> GoalSpec | None:
        """The ground-truth goal of the trial's task, if the scenario gives one."""
        return None if trial.task is None else self.goals.get(trial.task)


def load_scenario(name_or_path: str | PathLike[str]) -> Scenario:
    """A built-in scenario by name, or a scenario file by path; raises :class:`ScenarioError`."""
    path = Path(name_or_path)
    if path.suffix == ".toml" or path.exists() or path.parent != Path():
        if path.is_dir():
            raise ScenarioError(str(path), "is a folder, not a scenario file")
        try:
            text = path.read_text(encoding="utf-8")
        except FileNotFoundError:
            raise ScenarioError(str(path), "cannot read the file: no such file") from None
        except (OSError, UnicodeDecodeError) as error:
            raise ScenarioError(str(path), f"cannot read the file: {error}") from None
        return parse_scenario(text, str(path))
    resource = _BUILTIN.joinpath(f"{name_or_path}.toml")
    if not resource.is_file():
        known = ", ".join(builtin_names())
        raise ScenarioError(
            str(name_or_path), f"no such file or built-in scenario (built-ins: {known})"
        )
    source = f"leo/scenarios/builtin/{resource.name}"
    return parse_scenario(resource.read_text(encoding="utf-8"), source)


def builtin_names() -> list[str]:
    """The names of the built-in scenarios, sorted, the default first."""
    files = _BUILTIN.iterdir()
    names = sorted(item.name.removesuffix(".toml") for item in files if item.name.endswith(".toml"))
    return sorted(names, key=lambda name: name != DEFAULT_SCENARIO)


def builtin_scenarios() -> list[Scenario]:
    """Every built-in scenario, loaded and checked, the default first (for ``leo scenarios``)."""
    return [load_scenario(name) for name in builtin_names()]


def parse_scenario(text: str, file: str = "<string>") -> Scenario:
    """A scenario from TOML text; ``file`` names the source in error messages."""
    text = text.removeprefix("\ufeff")  # a UTF-8 byte-order mark, as some editors write
    return TomlChecker(text, file).scenario(read_toml(text, file))


def read_toml(text: str, file: str, error: type[ScenarioError] = ScenarioError) -> dict[str, Any]:
    """A TOML document, or ``error`` with the file, line and column of the syntax error."""
    try:
        return tomllib.loads(text)
    except tomllib.TOMLDecodeError as decode_error:
        raise _syntax_error(file, decode_error, error) from None


def _syntax_error(
    file: str, decode_error: tomllib.TOMLDecodeError, error: type[ScenarioError]
) -> ScenarioError:
    """TOML's own error, its "(at line L, column C)" moved into the file:line:column prefix."""
    message = str(decode_error)
    found = re.search(r"\s*\(at line (\d+), column (\d+)\)", message)
    if found is None:
        return error(file, f"TOML syntax error: {message}")
    reason = f"TOML syntax error: {message[: found.start()]}{message[found.end() :]}"
    return error(file, reason, line=int(found[1]), column=int(found[2]))


class TomlChecker:
    """Turns a decoded TOML document into a :class:`Scenario`, or fails at the first bad field.

    Its field checks (``keys``, ``string``, ``whole``, ``rate``, ...) serve the project's other
    TOML files too: a subclass sets ``error`` to its own :class:`ScenarioError` subclass.
    """

    error: type[ScenarioError] = ScenarioError

    def __init__(self, text: str, file: str) -> None:
        self._text = text
        self._file = file

    def fail(self, path: FieldPath, reason: str) -> NoReturn:
        """Raise the :attr:`error` of ``path``, with the line it is written on."""
        line = _Locator(self._text).line_of(path)
        raise self.error(self._file, reason, line=line, field=_field_name(path) or None)

    def scenario(self, document: dict[str, Any]) -> Scenario:
        """The whole file."""
        self.keys(document, (), _TOP_KEYS, required=("trials",))
        fault_rate = self.rate(document, (), "fault_rate", 0.0)
        speech_rate = self.rate(document, (), "speech_failure_rate", 0.0)
        goals = self.goals(document.get("goals", {}))
        trials = document["trials"]
        if not isinstance(trials, list) or not trials:
            self.fail(("trials",), "expected one or more [[trials]] tables")
        scenario = Scenario(
            name=self.string(document, (), "name", Path(self._file).stem),
            description=self.string(document, (), "description", ""),
            seed=self.whole(document.get("seed", 0), ("seed",), minimum=0),
            goals=goals,
            trials=tuple(
                self.trial(trial, index, fault_rate, speech_rate)
                for index, trial in enumerate(trials)
            ),
            fault_rate=fault_rate,
            speech_failure_rate=speech_rate,
            source=self._file,
        )
        for trial in scenario.trials:
            if trial.feedback == "auto" and scenario.goal_of(trial) is None:
                self.fail(
                    ("trials", trial.index - 1, "feedback"),
                    f"feedback = 'auto' needs [goals.<task>] for the trial's task "
                    f"({trial.task or 'none named'})",
                )
        return scenario

    def goals(self, goals: Any) -> dict[str, GoalSpec]:
        """The [goals.<task>] tables, keyed by the lower-cased task name."""
        if not isinstance(goals, dict):
            self.fail(("goals",), "expected a table of [goals.<task>] tables")
        checked: dict[str, GoalSpec] = {}
        for task, goal in goals.items():
            path: FieldPath = ("goals", task)
            name = task.lower()
            if not TASK_NAME.fullmatch(name):
                self.fail(path, "a task name is letters, digits and hyphens, like buttons-on")
            if name in checked:
                self.fail(path, f"task {name!r} has a goal already (names ignore case)")
            checked[name] = self.goal(goal, path)
        return checked

    def goal(self, goal: Any, path: FieldPath) -> GoalSpec:
        """One [goals.<task>] table: where = { feature = value, ... } and state."""
        self.keys(goal, path, _GOAL_KEYS, required=_GOAL_KEYS)
        where = goal["where"]
        self.keys(where, (*path, "where"), GOAL_FEATURES)
        features = {
            feature: self.feature(feature, value, (*path, "where", feature))
            for feature, value in where.items()
        }
        return GoalSpec(where=features, state=self.state(goal["state"], (*path, "state")))

    def feature(self, feature: str, value: Any, path: FieldPath) -> str:
        """A feature value of a goal's ``where``, checked against the known words."""
        if not isinstance(value, str):
            self.fail(path, f"expected a string, got {_shown(value)}")
        known = {
            "type": OBJECT_TYPES,
            "color": tuple(COLORS),
            "location": LOCATIONS,
        }.get(feature)
        if known is None:
            return value.upper()  # a label, as the dialog spells it
        if value.lower() not in known:
            self.fail(path, f"unknown {feature} {value!r} (known: {', '.join(known)})")
        return value.lower()

    def trial(self, trial: Any, index: int, fault_rate: float, speech_rate: float) -> Trial:
        """One [[trials]] table."""
        path: FieldPath = ("trials", index)
        self.keys(trial, path, _TRIAL_KEYS, required=("buttons", "say"))
        buttons = self.buttons(trial["buttons"], (*path, "buttons"))
        say = trial["say"]
        if not isinstance(say, list) or not say:
            self.fail((*path, "say"), "expected a list of one or more utterances")
        feedback = trial.get("feedback")
        if feedback is not None and feedback not in FEEDBACK:
            self.fail(
                (*path, "feedback"),
                f"unknown feedback {_shown(feedback)} (known: {', '.join(FEEDBACK)})",
            )
        return Trial(
            index=index + 1,
            buttons=buttons,
            say=tuple(
                self.utterance(item, (*path, "say", number), len(buttons))
                for number, item in enumerate(say)
            ),
            answers=self.answers(trial.get("answers", []), (*path, "answers")),
            feedback=feedback,
            fail_presses=self.faults(trial.get("faults", {}), (*path, "faults")),
            fault_rate=self.rate(trial, path, "fault_rate", fault_rate),
            speech_failure_rate=self.rate(trial, path, "speech_failure_rate", speech_rate),
        )

    def buttons(self, buttons: Any, path: FieldPath) -> tuple[ButtonSpec, ...]:
        """The ``buttons`` list: 2 to 5 "colour:state" strings."""
        if not isinstance(buttons, list):
            self.fail(path, f"expected a list of 'colour:state' strings, got {_shown(buttons)}")
        if not MIN_BUTTONS <= len(buttons) <= MAX_BUTTONS:
            self.fail(
                path, f"a trial has {MIN_BUTTONS} to {MAX_BUTTONS} buttons, got {len(buttons)}"
            )
        return tuple(self.button(item, (*path, slot)) for slot, item in enumerate(buttons))

    def button(self, item: Any, path: FieldPath) -> ButtonSpec:
        """One "colour:state" string, such as "red:OFF"."""
        if not isinstance(item, str):
            self.fail(path, f"expected 'colour:state' such as 'red:OFF', got {_shown(item)}")
        try:
            return parse_button(item)
        except ValueError as error:
            self.fail(path, str(error))

    def utterance(self, item: Any, path: FieldPath, slots: int) -> Utterance:
        """One item of ``say``: a string, or a table { text, point, heard }."""
        if isinstance(item, str):
            item = {"text": item}
        self.keys(item, path, _UTTERANCE_KEYS, required=("text",))
        text = self.string(item, path, "text", "")
        if not text.strip():
            self.fail((*path, "text"), "the words are empty")
        point = item.get("point")
        if point is not None:
            point = self.whole(point, (*path, "point"), minimum=0)
            if point >= slots:
                self.fail(
                    (*path, "point"),
                    f"point slot {point} is out of range: the trial has {slots} buttons "
                    f"(slots 0..{slots - 1})",
                )
        heard = self.string(item, path, "heard", "") or None
        return Utterance(text=text, point=point, heard=heard)

    def answers(self, answers: Any, path: FieldPath) -> tuple[str, ...]:
        """``answers = ["yes", "no, only the red ones"]``: each an answer the dialog reads."""
        if not isinstance(answers, list):
            self.fail(path, f"expected a list of answers, got {_shown(answers)}")
        checked = []
        for number, answer in enumerate(answers):
            if not isinstance(answer, str):
                self.fail((*path, number), f"expected a string, got {_shown(answer)}")
            try:
                act = parse(answer)
            except ParseError as error:
                self.fail((*path, number), f"not an answer Leo understands: {error.reason}")
            if not isinstance(act, Answer):
                self.fail((*path, number), f"{answer!r} is not an answer (yes, no, 'the colour "
                          "matters', 'no, only the red ones', ...)")
            checked.append(answer)
        return tuple(checked)

    def faults(self, faults: Any, path: FieldPath) -> tuple[int, ...]:
        """``faults = { fail_presses = [1, ...] }``: 1-based, distinct press indices."""
        self.keys(faults, path, _FAULT_KEYS)
        presses = faults.get("fail_presses", [])
        if not isinstance(presses, list):
            self.fail((*path, "fail_presses"), f"expected a list, got {_shown(presses)}")
        checked = [
            self.whole(press, (*path, "fail_presses", number), minimum=1)
            for number, press in enumerate(presses)
        ]
        for number, press in enumerate(checked):
            if press in checked[:number]:
                self.fail((*path, "fail_presses", number), f"press {press} is listed twice")
        return tuple(checked)

    def keys(
        self,
        table: Any,
        path: FieldPath,
        allowed: Iterable[str],
        required: Iterable[str] = (),
    ) -> None:
        """``table`` is a table with only ``allowed`` keys and every ``required`` one."""
        if not isinstance(table, dict):
            self.fail(path, f"expected a table, got {_shown(table)}")
        allowed = tuple(allowed)
        for key in table:
            if key not in allowed:
                close = difflib.get_close_matches(key, allowed, n=1)
                hint = f"did you mean {close[0]!r}? " if close else ""
                self.fail((*path, key), f"unknown key {key!r} ({hint}known: {', '.join(allowed)})")
        for key in required:
            if key not in table:
                self.fail(path, f"missing key {key!r}")

    def string(self, table: dict[str, Any], path: FieldPath, key: str, default: str) -> str:
        """A string-valued key of ``table``, or ``default`` when absent."""
        value = table.get(key, default)
        if not isinstance(value, str):
            self.fail((*path, key), f"expected a string, got {_shown(value)}")
        return value

    def state(self, value: Any, path: FieldPath) -> str:
        """A button state, "ON" or "OFF" (any case), upper-cased."""
        if not isinstance(value, str) or value.upper() not in STATES:
            self.fail(path, f"unknown state {_shown(value)} (known: {', '.join(STATES)})")
        return value.upper()

    def whole(self, value: Any, path: FieldPath, minimum: int) -> int:
        """A whole number (not a bool, float or string) of at least ``minimum``."""
        if isinstance(value, bool) or not isinstance(value, int):
            self.fail(path, f"expected a whole number, got {_shown(value)}")
        if value < minimum:
            self.fail(path, f"expected a whole number of at least {minimum}, got {value}")
        return value

    def rate(self, table: dict[str, Any], path: FieldPath, key: str, default: float) -> float:
        """A probability in [0, 1] under ``key``, or ``default`` when absent."""
        value = table.get(key, default)
        if isinstance(value, bool) or not isinstance(value, int | float) or not 0 <= value <= 1:
            self.fail((*path, key), f"expected a probability from 0 to 1, got {_shown(value)}")
        return float(value)


def parse_button(item: str) -> ButtonSpec:
    """One "colour:state" string such as "red:OFF" (either part in any case); raises
    ValueError with the reason. The one parser of button specs: scenarios and the command line."""
    if item.count(":") != 1:
        raise ValueError(f"expected 'colour:state' such as 'red:OFF', got {item!r}")
    color, state = (part.strip() for part in item.split(":"))
    if color.lower() not in COLORS:
        raise ValueError(f"unknown colour {color!r} (known: {', '.join(COLORS)})")
    if state.upper() not in STATES:
        raise ValueError(f"unknown state {state!r} (known: {', '.join(STATES)})")
    return ButtonSpec(color=color.lower(), state=state.upper())


def _shown(value: Any) -> str:
    """A value as the error message shows it, with its TOML kind."""
    kinds = {bool: "a boolean", str: "a string", float: "a float", int: "an integer"}
    kinds |= {list: "a list", dict: "a table"}
    kind = kinds.get(type(value), type(value).__name__)
    if isinstance(value, bool):
        return f"{str(value).lower()} ({kind})"
    return f"{value!r} ({kind})" if isinstance(value, str | float | int) else kind


def _field_name(path: FieldPath) -> str:
    """``("trials", 2, "faults", "fail_presses", 0)`` -> ``trials[2].faults.fail_presses[0]``."""
    name = ""
    for part in path:
        name += f"[{part}]" if isinstance(part, int) else f".{part}" if name else part
    return name


class _LocatorStopError(Exception):
    """Internal: the locator met text it does not follow; it keeps what it found so far."""


class _Locator:
    """The line of every key, table header and array item of a TOML text that tomllib accepted.

    A small scanner of TOML's structure (strings, comments, arrays, inline tables, headers), so a
    semantic error can name the line its field is written on.
    """

    _BARE_KEY = re.compile(r"[A-Za-z0-9_-]+")
    _SCALAR = re.compile(r"[^,\]}\n#]*")

    def __init__(self, text: str) -> None:
        self._text = text
        self._at = 0
        self._newlines = [match.start() for match in re.finditer("\n", text)]
        self._arrays_of_tables: dict[FieldPath, int] = {}
        self.lines: dict[FieldPath, int] = {}
        with contextlib.suppress(_LocatorStopError):
            self._document()

    def line_of(self, path: FieldPath) -> int | None:
        """The line of ``path``, or of its nearest enclosing field that has one."""
        for length in range(len(path), 0, -1):
            if path[:length] in self.lines:
                return self.lines[path[:length]]
        return None

    def _document(self) -> None:
        table: FieldPath = ()
        while self._skip(newlines=True) < len(self._text):
            start = self._at
            if self._text.startswith("[[", start):
                self._at += 2
                key = self._key()
                array = (*self._resolve(key[:-1]), key[-1])
                count = self._arrays_of_tables.get(array, 0)
                self._arrays_of_tables[array] = count + 1
                table = (*array, count)
                self._expect("]]")
            elif self._text[start] == "[":
                self._at += 1
                table = self._resolve(self._key())
                self._expect("]")
            else:
                self._pair(table)
                continue
            self._record(table, start)

    def _pair(self, table: FieldPath) -> None:
        """``key = value`` in ``table``."""
        start = self._at
        path = (*table, *self._key())
        self._record(path, start)
        self._skip(newlines=False)
        self._expect("=")
        self._value(path)

    def _value(self, path: FieldPath) -> None:
        self._skip(newlines=False)
        char = self._text[self._at : self._at + 1]
        if char == "[":
            self._items(path, close="]")
        elif char == "{":
            self._items(path, close="}")
        elif char in ('"', "'"):
            self._string()
        else:
            match = self._SCALAR.match(self._text, self._at)
            if match is None or not match.group().strip():
                raise _LocatorStopError
            self._at = match.end()

    def _items(self, path: FieldPath, close: str) -> None:
        """The items of an array (``close`` = "]") or the pairs of an inline table ("}")."""
        self._at += 1
        number = 0
        while self._skip(newlines=True) < len(self._text):
            if self._text[self._at] == close:
                self._at += 1
                return
            if close == "]":
                self._record((*path, number), self._at)
                self._value((*path, number))
            else:
                self._pair(path)
            self._skip(newlines=True)
            if self._text.startswith(",", self._at):
                self._at += 1
                number += 1
        raise _LocatorStopError

    def _key(self) -> tuple[str, ...]:
        """A dotted key, bare or quoted parts."""
        parts: list[str] = []
        while True:
            self._skip(newlines=False)
            if self._text[self._at : self._at + 1] in ('"', "'"):
                parts.append(self._string())
            else:
                match = self._BARE_KEY.match(self._text, self._at)
                if match is None:
                    raise _LocatorStopError
                parts.append(match.group())
                self._at = match.end()
            self._skip(newlines=False)
            if not self._text.startswith(".", self._at):
                return tuple(parts)
            self._at += 1

    def _string(self) -> str:
        """A basic, literal or multi-line string; returns its raw contents."""
        for quote in ('"""', "'''", '"', "'"):
            if self._text.startswith(quote, self._at):
                break
        start = self._at + len(quote)
        index = start
        while True:
            if quote[0] == '"' and self._text.startswith("\\", index):
                index += 2
            elif self._text.startswith(quote, index):
                self._at = index + len(quote)
                return self._text[start:index]
            elif index >= len(self._text):
                raise _LocatorStopError
            else:
                index += 1

    def _skip(self, newlines: bool) -> int:
        """Skip blanks and comments (and line breaks if ``newlines``); the new position."""
        blanks = " \t\r\n" if newlines else " \t"
        while self._at < len(self._text):
            char = self._text[self._at]
            if char in blanks:
                self._at += 1
            elif char == "#":
                end = self._text.find("\n", self._at)
                self._at = len(self._text) if end < 0 else end
            else:
                break
        return self._at

    def _expect(self, token: str) -> None:
        self._skip(newlines=False)
        if not self._text.startswith(token, self._at):
            raise _LocatorStopError
        self._at += len(token)

    def _resolve(self, key: tuple[str, ...]) -> FieldPath:
        """A header's key as a field path: an array of tables stands for its latest table."""
        path: FieldPath = ()
        for part in key:
            path = (*path, part)
            if path in self._arrays_of_tables:
                path = (*path, self._arrays_of_tables[path] - 1)
        return path

    def _record(self, path: FieldPath, position: int) -> None:
        self.lines.setdefault(path, bisect.bisect_left(self._newlines, position) + 1)
