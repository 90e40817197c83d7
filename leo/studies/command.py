"""`leo study STUDY|NAME [--workers N] [--ray ADDRESS|local] [--db FILE] [--plots DIR]`.

Every argument is checked before any cell runs (exit 2 with the argument and the reason); then
the cells not yet in the database run, the summary table is printed and the plots written.
"""

from __future__ import annotations

import argparse
from pathlib import Path

from leo.arguments import int_in
from leo.paths import check_output, plan_outputs
from leo.studies.plots import PLOTS, summary_table
from leo.studies.runner import check_ray, default_workers, run_study
from leo.studies.store import Store
from leo.studies.study import builtin_studies, load_study

DEFAULT_DB = Path("out/studies")
"""Where a study's database goes by default: ``out/studies/<study name>.sqlite``."""
WORKERS = int_in(1, 1024)


def add_parser(subparsers: argparse._SubParsersAction) -> None:
    """Register `leo study`."""
    parser = subparsers.add_parser(
        "study", help="many lessons, teachers, conditions and seeds; results in SQLite")
    parser.add_argument("study", help=f"a study file (TOML) or a built-in: "
                        f"{', '.join(builtin_studies())}")
    parser.add_argument("--workers", type=WORKERS, default=None,
                        help=f"worker processes, or Ray CPUs for --ray local, {WORKERS} "
                        "(default: the number of cores)")
    parser.add_argument("--ray", metavar="ADDRESS|local",
                        help="run on the Ray cluster at ADDRESS (HOST:6379), or start a local one")
    parser.add_argument("--db", help=f"results database (default: {DEFAULT_DB}/<study>.sqlite); "
                        "a re-run skips the cells it holds")
    parser.add_argument("--plots", help="write the plots (PNG) into this folder")
    parser.add_argument("--no-progress", action="store_true", help="no progress bar")
    parser.set_defaults(run=run)


def run(args: argparse.Namespace) -> int:
    """Check every argument, run the study, print its summary and write its plots."""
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
    return 0
