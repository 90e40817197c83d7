"""Study files: the lessons, conditions and seeds of a study, whose product is its cells.

```toml
name = "quick"
description = "a handful of short cells"
seeds = [0, 1]                  # or a count: seeds = 3 is 0, 1, 2
turn_budget = 30                # teacher turns a simulated teacher may spend per session

[lessons]
builtin = ["fig2-buttons-on"]   # built-in scenarios
files = ["my-lesson.toml"]      # scenario files, relative to the study file
generated = { all-on = 2 }      # generated lessons per family (leo.scenarios.generator)
generator_seed = 0              # lesson i of a family is generated from seed generator_seed + i

[conditions]                    # each a list; the conditions are their product
learner = ["default", "paper"]  # built-in learners (leo.learners) or "module:factory"
questions = [true, false]       # whether Leo may ask (a learner that never asks: false)
teacher = ["demonstrating"]     # teacher strategies (leo.studies.conditions.TEACHERS)
fault_rate = [0.0, 0.2]         # probability that a press fails to light
speech_failure_rate = [0.0]     # probability that an utterance is not recognised
perception = ["state", "vision"]  # how Leo perceives (default: state)
speech = ["text", "asr"]        # hearing: the words as typed, or through sound (PocketSphinx)
speech_snr_db = [20, 10]        # the room's signal-to-noise ratios for speech = "asr"
```

``[[conditions]]`` (an array of such tables) gives several products; each table may name the
kinds of lesson it applies to, ``lessons = ["builtin", "files", "generated"]`` (default: all).
A cell is one lesson taught under one condition with one seed; a teacher strategy that teaches
from a ground truth skips lessons without one. A bad file is refused with a
:class:`StudyError` naming the file, the line, the field and the reason.
"""

from __future__ import annotations

import itertools
from collections.abc import Mapping, Sequence
from dataclasses import asdict, dataclass, field
from importlib import resources
from os import PathLike
from pathlib import Path
from typing import Any

from learning.errors import BoundsError
from learning.storage.bounds import read_bounded
from leo.learners import LearnerError, check_spec
from leo.scenarios.checker import SNR_RANGE
from leo.scenarios.errors import ScenarioError
from leo.scenarios.format import builtin_names, load_scenario
from leo.scenarios.generator import FAMILIES, Truth, generate
from leo.scenarios.locator import FieldPath
from leo.scenarios.scenario import Scenario
from leo.scenarios.toml import MAX_BYTES, TomlChecker, read_toml
from leo.studies.conditions import LEARNERS, PERCEPTIONS, SPEECH, TEACHERS, asks, truth_of

_BUILTIN = resources.files("leo.studies").joinpath("builtin")
"""The folder of the built-in studies."""
_TOP_KEYS = ("name", "description", "seeds", "turn_budget", "lessons", "conditions")
_LESSON_KEYS = ("builtin", "files", "generated", "generator_seed")
_CONDITION_KEYS = ("learner", "questions", "teacher", "fault_rate", "speech_failure_rate",
                   "perception", "speech", "speech_snr_db", "lessons")
LESSON_KINDS = ("builtin", "files", "generated")
"""The kinds of lesson a ``[[conditions]]`` table may apply to (``LessonRef.kind`` + "s")."""
DEFAULT_TURN_BUDGET = 60
_ALL_KINDS = frozenset(("builtin", "file", "generated"))


class StudyError(ScenarioError):
    """A study that cannot be run: the file, the line (where known), the field and the reason."""


@dataclass(frozen=True)
class LessonRef:
    """One lesson of a study: a built-in scenario, a scenario file, or a generated lesson."""

    kind: str
    """ "builtin", "file" or "generated"."""
    name: str
    """The built-in's name, the file's path, or the generated lesson's family."""
    seed: int = 0
    """The generator's seed (generated lessons only)."""

    @property
    def label(self) -> str:
        """The lesson's name in the results: the scenario's name, or ``family-seed``."""
        if self.kind == "generated":
            return f"{self.name}-{self.seed}"
        return Path(self.name).stem

    @property
    def family(self) -> str:
        """The goal family of a generated lesson; ``builtin`` or ``file`` otherwise."""
        return self.name if self.kind == "generated" else self.kind

    def load(self) -> tuple[Scenario, Truth | None]:
        """The lesson's scripted scenario and its ground truth, if it has one."""
        if self.kind == "generated":
            lesson = generate(self.name, self.seed)
            return lesson.scenario, lesson.truth
        scenario = load_scenario(self.name)
        return scenario, truth_of(scenario)


@dataclass(frozen=True)
class Condition:
    """What a session is taught under: the learner, the teacher, and the fault rates."""

    learner: str
    questions: bool
    teacher: str
    fault_rate: float = 0.0
    speech_failure_rate: float = 0.0
    perception: str = "state"
    speech: str = "text"
    """How Leo hears (leo.studies.conditions.SPEECH): "text", or "asr" through sound."""
    speech_snr_db: float | None = None
    """The room's SNR for ``speech = "asr"`` (None: no noise, or text)."""

    @property
    def name(self) -> str:
        """A short name, e.g. ``default+q/demonstrating/f0.2/s0`` (``/vision`` appended when
        Leo perceives through its eye camera, ``/asr10dB`` when it hears through sound at
        10 dB)."""
        asks = "+q" if self.questions else ""
        seen = "" if self.perception == "state" else f"/{self.perception}"
        heard = ""
        if self.speech == "asr":
            heard = "/asr" + ("" if self.speech_snr_db is None else f"{self.speech_snr_db:g}dB")
        return (f"{self.learner}{asks}/{self.teacher}/f{self.fault_rate:g}"
                f"/s{self.speech_failure_rate:g}{seen}{heard}")


@dataclass(frozen=True)
class Cell:
    """One session of a study: a lesson under a condition with a seed."""

    study: str
    lesson: LessonRef
    condition: Condition
    seed: int
    turn_budget: int = DEFAULT_TURN_BUDGET

    @property
    def key(self) -> str:
        """The cell's key in the results (unique within a study)."""
        return f"{self.lesson.label}|{self.condition.name}|{self.seed}"

    def to_json(self) -> dict:
        """The cell as plain data, for a worker process (see :func:`Cell.from_json`)."""
        return asdict(self)

    @classmethod
    def from_json(cls, data: dict) -> Cell:
        return cls(**{**data, "lesson": LessonRef(**data["lesson"]),
                      "condition": Condition(**data["condition"])})


@dataclass(frozen=True)
class Study:
    """A checked study: its lessons, conditions and seeds."""

    name: str
    description: str
    lessons: tuple[LessonRef, ...]
    conditions: tuple[Condition, ...]
    seeds: tuple[int, ...]
    applies: Mapping[Condition, frozenset[str]] = field(default_factory=dict)
    """The kinds of lesson (``LessonRef.kind``) each condition applies to (default: all)."""
    judged: frozenset[LessonRef] = frozenset()
    """The lessons with a ground truth (found when the study was checked)."""
    lengths: Mapping[LessonRef, int] = field(default_factory=dict)
    """Each lesson's utterances in its script: its length before it runs (a two-level
    lesson's are about three times a one-level one's, as are its sessions with any teacher)."""
    turn_budget: int = DEFAULT_TURN_BUDGET
    source: str = "<string>"

    @property
    def cells(self) -> list[Cell]:
        """Every cell: lessons x conditions x seeds, without the pairs that do not apply; seed
        by seed, so that a study stopped early has every lesson under every condition once."""
        return [
            Cell(self.name, lesson, condition, seed, self.turn_budget)
            for seed, lesson, condition in itertools.product(
                self.seeds, self.lessons, self.conditions)
            if (lesson in self.judged or not TEACHERS[condition.teacher].needs_truth)
            and lesson.kind in self.applies.get(condition, _ALL_KINDS)
        ]


def load_study(name_or_path: str | PathLike[str]) -> Study:
    """A built-in study by name, or a study file by path; raises :class:`StudyError`."""
    path = Path(name_or_path)
    if path.suffix == ".toml" or path.is_file():
        try:
            text = read_bounded(path, MAX_BYTES).decode("utf-8")
        except BoundsError as error:
            raise StudyError(str(path), str(error)) from None
        except (OSError, UnicodeDecodeError) as error:
            raise StudyError(str(path), f"cannot read the file: {error}") from None
        return parse_study(text, str(path), path.parent)
    resource = _BUILTIN.joinpath(f"{name_or_path}.toml")
    if not resource.is_file():
        raise StudyError(str(name_or_path), f"no such file or built-in study "
                         f"(built-ins: {', '.join(builtin_studies())})")
    text = resource.read_text(encoding="utf-8")
    return parse_study(text, f"leo/studies/builtin/{resource.name}", Path(str(_BUILTIN)))


def builtin_studies() -> list[str]:
    """The names of the built-in studies, sorted."""
    return sorted(item.name.removesuffix(".toml") for item in _BUILTIN.iterdir()
                  if item.name.endswith(".toml"))


def parse_study(text: str, file: str = "<string>", folder: Path = Path(".")) -> Study:
    """A study from TOML text; ``file`` names it in errors, ``folder`` anchors its files."""
    return _StudyChecker(text, file, folder).study(read_toml(text, file, StudyError))


class _StudyChecker(TomlChecker):
    """Checks a study document field by field (the scenario checker's field checks)."""

    error = StudyError

    def __init__(self, text: str, file: str, folder: Path) -> None:
        super().__init__(text, file)
        self._folder = folder

    def study(self, document: dict[str, Any]) -> Study:
        self.keys(document, (), _TOP_KEYS, required=("lessons", "conditions"))
        lessons = self.lessons(document["lessons"])
        groups = document["conditions"]
        if isinstance(groups, dict):
            groups = [groups]
        elif not isinstance(groups, list) or not groups:
            self.fail(("conditions",), "expected a [conditions] table or [[conditions]] tables")
        applies: dict[Condition, frozenset[str]] = {}
        for number, group in enumerate(groups):
            path: FieldPath = ("conditions",) if len(groups) == 1 and isinstance(
                document["conditions"], dict) else ("conditions", number)
            kinds = frozenset(kind.removesuffix("s") for kind in self.names(
                group, path, "lessons", LESSON_KINDS) or LESSON_KINDS)
            for condition in self.conditions(group, path):
                applies[condition] = applies.get(condition, frozenset()) | kinds
        seeds = self.seeds(document.get("seeds", 1))
        budget = self.whole(document.get("turn_budget", DEFAULT_TURN_BUDGET), ("turn_budget",),
                            minimum=1)
        loaded = {lesson: lesson.load() for lesson in lessons}
        return Study(
            name=self.string(document, (), "name", Path(self._file).stem),
            description=self.string(document, (), "description", ""),
            lessons=lessons, conditions=tuple(applies), seeds=seeds, turn_budget=budget,
            applies=applies,
            judged=frozenset(lesson for lesson, (_, truth) in loaded.items() if truth is not None),
            lengths={lesson: sum(len(trial.say) for trial in scenario.trials)
                     for lesson, (scenario, _) in loaded.items()},
            source=self._file,
        )

    def lessons(self, table: Any) -> tuple[LessonRef, ...]:
        path: FieldPath = ("lessons",)
        self.keys(table, path, _LESSON_KEYS)
        found = [LessonRef("builtin", name) for name in
                 self.names(table, path, "builtin", builtin_names())]
        for number, file in enumerate(self.strings(table, path, "files")):
            where = self._folder / file
            try:
                load_scenario(where)
            except ScenarioError as error:
                self.fail((*path, "files", number), f"{file}: {error.reason}")
            found.append(LessonRef("file", str(where)))
        generated = table.get("generated", {})
        self.keys(generated, (*path, "generated"), FAMILIES)
        start = self.whole(table.get("generator_seed", 0), (*path, "generator_seed"), minimum=0)
        counts = {family: self.whole(count, (*path, "generated", family), minimum=1)
                  for family, count in generated.items()}
        # Families interleaved, so that a study stopped early has some of each.
        found += sorted((LessonRef("generated", family, start + i)
                         for family, count in counts.items() for i in range(count)),
                        key=lambda lesson: (lesson.seed, list(counts).index(lesson.name)))
        if not found:
            self.fail(path, "a study needs at least one lesson (builtin, files or generated)")
        return tuple(found)

    def conditions(self, table: Any, path: FieldPath) -> tuple[Condition, ...]:
        self.keys(table, path, _CONDITION_KEYS, required=("learner", "teacher"))
        learners = self.learners(table, path)
        teachers = self.names(table, path, "teacher", TEACHERS)
        questions = [self.boolean(value, (*path, "questions", i))
                     for i, value in enumerate(self.items(table, path, "questions", [False]))]
        faults = self.rates(table, path, "fault_rate")
        speech = self.rates(table, path, "speech_failure_rate")
        seen = self.names(table, path, "perception", PERCEPTIONS) or ["state"]
        hearing = self.names(table, path, "speech", SPEECH) if "speech" in table else ["text"]
        snrs = [self.snr(value, (*path, "speech_snr_db", i)) for i, value
                in enumerate(self.items(table, path, "speech_snr_db", [None]))]
        return tuple(dict.fromkeys(
            Condition(learner, ask and learners[learner], teacher, fault, misheard, eyes,
                      heard, snr if heard == "asr" else None)
            for learner, ask, teacher, fault, misheard, eyes, heard, snr in itertools.product(
                learners, questions, teachers, faults, speech, seen, hearing, snrs)
        ))

    def learners(self, table: dict, path: FieldPath) -> dict[str, bool]:
        """The learners named (built-ins or ``module:factory``), each made once to check it,
        with whether it can ask."""
        names = self.strings(table, path, "learner")
        found: dict[str, bool] = {}
        for i, name in enumerate(names):
            where = (*path, "learner", i)
            if name not in LEARNERS:
                try:
                    check_spec(name)
                except LearnerError:
                    self.fail(where, f"unknown learner {name!r} (known: "
                              f"{', '.join(LEARNERS)}, or module:factory)")
            if name in found:
                self.fail((*path, "learner"), "a name is listed twice")
            try:
                found[name] = asks(name)
            except LearnerError as error:
                self.fail(where, error.reason)
        if not found:
            self.fail((*path, "learner"), "expected a list of one or more names")
        return found

    def snr(self, value: Any, path: FieldPath) -> float | None:
        low, high = SNR_RANGE
        if value is None:
            return None
        if isinstance(value, bool) or not isinstance(value, int | float) or not (
                low <= value <= high):
            self.fail(path, f"expected a number of dB from {low:g} to {high:g}")
        return float(value)

    def seeds(self, value: Any) -> tuple[int, ...]:
        if isinstance(value, int) and not isinstance(value, bool):
            return tuple(range(self.whole(value, ("seeds",), minimum=1)))
        if not isinstance(value, list) or not value:
            self.fail(("seeds",), "expected a count or a list of one or more seeds")
        seeds = tuple(self.whole(seed, ("seeds", i), minimum=0) for i, seed in enumerate(value))
        if len(set(seeds)) != len(seeds):
            self.fail(("seeds",), "a seed is listed twice")
        return seeds

    def items(self, table: dict, path: FieldPath, key: str, default: list) -> list:
        """A non-empty list under ``key``."""
        value = table.get(key, default)
        if not isinstance(value, list) or not value:
            self.fail((*path, key), "expected a list of one or more values")
        return value

    def strings(self, table: dict, path: FieldPath, key: str) -> list[str]:
        values = table.get(key, [])
        if not isinstance(values, list):
            self.fail((*path, key), "expected a list of strings")
        for i, value in enumerate(values):
            if not isinstance(value, str):
                self.fail((*path, key, i), "expected a string")
        return values

    def names(self, table: dict, path: FieldPath, key: str, known: Sequence[str]) -> list[str]:
        """A list of names, each one of ``known``."""
        names = self.strings(table, path, key)
        if key in table and not names and key != "lessons":
            self.fail((*path, key), "expected a list of one or more names")
        for i, name in enumerate(names):
            if name not in known:
                self.fail((*path, key, i), f"unknown {key} {name!r} (known: {', '.join(known)})")
        if len(set(names)) != len(names):
            self.fail((*path, key), "a name is listed twice")
        return names

    def boolean(self, value: Any, path: FieldPath) -> bool:
        if not isinstance(value, bool):
            self.fail(path, "expected true or false")
        return value

    def rates(self, table: dict, path: FieldPath, key: str) -> list[float]:
        values = self.items(table, path, key, [0.0])
        return [self.probability(value, (*path, key, i)) for i, value in enumerate(values)]

    def probability(self, value: Any, path: FieldPath) -> float:
        if isinstance(value, bool) or not isinstance(value, int | float) or not 0 <= value <= 1:
            self.fail(path, "expected a probability from 0 to 1")
        return float(value)
