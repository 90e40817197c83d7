""""No, this one": the label queries a correction by pointing answers "no"."""

from learning import TaskLearner
from learning.questions.asking import label_query
from learning.questions.question import FEATURE_QUERY, LABEL_QUERY, Question
from leo.interaction.correction import Attempt, as_answer, corrected, take
from leo.vocabulary.dialog import Answer

WORLD = {
    "button0": {"type": "button", "color": "green", "location": "left", "state": "OFF"},
    "button1": {"type": "button", "color": "red", "location": "middle", "state": "ON"},
    "button2": {"type": "button", "color": "green", "location": "right", "state": "OFF"},
}


def test_every_object_leo_acted_on_but_the_one_named_is_answered_no() -> None:
    attempt = Attempt("red-on", WORLD, 0)
    done = [("press", "button0"), ("press", "button2"), ("press", "button0")]
    questions = corrected(attempt, done, "button2")
    assert [(q.kind, q.action, q.target, q.text) for q in questions] == [
        (LABEL_QUERY, "press", "button0", "Should I press the green button on the left?")]
    assert dict(questions[0].world)["button0"] == frozenset(WORLD["button0"].items())
    assert [q.target for q in corrected(attempt, done, "button1")] == ["button0", "button2"]
    assert corrected(attempt, done, None) == []  # nothing pointed at: nothing answered


def test_only_a_learner_that_takes_answers_is_told() -> None:
    questions = corrected(Attempt("red-on", WORLD, 0), [("press", "button0")], "button1")
    paper = TaskLearner(mode="paper")
    take(paper, questions)  # the paper's learner asks nothing, so it is told nothing
    assert not paper.tasks


def test_said_to_a_label_query_it_is_its_answer() -> None:
    asked = label_query("red-on", "press", "button0", WORLD)
    assert as_answer(asked, "button1") == Answer(agree=False)  # not green: the red one
    assert as_answer(asked, "button0") == Answer(agree=True)  # that very one
    assert as_answer(asked, None) is None
    feature = Question("red-on", FEATURE_QUERY, "Does the colour matter?", (), feature="color")
    assert as_answer(feature, "button1") is None  # a "no" there would say something else
