"""Generated lessons: valid scenarios, reproducible from their seed, with a ground truth that
tables are drawn for, written as TOML that reads back equal and runs with `leo teach`."""

import dataclasses
import json
import random

import pytest

from leo.cli import main
from leo.scenarios.format import parse_scenario
from leo.scenarios.generator import (
    FAMILIES,
    PALETTE,
    GeneratorError,
    Layout,
    Truth,
    draw_layout,
    generate,
    scenario_toml,
)
from leo.vocabulary.buttons import MAX_BUTTONS, MIN_BUTTONS, ButtonSpec
from leo.vocabulary.goal import GoalSpec

SEEDS = range(40)


def layout(text: str, labels: dict[int, str] | None = None) -> Layout:
    return Layout(tuple(ButtonSpec(*item.split(":")) for item in text.split(",")), labels or {})


@pytest.mark.parametrize("family", FAMILIES)
def test_lessons_are_reproducible_from_their_seed(family) -> None:
    lessons = [generate(family, seed) for seed in SEEDS]
    assert lessons == [generate(family, seed) for seed in SEEDS]
    layouts = {tuple(trial.buttons for trial in lesson.scenario.trials) for lesson in lessons}
    assert len(layouts) == len(SEEDS)  # every seed its own tables


@pytest.mark.parametrize("family", FAMILIES)
def test_lessons_read_back_equal_from_their_toml(family) -> None:
    for seed in SEEDS:
        scenario = generate(family, seed).scenario
        again = parse_scenario(scenario_toml(scenario), f"{scenario.name}.toml")
        assert dataclasses.replace(again, source=scenario.source) == scenario


@pytest.mark.parametrize("family", FAMILIES)
def test_every_table_teaches_or_tests_the_task(family) -> None:
    for seed in SEEDS:
        lesson = generate(family, seed)
        truth = lesson.truth
        trials = lesson.scenario.trials
        assert trials[-1].say[-1].text == f"Do {truth.task}"
        for trial in trials:
            assert MIN_BUTTONS <= len(trial.buttons) <= MAX_BUTTONS
            assert {b.color for b in trial.buttons} <= set(PALETTE)
        rng = random.Random(seed)
        for _ in range(5):
            table = lesson.layout(rng)
            beliefs = table.beliefs()
            assert truth.useful(table)
            if truth.point is not None:
                assert len(truth.targets(beliefs)) == 1
            else:
                assert truth.remaining(beliefs)
                assert not truth.achieved(beliefs)


def test_goal_families_and_their_truths() -> None:
    tasks = {family: {generate(family, seed).truth.task for seed in SEEDS} for family in FAMILIES}
    assert tasks["all-on"] == {"buttons-on"} and tasks["all-off"] == {"buttons-off"}
    assert tasks["color-on"] == {f"{color}s-on" for color in PALETTE}
    assert tasks["label-on"] <= {"a-on", "b-on", "c-on"}
    assert tasks["two-level"] == {f"on-but-{color}" for color in PALETTE}
    assert tasks["just-do-it"] == {f"show-{color}" for color in PALETTE}
    two_level = generate("two-level", 0)
    assert [step.task for step in two_level.truth.steps] == [
        "buttons-on", two_level.truth.task.replace("on-but-", "") + "s-off"]
    assert len(two_level.scenario.trials) == 6  # 2 x 2 sub-task demonstrations, 1, and "Do X"


def test_a_two_level_truth_is_its_steps_in_order() -> None:
    truth = Truth("on-but-red", steps=(Truth("buttons-on", GoalSpec({"type": "button"}, "ON")),
                                       Truth("reds-off", GoalSpec({"color": "red"}, "OFF"))))
    beliefs = layout("red:OFF,green:OFF,red:ON").beliefs()
    assert truth.expected(beliefs) == ["OFF", "ON", "OFF"]
    assert truth.remaining(beliefs) == [1, 2]
    assert truth.useful(layout("red:ON,green:OFF"))
    assert not truth.useful(layout("red:OFF,green:ON"))  # buttons-on would only touch red
    assert not truth.useful(layout("green:OFF,blue:OFF"))  # no red: reds-off has no target


def test_a_labelled_task_needs_its_label_taught() -> None:
    truth = Truth("a-on", GoalSpec({"label": "A"}, "ON"))
    assert truth.remaining(layout("red:OFF,red:OFF", {1: "A"}).beliefs()) == [1]
    assert not truth.useful(layout("red:OFF,red:OFF"))
    table = draw_layout(random.Random(3), truth)
    assert list(table.labels.values()) == ["A"]
    assert table.buttons[next(iter(table.labels))].state == "OFF"


def test_just_do_it_is_judged_by_the_pointing() -> None:
    truth = Truth("show-blue", point={"color": "blue"})
    beliefs = layout("red:OFF,blue:OFF,green:ON").beliefs()
    assert truth.achieved(beliefs, pointed=[1])
    assert not truth.achieved(beliefs, pointed=[0]) and not truth.achieved(beliefs, pointed=[])
    assert not truth.useful(layout("blue:OFF,blue:ON"))  # the target must be unique


def test_unknown_family_and_unsatisfiable_constraints_are_refused() -> None:
    with pytest.raises(GeneratorError, match="unknown lesson family 'all-blue'"):
        generate("all-blue", 0)
    impossible = Truth("pinks-on", GoalSpec({"color": "pink"}, "ON"))
    with pytest.raises(GeneratorError, match="pinks-on: no table"):
        draw_layout(random.Random(0), impossible)


def test_a_generated_lesson_replays_with_leo_teach(tmp_path, capsys) -> None:
    lesson = generate("all-on", 1)
    path = tmp_path / "lesson.toml"
    path.write_text(scenario_toml(lesson.scenario))
    assert main(["teach", str(path), "--quiet", "--report", str(tmp_path / "r.json")]) == 0
    report = json.loads((tmp_path / "r.json").read_text())
    assert report["scenario"] == "all-on-1"
    assert len(report["trials"]) == len(lesson.scenario.trials)
    assert report["trials"][-1]["goal_achieved"] is True
    assert report["tasks"]["buttons-on"]["best_hypothesis"]["goal"] == {
        "type": "button", "state": "ON"}
