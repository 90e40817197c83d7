"""Study files: lessons x conditions x seeds, built-ins, and bad files refused with file:line."""

import pytest

from leo.studies.study import Cell, StudyError, builtin_studies, load_study, parse_study

GOOD = """\
name = "tiny"
seeds = 2
turn_budget = 25

[lessons]
builtin = ["fig2-buttons-on", "just-do-it"]
generated = { all-on = 2, label-on = 1 }
generator_seed = 10

[conditions]
learner = ["default"]
questions = [false]
teacher = ["scripted", "demonstrating"]
fault_rate = [0.0, 0.25]
"""


def test_the_cells_are_the_product_where_the_teacher_applies() -> None:
    study = parse_study(GOOD, "tiny.toml")
    assert [lesson.label for lesson in study.lessons] == [
        "fig2-buttons-on", "just-do-it", "all-on-10", "label-on-10", "all-on-11"]
    assert study.seeds == (0, 1) and study.turn_budget == 25
    assert [c.name for c in study.conditions] == [
        "default/scripted/f0/s0", "default/scripted/f0.25/s0",
        "default/demonstrating/f0/s0", "default/demonstrating/f0.25/s0"]
    cells = study.cells
    # 5 lessons x 4 conditions x 2 seeds, less just-do-it (no ground truth) x demonstrating.
    assert len(cells) == 5 * 4 * 2 - 2 * 2
    assert len({cell.key for cell in cells}) == len(cells)
    assert "just-do-it|default/demonstrating/f0/s0|0" not in {cell.key for cell in cells}
    assert Cell.from_json(cells[7].to_json()) == cells[7]


def test_conditions_tables_can_apply_to_kinds_of_lesson() -> None:
    text = GOOD.replace("[conditions]", "[[conditions]]\nlessons = [\"builtin\"]").replace(
        'teacher = ["scripted", "demonstrating"]', 'teacher = ["scripted"]')
    text += '\n[[conditions]]\nlessons = ["generated"]\nlearner = ["default"]\n'
    text += 'teacher = ["demonstrating"]\n'
    cells = parse_study(text, "kinds.toml").cells
    assert {(c.lesson.kind, c.condition.teacher) for c in cells} == {
        ("builtin", "scripted"), ("generated", "demonstrating")}
    assert len(cells) == 2 * 2 * 2 + 3 * 1 * 2


def test_a_learner_that_never_asks_is_taught_without_questions() -> None:
    text = GOOD.replace('learner = ["default"]', 'learner = ["default", "paper"]').replace(
        "questions = [false]", "questions = [true, false]")
    names = [c.name for c in parse_study(text, "asks.toml").conditions]
    assert [name for name in names if name.endswith("demonstrating/f0/s0")] == [
        "default+q/demonstrating/f0/s0", "default/demonstrating/f0/s0",
        "paper/demonstrating/f0/s0"]
    only = parse_study(text.replace("questions = [true, false]", "questions = [true]"), "q.toml")
    assert {c.name.split("/")[0] for c in only.conditions} == {"default+q", "paper"}


def test_builtin_studies_load() -> None:
    assert {"quick", "paper-vs-ours", "faults"} <= set(builtin_studies())
    quick = load_study("quick")
    assert 2 <= len(quick.cells) <= 6
    paper = load_study("paper-vs-ours")
    generated = [lesson for lesson in paper.lessons if lesson.kind == "generated"]
    assert len(generated) >= 100 and len(paper.seeds) == 3
    assert {c.name.split("/")[0] for c in paper.conditions} == {"default+q", "default", "paper"}
    faults = load_study("faults")
    assert {c.fault_rate for c in faults.conditions} == {0, 0.1, 0.25, 0.4}
    assert {c.speech_failure_rate for c in faults.conditions} == {0, 0.2, 0.4}
    assert {c.teacher for c in faults.conditions} == {
        "demonstrating", "random-order", "disambiguating", "noisy-answers"}
    assert {c.name.split("/")[0] for c in faults.conditions} == {"default+q", "paper"}


@pytest.mark.parametrize(
    ("old", "new", "line", "message"),
    [
        ('seeds = 2', 'seeds = [0, 0]', 2, "seeds: a seed is listed twice"),
        ('turn_budget = 25', 'turn_budget = 0', 3, "turn_budget: expected a whole number of "
         "at least 1, got 0"),
        ('"just-do-it"]', '"just-do-itt"]', 6, "lessons.builtin[1]: unknown builtin "
         "'just-do-itt'"),
        ('all-on = 2', 'all-blue = 2', 7, "lessons.generated.all-blue: unknown key 'all-blue'"),
        ('all-on = 2', 'all-on = 0', 7, "lessons.generated.all-on: expected a whole number of "
         "at least 1, got 0"),
        ('learner = ["default"]', 'learner = ["clever"]', 11, "conditions.learner[0]: unknown "
         "learner 'clever'"),
        ('questions = [false]', 'questions = ["no"]', 12, "conditions.questions[0]: expected "
         "true or false"),
        ('fault_rate = [0.0, 0.25]', 'fault_rate = [0.0, 1.5]', 14, "conditions.fault_rate[1]: "
         "expected a probability from 0 to 1"),
        ('teacher = ["scripted", "demonstrating"]', 'teachr = ["scripted"]', 13,
         "conditions.teachr: unknown key 'teachr' (did you mean 'teacher'?"),
        ('seeds = 2', 'seeds = [2', 3, "TOML syntax error: Unclosed array"),
    ],
)
def test_bad_files_name_the_line_and_the_reason(old, new, line, message) -> None:
    assert old in GOOD
    with pytest.raises(StudyError) as caught:
        parse_study(GOOD.replace(old, new), "bad.toml")
    assert str(caught.value).startswith(f"bad.toml:{line}")
    assert message in str(caught.value)


def test_a_bad_lesson_file_is_refused_with_its_reason(tmp_path) -> None:
    (tmp_path / "lesson.toml").write_text('[[trials]]\nbuttons = ["red:OFF"]\nsay = ["Hi"]\n')
    study = tmp_path / "study.toml"
    study.write_text(GOOD.replace('generator_seed = 10', 'files = ["lesson.toml"]'))
    with pytest.raises(StudyError) as caught:
        load_study(study)
    assert str(caught.value).startswith(f"{study}:8: lessons.files[0]: lesson.toml: ")
    assert "a trial has 2 to 5 buttons, got 1" in str(caught.value)
    with pytest.raises(StudyError, match="no such file or built-in study"):
        load_study("no-such-study")
