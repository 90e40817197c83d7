"""Everyday phrasings in physics: counts resolved against the table in view, "look at me" turns
Leo's eyes to the teacher's face (in degrees), "do it again" does the task last done or taught
(or goes to repair), "not that one" corrects, a negation moves nothing."""

import pytest

from control import gestures as g
from control.dynamics import Dynamics
from control.ik import angle_deg
from learning import TaskLearner
from leo.interaction.agent import Agent
from leo.sim.body import Body
from leo.sim.world import World
from leo.vocabulary.buttons import ButtonSpec
from leo.vocabulary.dialog import Recognizer
from leo.vocabulary.transcript import Event
from leo.vocabulary.utterance import Utterance

FIVE = tuple(ButtonSpec(c, "OFF") for c in ("green", "blue", "red", "yellow", "white"))
TWO_REDS = tuple(ButtonSpec(c, "OFF") for c in ("red", "green", "red"))
GAZE_DEG = 1.0
"""How far off the eyes may look once the gaze has settled (tests/control: gaze)."""


@pytest.fixture(scope="module")
def five() -> Dynamics:
    return Dynamics(World(FIVE).model)


@pytest.fixture(scope="module")
def three() -> Dynamics:
    return Dynamics(World(TWO_REDS).model)


def _leo(buttons, dynamics: Dynamics) -> tuple[Agent, list[Event]]:
    events: list[Event] = []
    agent = Agent(TaskLearner(), Recognizer(0.0, 0), events.append)
    agent.enter(Body(World(buttons), dynamics))
    return agent, events


def _pressed(agent: Agent) -> list[int]:
    return [a.button for a in agent.actions if a.action == "press"]


def _look_away(agent: Agent, button: int) -> None:
    """Leo's eyes on a button's cap, as while it presses one (a command ends in eye contact)."""
    world = agent.body.world
    cap = world.data.site(f"button{button}_cap_top").xpos.copy()
    agent.body.perform([g.look_at(world.model, world.data.qpos, cap, hold=0.3)])


def _gaze_off_teacher_deg(agent: Agent) -> float:
    """The larger of the two eyes' angles off the teacher's face."""
    data = agent.body.world.data
    face = data.site("teacher_face").xpos
    return max(angle_deg(data.site(eye).xmat.reshape(3, 3)[:, 0], face - data.site(eye).xpos)
               for eye in ("gaze_l", "gaze_r"))


@pytest.mark.parametrize(("text", "button"), [
    ("press the first button", 0), ("Press the leftmost one", 0), ("hit the second button", 1),
    ("the third one please", 2), ("press the last one", 4), ("push the rightmost button", 4),
    ("press the second to last button", 3), ("press the one second from the right", 3),
    ("press the middle one", 2),
])
def test_a_count_is_resolved_against_the_table_from_leos_left(five, text, button) -> None:
    agent, _ = _leo(FIVE, five)
    agent.hear(Utterance(text))
    assert _pressed(agent) == [button]
    assert [agent.body.world.is_on(i) for i in range(5)] == [i == button for i in range(5)]


def test_a_count_among_the_buttons_of_a_colour(three) -> None:
    agent, _ = _leo(TWO_REDS, three)
    agent.hear(Utterance("press the second red button"))
    agent.hear(Utterance("now the first red one"))
    assert _pressed(agent) == [2, 0]


def test_a_count_past_the_table_is_a_shake_and_no_press(three) -> None:
    agent, events = _leo(TWO_REDS, three)
    agent.hear(Utterance("press the fourth button"))
    assert agent.actions == []
    assert "I don't see the fourth button." in [e.text for e in events]


def test_look_at_me_turns_the_eyes_to_the_teachers_face(three) -> None:
    agent, events = _leo(TWO_REDS, three)
    _look_away(agent, 2)
    away = _gaze_off_teacher_deg(agent)
    agent.hear(Utterance("Leo, look at me please"))
    assert away > 10.0
    assert _gaze_off_teacher_deg(agent) <= GAZE_DEG
    assert [e.text for e in events if e.kind == "cue"][-1] == "makes eye contact"
    assert agent.actions == []  # no action on a button


def test_can_you_look_at_me_nods_then_looks(three) -> None:
    agent, events = _leo(TWO_REDS, three)
    _look_away(agent, 0)
    agent.hear(Utterance("can you look at me?"))
    cues = [e.text for e in events if e.kind == "cue"]
    assert cues[-2:] == ["nods", "makes eye contact"]
    assert _gaze_off_teacher_deg(agent) <= GAZE_DEG


def test_do_it_again_does_the_task_last_taught(three) -> None:
    agent, _ = _leo(TWO_REDS, three)
    for text in ("Let's learn first-red", "Press the first button", "first-red is done",
                 "press the red one on the left"):  # off again
        agent.hear(Utterance(text))
    assert not agent.body.world.is_on(0)
    agent.hear(Utterance("ok, do it again"))
    assert _pressed(agent) == [0, 0, 0]
    assert agent.body.world.is_on(0) and not agent.body.world.is_on(2)


def test_do_it_again_with_no_task_goes_to_repair(three) -> None:
    agent, events = _leo(TWO_REDS, three)
    agent.hear(Utterance("do it again"), repair=True)
    assert agent.actions == []
    assert [e.text for e in events if e.kind == "cue"][-1] == "hand to ear"
    assert any("there is no task to do again" in e.text for e in events)
    assert agent.not_understood == ["do it again"]


def test_not_that_one_after_an_attempt_is_not_quite(three) -> None:
    agent, events = _leo(TWO_REDS, three)
    for text in ("Let's learn green-on", "Press the green button", "green-on is done",
                 "press the green button", "Do green-on"):
        agent.hear(Utterance(text))
    presses = len(agent.actions)
    agent.hear(Utterance("not that one"))
    agent.hear(Utterance("wrong one!"))
    assert len(agent.actions) == presses  # a correction moves no button
    assert [e.text for e in events][-1] == "expecting to be led through the rest"


@pytest.mark.parametrize("text", ["don't do it again", "please don't press the second one",
                                  "Don't look at me"])
def test_a_negation_of_the_new_phrasings_moves_nothing(three, text) -> None:
    agent, events = _leo(TWO_REDS, three)
    agent.hear(Utterance(text))
    assert agent.actions == []
    assert not any(agent.body.world.is_on(i) for i in range(3))
    assert [e.text for e in events if e.kind == "cue"][-1] == "subtle nod"
    assert any(e.text.startswith("All right, I won't") for e in events)
