import pytest

from learning import (
    Action,
    GoalKind,
    TaskFileError,
    TaskLearner,
    TeachingError,
    UnknownTaskError,
    label,
)
from learning.learners.default import DefaultLearner
from learning.learners.paper import PaperLearner
from learning.learners.tutelage import MAX_NESTING, TutelageLearner
from learning.questions.question import Question


def goal_of(learner, name):
    return learner.best(name)[0].goal.describe()["goal"]


def learn_buttons_on(learner, buttons, teach):
    teach(learner, "buttons-on", buttons("red:OFF", "green:ON", prefix="t1_"), ["t1_0"])
    teach(learner, "buttons-on", buttons("red:OFF", "green:OFF", prefix="t2_"), ["t2_0", "t2_1"])


def learn_buttons_off(learner, buttons, teach):
    teach(learner, "buttons-off", buttons("red:ON", "green:ON", prefix="o_"), ["o_0", "o_1"])


def test_fig2_turn_the_buttons_on(buttons, teach, run):
    leo = TaskLearner(mode="paper")
    # Trial 1: green already ON; "Press the red button".
    summary, _ = teach(leo, "buttons-on", buttons("red:OFF", "green:ON", prefix="t1_"), ["t1_0"])
    assert summary["best_hypothesis"]["executable"] == "press"
    assert summary["best_hypothesis"]["goal"] == {
        "type": "button", "color": "red", "location": "left", "state": "ON"}
    assert summary["confidence"] == pytest.approx(0.1603, abs=1e-4)
    assert summary["tentative"] and summary["examples"] == 1 and summary["hypotheses"] == 8

    # Trial 2: both OFF; the teacher presses both (a new example of a known task).
    summary, _ = teach(leo, "buttons-on", buttons("red:OFF", "green:OFF", prefix="t2_"),
                       ["t2_0", "t2_1"])
    assert summary["best_hypothesis"]["goal"] == {"type": "button", "state": "ON"}
    assert summary["best_hypothesis"]["expectation"] == {"state": "ON"}
    assert summary["best_hypothesis"]["coverage"] == 2
    assert summary["confidence"] == pytest.approx(0.1932, abs=1e-4)

    # Trial 3: a third button; "Do buttons-on" presses all three.
    world = buttons("red:OFF", "green:OFF", "blue:OFF", prefix="t3_")
    execution = leo.execute("buttons-on", world)
    assert execution.tentative
    world, actions = run(execution, world)
    assert actions == [Action("press", f"t3_{i}") for i in range(3)]
    assert execution.achieved and leo.awaiting_feedback
    assert leo.good()["examples"] == 3

    # Trial 4: partly done; only the OFF ones are pressed, and a press that fails is repeated.
    world = buttons("red:ON", "green:OFF", "blue:OFF", prefix="t4_")
    execution = leo.execute("buttons-on", world)
    world, actions = run(execution, world, fail={0})
    assert [a.target for a in actions] == ["t4_1", "t4_1", "t4_2"]
    assert execution.achieved and execution.gave_up == []
    summary = leo.good()
    assert summary["examples"] == 4
    assert summary["best_hypothesis"]["goal"] == {"type": "button", "state": "ON"}
    assert summary["best_hypothesis"]["coverage"] == 4


def test_narrower_goal_generalises_over_location_but_keeps_colour(buttons, teach, run):
    leo = TaskLearner()
    summary, _ = teach(leo, "reds-on", buttons("red:OFF", "green:OFF", "red:OFF"),
                       ["button0", "button2"])
    assert summary["best_hypothesis"]["goal"] == {"type": "button", "color": "red", "state": "ON"}
    world = buttons("green:OFF", "red:OFF", "red:OFF", prefix="n")
    world, actions = run(leo.execute("reds-on", world), world)
    assert [a.target for a in actions] == ["n1", "n2"]
    assert world["n0"]["state"] == "OFF"


def test_just_do_it_task_points_without_changing_anything(buttons, run):
    leo = TaskLearner()
    world = buttons("red:OFF", "green:OFF")
    leo.begin("point-red", world)
    leo.record_action(Action("point", "button0"), world, world)
    summary = leo.end(world)
    best = summary["best_hypothesis"]
    assert best["kind"] == "just-do-it" and best["executable"] == "point"
    assert best["steps"][0]["target"]["color"] == "red"
    new = buttons("red:ON", "blue:OFF", prefix="n")
    _, actions = run(leo.execute("point-red", new), new)
    assert actions == [Action("point", "n0")]


def test_on_then_off_from_two_subtasks(buttons, teach, run):
    leo = TaskLearner()
    learn_buttons_on(leo, buttons, teach)
    learn_buttons_off(leo, buttons, teach)
    world = buttons("red:OFF", "green:OFF", prefix="s_")
    leo.begin("on-then-off", world)
    for sub in ("buttons-on", "buttons-off"):  # "Do buttons-on", then "Do buttons-off"
        world, _ = run(leo.execute(sub, world), world)
        leo.record_subtask(sub)
    summary = leo.end(world)
    best = summary["best_hypothesis"]
    assert best["kind"] == "just-do-it" and best["executable"] == "sequence"
    assert [s["name"] for s in best["subtasks"]] == ["buttons-on", "buttons-off"]
    assert [s["goal"] for s in best["subtasks"]] == [
        {"type": "button", "state": "ON"}, {"type": "button", "state": "OFF"}]
    assert not leo.awaiting_feedback

    world = buttons("red:OFF", "green:OFF", "blue:OFF", prefix="x")
    world, actions = run(leo.execute("on-then-off", world), world)
    assert [a.target for a in actions] == ["x0", "x1", "x2", "x0", "x1", "x2"]
    assert all(b["state"] == "OFF" for b in world.values())


def test_subtasks_taught_inside_a_task_are_learned_too(buttons, press, run):
    leo = TaskLearner()
    world = buttons("red:OFF", "green:OFF")
    leo.begin("on-then-off", world)
    for name, state in (("both-on", "ON"), ("both-off", "OFF")):
        leo.begin(name, world)
        for target in ("button0", "button1"):
            after = press(world, target)
            leo.record_action(Action("press", target), world, after)
            world = after
        assert leo.end(world, name)["best_hypothesis"]["goal"] == {"type": "button", "state": state}
    leo.end(world, "on-then-off")
    assert leo.knows("both-on") and leo.knows("both-off")
    assert leo.best("on-then-off")[0].subtasks == ["both-on", "both-off"]


def test_button_on_task_used_as_a_subtask(buttons, press, teach, run):
    leo = TaskLearner()
    teach(leo, "red-on", buttons("red:OFF", "green:OFF"), ["button0"])
    world = buttons("red:OFF", "green:OFF")
    leo.begin("red-then-green", world)
    world, _ = run(leo.execute("red-on", world), world)
    leo.record_subtask("red-on")
    after = press(world, "button1")
    leo.record_action(Action("press", "button1"), world, after)
    summary = leo.end(after)
    assert summary["best_hypothesis"]["executable"] == "sequence"
    assert summary["best_hypothesis"]["subtasks"][0]["goal"] == {
        "type": "button", "color": "red", "location": "left", "state": "ON"}
    world = buttons("red:ON", "green:OFF", prefix="n")  # the sub-task's goal already holds
    _, actions = run(leo.execute("red-then-green", world), world)
    assert actions == [Action("press", "n1")]


def test_refinement_after_not_quite_becomes_a_new_example(buttons, press, teach, run):
    leo = TaskLearner()
    teach(leo, "buttons-on", buttons("red:OFF", "green:ON", prefix="t1_"), ["t1_0"])
    world = buttons("red:OFF", "green:OFF", prefix="t2_")
    world, actions = run(leo.execute("buttons-on", world), world)
    assert actions == [Action("press", "t2_0")]  # the most specific: only the red one
    leo.not_quite()
    assert leo.refining and leo.teaching == "buttons-on"
    after = press(world, "t2_1")
    leo.record_action(Action("press", "t2_1"), world, after)
    summary = leo.good(after)
    assert not leo.refining
    assert summary["examples"] == 2
    assert summary["best_hypothesis"]["goal"] == {"type": "button", "state": "ON"}


def test_end_refinement_uses_the_latest_world_by_default(buttons, press, teach, run):
    leo = TaskLearner()
    teach(leo, "buttons-on", buttons("red:OFF", "green:ON"), ["button0"])
    world = buttons("red:OFF", "green:OFF")
    world, _ = run(leo.execute("buttons-on", world), world)
    leo.not_quite(world)
    after = press(world, "button1")
    leo.record_action(Action("press", "button1"), world, after)
    assert leo.end_refinement()["best_hypothesis"]["goal"] == {"type": "button", "state": "ON"}


def test_labels_become_criteria(buttons, teach, run):
    leo = TaskLearner()
    # "This is button A" (a different button each trial), "Press button A".
    teach(leo, "press-a", label(buttons("red:OFF", "green:OFF"), "button0", "A"), ["button0"])
    summary, _ = teach(leo, "press-a", label(buttons("red:OFF", "green:OFF", prefix="t"),
                                             "t1", "A"), ["t1"])
    assert summary["best_hypothesis"]["goal"] == {"type": "button", "label": "A", "state": "ON"}
    world = label(buttons("red:OFF", "blue:OFF", "green:OFF", prefix="n"), "n1", "A")
    world, actions = run(leo.execute("press-a", world), world)
    assert actions == [Action("press", "n1")]


def test_good_without_anything_done_only_confirms(buttons, teach, run):
    leo = TaskLearner()
    assert leo.good() is None
    learn_buttons_on(leo, buttons, teach)
    world = buttons("red:ON", "green:ON")
    _, actions = run(leo.execute("buttons-on", world), world)
    assert actions == []
    assert leo.good()["examples"] == 2
    assert leo.good() is None


def test_dialog_out_of_order_is_refused_with_reasons(buttons, teach):
    leo = TaskLearner()
    world = buttons("red:OFF")
    with pytest.raises(TeachingError, match="no task is being taught"):
        leo.record_action(Action("press", "button0"), world, world)
    with pytest.raises(TeachingError, match="awaiting feedback"):
        leo.not_quite()
    with pytest.raises(TeachingError, match="no refinement"):
        leo.end_refinement(world)
    with pytest.raises(UnknownTaskError, match="unknown task 'x'; known tasks: none yet"):
        leo.execute("x", world)
    leo.begin("outer", world)
    with pytest.raises(TeachingError, match="already teaching 'outer'"):
        leo.begin("outer", world)
    with pytest.raises(UnknownTaskError):
        leo.record_subtask("nope")
    with pytest.raises(TeachingError, match="'other' is done, but the task being taught is"):
        leo.end(world, "other")


def test_just_do_it_goal_kind_is_exposed(buttons):
    leo = TaskLearner()
    world = buttons("red:OFF")
    leo.begin("look", world)
    leo.record_action(Action("look"), world, world)
    leo.end(world)
    assert leo.best("look")[0].goal.kind is GoalKind.JUST_DO_IT
    assert set(leo.tasks) == {"look"}


def test_open_lessons_are_abandoned_and_named(buttons, press, teach):
    leo = TaskLearner()
    world = buttons("red:OFF", "green:OFF")
    teach(leo, "red-on", world, ["button0"])
    leo.begin("outer", world)
    leo.begin("inner", world)
    leo.record_action(Action("press", "button1"), world, press(world, "button1"))
    assert leo.abandon() == ["inner", "outer"]
    assert leo.teaching is None and set(leo.tasks) == {"red-on"}
    leo.begin("outer", world)  # no "already teaching 'outer'" in the next trial
    assert leo.teaching == "outer"
    leo.execute("red-on", world)
    leo.abandon()
    leo.execute("red-on", world)
    leo.not_quite(world)
    assert leo.abandon() == ["red-on"] and not leo.refining
    assert leo.task("red-on").examples == 1
    assert leo.abandon() == []


def test_nesting_is_bounded_and_deep_chains_summarise_without_recursion(buttons, press):
    leo = TaskLearner()
    world = buttons("red:OFF", "green:OFF")
    for depth in range(MAX_NESTING):
        leo.begin(f"t{depth}", world)
    with pytest.raises(TeachingError, match=f"lessons nest at most {MAX_NESTING} deep"):
        leo.begin("one-too-many", world)
    leo.record_action(Action("press", "button0"), world, press(world, "button0"))
    for _ in range(MAX_NESTING):
        leo.end(press(world, "button0"))
    # a chain of 1,100 tasks (deeper than Python's recursion limit), each the step of the next
    leo.begin("c0", world)
    leo.record_action(Action("point", "button0"), world, world)
    leo.end(world)
    for n in range(1, 1100):
        leo.begin(f"c{n}", world)
        leo.record_subtask(f"c{n - 1}")
        leo.end(world)
    nested, depth = leo.summary("c1099")["best_hypothesis"]["subtasks"], 1
    while nested and nested[0]["subtasks"]:
        nested, depth = nested[0]["subtasks"], depth + 1
    assert depth == MAX_NESTING and nested[0]["truncated"] is True


def test_the_two_learners_are_two_classes_behind_one_dialog(buttons, teach, tmp_path) -> None:
    paper, ours = TaskLearner(mode="paper"), TaskLearner()
    assert (type(paper), type(ours)) == (PaperLearner, DefaultLearner)
    assert isinstance(paper, TutelageLearner) and isinstance(ours, TutelageLearner)
    assert (paper.name, paper.asks, ours.name, ours.asks) == ("paper", False, "default", True)
    world = buttons("red:OFF", "green:ON", prefix="a_")
    for leo in (paper, ours):
        learn_buttons_on(leo, buttons, teach)
    assert paper.question("buttons-on", world) is None
    with pytest.raises(TeachingError, match="the paper learner asks no questions"):
        paper.answer(Question("buttons-on", "label", "Should I press it?", ("k",)), None)
    # the tasks file says which learner wrote it; a file of another learner's tasks is refused
    ours.save(tmp_path / "ours.json")
    assert '"learner": "default"' in (tmp_path / "ours.json").read_text()
    with pytest.raises(TaskFileError, match="learned by the default learner, not the paper one"):
        PaperLearner.load(tmp_path / "ours.json")
    with pytest.raises(ValueError, match="mode must be one of default, paper, got 'q'"):
        TaskLearner(mode="q")
