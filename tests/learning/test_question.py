"""Questions: asked only when the hypotheses with real mass disagree here, chosen to leave Leo
most confident, taken as evidence, not asked twice, at most two per trial."""

import pytest

from learning import TaskLearner
from learning.question import MAX_QUESTIONS, Reply, describe


def fig2_trial_1(buttons, teach):
    leo = TaskLearner()
    teach(leo, "on", buttons("red:OFF", "green:ON", prefix="a"), ["a0"])
    return leo


def test_after_one_ambiguous_example_leo_asks_a_label_query(buttons, teach):
    leo = fig2_trial_1(buttons, teach)
    world = buttons("red:OFF", "green:OFF", "blue:OFF", prefix="q")
    assert leo.choose("on", world)[1] == pytest.approx(0.786, abs=1e-3)
    question = leo.question("on", world)
    assert question.kind == "label"
    assert question.text == "Should I press the green button too?"
    assert (question.action, question.target) == ("press", "q1")


def test_a_yes_prunes_the_hypotheses_that_would_not_press_it(buttons, teach, run):
    leo = fig2_trial_1(buttons, teach)
    world = buttons("red:OFF", "green:OFF", "blue:OFF", prefix="q")
    leo.answer(leo.question("on", world), Reply(agree=True))
    hypothesis, confidence = leo.choose("on", world)
    assert hypothesis.goal.describe()["goal"] == {"type": "button", "state": "ON"}
    assert confidence == pytest.approx(0.932, abs=1e-3)
    assert leo.question("on", world, asked=1) is None
    _, actions = run(leo.execute("on", world), world)
    assert [a.target for a in actions] == ["q0", "q1", "q2"]


def test_a_no_keeps_to_the_red_one(buttons, teach, run):
    leo = fig2_trial_1(buttons, teach)
    world = buttons("red:OFF", "green:OFF", "blue:OFF", prefix="q")
    leo.answer(leo.question("on", world), Reply(agree=False))
    _, actions = run(leo.execute("on", world), world)
    assert [a.target for a in actions] == ["q0"]


def test_no_question_when_the_hypotheses_agree_here(buttons, teach):
    leo = fig2_trial_1(buttons, teach)
    # Every hypothesis of trial 1 presses the red one on the left, and only it.
    assert leo.question("on", buttons("red:OFF", "green:ON")) is None
    leo = TaskLearner(mode="paper")
    teach(leo, "on", buttons("red:OFF", "green:ON", prefix="a"), ["a0"])
    assert leo.question("on", buttons("red:OFF", "green:OFF", "blue:OFF")) is None


def test_the_same_question_is_not_asked_twice(buttons, teach):
    leo = fig2_trial_1(buttons, teach)
    world = buttons("red:OFF", "green:OFF", "blue:OFF", prefix="q")
    first = leo.question("on", world)
    leo.answer(first, None)  # unanswered
    second = leo.question("on", world)
    assert second is None or second.key != first.key
    assert first.key in leo.task("on").asked


def test_at_most_two_questions_per_trial(buttons, teach):
    leo = TaskLearner()
    teach(leo, "red", buttons("green:OFF", "blue:OFF", "red:OFF"), ["button2"])
    world = buttons("blue:OFF", "red:OFF", "green:OFF", prefix="n")
    asked = []
    while (question := leo.question("red", world, asked=len(asked))) is not None:
        asked.append(question)
        leo.answer(question, None)
    assert len(asked) == MAX_QUESTIONS


def test_a_feature_answer_is_evidence(buttons, teach, run):
    """The one-colour task in a new layout: "the colour matters" settles it on the red one."""
    leo = TaskLearner()
    teach(leo, "red", buttons("green:OFF", "blue:OFF", "red:OFF"), ["button2"])
    world = buttons("blue:OFF", "red:OFF", "green:OFF", prefix="n")
    before = leo.choose("red", world)[1]
    question = leo.question("red", world)
    leo.answer(question, Reply(feature="color", matters=True))
    hypothesis, after = leo.choose("red", world)
    assert ("color", "red") in next(iter(hypothesis.goal.beliefs)).criteria
    assert after > before


def test_only_the_red_ones(buttons, teach, run):
    leo = fig2_trial_1(buttons, teach)
    world = buttons("green:OFF", "red:OFF", "red:OFF", prefix="q")
    question = leo.question("on", world)
    assert question.text == "Should I press the green button too?"
    leo.answer(question, Reply(agree=False, only=("color", "red")))
    _, actions = run(leo.execute("on", world), world)
    assert [a.target for a in actions] == ["q1", "q2"]


def test_answers_persist_with_the_task(buttons, teach, tmp_path):
    leo = fig2_trial_1(buttons, teach)
    world = buttons("red:OFF", "green:OFF", "blue:OFF", prefix="q")
    question = leo.question("on", world)
    leo.answer(question, Reply(agree=True))
    leo.save(tmp_path / "tasks.json")
    loaded = TaskLearner.load(tmp_path / "tasks.json")
    assert loaded.task("on") == leo.task("on")
    assert loaded.choose("on", world) == leo.choose("on", world)
    assert loaded.question("on", world) is None


def test_a_contradiction_is_asked_about_and_resolved(buttons, teach):
    leo = TaskLearner()
    teach(leo, "t", buttons("red:OFF", "green:OFF", "red:OFF"), ["button0", "button2"])
    teach(leo, "t", buttons("red:OFF", "green:OFF", "blue:OFF", prefix="b"), ["b0", "b1", "b2"])
    question = leo.question("t", buttons("red:OFF", "green:OFF"))
    assert question.kind == "contradiction"
    summary = leo.answer(question, Reply(agree=True))
    assert summary["examples"] == 1 and not summary["contradiction"]
    assert summary["best_hypothesis"]["goal"] == {"type": "button", "state": "ON"}


def test_objects_are_described_by_what_sets_them_apart(buttons):
    world = buttons("red:OFF", "green:OFF", "red:OFF")
    assert describe(world, "button1") == "the green button"
    assert describe(world, "button2") == "the red button on the right"
    world["button0"]["label"] = "A"
    assert describe(world, "button0") == "button A"
