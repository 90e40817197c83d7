"""The lesson benchmark: a fixed, versioned set of lessons, per-family rows, reference rows."""

import pytest

from leo.cli import main
from leo.scenarios.generator import FAMILIES
from leo.studies.benchmark import (
    BUILTINS,
    FAMILY_NAMES,
    GENERATED_PER_FAMILY,
    REFERENCE_LEARNERS,
    VERSION,
    BenchmarkRow,
    benchmark_study,
    format_rows,
    reference,
    rows_of,
)
from leo.testing import shortfalls


def test_version_1_is_every_built_in_and_two_lessons_of_each_family() -> None:
    assert VERSION == 1
    study = benchmark_study("default")
    assert study.name == "benchmark-v1-default"
    labels = sorted(cell.lesson.label for cell in study.cells)
    assert len(BUILTINS) == 13
    assert labels == sorted([*BUILTINS,
                             *(f"{f}-{i}" for f in FAMILIES for i in range(GENERATED_PER_FAMILY))])
    teachers = {cell.lesson.kind: cell.condition.teacher for cell in study.cells}
    assert teachers == {"builtin": "scripted", "generated": "demonstrating"}
    assert {cell.condition.questions for cell in study.cells} == {True}
    assert {cell.condition.questions for cell in benchmark_study("paper").cells} == {False}
    only = benchmark_study("paper", ["all-on"])
    assert [cell.lesson.label for cell in only.cells] == ["all-on-0", "all-on-1"]


def test_rows_are_per_family() -> None:
    sessions = [
        {"family": "all-on", "mastered": 1, "turns_to_mastery": 4, "questions_asked": 1,
         "failure": None},
        {"family": "all-on", "mastered": 0, "turns_to_mastery": None, "questions_asked": 0,
         "failure": None},
        {"family": "builtin", "mastered": None, "turns_to_mastery": None,
         "questions_asked": None, "failure": "ValueError: x"},
    ]
    rows = rows_of("mine", sessions)
    assert rows == [BenchmarkRow("mine", "builtin", 1, 0, 0, None, 0.0, 1),
                    BenchmarkRow("mine", "all-on", 2, 2, 1, 4.0, 0.5, 0)]
    assert rows[1].mastery == 0.5 and rows[0].mastery is None
    assert shortfalls(rows, min_mastery=0.5) == [rows[0]]  # a failed session falls short
    assert shortfalls(rows[1:], min_mastery=0.6) == rows[1:]
    assert shortfalls(rows[1:], min_mastery=0.5, max_turns=3.5) == rows[1:]


def test_the_reference_rows_are_ours_for_every_family() -> None:
    rows = reference()
    assert [(r.learner, r.family) for r in rows] == [
        (learner, family) for learner in REFERENCE_LEARNERS for family in FAMILY_NAMES]
    table = format_rows(rows[:1], ["builtin"])
    assert table.splitlines()[0] == "lesson benchmark v1"
    assert table.count("(reference)") == 2


@pytest.mark.parametrize(("args", "error"), [
    (["study", "quick", "--learner", "default"], "--learner: only with `leo study benchmark`"),
    (["study", "benchmark"], "--learner: `leo study benchmark` needs the learner to benchmark"),
    (["study", "benchmark", "--learner", "paper", "--families", "all-on,nope"],
     "--families all-on,nope: unknown family nope (known: builtin, "),
])
def test_bad_benchmark_arguments_exit_2(args, error, capsys) -> None:
    assert main(args) == 2
    assert error in capsys.readouterr().err
