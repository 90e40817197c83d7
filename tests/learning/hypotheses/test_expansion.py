from learning import Action
from learning.hypotheses.expansion import Example, expand, generalized_action
from learning.representation.executable import PrimitiveStep, SubtaskStep, primitive_step
from learning.representation.goal import GoalKind


def pressed(world, press, *targets):
    steps = []
    for target in targets:
        after = press(world, target)
        steps.append(primitive_step(Action("press", target), world, after))
        world = after
    return world, tuple(steps)


def goals(expansion):
    return [h.goal.describe()["goal"] for h in expansion.hypotheses()]


def test_fig2_trial1_expands_every_combination_with_state(buttons, press):
    start = buttons("red:OFF", "green:ON")
    end, steps = pressed(start, press, "button0")
    expansion = expand(Example(start, end, steps))
    assert expansion.action == "press"
    found = goals(expansion)
    assert len(found) == 8
    assert found[0] == {"type": "button", "color": "red", "location": "left", "state": "ON"}
    assert {"state": "ON"} in found and {"type": "button", "state": "ON"} in found
    assert all(g["state"] == "ON" for g in found)


def test_fig2_trial2_common_goal_belief_is_type_and_state(buttons, press):
    start = buttons("red:OFF", "green:OFF")
    end, steps = pressed(start, press, "button0", "button1")
    assert goals(expand(Example(start, end, steps))) == [
        {"type": "button", "state": "ON"}, {"state": "ON"}
    ]


def test_generalized_action_needs_one_primitive_on_objects(buttons):
    world = buttons("red:OFF")
    point = primitive_step(Action("point", "button0"), world, world)
    press = PrimitiveStep("press", point.target, point.goal)
    assert generalized_action([press, press]) == "press"
    assert generalized_action([press, point]) is None
    assert generalized_action([press, SubtaskStep("x")]) is None
    assert generalized_action([PrimitiveStep("press", None, point.goal)]) is None


def test_just_do_it_and_mixed_examples_stay_literal(buttons, press):
    world = buttons("red:OFF", "green:OFF")
    point = primitive_step(Action("point", "button0"), world, world)
    (h,) = expand(Example(world, world, (point,))).hypotheses()
    assert h.goal.kind is GoalKind.JUST_DO_IT and h.executables == (point,)
    end, steps = pressed(world, press, "button1")
    (mixed,) = expand(Example(world, end, (SubtaskStep("red-on"), *steps))).hypotheses()
    assert mixed.executables == (SubtaskStep("red-on"), *steps)
    assert mixed.goal.kind is GoalKind.STATE_CHANGE


def test_changes_with_nothing_in_common_to_expect_stay_literal(buttons, press):
    start = buttons("red:OFF", "green:ON")
    end, steps = pressed(start, press, "button0", "button1")  # red ON, green OFF
    (h,) = expand(Example(start, end, steps)).hypotheses()
    assert h.executables == steps and len(h.goal.beliefs) == 2
