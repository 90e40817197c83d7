"""A study's results as pictures (matplotlib, Agg, PNG) and as a summary table.

Turns to mastery per condition with 95 % intervals, the mastery rate against the fault rate and
the speech failure rate (Wilson 95 % intervals), and the confidence per trial as learning curves.
"""

from __future__ import annotations

import math
from collections import defaultdict
from collections.abc import Callable, Iterable, Sequence
from dataclasses import dataclass
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
from matplotlib.ticker import MaxNLocator

Z95 = 1.96
"""The normal quantile of a two-sided 95 % interval."""
DODGE = 0.01
"""How far apart the lines of one rate are drawn, as a share of the rate's plotted span, so that
equal ones stay visible."""
RATE_MARGIN = 0.05
"""The least margin (in rate) either side of a rate's levels on its axis: one level is a point
in a readable axis, not a jitter."""


def mean_interval(values: Sequence[float]) -> tuple[float, float, float] | None:
    """The mean and its 95 % interval (normal approximation); None without values."""
    if not values:
        return None
    mean = sum(values) / len(values)
    if len(values) < 2:
        return mean, mean, mean
    sd = math.sqrt(sum((v - mean) ** 2 for v in values) / (len(values) - 1))
    half = Z95 * sd / math.sqrt(len(values))
    return mean, mean - half, mean + half


def rate_interval(successes: int, n: int) -> tuple[float, float, float] | None:
    """A rate and its Wilson 95 % interval; None when n is 0."""
    if n == 0:
        return None
    p = successes / n
    centre = (p + Z95**2 / (2 * n)) / (1 + Z95**2 / n)
    half = Z95 * math.sqrt(p * (1 - p) / n + Z95**2 / (4 * n**2)) / (1 + Z95**2 / n)
    return p, max(0.0, centre - half), min(1.0, centre + half)


def _by(rows: Iterable[dict], *keys: str) -> dict[tuple, list[dict]]:
    groups: dict[tuple, list[dict]] = defaultdict(list)
    for row in rows:
        groups[tuple(row[key] for key in keys)].append(row)
    return dict(sorted(groups.items(), key=lambda item: tuple(map(str, item[0]))))


def _conditions(sessions: Iterable[dict]) -> list[list[dict]]:
    """The sessions by condition: by learner, teacher, then the rates in numeric order (and
    then the name, which alone tells a ``vision`` condition from its ``state`` twin)."""
    return list(_by(sessions, "learner", "questions", "teacher", "fault_rate",
                    "speech_failure_rate", "condition").values())


def _learner(row: dict) -> str:
    """The condition without its fault rates: learner[+q]/teacher."""
    return f"{row['learner']}{'+q' if row['questions'] else ''}/{row['teacher']}"


def condition_labels(sessions: Sequence[dict]) -> dict[str, str]:
    """A readable label per condition name ("default+q/scripted/f0/s0" ->
    "default learner, asks / scripted teacher"), the rates named only where the study varies
    them ("press faults 10 %")."""
    varied = [key for key in RATE_NAMES if len({row[key] for row in sessions}) > 1]
    labels = {}
    for row in sessions:
        parts = [f"{row['learner']} learner{', asks' if row['questions'] else ''} / "
                 f"{row['teacher']} teacher"]
        parts += [f"{RATE_NAMES[key]} {100 * row[key]:g} %" for key in varied]
        labels[row["condition"]] = "\n".join(parts)
    return labels


def _readable(label: str) -> str:
    """A series label "default+q/demonstrating" as "default learner, asks / demonstrating
    teacher"."""
    learner, teacher = label.split("/", 1)
    asks = learner.endswith("+q")
    return f"{learner.removesuffix('+q')} learner{', asks' if asks else ''} / {teacher} teacher"


def _judged(rows: Iterable[dict]) -> list[dict]:
    """The sessions that ran and had a ground truth to judge mastery by."""
    return [row for row in rows if row["failure"] is None and row["mastered"] is not None]


SUMMARY_COLUMNS = ("condition", "cells", "failed", "mastered", "turns to mastery", "examples",
                   "questions")
"""The columns of the summary table (rates and means with their 95 % intervals)."""


def summary_rows(sessions: Sequence[dict]) -> list[tuple[str, ...]]:
    """One row per condition: sessions, failures, mastery rate, turns to mastery and more."""
    found = []
    for rows in _conditions(sessions):
        condition = rows[0]["condition"]
        judged = _judged(rows)
        mastered = [row for row in judged if row["mastered"]]
        rate = rate_interval(len(mastered), len(judged))
        turns = mean_interval([row["turns_to_mastery"] for row in mastered])
        ran = [row for row in rows if row["failure"] is None]
        examples = mean_interval([row["examples"] or 0 for row in ran])
        asked = mean_interval([row["questions_asked"] or 0 for row in ran])
        found.append((condition, str(len(rows)), str(len(rows) - len(ran)), _rate(rate),
                      _mean(turns), f"{(examples or (0,))[0]:.2f}", f"{(asked or (0,))[0]:.2f}"))
    return found


def summary_table(sessions: Sequence[dict]) -> str:
    """The summary rows as text, one line per condition."""
    widths = (40, 5, 6, 16, 22, 8, 9)
    lines = [(SUMMARY_COLUMNS, "header"), *((row, "") for row in summary_rows(sessions))]
    return "\n".join(
        " ".join(value.ljust(width) if number == 0 else value.rjust(width)
                 for number, (value, width) in enumerate(zip(row, widths, strict=True)))
        for row, _ in lines)


def table_plot(sessions: Sequence[dict], trials: Sequence[dict], out: Path) -> Path:
    """The summary table as a picture."""
    rows = summary_rows(sessions)
    figure, axes = plt.subplots(figsize=(12, 0.45 * len(rows) + 1.0))
    axes.axis("off")
    table = axes.table(cellText=[list(row) for row in rows] or [["-"] * len(SUMMARY_COLUMNS)],
                       colLabels=SUMMARY_COLUMNS, loc="center", cellLoc="center")
    table.auto_set_font_size(False)
    table.set_fontsize(9)
    table.auto_set_column_width(list(range(len(SUMMARY_COLUMNS))))
    table.scale(1, 1.4)
    return _save(figure, out)


def _rate(rate: tuple[float, float, float] | None) -> str:
    if rate is None:
        return "-"
    return f"{100 * rate[0]:.0f} % [{100 * rate[1]:.0f}, {100 * rate[2]:.0f}]"


def _mean(mean: tuple[float, float, float] | None) -> str:
    if mean is None:
        return "-"
    return f"{mean[0]:.1f} [{mean[1]:.1f}, {mean[2]:.1f}]"


def turns_plot(sessions: Sequence[dict], trials: Sequence[dict], out: Path) -> Path:
    """Teacher turns to mastery per condition (mean, 95 % interval), mastery rate on top."""
    return _save(turns_figure(sessions), out)


def turns_figure(sessions: Sequence[dict]) -> plt.Figure:
    """The figure of :func:`turns_plot`."""
    groups = _conditions(sessions)
    labels = condition_labels(sessions)
    figure, axes = plt.subplots(figsize=(max(6.0, 2.0 * len(groups) + 2), 4.8))
    for x, rows in enumerate(groups):
        judged = _judged(rows)
        mastered = [row["turns_to_mastery"] for row in judged if row["mastered"]]
        turns = mean_interval(mastered)
        if turns is None:
            continue
        mean, low, high = turns
        axes.bar(x, mean, color=f"C{x % 10}", alpha=0.8)
        axes.errorbar(x, mean, yerr=[[mean - low], [high - mean]], color="black", capsize=5)
        axes.annotate(_counts(len(rows), len(judged), len(mastered)), (x, high),
                      textcoords="offset points", xytext=(0, 6), ha="center", fontsize=8)
    axes.set_xticks(range(len(groups)), [labels[rows[0]["condition"]] for rows in groups],
                    fontsize=8)
    axes.set_ylabel("teacher turns to mastery")
    axes.set_title("Teacher turns to mastery (mean, 95 % interval; mastered sessions)")
    axes.margins(y=0.25)
    return figure


def _counts(cells: int, judged: int, mastered: int) -> str:
    """A bar's note: the mastery rate and n, the condition's cells (and how many of them had a
    ground truth to be judged by, where not all)."""
    note = f"{100 * mastered / judged:.0f} % mastered\nn={cells}"
    return note if judged == cells else f"{note} ({judged} judged)"


FAULT_AXES = (("fault_rate", "speech_failure_rate"), ("speech_failure_rate", "fault_rate"))
"""The rates mastery is plotted against, each with the rate held at its lowest meanwhile."""
RATE_NAMES = {"fault_rate": "press fault rate", "speech_failure_rate": "speech failure rate"}

Interval = tuple[float, float, float]


@dataclass(frozen=True)
class FaultSeries:
    """One line of the mastery-vs-faults plot: a learner and teacher along one rate, the other
    rate held; per value of the rate, the mastery rate (Wilson) and the turns to mastery (mean),
    each with its 95 % interval (None: no judged or no mastered session there)."""

    label: str
    axis: str
    held: float
    points: tuple[tuple[float, Interval | None, Interval | None], ...]


def fault_series(sessions: Sequence[dict]) -> list[FaultSeries]:
    """The lines of the mastery-vs-faults plot: for each rate, the learners and teachers that
    the study varies along it (all of them if none), the other rate at its lowest."""
    judged = _judged(sessions)
    found = []
    for axis, other in FAULT_AXES:
        held = min((row[other] for row in judged), default=0.0)
        groups = _by([row for row in judged if row[other] == held],
                     "learner", "questions", "teacher")
        varied = [rows for rows in groups.values() if len({row[axis] for row in rows}) > 1]
        for rows in varied or groups.values():
            points = tuple(
                (x, rate_interval(sum(bool(r["mastered"]) for r in group), len(group)),
                 mean_interval([r["turns_to_mastery"] for r in group if r["mastered"]]))
                for (x,), group in _by(rows, axis).items())
            found.append(FaultSeries(_learner(rows[0]), axis, held, points))
    return found


def mastery_plot(sessions: Sequence[dict], trials: Sequence[dict], out: Path) -> Path:
    """The mastery rate and the turns to mastery against the fault rate and against the speech
    failure rate (:func:`fault_series`), with their 95 % intervals."""
    return _save(mastery_figure(sessions), out)


def mastery_figure(sessions: Sequence[dict]) -> plt.Figure:
    """The figure of :func:`mastery_plot`; a rate with one level shows it as one tick."""
    figure, panels = plt.subplots(2, 2, figsize=(11, 8), sharex="col", sharey="row")
    series = fault_series(sessions)
    for column, (axis, other) in enumerate(FAULT_AXES):
        lines = [line for line in series if line.axis == axis]
        levels = sorted({point[0] for line in lines for point in line.points}) or [0.0]
        low, high = levels[0] - RATE_MARGIN, levels[-1] + RATE_MARGIN
        for number, line in enumerate(lines):
            shift = DODGE * (high - low) * (number - (len(lines) - 1) / 2)
            for row in (0, 1):  # the mastery rates, then the turns
                points = [(point[0] + shift, *point[1 + row]) for point in line.points
                          if point[1 + row] is not None]
                if points:
                    _interval_line(panels[row][column], points, _readable(line.label),
                                   f"C{number % 10}")
        held = lines[0].held if lines else 0.0
        panels[1][column].set_xlabel(f"{RATE_NAMES[axis]} ({RATE_NAMES[other]} {held:g})")
        panels[1][column].set_xlim(low, high)
        panels[1][column].set_xticks(levels, [f"{level:g}" for level in levels])
        panels[0][column].legend(fontsize=8)
        for axes in panels[:, column]:
            axes.grid(alpha=0.3)
    panels[0][0].set_ylim(-0.05, 1.05)
    panels[0][0].set_ylabel("mastery rate (Wilson 95 %)")
    panels[1][0].set_ylabel("teacher turns to mastery (95 %)")
    figure.suptitle("Mastery and teacher turns to mastery against faults")
    return figure


def _interval_line(axes: plt.Axes, points: list[tuple[float, float, float, float]],
                   label: str, color: str) -> None:
    """A line through (x, value) with the interval (low, high) as error bars (an interval
    that rounding leaves a hair short of its value, as at a 100 % rate, draws as none)."""
    xs, values, lows, highs = zip(*points, strict=True)
    below = [max(0.0, v - lo) for v, lo in zip(values, lows, strict=True)]
    above = [max(0.0, hi - v) for v, hi in zip(values, highs, strict=True)]
    axes.errorbar(xs, values, yerr=[below, above], marker="o", capsize=4, label=label,
                  color=color)


def confidence_plot(sessions: Sequence[dict], trials: Sequence[dict], out: Path) -> Path:
    """The learning curves: per condition and trial, the mean confidence Leo acted on when it
    did the task (solid, with its 95 % interval) and the best hypothesis's posterior share after
    the trial (dashed, labelled so)."""
    return _save(confidence_figure(sessions, trials), out)


def confidence_figure(sessions: Sequence[dict], trials: Sequence[dict]) -> plt.Figure:
    """The figure of :func:`confidence_plot`."""
    condition = {(row["study"], row["cell"]): row["condition"] for row in sessions}
    labels = condition_labels(sessions)
    rows = [{**trial, "condition": condition[trial["study"], trial["cell"]]} for trial in trials]
    figure, axes = plt.subplots(figsize=(9, 5))
    for number, ((name,), group) in enumerate(_by(rows, "condition").items()):
        color, label = f"C{number % 10}", labels[name].replace("\n", ", ")
        acted = _curve(group, "confidence")
        if acted:
            xs, means, lows, highs = zip(*acted, strict=True)
            axes.plot(xs, means, marker="o", label=f"{label}: confidence acted on", color=color)
            axes.fill_between(xs, lows, highs, alpha=0.15, color=color)
        share = _curve(group, "posterior_share")
        if share:
            xs, means = zip(*((point[0], point[1]) for point in share), strict=True)
            axes.plot(xs, means, linestyle="--", marker=".", color=color, alpha=0.7,
                      label=f"{label}: posterior share")
    axes.axhline(0.5, color="grey", linestyle=":", linewidth=1)
    axes.set_xlabel("trial")
    axes.xaxis.set_major_locator(MaxNLocator(integer=True))
    axes.set_ylabel("confidence")
    axes.set_ylim(0, 1.02)
    axes.set_title("Confidence Leo acted on per trial (mean, 95 %; below 0.5 it is tentative)\n"
                   "dashed: the best hypothesis's posterior share after the trial", fontsize=10)
    if axes.lines[1:]:
        axes.legend(fontsize=7)
    axes.grid(alpha=0.3)
    return figure


def _curve(rows: Sequence[dict], key: str) -> list[tuple[int, float, float, float]]:
    """(trial, mean, low, high) of a trial column over the rows that have it, by trial."""
    found = []
    for (index,), at in _by([row for row in rows if row.get(key) is not None], "trial").items():
        found.append((index, *mean_interval([row[key] for row in at])))
    return sorted(found)


def _save(figure: plt.Figure, out: Path) -> Path:
    figure.tight_layout()
    figure.savefig(out, dpi=110, format="png")
    plt.close(figure)
    return out


PLOTS: dict[str, Callable[[Sequence[dict], Sequence[dict], Path], Path]] = {
    "turns-to-mastery.png": turns_plot,
    "mastery-vs-faults.png": mastery_plot,
    "confidence-per-trial.png": confidence_plot,
    "summary.png": table_plot,
}
"""The plots of a study by file name, each drawn from the session and trial rows."""
