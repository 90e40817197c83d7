"""The generated parts of the documentation: the `leo` command reference and the README's
transcript excerpt, rebuilt from the code so that they cannot go stale (``make docs``; the tests
fail when the checked-in copies differ).

    python -m leo.docs            # rewrite docs/cli.md, the README's transcript excerpt and
                                  # the leo chat session of docs/live-session.md
    python -m leo.docs --bench out/bench.json   # the README's figures from `leo bench --json`
"""

import argparse
import dataclasses
import json
import re
import sys
from functools import partial
from pathlib import Path

from leo import chat
from leo.cli import build_parser
from leo.errors import LeoError
from leo.interaction.session import Session
from leo.scenarios.format import DEFAULT_SCENARIO, load_scenario

ROOT = Path(__file__).resolve().parents[1]
CLI_REFERENCE = ROOT / "docs" / "cli.md"
README = ROOT / "README.md"
LIVE_SESSION = ROOT / "docs" / "live-session.md"
HELP_WIDTH = 100
"""Columns of the help text in the reference (argparse would take the terminal's)."""
EXCERPT_INTRO = ("A transcript reads like this: the first of the Fig. 2 session's four trials, "
                 "as `leo teach`\nprints it (shortened: trials 2 to 4 are left out):\n\n```\n")
"""The README's words just before the excerpt's code block."""
BENCH_SPAN = re.compile(r"(<!-- bench: .*? -->\n)(.*?)(<!-- /bench -->)", re.S)
"""The README's figures table, between its two markers."""


class DocsError(LeoError):
    """The README has no transcript excerpt where one is expected."""


def cli_reference() -> str:
    """docs/cli.md: every subcommand's help, as `leo SUBCOMMAND --help` prints it."""
    parser = build_parser()
    subcommands = next(
        a for a in parser._actions if isinstance(a, argparse._SubParsersAction)
    )
    lines = [
        "# The `leo` command",
        "",
        "Generated from the argument parser by `python -m leo.docs` (`make docs`); a test fails",
        "when this file is stale. Every command exits 0 on success and 2 on a bad argument, file",
        "or setting (with one line on stderr naming it and the reason, before anything runs);",
        "`leo teach` exits 3 when a trial missed its ground-truth goal (unless `--no-goal-check`),",
        "and 128 + the signal's number when Ctrl-C (130), `kill` (143) or a closed terminal (129)",
        "stopped it: it saves what was learned into `--tasks` and says so in one line on stderr.",
        "",
        "| command | what it does |",
        "|---|---|",
    ]
    helps = {a.dest: a.help for a in subcommands._choices_actions}
    lines += [f"| [`leo {name}`](#leo-{name}) | {helps.get(name, '')} |"
              for name in subcommands.choices]
    for name, sub in subcommands.choices.items():
        sub.formatter_class = partial(argparse.HelpFormatter, width=HELP_WIDTH)
        lines += ["", f"## leo {name}", "", "```", sub.format_help().rstrip(), "```"]
    return "\n".join(lines) + "\n"


def transcript_excerpt() -> str:
    """The transcript of the default scenario's first trial, as `leo teach` prints it."""
    scenario = load_scenario(DEFAULT_SCENARIO)
    session = Session(dataclasses.replace(scenario, trials=scenario.trials[:1]))
    session.run()
    return "\n".join(str(event) for event in session.events) + "\n"


def readme_excerpt(readme: str) -> str:
    """The transcript excerpt the README shows now."""
    return _excerpt_span(readme).group(1)


def with_excerpt(readme: str, excerpt: str) -> str:
    """The README with its transcript excerpt replaced."""
    span = _excerpt_span(readme)
    return readme[: span.start(1)] + excerpt + readme[span.end(1) :]


def _excerpt_span(readme: str) -> re.Match:
    found = re.search(re.escape(EXCERPT_INTRO) + r"(.*?)```", readme, re.S)
    if found is None:
        raise DocsError(f"README.md: no code block after {EXCERPT_INTRO.splitlines()[0]!r}")
    return found


def bench_table(document: dict) -> str:
    """`leo bench --json`'s rows as the README's markdown table, each beside its reference."""
    lines = ["| what | median | p95 | reference, same run | ratio | goal |",
             "|---|---|---|---|---|---|"]
    for row in document["rows"]:
        mark = "" if row["met"] is None else (" (met)" if row["met"] else " (missed)")
        reference = row["reference"]
        if row["reference_value"] is not None:
            reference += f": {_number(row['reference_value'])}"
        ratio = "" if row["ratio"] is None else f"{row['ratio']:.2f}"
        lines.append(f"| {row['name']} | {_number(row['median'])} {row['unit']} | "
                     f"{_number(row['p95'])} {row['unit']} | {reference} | {ratio} | "
                     f"{row['goal']}{mark} |")
    return "\n".join(lines) + "\n"


def _number(value: float) -> str:
    """Three significant digits, without an exponent."""
    return f"{value:.0f}" if abs(value) >= 100 else f"{value:.3g}"


def with_bench(readme: str, table: str) -> str:
    """The README with its figures table replaced."""
    found = BENCH_SPAN.search(readme)
    if found is None:
        raise DocsError("README.md: no <!-- bench: ... --> ... <!-- /bench --> markers")
    return readme[: found.start(2)] + table + readme[found.end(2) :]


def main(argv: list[str] | None = None) -> int:
    args = argparse.ArgumentParser(prog="python -m leo.docs", description=__doc__)
    args.add_argument("--bench", type=Path, help="only rewrite the README's figures from this "
                      "`leo bench --json` file")
    bench = args.parse_args(argv).bench
    if bench is not None:
        table = bench_table(json.loads(bench.read_text(encoding="utf-8")))
        README.write_text(with_bench(README.read_text(encoding="utf-8"), table),
                          encoding="utf-8")
        print(f"wrote {README.relative_to(ROOT)} (figures from {bench})")
        return 0
    CLI_REFERENCE.write_text(cli_reference(), encoding="utf-8")
    print(f"wrote {CLI_REFERENCE.relative_to(ROOT)}")
    README.write_text(with_excerpt(README.read_text(encoding="utf-8"), transcript_excerpt()),
                      encoding="utf-8")
    print(f"wrote {README.relative_to(ROOT)} (transcript excerpt)")
    page = LIVE_SESSION.read_text(encoding="utf-8")
    LIVE_SESSION.write_text(chat.with_demo(page, chat.demo_transcript()), encoding="utf-8")
    print(f"wrote {LIVE_SESSION.relative_to(ROOT)} (leo chat session)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
