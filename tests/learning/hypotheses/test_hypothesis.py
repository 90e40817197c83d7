from learning import Action
from learning.hypotheses.hypothesis import Hypothesis
from learning.representation.executable import AbstractAction, SubtaskStep, primitive_step
from learning.representation.goal import Goal, GoalBelief

ANY_ON = GoalBelief(frozenset({("type", "button")}), frozenset({("state", "ON")}))


def test_generalized_hypothesis_checks_its_whole_class(buttons):
    h = Hypothesis((AbstractAction("press"),), Goal.state_change([ANY_ON]))
    assert h.generalized and h.executable == "press" and h.subtasks == []
    assert h.specificity == 2
    assert not h.achieved(buttons("red:ON", "green:OFF"))
    assert h.achieved(buttons("red:ON", "green:ON"))
    assert h.describe() == {"executable": "press", "kind": "state-change",
                            "goal": {"state": "ON", "type": "button"},
                            "expectation": {"state": "ON"}}


def test_sequence_hypothesis_names_steps_and_subtasks(buttons, press):
    world = buttons("red:OFF", "green:OFF")
    after = press(world, "button1")
    step = primitive_step(Action("press", "button1"), world, after)
    h = Hypothesis((SubtaskStep("red-on"), step), step.goal)
    assert not h.generalized
    assert h.executable == "sequence" and h.subtasks == ["red-on"]
    assert [s.get("subtask", s.get("action")) for s in h.describe()["steps"]] == ["red-on", "press"]
    moved = buttons("green:ON", "red:OFF")  # green now on the left: its referent still found
    assert h.achieved(moved)


def test_single_primitive_sequence_is_named_after_it(buttons):
    world = buttons("red:OFF")
    point = primitive_step(Action("point", "button0"), world, world)
    assert Hypothesis((point,), point.goal).executable == "point"
