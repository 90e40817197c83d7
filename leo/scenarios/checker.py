"""The scenario checker: a decoded scenario file into a :class:`Scenario`, or the first bad field.

Every field is checked before anything runs, and a refusal names the file, the line, the field and
the reason (a :class:`~leo.scenarios.errors.ScenarioError`).
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

from learning.storage.codec import MAX_NAME
from leo.scenarios.locator import FieldPath
from leo.scenarios.scenario import FEEDBACK, Scenario, Trial
from leo.scenarios.toml import TomlChecker, shown
from leo.vocabulary.buttons import (
    BUTTON_COUNTS,
    COLORS,
    MAX_BUTTONS,
    MIN_BUTTONS,
    ButtonSpec,
    parse_button,
)
from leo.vocabulary.dialog import (
    TASK_NAME,
    Answer,
    BeginTask,
    CanYou,
    DoTask,
    EndTask,
    ParseError,
    parse,
)
from leo.vocabulary.features import GOAL_FEATURES, LOCATIONS, OBJECT_TYPES
from leo.vocabulary.goal import GoalSpec
from leo.vocabulary.utterance import MAX_TEXT, MAX_UTTERANCES, Utterance

_TOP_KEYS = ("name", "description", "seed", "goals", "trials", "fault_rate", "speech_failure_rate",
             "speech_snr_db")
SNR_RANGE = (-10.0, 60.0)
"""The signal-to-noise ratios (dB) a scenario may set for ``--speech asr``."""
_TRIAL_KEYS = ("buttons", "say", "answers", "feedback", "faults", "fault_rate",
               "speech_failure_rate", "light", "led", "covers", "pointing_error")
_GOAL_KEYS = ("where", "state")
_FAULT_KEYS = ("fail_presses",)
_UTTERANCE_KEYS = ("text", "point", "heard")
_COVER_KEYS = ("button", "share")
MIN_LIGHT = 0.05
"""The dimmest room a trial may ask for (share of the normal light)."""
MAX_POINTING_ERROR = 30.0
"""The largest pointing error a trial may give the teacher (degrees)."""


class ScenarioChecker(TomlChecker):
    """Turns a decoded TOML document into a :class:`Scenario`, or fails at the first bad field."""

    def snr(self, document: dict[str, Any]) -> float | None:
        """``speech_snr_db``: the room's signal-to-noise ratio for ``--speech asr`` (None:
        no noise)."""
        value = document.get("speech_snr_db")
        low, high = SNR_RANGE
        if value is not None and (isinstance(value, bool) or not isinstance(value, int | float)
                                  or not low <= value <= high):
            self.fail(("speech_snr_db",), f"expected a number of dB from {low:g} to {high:g}, "
                      f"got {shown(value)}")
        return None if value is None else float(value)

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
            speech_snr_db=self.snr(document),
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
            if len(name) > MAX_NAME:
                self.fail(path, f"a task name has at most {MAX_NAME} characters, not {len(name)}")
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
            self.fail(path, f"expected a string, got {shown(value)}")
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
        if len(say) > MAX_UTTERANCES:
            self.fail((*path, "say"), f"{len(say)} utterances; a trial says at most "
                      f"{MAX_UTTERANCES}")
        feedback = trial.get("feedback")
        if feedback is not None and feedback not in FEEDBACK:
            self.fail(
                (*path, "feedback"),
                f"unknown feedback {shown(feedback)} (known: {', '.join(FEEDBACK)})",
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
            light=self.number(trial, path, "light", 1.0, (MIN_LIGHT, 1.0)),
            led=self.number(trial, path, "led", 1.0, (0.0, 1.0)),
            covers=self.covers(trial.get("covers", []), (*path, "covers"), len(buttons)),
            pointing_error=self.number(trial, path, "pointing_error", 0.0,
                                       (0.0, MAX_POINTING_ERROR)),
        )

    def number(self, table: dict[str, Any], path: FieldPath, key: str, default: float,
               bounds: tuple[float, float]) -> float:
        """A number from ``bounds[0]`` to ``bounds[1]`` under ``key``, or ``default``."""
        value = table.get(key, default)
        low, high = bounds
        if isinstance(value, bool) or not isinstance(value, int | float) or not (
                low <= value <= high):
            self.fail((*path, key), f"expected a number from {low:g} to {high:g}, "
                      f"got {shown(value)}")
        return float(value)

    def covers(self, covers: Any, path: FieldPath, slots: int) -> tuple[tuple[int, float], ...]:
        """``covers = [{ button = 1, share = 0.5 }]``: screens in front of buttons, each hiding
        a share (0 to 1, from Leo's side) of its cap from Leo's eye."""
        if not isinstance(covers, list):
            self.fail(path, f"expected a list of {{ button, share }} tables, got {shown(covers)}")
        checked: list[tuple[int, float]] = []
        for number, cover in enumerate(covers):
            self.keys(cover, (*path, number), _COVER_KEYS, required=_COVER_KEYS)
            button = self.whole(cover["button"], (*path, number, "button"), minimum=0)
            if button >= slots:
                self.fail((*path, number, "button"), f"button {button} is out of range: the "
                          f"trial has {slots} buttons (slots 0..{slots - 1})")
            if button in dict(checked):
                self.fail((*path, number, "button"), f"button {button} is covered twice")
            share = self.number(cover, (*path, number), "share", 0.0, (0.0, 1.0))
            if share == 0:
                self.fail((*path, number, "share"), "a cover hides more than nothing (0 < share)")
            checked.append((button, share))
        return tuple(checked)

    def buttons(self, buttons: Any, path: FieldPath) -> tuple[ButtonSpec, ...]:
        """The ``buttons`` list: 2 to 5 "colour:state" strings."""
        if not isinstance(buttons, list):
            self.fail(path, f"expected a list of 'colour:state' strings, got {shown(buttons)}")
        if len(buttons) not in BUTTON_COUNTS:
            self.fail(
                path, f"a trial has {MIN_BUTTONS} to {MAX_BUTTONS} buttons, got {len(buttons)}"
            )
        return tuple(self.button(item, (*path, slot)) for slot, item in enumerate(buttons))

    def button(self, item: Any, path: FieldPath) -> ButtonSpec:
        """One "colour:state" string, such as "red:OFF"."""
        if not isinstance(item, str):
            self.fail(path, f"expected 'colour:state' such as 'red:OFF', got {shown(item)}")
        try:
            return parse_button(item)
        except ValueError as error:
            self.fail(path, str(error))

    def utterance(self, item: Any, path: FieldPath, slots: int) -> Utterance:
        """One item of ``say``: a string, or a table { text, point, heard }."""
        if isinstance(item, str):
            item = {"text": item}
        self.keys(item, path, _UTTERANCE_KEYS, required=("text",))
        text = self.words(item, path, "text")
        point = item.get("point")
        if point is not None:
            point = self.whole(point, (*path, "point"), minimum=0)
            if point >= slots:
                self.fail(
                    (*path, "point"),
                    f"point slot {point} is out of range: the trial has {slots} buttons "
                    f"(slots 0..{slots - 1})",
                )
        heard = self.words(item, path, "heard") if item.get("heard", "") != "" else None
        utterance = Utterance(text=text, point=point, heard=heard)
        for key, act in (("text", utterance.act), ("heard", _act(heard))):
            name = _task_named(act)
            if name is not None and len(name) > MAX_NAME:
                self.fail((*path, key), f"a task name has at most {MAX_NAME} characters, "
                          f"not {len(name)}")
        return utterance

    def words(self, item: dict[str, Any], path: FieldPath, key: str) -> str:
        """The ``text`` or ``heard`` of an utterance: not empty, at most 500 characters."""
        words = self.string(item, path, key, "")
        if not words.strip():
            self.fail((*path, key), "the words are empty")
        if len(words) > MAX_TEXT:
            self.fail((*path, key), f"{len(words)} characters; at most {MAX_TEXT}")
        return words

    def answers(self, answers: Any, path: FieldPath) -> tuple[str, ...]:
        """``answers = ["yes", "no, only the red ones"]``: each an answer the dialog reads."""
        if not isinstance(answers, list):
            self.fail(path, f"expected a list of answers, got {shown(answers)}")
        checked = []
        for number, answer in enumerate(answers):
            if not isinstance(answer, str):
                self.fail((*path, number), f"expected a string, got {shown(answer)}")
            if len(answer) > MAX_TEXT:  # said as an utterance: the session's limit
                self.fail((*path, number), f"{len(answer)} characters; at most {MAX_TEXT}")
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
            self.fail((*path, "fail_presses"), f"expected a list, got {shown(presses)}")
        checked = [
            self.whole(press, (*path, "fail_presses", number), minimum=1)
            for number, press in enumerate(presses)
        ]
        for number, press in enumerate(checked):
            if press in checked[:number]:
                self.fail((*path, "fail_presses", number), f"press {press} is listed twice")
        return tuple(checked)


def _act(words: str | None) -> object:
    try:
        return None if words is None else parse(words)
    except ParseError:
        return None


def _task_named(act: object) -> str | None:
    """The task a dialog act names ("Let's learn X", "X is done", "Do X", "Can you X?")."""
    if isinstance(act, CanYou):
        act = act.act
    return act.task if isinstance(act, BeginTask | EndTask | DoTask) else None
