"""Helpers for testing a learner of your own in your own CI (pytest or plain asserts).

```python
from leo.testing import check_learner

def test_my_learner_masters_all_on():
    check_learner("my_package.learner:make", families=["all-on"], min_mastery=1.0)
```

Each call teaches the learner the lesson benchmark's families in physics
(:mod:`leo.studies.benchmark`, versioned, so a threshold keeps its meaning across releases).
"""

from __future__ import annotations

from collections.abc import Sequence

from leo.studies.benchmark import FAMILY_NAMES, BenchmarkRow, format_rows, run_benchmark


def check_learner(learner: str, families: Sequence[str] = FAMILY_NAMES, *,
                  min_mastery: float = 0.0, max_turns: float | None = None,
                  workers: int = 1) -> list[BenchmarkRow]:
    """Run the benchmark for ``learner`` on ``families`` and fail (AssertionError, with the
    table beside the reference rows) unless every family with judged lessons is mastered at
    least at ``min_mastery`` and, if given, within ``max_turns`` mean teacher turns, and no
    session failed. Returns the rows."""
    rows = run_benchmark(learner, families, workers=workers)
    short = shortfalls(rows, min_mastery, max_turns)
    assert not short, (
        f"{learner} falls short on {', '.join(r.family for r in short)} (mastery at least "
        f"{min_mastery:.0%}{'' if max_turns is None else f', at most {max_turns} turns'}, "
        f"no failed session):\n{format_rows(rows, families)}")
    return rows


def shortfalls(rows: Sequence[BenchmarkRow], min_mastery: float = 0.0,
               max_turns: float | None = None) -> list[BenchmarkRow]:
    """The rows that miss the thresholds: a failed session, mastery below ``min_mastery``,
    or more than ``max_turns`` mean turns to mastery."""
    return [row for row in rows if row.failed or (row.mastery is not None and (
        row.mastery < min_mastery or (max_turns is not None and row.turns_to_mastery is not None
                                      and row.turns_to_mastery > max_turns)))]
