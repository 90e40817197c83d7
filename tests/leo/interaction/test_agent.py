"""Leo the agent, one utterance at a time in physics: referents, cues and refusals."""

import pytest

from control.dynamics import Dynamics
from learning import TaskLearner
from leo.interaction.agent import Agent, Event
from leo.sim.body import Body
from leo.sim.world import World
from leo.vocabulary.buttons import ButtonSpec
from leo.vocabulary.dialog import Recognizer
from leo.vocabulary.utterance import Utterance

BUTTONS = (ButtonSpec("red", "OFF"), ButtonSpec("green", "OFF"), ButtonSpec("blue", "ON"))


@pytest.fixture(scope="module")
def dynamics() -> Dynamics:
    return Dynamics(World(BUTTONS).model)


@pytest.fixture
def leo(dynamics: Dynamics) -> tuple[Agent, list[Event]]:
    events: list[Event] = []
    agent = Agent(TaskLearner(), Recognizer(0.0, 0), events.append)
    agent.enter(Body(World(BUTTONS), dynamics))
    return agent, events


def _cues(events: list[Event]) -> list[str]:
    return [e.text for e in events if e.kind == "cue"]


def test_press_this_follows_the_pointing_ray(leo) -> None:
    agent, events = leo
    agent.hear(Utterance("Press this", point=1))
    assert [(a.action, a.button, a.lit) for a in agent.actions] == [("press", 1, True)]
    assert agent.body.world.is_on(1) and not agent.body.world.is_on(0)
    cues = _cues(events)
    assert cues[0] == "perks ears" and cues[1] == "looks at object"  # at what the teacher shows
    times = [e.time for e in events]
    assert times == sorted(times) and times[-1] > 3.0


def test_an_unknown_referent_gets_a_shake_and_no_action(leo) -> None:
    agent, events = leo
    agent.hear(Utterance("Press the purple button"))
    assert agent.actions == []
    assert "shakes head" in _cues(events)
    assert any(e.who == "leo" and "I don't see the purple button" in e.text for e in events)


def test_unparsed_speech_gets_hand_to_ear_and_the_teacher_repeats(leo) -> None:
    agent, events = leo
    agent.hear(Utterance("Press the red button", heard="mumble mumble"))
    teacher = [e.text for e in events if e.who == "teacher"]
    assert teacher == ["Press the red button", "Press the red button"]
    assert "hand to ear" in _cues(events)
    assert [(a.button, a.lit) for a in agent.actions] == [(0, True)]


def test_can_you_on_a_primitive_nods_and_does_it(leo) -> None:
    agent, events = leo
    agent.hear(Utterance("Can you press the blue button?"))
    assert "nods" in _cues(events)
    assert [(a.button, a.lit) for a in agent.actions] == [(2, True)]
    assert not agent.body.world.is_on(2)  # it was ON: a press toggles it OFF


def test_an_unknown_task_gets_a_shake(leo) -> None:
    agent, events = leo
    agent.hear(Utterance("Do buttons-on"))
    assert "shakes head" in _cues(events) and agent.actions == []
    assert any(e.text == "I don't know buttons-on yet." for e in events)


def test_a_dialog_step_out_of_order_gets_a_shake_not_a_crash(leo) -> None:
    agent, events = leo
    agent.hear(Utterance("buttons-on is done"))  # nothing is being taught
    assert "shakes head" in _cues(events)
    assert any(e.kind == "speech" and e.text.startswith("I can't: ") for e in events)


def test_an_utterance_never_understood_ends_with_leo_saying_so(leo) -> None:
    agent, events = leo
    agent.hear(Utterance("Do it"))
    teacher = [e.text for e in events if e.who == "teacher"]
    assert teacher == ["Do it"] * 5
    assert _cues(events).count("hand to ear") == 5
    said = [e.text for e in events if e.who == "leo" and e.kind == "speech"]
    assert said == ["I did not understand 'Do it', even after 5 tries; let's go on."]
    assert agent.not_understood == ["Do it"] and agent.actions == []
