"""A teacher's answers from the ground truth: dialog acts, said in words Leo parses back."""

from learning.questions.question import Question
from leo.interaction.answers import goal_answer
from leo.vocabulary.dialog import Answer, parse, phrase
from leo.vocabulary.goal import GoalSpec

WORLD = (("b0", frozenset({("type", "button"), ("color", "red"), ("state", "OFF")})),
         ("b1", frozenset({("type", "button"), ("color", "green"), ("state", "OFF")})),
         ("b2", frozenset({("type", "button"), ("color", "red"), ("state", "ON")})))
REDS = GoalSpec(where={"color": "red"}, state="ON")


def _label(target: str) -> Question:
    return Question("t", "label", "?", (), "press", target, world=WORLD)


def _said(goal: GoalSpec, question: Question) -> str:
    return phrase(goal_answer(goal, question, []))


def test_the_ground_truth_answers_leos_questions():
    assert _said(REDS, _label("b0")) == "Yes"
    assert _said(REDS, _label("b1")) == "No, only the red ones"
    assert _said(REDS, _label("b2")) == "No"  # a red one, but ON already
    assert _said(GoalSpec(where={"type": "button"}, state="ON"), _label("b1")) == "Yes"
    colour = Question("t", "feature", "Does the colour matter?", (), feature="color")
    assert _said(REDS, colour) == "Yes, the colour matters"
    place = Question("t", "feature", "Does the place matter?", (), feature="location")
    assert _said(REDS, place) == "No, the place doesn't matter"
    for question in (_label("b0"), _label("b1"), colour, place):
        answer = goal_answer(REDS, question, [])
        assert parse(phrase(answer)) == answer


def test_a_contradiction_is_answered_by_whether_the_latest_example_met_the_goal():
    met = Question("t", "contradiction", "?", (), world=WORLD[2:])
    missed = Question("t", "contradiction", "?", (), world=WORLD[:1])
    assert goal_answer(REDS, met, []) == Answer(agree=True)
    assert goal_answer(REDS, missed, []) == Answer(agree=False)


def test_the_truth_answers_a_contradiction_only_where_it_selects_something():
    """An example that ended with no red button at all is not one that "achieved" the red
    goal: the truth says nothing (Leo acts on its guess), not "Yes, forget the earlier one"."""
    nothing_red = Question("t", "contradiction", "?", (), world=WORLD[1:2])
    assert goal_answer(REDS, nothing_red, []) is None
