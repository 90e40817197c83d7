"""`leo study STUDY|NAME [--workers N] [--ray ADDRESS|local] [--db FILE] [--plots DIR]`, and
`leo study benchmark --learner NAME|module:factory [--families F,...] [--json FILE]`;
`leo study --status DB`.

Every argument is checked before any cell runs (exit 2 with the argument and the reason); then
the cells not yet in the database run, the summary table is printed and the plots written.
``--status`` reads a results database (while its study runs, or after) and prints where each
study in it stands.
"""

from __future__ import annotations

import argparse
import dataclasses
import sys
import time
from pathlib import Path

from leo.arguments import int_in, learner_spec
from leo.errors import UsageError
from leo.paths import check_output, plan_outputs
from leo.studies.plots import PLOTS, summary_table
from leo.studies.runner import check_ray, default_workers, run_study
from leo.studies.store import Progress, Store
from leo.studies.study import builtin_studies, load_study
from leo.vocabulary.transcript import printable

DEFAULT_DB = Path("out/studies")
"""Where a study's database goes by default: ``out/studies/<study name>.sqlite``."""
WORKERS = int_in(1, 1024)
BENCHMARK = "benchmark"
"""The study name that runs the lesson benchmark (:mod:`leo.studies.benchmark`)."""
LEARNER = learner_spec(("default", "paper", "qlearning", "qlearning-seeded"))
"""leo.learners.BUILTIN's names, spelled out so that parsing arguments imports no learner."""


def add_parser(subparsers: argparse._SubParsersAction) -> None:
    """Register `leo study`."""
    parser = subparsers.add_parser(
        "study", help="many lessons, teachers, conditions and seeds; results in SQLite")
    parser.add_argument("study", nargs="?", help=f"a study file (TOML), a built-in: "
                        f"{', '.join(builtin_studies())}; or {BENCHMARK} (the lesson "
                        "benchmark, with --learner)")
    parser.add_argument("--workers", type=WORKERS, default=None,
                        help=f"worker processes, or Ray CPUs for --ray local, {WORKERS} "
                        "(default: the number of cores)")
    parser.add_argument("--ray", metavar="ADDRESS|local",
                        help="run on the Ray cluster at ADDRESS (HOST:6379), or start a local one")
    parser.add_argument("--db", help=f"results database (default: {DEFAULT_DB}/<study>.sqlite); "
                        "a re-run skips the cells it holds")
    parser.add_argument("--plots", help="write the plots (PNG) into this folder")
    parser.add_argument("--no-progress", action="store_true", help="no progress bar")
    parser.add_argument("--learner", type=LEARNER,
                        help=f"{BENCHMARK} only: the learner to benchmark, {LEARNER}")
    parser.add_argument("--families", help=f"{BENCHMARK} only: the lesson families, comma "
                        "separated (default: all)")
    parser.add_argument("--json", help=f"{BENCHMARK} only: write the rows here")
    parser.add_argument("--status", metavar="DB",
                        help="print each study's cells done, failed and remaining in the results "
                        "database DB, and the rate of its last run (runs nothing)")
    parser.set_defaults(run=run)


def run(args: argparse.Namespace) -> int:
    """Check every argument, run the study, print its summary and write its plots."""
    if args.status is not None:
        if args.study is not None:
            raise UsageError(f"--status {args.status}: give a study to run or --status DB, "
                             "not both")
        return status(Path(args.status))
    if args.study == BENCHMARK:
        return run_benchmark_command(args)
    for option in ("learner", "families", "json"):
        if getattr(args, option) is not None:
            raise UsageError(f"--{option}: only with `leo study {BENCHMARK}`")
    if args.study is None:
        raise UsageError("STUDY: give a study file or a built-in study to run, or --status DB")
    study = load_study(args.study)
    workers = args.workers or default_workers()
    if args.ray is not None:
        check_ray()
    db = check_output("--db", Path(args.db) if args.db else DEFAULT_DB / f"{study.name}.sqlite",
                      ".sqlite")
    folder = Path(args.plots) if args.plots else None
    plots = plan_outputs({f"--plots {name}": folder / name for name in PLOTS} if folder else {})
    cells = study.cells
    store = Store(db.target)
    print(f"study {study.name}: {len(cells)} cells ({len(study.lessons)} lessons x "
          f"{len(study.conditions)} conditions x {len(study.seeds)} seeds, where they apply) "
          f"-> {db}")
    try:
        summary = run_study(study, store, workers=workers, ray_address=args.ray,
                            progress=False if args.no_progress else None)
        sessions, trials = store.sessions(study.name), store.trials(study.name)
    finally:
        store.close()
    print(f"ran {summary.ran} cells, {summary.skipped} already stored, {summary.failed} failed")
    print(summary_table(sessions))
    for output in plots.values():
        with output.staged() as temporary:
            PLOTS[output.target.name](sessions, trials, temporary)
        print(f"wrote {output}")
    if summary.lost:
        print(f"leo study: {summary.lost} cells lost with their Ray workers on every try, not "
              "stored: run the study again to run them", file=sys.stderr)
        return 1
    return 0


def run_benchmark_command(args: argparse.Namespace) -> int:
    """`leo study benchmark`: the learner on the versioned lessons, beside the reference rows."""
    from leo.learners import resolve
    from leo.studies import benchmark

    if args.learner is None:
        raise UsageError(f"--learner: `leo study {BENCHMARK}` needs the learner to benchmark")
    if args.plots is not None or args.ray is not None:
        raise UsageError(f"--{'plots' if args.plots else 'ray'}: not with `leo study {BENCHMARK}`")
    resolve(args.learner)  # the learner's own error, before the lessons are checked
    families = args.families.split(",") if args.families is not None else None
    study = benchmark.benchmark_study(args.learner, families)
    db = check_output("--db", Path(args.db), ".sqlite") if args.db else None
    out = plan_outputs({"--json": args.json}, suffixes={"--json": ".json"}) if args.json else {}
    print(f"lesson benchmark v{benchmark.VERSION}: {len(study.cells)} lessons for "
          f"{args.learner}")
    rows = benchmark.run_benchmark(args.learner, families, workers=args.workers or 1,
                                   db=db.target if db else None,
                                   progress=not args.no_progress)
    print(benchmark.format_rows(rows, families))
    if out:
        out["--json"].write_json({"version": benchmark.VERSION, "learner": args.learner,
                                  "rows": [dataclasses.asdict(row) for row in rows]})
        print(f"wrote {out['--json']}")
    return 0


def status(db: Path) -> int:
    """Print where each study in ``db`` stands; the database is only read."""
    store = Store(db, readonly=True, option="--status")
    try:
        found = store.progress()
    finally:
        store.close()
    if not found:
        print(f"{db}: no study has started in it")
    for progress in found:
        print(status_line(progress, time.time()))
    return 0


def status_line(progress: Progress, now: float) -> str:
    """One study's cells done, failed and remaining, and the rate of its last run (the name
    escaped for the terminal: it comes from a file)."""
    line = (f"{printable(progress.study)}: {progress.cells} cells, {progress.done} done, "
            f"{progress.failed} failed, {progress.remaining} remaining")
    rate = progress.rate
    if rate is None:
        return f"{line}; no cell stored since its last run started"
    line += (f"; last run: {progress.run_cells} cells at {rate:.3g} cells/s, the last stored "
             f"{now - progress.last_stored_at:.0f} s ago")
    if progress.remaining:
        line += f", about {progress.remaining / rate:.0f} s to go at that rate"
    return line
