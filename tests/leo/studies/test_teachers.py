"""The simulated teachers' judgement, without physics: what they say to a view of the trial."""

import random

from learning.questions.question import Question
from leo.interaction.teacher import TeacherView
from leo.scenarios.generator import Layout, Truth
from leo.studies.teachers import (
    Demonstration,
    Observer,
    RandomOrder,
    Request,
    contrary,
    disagreement,
    predicted,
    truthful_answer,
)
from leo.vocabulary.buttons import ButtonSpec
from leo.vocabulary.dialog import Answer, phrase
from leo.vocabulary.goal import GoalSpec
from leo.vocabulary.transcript import Event

REDS = Truth("reds-on", GoalSpec({"color": "red"}, "ON"))


def layout(text: str) -> Layout:
    return Layout(tuple(ButtonSpec(*item.split(":")) for item in text.split(",")))


def view(table: Layout, events=(), pending=False) -> TeacherView:
    return TeacherView(list(events), table.beliefs(), None, pending)


def said(teacher, views) -> list[str]:
    lines = []
    for v in views:
        utterance = teacher.next_utterance(v)
        lines.append(None if utterance is None else (utterance.text, utterance.point))
    return lines


def test_a_demonstration_leads_through_what_the_truth_needs() -> None:
    table = layout("red:OFF,green:OFF,red:ON,red:OFF")
    half = layout("red:ON,green:OFF,red:ON,red:OFF")
    done = layout("red:ON,green:OFF,red:ON,red:ON")
    demo = Demonstration(REDS, table)
    assert said(demo, [view(table)] * 2 + [view(half)] + [view(done)] * 2) == [
        ("Let's learn reds-on", None), ("Press this", 0), ("Press this", 3),
        ("reds-on is done", None), None]


def test_a_request_is_judged_then_led() -> None:
    table = layout("red:OFF,green:OFF")
    wrong = layout("red:OFF,green:ON")
    fixed = layout("red:ON,green:ON")
    request = Request(REDS, table)
    assert said(request, [view(table), view(wrong, pending=True), view(wrong), view(wrong),
                          view(wrong), view(wrong), view(fixed)]) == [
        ("Do reds-on", None), ("Not quite", None), ("Press the red button", None),
        ("Press the red button", None), ("Press the red button", None),  # a faulty button
        ("Good!", None), None]
    right = Request(REDS, table)
    assert said(right, [view(table), view(fixed, pending=True), view(fixed)]) == [
        ("Do reds-on", None), ("Good!", None), None]
    unknown = Request(REDS, table)
    assert said(unknown, [view(table), view(table)]) == [("Do reds-on", None), None]
    assert not unknown.attempted


def test_the_observer_counts_turns_and_judges_the_attempt() -> None:
    table = layout("blue:OFF,red:OFF")
    point = Truth("show-red", point={"color": "red"})
    observer = Observer([Request(point, table)], point)
    pointed = [Event(3.0, "leo", "action", "point button 1 (red)", button=1, action="point")]
    assert observer.next_utterance(view(table)).text == "Do show-red"
    assert observer.next_utterance(view(table, pointed, pending=True)).text == "Good!"
    assert observer.next_utterance(view(table, pointed)) is None
    assert (observer.turns, observer.presses, observer.unaided) == (2, 0, True)
    missed = Observer([Request(point, table)], point)
    missed.next_utterance(view(table))
    wrong = [Event(3.0, "leo", "action", "point button 0 (blue)", button=0, action="point")]
    assert missed.next_utterance(view(table, wrong, pending=True)).text == "Not quite"
    assert missed.unaided is False


def test_random_order_demonstrates_in_a_shuffled_order() -> None:
    table = layout("red:OFF,red:OFF,red:OFF,red:OFF,red:OFF")
    truth = Truth("buttons-on", GoalSpec({"type": "button"}, "ON"))
    teacher = RandomOrder(None, truth, budget=10, fault_rate=0, speech_failure_rate=0,
                          rng=random.Random(1))
    order = teacher.order(table)
    assert sorted(order) == [0, 1, 2, 3, 4] and order != [0, 1, 2, 3, 4]
    demo = Demonstration(truth, table, order)
    states = ["OFF"] * 5
    pressed = []
    assert demo.next_utterance(view(table)).text == "Let's learn buttons-on"
    while (utterance := demo.next_utterance(view(layout(",".join(
            f"red:{state}" for state in states))))).text == "Press this":
        pressed.append(utterance.point)
        states[utterance.point] = "ON"
    assert pressed == order and utterance.text == "buttons-on is done"


def test_disagreement_is_the_mass_that_would_act_otherwise() -> None:
    red_only = {"goal": {"color": "red", "state": "ON", "type": "button"},
                "expectation": {"state": "ON"}}
    every = {"goal": {"state": "ON", "type": "button"}, "expectation": {"state": "ON"}}
    beliefs = layout("red:OFF,green:OFF").beliefs()
    assert predicted(red_only, beliefs) == ["ON", "OFF"]
    assert predicted(every, beliefs) == ["ON", "ON"]
    top = [(red_only, 0.6), (every, 0.3)]
    truth = Truth("buttons-on", GoalSpec({"type": "button"}, "ON"))
    assert disagreement(top, truth, layout("red:OFF,green:OFF")) == 0.6  # tells them apart
    assert disagreement(top, truth, layout("red:OFF,red:OFF")) == 0.0  # does not


def test_answers_from_the_truth_are_acts_and_their_contraries_flip_them() -> None:
    colour = Question("reds-on", "feature", "Does the colour matter?", (), feature="color")
    answer = truthful_answer(REDS, colour, [])
    assert answer == Answer(agree=True, feature="color", matters=True)
    assert phrase(contrary(answer)) == "No, the colour doesn't matter"
    assert contrary(contrary(answer)) == answer
    point = Truth("show-red", point={"color": "red"})
    place = Question("show-red", "feature", "Does the place matter?", (), feature="location")
    assert phrase(truthful_answer(point, place, [])) == "No, the place doesn't matter"
    assert contrary(Answer(agree=False, only=("color", "red"))) == Answer(agree=True)
    assert truthful_answer(REDS, Question("other", "feature", "?", (), feature="color"), []) is None
