"""The default learner's evidence: the consistency rule, the literal fallback, the confidence of
what it would do (item 2), layouts it has not seen and contradictions."""

import pytest

from learning import Action, TaskLearner
from learning.hypotheses.space import DONE, NOWHERE
from learning.tasks.evidence import EvidenceTask


def generalized_goal(learner, name, world):
    hypothesis, _ = learner.choose(name, world)
    return hypothesis.goal.describe()["goal"]


def test_an_object_left_off_counts_against_every_button_on(buttons, teach, run):
    """Blue and red pressed, green left OFF, "done": not "every button ON" but those two."""
    leo = TaskLearner()
    summary, _ = teach(leo, "two", buttons("blue:OFF", "red:OFF", "green:OFF"),
                       ["button0", "button1"])
    steps = summary["best_hypothesis"]["steps"]
    assert [s["target"] for s in steps] == [{"color": "blue"}, {"color": "red"}]
    four = {f"b{i}": {"type": "button", "color": c, "location": p, "state": "OFF"}
            for i, (c, p) in enumerate([("green", "far-left"), ("red", "left"),
                                        ("yellow", "right"), ("blue", "far-right")])}
    execution = leo.execute("two", four)
    assert execution.confidence > 0.95
    _, actions = run(execution, four)
    assert actions == [Action("press", "b3"), Action("press", "b1")]


def test_the_paper_learner_overgeneralises_the_same_lesson(buttons, teach, run):
    leo = TaskLearner(mode="paper")
    teach(leo, "two", buttons("blue:OFF", "red:OFF", "green:OFF"), ["button0", "button1"])
    world = buttons("green:OFF", "red:OFF", "blue:OFF", prefix="n")
    _, actions = run(leo.execute("two", world), world)
    assert len(actions) == 3


def test_an_object_already_on_is_no_evidence_against(buttons, teach):
    """Fig. 2 trial 1: green was ON already, so "every button ON" stays consistent."""
    task = EvidenceTask("on")
    leo = TaskLearner([task])
    teach(leo, "on", buttons("red:OFF", "green:ON"), ["button0"])
    assert leo.summary("on")["hypotheses"] == 8
    assert {a.coverage for a in task.atoms()} == {1}


def test_hypotheses_that_do_the_same_here_sum(buttons, teach):
    """After Fig. 2's two lessons "every button ON" and "every object ON" both press all three:
    their masses add up, so the confidence is above one half although neither share is."""
    leo = TaskLearner()
    teach(leo, "on", buttons("red:OFF", "green:ON", prefix="a"), ["a0"])
    teach(leo, "on", buttons("red:OFF", "green:OFF", prefix="b"), ["b0", "b1"])
    world = buttons("red:OFF", "green:OFF", "blue:OFF", prefix="c")
    choice = leo.task("on").choice(world)
    assert choice.behaviour == frozenset({("press", "c0"), ("press", "c1"), ("press", "c2")})
    shares = sorted((a.mass for a in choice.atoms if a.behaviour == choice.behaviour),
                    reverse=True)
    total = sum(a.mass for a in choice.atoms)
    assert len(shares) == 2 and shares[0] / total < 0.5
    assert choice.confidence == pytest.approx(sum(shares) / total)
    assert choice.confidence == pytest.approx(0.937, abs=1e-3)
    assert sum(choice.behaviours.values()) == pytest.approx(1.0)


def test_fig2_confidence_rises_past_one_half(buttons, teach, run):
    leo = TaskLearner()
    teach(leo, "on", buttons("red:OFF", "green:ON", prefix="a"), ["a0"])
    teach(leo, "on", buttons("red:OFF", "green:OFF", prefix="b"), ["b0", "b1"])
    confidences = []
    for prefix, specs in (("c", ("red:OFF", "green:OFF", "blue:OFF")),
                          ("d", ("red:ON", "green:OFF", "blue:OFF"))):
        world = buttons(*specs, prefix=prefix)
        execution = leo.execute("on", world)
        confidences.append(execution.confidence)
        world, _ = run(execution, world)
        leo.good(world)
    assert confidences[0] == pytest.approx(0.937, abs=1e-3)
    assert confidences[1] > confidences[0] > 0.5


def test_a_one_colour_task_in_a_new_layout_presses_that_colour(buttons, teach, run):
    """Red was on the right; now it is in the middle. "red AND right" selects nothing here and
    does not pass as done; Leo presses the red one, tentatively."""
    leo = TaskLearner()
    teach(leo, "red", buttons("green:OFF", "blue:OFF", "red:OFF"), ["button2"])
    world = buttons("blue:OFF", "red:OFF", "green:OFF", prefix="n")
    choice = leo.task("red").choice(world)
    assert choice.behaviours[NOWHERE] == pytest.approx(0.365, abs=1e-3)
    assert choice.behaviour == frozenset({("press", "n1")})
    assert choice.tentative
    _, actions = run(leo.execute("red", world), world)
    assert actions == [Action("press", "n1")]


def test_the_paper_learner_does_nothing_in_the_new_layout(buttons, teach, run):
    leo = TaskLearner(mode="paper")
    teach(leo, "red", buttons("green:OFF", "blue:OFF", "red:OFF"), ["button2"])
    world = buttons("blue:OFF", "red:OFF", "green:OFF", prefix="n")
    _, actions = run(leo.execute("red", world), world)
    assert actions == []


def test_a_task_that_selects_nothing_here_gives_up_and_says_so(buttons, teach, run):
    leo = TaskLearner()
    teach(leo, "blue", buttons("red:OFF", "blue:OFF"), ["button1"])
    teach(leo, "blue", buttons("blue:OFF", "green:OFF", prefix="b"), ["b0"])
    world = buttons("red:OFF", "green:OFF", prefix="n")
    choice = leo.task("blue").choice(world)
    assert choice.behaviours[NOWHERE] > 0.9
    execution = leo.execute("blue", world)
    _, actions = run(execution, world)
    assert actions == []
    assert not execution.achieved
    assert execution.gave_up[0].message.startswith("press: no object here is like")


def test_a_sub_task_that_selects_nothing_gives_up(buttons, teach, run):
    leo = TaskLearner()
    teach(leo, "blue", buttons("red:OFF", "blue:OFF"), ["button1"])
    teach(leo, "blue", buttons("blue:OFF", "green:OFF", prefix="b"), ["b0"])
    world = buttons("red:OFF", "blue:OFF")
    leo.begin("both", world)
    world, _ = run(leo.execute("blue", world), world)
    leo.record_subtask("blue")
    after = {**world, "button0": {**world["button0"], "state": "ON"}}
    leo.record_action(Action("press", "button0"), world, after)
    leo.end(after)
    world = buttons("red:OFF", "green:OFF", prefix="n")
    execution = leo.execute("both", world)
    _, actions = run(execution, world)
    assert actions == [Action("press", "n0")]
    assert len(execution.gave_up) == 1


def test_already_done_is_a_behaviour(buttons, teach):
    leo = TaskLearner()
    teach(leo, "on", buttons("red:OFF", "green:OFF"), ["button0", "button1"])
    choice = leo.task("on").choice(buttons("red:ON", "green:ON"))
    assert choice.behaviour == DONE and choice.confidence > 0.99


def test_two_examples_no_hypothesis_explains_are_a_contradiction(buttons, teach):
    leo = TaskLearner()
    summary, _ = teach(leo, "t", buttons("red:OFF", "green:OFF", "red:OFF"),
                       ["button0", "button2"])
    assert not summary["contradiction"]
    summary, _ = teach(leo, "t", buttons("red:OFF", "green:OFF", "blue:OFF", prefix="b"),
                       ["b0", "b1", "b2"])
    assert summary["contradiction"]
    assert max(a.coverage for a in leo.task("t").atoms()) == 1
