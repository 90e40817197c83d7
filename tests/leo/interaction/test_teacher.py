"""The automatic teacher judges by the ground-truth goal and leads Leo through the rest."""

import numpy as np

from leo.interaction.teacher import AutoTeacher, ScriptedTeacher, TeacherBody, TeacherView
from leo.scenarios.format import parse_scenario
from leo.sim.world import World
from leo.vocabulary.buttons import ButtonSpec
from leo.vocabulary.goal import GoalSpec

GOAL = GoalSpec(where={"type": "button"}, state="ON")


def _view(*states: str, pending: bool = True) -> TeacherView:
    beliefs = [{"type": "button", "color": "red", "state": s} for s in states]
    return TeacherView(events=[], beliefs=beliefs, question=None, feedback_pending=pending)


def test_achieved_goal_gets_good() -> None:
    teacher = AutoTeacher(GOAL)
    assert teacher.next_utterance(_view("ON", "ON")).text == "Good!"
    assert teacher.next_utterance(_view("ON", "ON")) is None


def test_not_quite_then_leads_through_each_remaining_button() -> None:
    teacher = AutoTeacher(GOAL)
    assert teacher.next_utterance(_view("ON", "OFF", "OFF")).text == "Not quite"
    line = teacher.next_utterance(_view("ON", "OFF", "OFF"))
    assert (line.text, line.point) == ("Press this", 1)
    line = teacher.next_utterance(_view("ON", "ON", "OFF"))
    assert (line.text, line.point) == ("Press this", 2)
    assert teacher.next_utterance(_view("ON", "ON", "ON")).text == "Good!"


def test_nothing_to_judge_without_an_attempt_awaiting_feedback() -> None:
    teacher = AutoTeacher(GOAL)
    assert teacher.next_utterance(_view("OFF", pending=False)) is None
    assert teacher.next_utterance(_view("OFF")) is None


def test_the_scripted_teacher_says_its_lines_in_order_then_nothing() -> None:
    trial = parse_scenario(
        'name = "s"\ndescription = "d"\n[[trials]]\nbuttons = ["red:OFF", "green:ON"]\n'
        'say = ["Let\'s learn x", { text = "Press this", point = 1 }]\n'
    ).trials[0]
    teacher = ScriptedTeacher(trial)
    lines = [teacher.next_utterance(_view("OFF", "ON")) for _ in range(3)]
    assert [(u.text, u.point) if u else None for u in lines] == [
        ("Let's learn x", None), ("Press this", 1), None]


def test_a_button_that_never_lights_is_given_up_after_three_asks() -> None:
    teacher = AutoTeacher(GOAL, max_asks=3)
    stuck = _view("OFF")
    lines = [teacher.next_utterance(stuck) for _ in range(6)]
    assert [line.text if line else None for line in lines] == [
        "Not quite", "Press this", "Press this", "Press this", "Good!", None]


def test_the_teacher_looks_at_what_it_points_to_and_back_at_leo() -> None:
    world = World((ButtonSpec("red", "OFF"), ButtonSpec("green", "OFF"), ButtonSpec("blue", "OFF")))
    teacher = TeacherBody(world)
    data = world.data

    def facing(target: np.ndarray) -> float:
        face = data.body("teacher_head").xmat.reshape(3, 3)[:, 0] * -1.0
        to = target - data.body("teacher_head").xpos
        return float(np.degrees(np.arccos(face @ to / np.linalg.norm(to))))

    assert facing(data.site("head_gaze").xpos) < 1.0
    teacher.point_at(2)
    assert facing(data.site("button2_cap_top").xpos) < 1.0
    teacher.rest()
    assert facing(data.site("head_gaze").xpos) < 1.0


def test_the_teacher_leads_leo_to_undo_a_button_it_should_have_left_alone() -> None:
    reds = GoalSpec(where={"color": "red"}, state="ON")
    teacher = AutoTeacher(reds, start=["OFF", "OFF"])
    beliefs = [{"type": "button", "color": "red", "state": "ON"},
               {"type": "button", "color": "green", "state": "ON"}]
    view = TeacherView(events=[], beliefs=beliefs, question=None, feedback_pending=True)
    assert teacher.next_utterance(view).text == "Not quite"
    line = teacher.next_utterance(view)
    assert (line.text, line.point) == ("Press this", 1)


def test_teachers_answer_leos_questions() -> None:
    from learning.questions.question import Question

    world = (("button0", frozenset({("type", "button"), ("color", "green"), ("state", "OFF")})),)
    question = Question("t", "label", "Should I press the green button?", (), "press", "button0",
                        world=world)
    view = TeacherView(events=[], beliefs=[], question=question.text, feedback_pending=False,
                       asked=question)
    trial = parse_scenario(
        'name = "s"\n[[trials]]\nbuttons = ["green:OFF", "red:ON"]\nsay = ["Do x"]\n'
        'answers = ["No, only the red ones"]\n'
    ).trials[0]
    scripted = ScriptedTeacher(trial, GOAL)
    assert scripted.next_utterance(view).text == "No, only the red ones"  # the script first
    assert scripted.next_utterance(view).text == "Yes"  # then the ground truth
    assert ScriptedTeacher(trial).next_utterance(view).text == "No, only the red ones"
    silent = ScriptedTeacher(trial)
    silent.next_utterance(view)
    assert silent.next_utterance(view) is None  # nobody answers: Leo acts on its best guess
    assert AutoTeacher(GOAL).next_utterance(view).text == "Yes"
