"""Questions: asked only when the hypotheses with real mass disagree here, chosen to leave Leo
most confident, taken as evidence, never again once answered, at most two per trial."""

import pytest

from learning import TaskLearner
from learning.hypotheses.space import FeatureEvidence, LabelEvidence
from learning.questions.answers import evidence
from learning.questions.asking import MAX_QUESTIONS, describe
from learning.questions.question import Question, Reply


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
    question = leo.question("on", world)
    leo.answer(question, Reply(agree=True))
    hypothesis, confidence = leo.choose("on", world)
    assert hypothesis.goal.describe()["goal"] == {"type": "button", "state": "ON"}
    assert confidence == pytest.approx(0.932, abs=1e-3)
    assert leo.question("on", world, asked=[question]) is None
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


def test_an_unanswered_question_comes_again_only_in_a_later_trial(buttons, teach):
    leo = fig2_trial_1(buttons, teach)
    world = buttons("red:OFF", "green:OFF", "blue:OFF", prefix="q")
    first = leo.question("on", world)
    leo.answer(first, None)  # unanswered
    second = leo.question("on", world, asked=[first])
    assert second is None or second.key != first.key
    assert first.key not in leo.task("on").asked
    assert leo.question("on", world).key == first.key  # the next trial


def test_an_answered_question_is_never_asked_again_whatever_was_learned_since(
    buttons, teach, tmp_path
):
    """Its identity is what it asks, not how many examples there were: a later lesson, a
    saved and loaded tasks file, a new trial do not bring it back."""
    leo = fig2_trial_1(buttons, teach)
    world = buttons("red:OFF", "green:OFF", "blue:OFF", prefix="q")
    first = leo.question("on", world)
    assert first.key == ("label", "on", ("press", (("color", "green"),)), None)
    leo.answer(first, Reply(agree=True))
    teach(leo, "on", buttons("red:OFF", "green:ON", prefix="c"), ["c0"])
    leo.save(tmp_path / "tasks.json")
    loaded = TaskLearner.load(tmp_path / "tasks.json")
    for learner in (leo, loaded):
        again = learner.question("on", world)
        assert again is None or again.key != first.key


def test_a_contradiction_is_asked_about_once(buttons, teach):
    """After "Should I forget the earlier example?" is answered, a further contradicting
    lesson does not bring the same question back (it used to carry the example count)."""
    leo = TaskLearner()
    teach(leo, "t", buttons("red:OFF", "green:OFF", "red:OFF"), ["button0", "button2"])
    teach(leo, "t", buttons("red:OFF", "green:OFF", "blue:OFF", prefix="b"), ["b0", "b1", "b2"])
    world = buttons("red:OFF", "green:OFF")
    question = leo.question("t", world)
    assert question.kind == "contradiction"
    leo.answer(question, Reply(agree=False))
    teach(leo, "t", buttons("red:OFF", "blue:OFF", prefix="d"), ["d0", "d1"])
    teach(leo, "t", buttons("red:OFF", "green:OFF", prefix="e"), ["e0"])
    asked = []
    while (again := leo.question("t", world, asked=asked)) is not None:
        asked.append(again)
    assert all(q.kind != "contradiction" for q in asked)


def test_at_most_two_questions_per_trial(buttons, teach):
    leo = TaskLearner()
    teach(leo, "red", buttons("green:OFF", "blue:OFF", "red:OFF"), ["button2"])
    world = buttons("blue:OFF", "red:OFF", "green:OFF", prefix="n")
    asked = []
    while (question := leo.question("red", world, asked=asked)) is not None:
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


@pytest.mark.parametrize("words", [
    Reply(only=("color", "red")),                # "only the red ones"
    Reply(agree=False, only=("color", "red")),   # "no, only the red ones"
])
def test_only_the_red_ones_alone_settles_the_task(buttons, teach, run, words):
    """To whatever Leo asks, "only the red ones" is "the colour matters and is red": no second
    question, confidence at least 0.9, and only the red buttons pressed."""
    leo = TaskLearner()
    teach(leo, "t", buttons("red:OFF", "green:OFF", "blue:ON", prefix="a"), ["a0"])
    world = buttons("green:OFF", "red:OFF", "red:OFF", prefix="q")
    before = leo.choose("t", world)[1]
    question = leo.question("t", world)
    assert question is not None
    leo.answer(question, words)
    assert leo.question("t", world, asked=[question]) is None
    hypothesis, confidence = leo.choose("t", world)
    assert confidence >= 0.9 > before
    assert ("color", "red") in next(iter(hypothesis.goal.beliefs)).criteria
    _, actions = run(leo.execute("t", world), world)
    assert [a.target for a in actions] == ["q1", "q2"]


@pytest.mark.parametrize("kind", ["label", "feature"])
def test_only_the_red_ones_is_one_piece_of_evidence_to_any_question(buttons, teach, kind):
    """It does not also say "the colour does not matter" to a feature query, and to a label
    query about a red button it is a yes."""
    leo = TaskLearner()
    teach(leo, "t", buttons("red:OFF", "green:OFF", "blue:ON", prefix="a"), ["a0"])
    world = buttons("green:OFF", "red:OFF", "red:OFF", prefix="q")
    if kind == "label":
        question = Question("t", "label", "Should I press the red button?", (), "press", "q1",
                            world=tuple((i, frozenset(b.items())) for i, b in world.items()))
    else:
        question = Question("t", "feature", "Does the colour matter?", (), feature="color")
    found = evidence(question, Reply(agree=False, only=("color", "red")))
    assert FeatureEvidence("color", True, "red") in found
    assert FeatureEvidence("color", False) not in found
    labels = [e for e in found if isinstance(e, LabelEvidence)]
    assert [e.pending for e in labels] == ([True] if kind == "label" else [])


def test_just_the_red_ones_to_does_the_place_matter(buttons, teach):
    """Red pressed on the left, now ON on the right: Leo asks whether the place matters; "just
    the red ones" says it does not, and that the colour does: red-on is already done here,
    and on a new table the red one is pressed, confidently."""
    leo = TaskLearner()
    teach(leo, "t", buttons("red:OFF", "green:OFF", "blue:OFF", prefix="a"), ["a0"])
    world = buttons("green:OFF", "blue:OFF", "red:ON", prefix="q")
    question = leo.question("t", world)
    assert question.text == "Does the place matter?"
    leo.answer(question, Reply(only=("color", "red")))
    assert leo.task("t").choice(world).behaviour == "done"
    assert leo.choose("t", world)[1] >= 0.9
    new = buttons("blue:OFF", "red:OFF", "green:OFF", prefix="n")
    assert leo.task("t").choice(new).behaviour == frozenset({("press", "n1")})
    assert leo.choose("t", new)[1] >= 0.9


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


def test_too_is_said_only_once_the_robot_has_acted() -> None:
    question = Question("t", "label", "Should I press the green button too?", ("k",), too=True)
    assert question.worded(acted=False) == "Should I press the green button?"
    assert question.worded(acted=True) == "Should I press the green button too?"
    plain = Question("t", "label", "Should I press the green button?", ("k",))
    assert plain.worded(acted=False) == plain.worded(acted=True) == plain.text
