"""`leo plot REPORT.json --out FILE.png [--task X]`: one session's learning, as a picture.

Left, per task, the confidence Leo acted on in each trial where it did the task (below 0.5 it
acts tentatively) and, dashed and labelled so, the best hypothesis's posterior share after each
trial; right, the posterior of the most probable hypotheses of one task after each trial (the
transparency of the paper: what Leo believes, and how sure it is).
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

from learning.errors import BoundsError
from learning.storage.bounds import parse_bounded, read_bounded
from leo.errors import UsageError
from leo.paths import check_input, plan_outputs
from leo.vocabulary.transcript import HypothesisSummary

MAX_DEPTH = 256
"""The deepest nesting a report may have: a task's sub-tasks nest up to 64 levels, two each."""
_UNIT = {"type": ["number", "null"], "minimum": 0, "maximum": 1}
_GOAL = {"oneOf": [{"type": "null"}, {"type": "object"},
                   {"type": "array", "items": {"type": "object"}}]}
PLOTTED = {
    "type": "object",
    "required": ["trials"],
    "properties": {"trials": {"type": "array", "minItems": 1, "items": {
        "type": "object",
        "required": ["index", "task", "confidence", "top_hypotheses"],
        "properties": {
            "index": {"type": "integer"},
            "task": {"type": ["string", "null"]},
            "confidence": _UNIT,
            "posterior_share": _UNIT,
            "top_hypotheses": {"type": "array", "items": {
                "type": "object",
                "required": ["hypothesis", "posterior"],
                "properties": {
                    "hypothesis": {"type": "object", "required": ["executable"],
                                   "properties": {"executable": {"type": "string"},
                                                  "goal": _GOAL}},
                    "posterior": {"type": "number", "minimum": 0, "maximum": 1},
                },
            }},
        },
    }}},
}
"""What the plot reads of a report (docs/report.schema.json has all of it; older reports lack
some keys), with the types it needs."""


class PlotError(UsageError):
    """A report that cannot be plotted, or an output that cannot be written."""


def add_parser(subparsers: argparse._SubParsersAction) -> None:
    """Register `leo plot`."""
    parser = subparsers.add_parser(
        "plot", help="a session report's confidence and hypotheses per trial, as a PNG")
    parser.add_argument("report", help="a report written by leo teach --report")
    parser.add_argument("--out", required=True, help="PNG file to write")
    parser.add_argument("--task", help="the task whose hypotheses to show "
                        "(default: the last trial's)")
    parser.set_defaults(run=run)


def run(args: argparse.Namespace) -> int:
    report = read_report(check_input("report", args.report))
    out = plan_outputs({"--out": args.out}, {"report": args.report}, {"--out": ".png"})["--out"]
    task = args.task or next((t["task"] for t in reversed(report["trials"]) if t["task"]), None)
    if task is None:
        raise PlotError(f"{args.report}: no trial names a task; nothing to plot")
    if not any(t["task"] == task for t in report["trials"]):
        raise PlotError(f"--task {task}: no trial of {args.report} teaches it")
    with out.staged() as temporary:
        plot_report(report, task, temporary)
    print(f"wrote {out}")
    return 0


def read_report(path: Path) -> dict:
    """A session report, checked for what the plot needs."""
    import jsonschema
    from jsonschema.exceptions import best_match

    try:
        text = read_bounded(path).decode("utf-8")
        report = parse_bounded(lambda t: json.loads(t, parse_constant=_no_constant), text,
                               MAX_DEPTH)
    except (OSError, UnicodeDecodeError) as error:
        raise PlotError(f"{path}: cannot read it ({error})") from None
    except BoundsError as error:
        raise PlotError(f"{path}: {error}") from None
    except json.JSONDecodeError as error:
        raise PlotError(f"{path}:{error.lineno}: not JSON: {error.msg}") from None
    except ValueError as error:  # NaN or an infinity
        raise PlotError(f"{path}: not JSON: {error}") from None
    trials = report.get("trials") if isinstance(report, dict) else None
    if not isinstance(trials, list) or not trials:
        raise PlotError(f"{path}: trials: a report has a list of one or more trials")
    for number, trial in enumerate(trials):
        for key in ("task", "confidence", "top_hypotheses"):
            if not isinstance(trial, dict) or key not in trial:
                raise PlotError(f"{path}: trials[{number}].{key}: missing "
                                "(write the report with leo teach --report)")
    error = best_match(jsonschema.Draft202012Validator(PLOTTED).iter_errors(report))
    if error is not None:
        where = error.json_path.removeprefix("$.")
        raise PlotError(f"{path}: {where}: {error.message[:200]}")
    return report


def _no_constant(name: str) -> float:
    raise ValueError(f"{name} is not a number JSON can hold")


def plot_report(report: dict, task: str, out: Path) -> Path:
    """Draw the report's confidence per trial and ``task``'s top hypotheses per trial."""
    figure = report_figure(report, task)
    figure.savefig(out, dpi=110, format="png")
    plt.close(figure)
    return out


def report_figure(report: dict, task: str) -> plt.Figure:
    """The figure of :func:`plot_report`."""
    trials = report["trials"]
    figure, (left, right) = plt.subplots(1, 2, figsize=(13, 5),
                                         gridspec_kw={"width_ratios": [1, 1.6]})
    tasks = sorted({t["task"] for t in trials if t["task"]})
    for number, name in enumerate(tasks):
        color = f"C{number % 10}"
        for key, style, label in (("confidence", "-", "confidence acted on"),
                                  ("posterior_share", "--", "posterior share")):
            points = [(t["index"], t[key]) for t in trials
                      if t["task"] == name and t.get(key) is not None]
            if points:
                xs, ys = zip(*points, strict=True)
                left.plot(xs, ys, marker="o" if style == "-" else ".", linestyle=style,
                          color=color, label=f"{name}: {label}")
    left.axhline(0.5, color="grey", linestyle=":", linewidth=1)
    left.set(xlabel="trial", ylabel="confidence", ylim=(0, 1.02))
    left.set_title("Confidence Leo acted on (below 0.5: tentative)\n"
                   "dashed: the best hypothesis's posterior share after the trial", fontsize=10)
    left.set_xticks([t["index"] for t in trials])
    if left.get_legend_handles_labels()[0]:
        left.legend(fontsize=8)
    _posterior_map(right, [t for t in trials if t["task"] == task], task)
    figure.suptitle(f"{report.get('scenario', '')} (seed {report.get('seed', '?')})")
    figure.tight_layout()
    return figure


def _posterior_map(axes: plt.Axes, trials: list[dict], task: str) -> None:
    """Rows: every hypothesis that was among the top ones after some trial; columns: trials."""
    names: list[str] = []
    cells: dict[tuple[str, int], float] = {}
    for column, trial in enumerate(trials):
        for entry in trial["top_hypotheses"]:
            summary = HypothesisSummary.of(entry["hypothesis"])
            name = f"[{summary.executable}] {summary.goal_words()}"
            if name not in names:
                names.append(name)
            cells[name, column] = entry["posterior"]
    axes.set_title(f"Posterior of the top hypotheses of {task} after each trial")
    if not names:  # Leo never had a hypothesis of it (a "Do X" of a task it was not taught)
        axes.text(0.5, 0.5, f"no hypotheses of {task}", ha="center", va="center")
        axes.set_axis_off()
        return
    grid = [[cells.get((name, column), float("nan")) for column in range(len(trials))]
            for name in names]
    image = axes.imshow(grid, cmap="viridis", vmin=0, vmax=1, aspect="auto")
    for (name, column), p in cells.items():
        axes.text(column, names.index(name), f"{p:.2f}", ha="center", va="center",
                  color="white" if p < 0.6 else "black", fontsize=8)
    axes.set_xticks(range(len(trials)), [f"trial {t['index']}" for t in trials])
    axes.set_yticks(range(len(names)), [name[:60] for name in names], fontsize=7)
    plt.colorbar(image, ax=axes, fraction=0.04, label="posterior")
