import pytest

from learning import Action, ExecutionError, label
from learning.hypotheses.hypothesis import Hypothesis
from learning.learners.execution import Execution
from learning.representation.executable import (
    AbstractAction,
    PrimitiveStep,
    SubtaskStep,
    primitive_step,
)
from learning.representation.goal import Goal, GoalBelief


def on_goal(**criteria) -> Goal:
    return Goal.state_change(
        [GoalBelief(frozenset(criteria.items()), frozenset({("state", "ON")}))]
    )


def press_until(goal: Goal) -> Hypothesis:
    return Hypothesis((AbstractAction("press"),), goal)


def no_subtasks(name):
    raise AssertionError(f"no sub-task expected, asked for {name}")


def test_abstract_action_presses_each_pending_object_one_request_at_a_time(buttons, press):
    world = buttons("red:OFF", "green:ON", "blue:OFF")
    execution = Execution("on", press_until(on_goal(type="button")), 0.9, world, no_subtasks)
    assert execution.next(world) == Action("press", "button0")
    world = press(world, "button0")
    assert execution.next(world) == Action("press", "button2")
    world = press(world, "button2")
    assert execution.next(world) is None
    assert execution.done and execution.achieved and not execution.tentative
    assert execution.actions == [Action("press", "button0"), Action("press", "button2")]
    assert [s.target for s in execution.steps] == [
        frozenset(buttons("red:OFF", "green:ON", "blue:OFF")["button0"].items()),
        frozenset(buttons("red:ON", "green:ON", "blue:OFF")["button2"].items()),
    ]


def test_world_is_looked_at_anew_each_time(buttons):
    world = buttons("red:OFF", "green:OFF")
    execution = Execution("on", press_until(on_goal(type="button")), 0.9, world, no_subtasks)
    assert execution.next(world) == Action("press", "button0")
    teacher_did_both = buttons("red:ON", "green:ON")
    assert execution.next(teacher_did_both) is None


def test_an_achieved_goal_needs_nothing(buttons):
    world = buttons("red:ON", "green:ON")
    execution = Execution("on", press_until(on_goal(type="button")), 0.3, world, no_subtasks)
    assert execution.next(world) is None
    assert execution.actions == [] and execution.achieved and execution.tentative


def test_failed_press_is_repeated_then_given_up_after_three(buttons, run):
    world = buttons("red:OFF", "green:OFF")
    execution = Execution("on", press_until(on_goal(type="button")), 0.9, world, no_subtasks)
    world, actions = run(execution, world, fail={0, 1, 2})
    assert [a.target for a in actions] == ["button0"] * 3 + ["button1"]
    (gave_up,) = execution.gave_up
    assert gave_up.target == "button0" and gave_up.attempts == 3
    assert gave_up.message == (
        "gave up on button0: press did not bring about {'state': 'ON'} after 3 attempts"
    )
    assert world["button1"]["state"] == "ON" and not execution.achieved


def test_attempt_limit_is_configurable(buttons, run):
    world = buttons("red:OFF")
    execution = Execution("on", press_until(on_goal()), 0.9, world, no_subtasks, max_attempts=5)
    _, actions = run(execution, world, fail={0, 1, 2, 3})
    assert len(actions) == 5 and execution.achieved and execution.gave_up == []


def test_subtask_goal_is_tested_before_its_actions_are_pushed(buttons, run, press):
    world = buttons("red:ON", "green:OFF")
    red_on = press_until(on_goal(type="button", color="red"))
    green = primitive_step(Action("press", "button1"), world, press(world, "button1"))
    both = Hypothesis((SubtaskStep("red-on"), green), green.goal)
    asked = []

    def resolve(name):
        asked.append(name)
        return red_on

    execution = Execution("both", both, 0.9, world, resolve)
    world, actions = run(execution, world)
    assert asked == ["red-on"]
    assert actions == [Action("press", "button1")]
    assert execution.steps == [SubtaskStep("red-on"), primitive_step(
        Action("press", "button1"), buttons("red:ON", "green:OFF"), world)]


def test_a_task_containing_itself_is_refused(buttons):
    world = buttons("red:OFF")
    loop = Hypothesis((SubtaskStep("loop"),), Goal.just_do_it())
    execution = Execution("loop", loop, 1.0, world, lambda name: loop)
    with pytest.raises(ExecutionError, match="loop -> loop"):
        execution.next(world)


def test_just_do_it_step_is_replayed_once_on_the_object_found_by_features(buttons):
    taught = buttons("red:OFF", "green:OFF")
    point = primitive_step(Action("point", "button0"), taught, taught)
    hypothesis = Hypothesis((point,), Goal.just_do_it())
    new = buttons("red:ON", "green:OFF", "blue:OFF", prefix="n")
    execution = Execution("point-red", hypothesis, 1.0, new, no_subtasks)
    assert execution.next(new) == Action("point", "n0")
    assert execution.next(new) is None
    assert execution.achieved and execution.actions == [Action("point", "n0")]


def test_a_labelled_target_is_found_by_its_label(buttons):
    taught = label(buttons("red:OFF", "green:OFF"), "button0", "A")
    point = primitive_step(Action("point", "button0"), taught, taught)
    moved = label(buttons("red:OFF", "green:OFF", prefix="n"), "n1", "A")
    execution = Execution("point-a", Hypothesis((point,), Goal.just_do_it()), 1.0, moved,
                          no_subtasks)
    assert execution.next(moved) == Action("point", "n1")


def test_recorded_state_change_step_is_retried_and_given_up(buttons, press, run):
    taught = buttons("red:OFF", "green:OFF")
    step = primitive_step(Action("press", "button0"), taught, press(taught, "button0"))
    hypothesis = Hypothesis((step,), step.goal)
    execution = Execution("red", hypothesis, 1.0, taught, no_subtasks)
    _, actions = run(execution, taught, fail={0, 1, 2})
    assert actions == [Action("press", "button0")] * 3
    assert execution.gave_up[0].target == "button0"


def test_no_object_like_the_recorded_one_is_reported(buttons):
    taught = buttons("red:OFF")
    point = PrimitiveStep("point", frozenset({("type", "toy")}), Goal.just_do_it())
    execution = Execution("p", Hypothesis((point,), Goal.just_do_it()), 1.0, taught, no_subtasks)
    assert execution.next(taught) is None
    (gave_up,) = execution.gave_up
    assert gave_up.target is None and "no object" in gave_up.message
    assert not execution.achieved
