"""The lesson benchmark: any learner on a fixed, versioned set of lessons, beside ours.

``leo study benchmark --learner module:factory`` (or :func:`run_benchmark` from Python, or
:func:`leo.testing.check_learner` in a user's own tests) teaches the learner every lesson of
:data:`LESSONS` (version :data:`VERSION`) in physics: the built-in scenarios as scripted, and
the first lessons of each generated family taught from their ground truth by the demonstrating
teacher. Per family it reports how many lessons the learner mastered, the teacher turns to
mastery and the questions it asked, with our two learners' figures of the same version as
reference rows (:data:`REFERENCE`, measured once with this code). A new set of lessons is a new
version, so numbers of one version stay comparable across releases.
"""

from __future__ import annotations

import json
import re
import tempfile
from collections.abc import Sequence
from dataclasses import asdict, dataclass
from importlib import resources
from pathlib import Path

from leo.errors import UsageError
from leo.scenarios.generator import FAMILIES
from leo.studies.runner import run_study
from leo.studies.store import Store
from leo.studies.study import Study, parse_study

VERSION = 1
"""The version of the lesson set; bump it (and re-measure :data:`REFERENCE`) when it changes."""
BUILTINS = ("ask-first", "button-on-subtask", "can-you", "contradiction", "fig2-buttons-on",
            "just-do-it", "labelling", "narrow-goal", "new-layout", "on-then-off",
            "parse-failure", "refinement", "two-colours")
"""Version 1's built-in scenarios, by name: built-ins added later are not in it."""
GENERATED_PER_FAMILY = 2
"""Generated lessons per family (generator seeds 0 and 1)."""
TURN_BUDGET = 40
BUILTIN_FAMILY = "builtin"
FAMILY_NAMES = (BUILTIN_FAMILY, *FAMILIES)
"""The families a benchmark may be limited to."""
REFERENCE_LEARNERS = ("default", "paper")
_REFERENCE = resources.files("leo.studies").joinpath("builtin", f"benchmark-v{VERSION}.json")


class BenchmarkError(UsageError):
    """A benchmark that cannot run: an unknown family, say."""


@dataclass(frozen=True)
class BenchmarkRow:
    """One learner's figures on one family of lessons."""

    learner: str
    family: str
    lessons: int
    judged: int
    """Lessons with a ground truth (the others cannot be mastered or failed)."""
    mastered: int
    turns_to_mastery: float | None
    """Mean teacher turns before the attempts that showed mastery, over the mastered lessons."""
    questions: float
    """Mean questions asked per lesson."""
    failed: int
    """Lessons whose session raised (the learner's error, shown by ``leo study --status``)."""

    @property
    def mastery(self) -> float | None:
        return self.mastered / self.judged if self.judged else None

    def __str__(self) -> str:
        rate = f"{self.mastered}/{self.judged}" if self.judged else "-"
        turns = "-" if self.turns_to_mastery is None else f"{self.turns_to_mastery:.1f}"
        failed = f"  ({self.failed} failed)" if self.failed else ""
        return (f"{self.learner:<28} {self.family:<12} {self.lessons:>7} {rate:>8} "
                f"{turns:>16} {self.questions:>9.2f}{failed}")


HEADER = (f"{'learner':<28} {'family':<12} {'lessons':>7} {'mastered':>8} "
          f"{'turns to mastery':>16} {'questions':>9}")


def study_text(learner: str, families: Sequence[str] = FAMILY_NAMES) -> str:
    """The benchmark as a study file, for one learner and some families."""
    generated = ", ".join(f"{f} = {GENERATED_PER_FAMILY}" for f in families if f in FAMILIES)
    builtins = ", ".join(f'"{name}"' for name in BUILTINS) \
        if BUILTIN_FAMILY in families else ""
    tables = []
    if builtins:
        tables.append(f'[[conditions]]\nlessons = ["builtin"]\nlearner = ["{learner}"]\n'
                      'questions = [true]\nteacher = ["scripted"]\n')
    if generated:
        tables.append(f'[[conditions]]\nlessons = ["generated"]\nlearner = ["{learner}"]\n'
                      'questions = [true]\nteacher = ["demonstrating"]\n')
    lessons = ([f"builtin = [{builtins}]"] if builtins else []) + \
        ([f"generated = {{ {generated} }}"] if generated else [])
    name = re.sub(r"[^\w.-]+", "-", learner)
    return "\n".join([
        f'name = "benchmark-v{VERSION}-{name}"',
        f'description = "the lesson benchmark, version {VERSION}"',
        "seeds = [0]", f"turn_budget = {TURN_BUDGET}", "", "[lessons]", *lessons, "",
        *tables])


def benchmark_study(learner: str, families: Sequence[str] | None = None) -> Study:
    """The checked study of the benchmark (the learner is imported and tried here)."""
    families = tuple(families) if families is not None else FAMILY_NAMES
    unknown = [f for f in families if f not in FAMILY_NAMES]
    if unknown or not families:
        raise BenchmarkError(f"--families {','.join(families)}: unknown family "
                             f"{', '.join(unknown) or '(none given)'} (known: "
                             f"{', '.join(FAMILY_NAMES)})")
    return parse_study(study_text(learner, families), f"benchmark v{VERSION}")


def run_benchmark(learner: str, families: Sequence[str] | None = None, *, workers: int = 1,
                  db: Path | None = None, progress: bool = False) -> list[BenchmarkRow]:
    """Run the benchmark for ``learner`` (a built-in name or ``module:factory``); one row
    per family. ``db`` keeps the sessions (a re-run resumes); default: a temporary file."""
    study = benchmark_study(learner, families)
    with tempfile.TemporaryDirectory() as folder:
        store = Store(db if db is not None else Path(folder) / "benchmark.sqlite")
        try:
            run_study(study, store, workers=workers, progress=progress)
            sessions = store.sessions(study.name)
        finally:
            store.close()
    return rows_of(learner, sessions)


def rows_of(learner: str, sessions: Sequence[dict]) -> list[BenchmarkRow]:
    """The per-family rows of a benchmark's session rows."""
    rows = []
    for family in FAMILY_NAMES:
        group = [s for s in sessions if s["family"] == family]
        if not group:
            continue
        judged = [s for s in group if s["mastered"] is not None]
        mastered = [s for s in judged if s["mastered"]]
        turns = [s["turns_to_mastery"] for s in mastered]
        rows.append(BenchmarkRow(
            learner, family, len(group), len(judged), len(mastered),
            round(sum(turns) / len(turns), 2) if turns else None,
            round(sum(s["questions_asked"] or 0 for s in group) / len(group), 2),
            sum(s["failure"] is not None for s in group)))
    return rows


def reference() -> list[BenchmarkRow]:
    """Our two learners' rows of this version, as measured."""
    data = json.loads(_REFERENCE.read_text(encoding="utf-8"))
    if data["version"] != VERSION:
        raise BenchmarkError(f"{_REFERENCE.name}: version {data['version']}, not {VERSION}")
    return [BenchmarkRow(**row) for row in data["rows"]]


def format_rows(rows: Sequence[BenchmarkRow], families: Sequence[str] | None = None,
                with_reference: bool = True) -> str:
    """The rows as a table, each family's reference rows under it."""
    shown = set(families) if families is not None else set(FAMILY_NAMES)
    lines = [f"lesson benchmark v{VERSION}", HEADER]
    references = reference() if with_reference else []
    for family in FAMILY_NAMES:
        if family not in shown:
            continue
        lines += [str(r) for r in rows if r.family == family]
        lines += [f"{r!s}  (reference)" for r in references if r.family == family]
    return "\n".join(lines)


def write_reference(workers: int = 1) -> Path:
    """Measure our two learners and write :data:`REFERENCE`'s file (run by hand)."""
    rows = [row for learner in REFERENCE_LEARNERS for row in run_benchmark(learner,
                                                                          workers=workers)]
    path = Path(str(_REFERENCE))
    path.write_text(json.dumps({"version": VERSION, "rows": [asdict(r) for r in rows]},
                               indent=1) + "\n", encoding="utf-8")
    return path


if __name__ == "__main__":
    print(f"wrote {write_reference()}")
