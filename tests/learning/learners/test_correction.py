"""Corrections that stick: what the teacher undoes after "Not quite" counts against every
hypothesis that would do it again in that world, and Leo does not do it again there."""

import pytest

from learning import Action, TaskLearner
from learning.hypotheses.expansion import Example
from learning.hypotheses.literal import literal
from learning.questions.asking import label_query
from learning.questions.question import Reply
from learning.representation.executable import primitive_step
from learning.representation.goal import GoalKind


def undo_what_leo_did(leo, world, press, run, task="on"):
    """Leo attempts ``task`` in ``world``; "Not quite"; the teacher has Leo press again every
    button Leo pressed (undoing each press); "Good!". Returns Leo's presses and the world."""
    after, actions = run(leo.execute(task, world), world)
    leo.not_quite(after)
    for action in actions:
        undone = press(after, action.target)
        leo.record_action(Action("press", action.target), after, undone)
        after = undone
    leo.good(after)
    return actions, after


def test_an_undone_press_is_not_repeated_in_the_same_world(buttons, press, teach, run):
    """Taught on red (left) OFF, blue ON: "the red one ON" and "the left one ON" both explain
    it. With green OFF on the left and red ON on the right, Leo presses green; the teacher
    undoes it. Next time, same table: Leo presses nothing, and is confident of it."""
    leo = TaskLearner()
    teach(leo, "on", buttons("red:OFF", "blue:ON", prefix="a"), ["a0"])
    world = buttons("green:OFF", "red:ON", prefix="w")
    actions, after = undo_what_leo_did(leo, world, press, run)
    assert [a.target for a in actions] == ["w0"]
    assert after == world
    choice = leo.task("on").choice(world)
    assert choice.behaviour == "done"
    assert choice.confidence >= 0.9
    _, again = run(leo.execute("on", world), world)
    assert again == []


def test_the_hypothesis_that_pressed_it_loses_its_mass(buttons, press, teach, run):
    leo = TaskLearner()
    teach(leo, "on", buttons("red:OFF", "blue:ON", prefix="a"), ["a0"])
    world = buttons("green:OFF", "red:ON", prefix="w")
    before = leo.task("on").choice(world).behaviours[frozenset({("press", "w0")})]
    undo_what_leo_did(leo, world, press, run)
    after = leo.task("on").choice(world).behaviours.get(frozenset({("press", "w0")}), 0.0)
    assert before >= 0.4
    assert after < 0.05


def test_an_undone_press_leaves_the_example(buttons, press, teach, run):
    """Taught red and blue ON, Leo presses all three of red, blue and green; the teacher undoes
    green: the example is the two presses (green's press and its undo leave it), and green is
    not pressed again on that table."""
    leo = TaskLearner()
    teach(leo, "on", buttons("red:OFF", "blue:OFF", prefix="a"), ["a0", "a1"])
    world = buttons("red:OFF", "blue:OFF", "green:OFF", prefix="w")
    after, actions = run(leo.execute("on", world), world)
    assert [a.target for a in actions] == ["w0", "w1", "w2"]
    leo.not_quite(after)
    undone = press(after, "w2")
    leo.record_action(Action("press", "w2"), after, undone)
    leo.good(undone)
    example = leo.task("on").history[-1]
    assert [dict(step.target)["color"] for step in example.steps] == ["red", "blue"]
    _, again = run(leo.execute("on", world), world)
    assert [a.target for a in again] == ["w0", "w1"]


def test_the_paper_learner_keeps_the_refinement_as_it_was(buttons, press, teach, run):
    leo = TaskLearner(mode="paper")
    teach(leo, "on", buttons("red:OFF", "blue:ON", prefix="a"), ["a0"])
    world = buttons("red:OFF", "green:OFF", prefix="w")
    after, actions = run(leo.execute("on", world), world)
    leo.not_quite(after)
    undone = press(after, actions[-1].target)
    leo.record_action(Action("press", actions[-1].target), after, undone)
    assert leo.good(undone)["examples"] == 2


def test_a_literal_never_names_an_object_by_what_its_step_changes(buttons, press):
    """A press and its undo: no net change, but ``state`` changed in each step, so it cannot
    identify the button (a step goal "the OFF one, ON" could never hold)."""
    start = buttons("green:OFF", "green:ON")
    on = press(start, "button0")
    steps = (primitive_step(Action("press", "button0"), start, on),
             primitive_step(Action("press", "button0"), on, start))
    hypothesis = literal(Example(start, start, steps))
    assert hypothesis.goal.kind is GoalKind.JUST_DO_IT
    for step in hypothesis.executables:
        names = {name for name, _ in step.target}
        assert "state" not in names
        for belief in step.goal.beliefs:
            assert not {n for n, _ in belief.criteria} & {n for n, _ in belief.expectation}


@pytest.mark.parametrize("mode", ["default", "paper"])
def test_nothing_undone_nothing_changed(buttons, press, teach, run, mode):
    """A refinement that only adds presses keeps every step, in both learners."""
    leo = TaskLearner(mode=mode)
    teach(leo, "on", buttons("red:OFF", "green:ON", prefix="a"), ["a0"])
    world = buttons("red:OFF", "green:OFF", prefix="w")
    after, _ = run(leo.execute("on", world), world)
    leo.not_quite(after)
    more = press(after, "w1")
    leo.record_action(Action("press", "w1"), after, more)
    assert leo.good(more)["examples"] == 2
    assert leo.task("on").examples == 2


def test_a_refused_press_is_never_chosen_in_that_world(buttons, teach, run):
    """However much mass pressing green has, after "No" to "Should I press the green button
    too?" in this world, green is left alone here (and pressed on another table)."""
    from learning.questions.question import Reply

    leo = TaskLearner()
    teach(leo, "on", buttons("red:OFF", "green:ON", prefix="a"), ["a0"])
    world = buttons("red:OFF", "green:OFF", "blue:OFF", prefix="q")
    question = leo.question("on", world)
    assert question.text == "Should I press the green button too?"
    leo.answer(question, Reply(agree=False))
    for _ in range(3):  # lessons that press every button, in another world
        teach(leo, "on", buttons("red:OFF", "green:OFF", "blue:OFF", prefix="b"),
              ["b0", "b1", "b2"])
    assert ("press", "q1") not in leo.task("on").choice(world).behaviour
    other = buttons("red:OFF", "green:OFF", "blue:OFF", prefix="r")
    assert ("press", "r1") in leo.task("on").choice(other).behaviour


@pytest.mark.parametrize("pointed", [True, False])
def test_a_correction_by_pointing_takes_the_mass_off_the_press(buttons, teach, run, pointed):
    """As above, but the teacher says "No, this one" pointing at red, and nothing changes
    state: the "no" to "Should I press the green button?" (what pointing away says, through
    ``evidence``) takes the mass off pressing green; a bare "Not quite" (``pointed`` False)
    leaves it. The trial then ends with nobody saying it was done."""
    leo = TaskLearner()
    teach(leo, "on", buttons("red:OFF", "blue:ON", prefix="a"), ["a0"])
    world = buttons("green:OFF", "red:ON", prefix="w")
    wrong = frozenset({("press", "w0")})
    before = leo.task("on").choice(world).behaviours[wrong]
    after, actions = run(leo.execute("on", world), world)
    assert [a.target for a in actions] == ["w0"]
    leo.not_quite(after)
    if pointed:
        leo.answer(label_query("on", "press", "w0", world), Reply(agree=False))
    assert leo.abandon() == ["on"]
    choice = leo.task("on").choice(world)
    mass = choice.behaviours.get(wrong, 0.0)
    assert before == pytest.approx(0.4507, abs=1e-4)
    if not pointed:
        assert mass == pytest.approx(before)
        return
    assert mass == pytest.approx(0.0161, abs=1e-4)  # from 0.4507
    assert choice.behaviour == "done"  # nothing to press here: red is ON
    _, again = run(leo.execute("on", world), world)
    assert again == []
