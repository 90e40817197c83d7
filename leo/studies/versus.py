"""The tutelage-vs-Q-learning table and plot, from the ``tutelage-vs-qlearning`` study's rows.

For each learner and number of buttons: what the teacher spent before the attempt that showed
mastery (Q-learning: the episodes until its greedy policy was optimal; tutelage: the lesson
before its test) — Leo's presses (its own and those the teacher asked for), the teacher's
utterances, the goal visits the teacher rewarded with "Good!", and the sim seconds of the
teacher's time — as the mean with the smallest and largest over the seeds.

    python -m leo.studies.versus out/studies/tutelage-vs-qlearning.sqlite \
        docs/tutelage-vs-qlearning.png
"""

from __future__ import annotations

import sys
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

from leo.studies.store import Store

STUDY = "tutelage-vs-qlearning"
MEASURES = ("presses", "utterances", "rewards", "sim_time_s")
ORDER = ("qlearning", "qlearning-seeded", "default", "paper")


@dataclass(frozen=True)
class Spent:
    """What one session's teacher spent before the attempt that showed mastery."""

    learner: str
    buttons: int
    mastered: bool
    presses: int
    utterances: int
    rewards: int
    sim_time_s: float


def spent(session: dict, trials: Sequence[dict]) -> Spent:
    """The figures of one session from its trial rows."""
    tested = [t for t in trials if t["unaided"] is not None]
    before = [t for t in trials if not tested or t["trial"] < tested[-1]["trial"]]
    buttons = len(trials[0]["buttons"].split(",")) if trials else 0
    return Spent(
        session["learner"], buttons, bool(session["mastered"]),
        sum(t["presses"] or 0 for t in before), sum(t["turns"] for t in before),
        sum(t["kind"] == "episode" and t["turns"] == 2 for t in before),
        before[-1]["sim_time_s"] if before else 0.0)


def table_rows(sessions: Sequence[dict], trials: Sequence[dict]) -> list[dict]:
    """One row per learner and number of buttons: sessions, mastered, and each measure's
    mean, min and max."""
    by_cell: dict[str, list[dict]] = {}
    for trial in trials:
        by_cell.setdefault(trial["cell"], []).append(trial)
    found = [spent(s, by_cell.get(s["cell"], [])) for s in sessions if s["failure"] is None]
    rows = []
    for buttons in sorted({f.buttons for f in found}):
        for learner in ORDER:
            group = [f for f in found if f.learner == learner and f.buttons == buttons]
            if not group or (learner == "qlearning-seeded" and buttons != 3):
                continue  # seeding applies to three buttons only
            row = {"learner": learner, "buttons": buttons, "sessions": len(group),
                   "mastered": sum(f.mastered for f in group)}
            for measure in MEASURES:
                values = [getattr(f, measure) for f in group]
                row[measure] = (sum(values) / len(values), min(values), max(values))
            rows.append(row)
    return rows


def _cell(stats: tuple[float, float, float], digits: int = 1) -> str:
    """The mean (one decimal) with the smallest and largest (``digits`` decimals)."""
    mean, low, high = stats
    return f"{mean:.1f} ({low:.{digits}f} to {high:.{digits}f})"


def markdown(rows: Sequence[dict]) -> str:
    """The table as Markdown, for the README."""
    lines = ["| buttons | learner | mastered | presses | teacher utterances | 'Good!' at the goal "
             "| teacher's time (sim s) |", "|---|---|---|---|---|---|---|"]
    for row in rows:
        lines.append(
            f"| {row['buttons']} | {row['learner']} | {row['mastered']}/{row['sessions']} | "
            f"{_cell(row['presses'], 0)} | {_cell(row['utterances'], 0)} | "
            f"{_cell(row['rewards'], 0)} | {_cell(row['sim_time_s'])} |")
    return "\n".join(lines)


def plot(rows: Sequence[dict], out: Path) -> Path:
    """Presses and the teacher's sim seconds to mastery, per learner, for each number of
    buttons (bars: the mean; whiskers: the smallest and largest)."""
    figure, axes = plt.subplots(1, 2, figsize=(10, 4))
    groups = sorted({row["buttons"] for row in rows})
    learners = [name for name in ORDER if any(row["learner"] == name for row in rows)]
    width = 0.8 / len(learners)
    for axis, measure, label in ((axes[0], "presses", "presses until mastery"),
                                 (axes[1], "sim_time_s", "teacher's time until mastery (sim s)")):
        for i, learner in enumerate(learners):
            xs, means, errors = [], [], [[], []]
            for g, buttons in enumerate(groups):
                row = next((r for r in rows if r["learner"] == learner
                            and r["buttons"] == buttons), None)
                if row is None:
                    continue
                mean, low, high = row[measure]
                xs.append(g + (i - (len(learners) - 1) / 2) * width)
                means.append(mean)
                errors[0].append(max(mean - low, 0.0))  # a mean equal to the smallest: 0
                errors[1].append(max(high - mean, 0.0))
            axis.bar(xs, means, width, yerr=errors, capsize=3, label=learner)
        axis.set_xticks(range(len(groups)), [f"{b} buttons" for b in groups])
        axis.set_ylabel(label)
        axis.grid(axis="y", alpha=0.3)
    axes[0].legend()
    figure.suptitle("Q-learning in the loop (rewarded by 'Good!') vs tutelage (one lesson)")
    figure.tight_layout()
    figure.savefig(out, dpi=100)
    plt.close(figure)
    return out


def main(argv: Sequence[str]) -> int:
    """``python -m leo.studies.versus DB.sqlite OUT.png``: print the table, write the plot."""
    db, out = Path(argv[0]), Path(argv[1])
    store = Store(db)
    try:
        rows = table_rows(store.sessions(STUDY), store.trials(STUDY))
    finally:
        store.close()
    print(markdown(rows))
    print(f"wrote {plot(rows, out)}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
