"""The automatic teacher judges by the ground-truth goal and leads Leo through the rest."""

import numpy as np

from leo.interaction.teacher import AutoTeacher, TeacherBody
from leo.scenarios.format import ButtonSpec, GoalSpec
from leo.sim.world import World

GOAL = GoalSpec(where={"type": "button"}, state="ON")


def _beliefs(*states: str) -> list[dict[str, str]]:
    return [{"type": "button", "color": "red", "state": s} for s in states]


def test_achieved_goal_gets_good() -> None:
    teacher = AutoTeacher(GOAL)
    assert teacher.next_line(_beliefs("ON", "ON")).text == "Good!"
    assert teacher.next_line(_beliefs("ON", "ON")) is None


def test_not_quite_then_leads_through_each_remaining_button() -> None:
    teacher = AutoTeacher(GOAL)
    assert teacher.next_line(_beliefs("ON", "OFF", "OFF")).text == "Not quite"
    line = teacher.next_line(_beliefs("ON", "OFF", "OFF"))
    assert (line.text, line.point) == ("Press this", 1)
    line = teacher.next_line(_beliefs("ON", "ON", "OFF"))
    assert (line.text, line.point) == ("Press this", 2)
    assert teacher.next_line(_beliefs("ON", "ON", "ON")).text == "Good!"


def test_a_button_that_never_lights_is_given_up_after_three_asks() -> None:
    teacher = AutoTeacher(GOAL, max_asks=3)
    stuck = _beliefs("OFF")
    lines = [teacher.next_line(stuck) for _ in range(6)]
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
