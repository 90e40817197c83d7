import pytest

from learning import Action
from learning.representation.executable import AbstractAction, SubtaskStep, describe, primitive_step
from learning.representation.goal import GoalKind


def test_primitive_step_keeps_target_features_and_inferred_goal(buttons, press):
    before = buttons("red:OFF", "green:ON")
    step = primitive_step(Action("press", "button0"), before, press(before, "button0"))
    assert dict(step.target) == before["button0"]
    assert step.goal.kind is GoalKind.STATE_CHANGE
    (belief,) = step.goal.beliefs
    assert dict(belief.expectation) == {"state": "ON"}
    assert dict(belief.criteria) == {"type": "button", "color": "red", "location": "left"}


def test_pointing_is_just_do_it_and_untargeted_actions_are_fine(buttons):
    world = buttons("red:OFF", "green:ON")
    point = primitive_step(Action("point", "button1"), world, world)
    assert point.goal.kind is GoalKind.JUST_DO_IT
    assert describe(point)["goal"] == world["button1"]
    look = primitive_step(Action("look"), world, world)
    assert look.target is None and describe(look)["target"] is None


def test_unknown_target_is_refused(buttons):
    world = buttons("red:OFF")
    with pytest.raises(KeyError, match="button7"):
        primitive_step(Action("press", "button7"), world, world)


def test_describe_abstract_and_subtask():
    assert describe(AbstractAction("press")) == {"abstract": "press"}
    assert describe(SubtaskStep("buttons-on")) == {"subtask": "buttons-on"}
