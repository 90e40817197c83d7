"""The live session API: Fig. 2 turn by turn, refused input, the step hook and pacing."""

import itertools
import json
import time

import pytest

from control.runner import CHUNK_STEPS
from learning import TaskLearner
from leo.cli import main
from leo.interaction.live import MAX_TEXT, LiveSession, LiveSessionError, Turn
from leo.vocabulary.buttons import ButtonSpec
from leo.vocabulary.goal import GoalSpec

GOAL = GoalSpec(where={"type": "button"}, state="ON")


def buttons(text: str) -> list[ButtonSpec]:
    return [ButtonSpec(*item.split(":")) for item in text.split(",")]


def states(turn: Turn) -> list[str]:
    return [b["state"] for b in turn.buttons]


def said(turn: Turn, kind: str) -> list[str]:
    return [e.text for e in turn.events if e.who == "leo" and e.kind == kind]


def test_fig2_turn_by_turn_gives_the_report_of_leo_teach(tmp_path) -> None:
    path = tmp_path / "fig2.json"
    assert main(["teach", "fig2-buttons-on", "--quiet", "--learner", "paper",
                 "--report", str(path)]) == 0
    scripted = json.loads(path.read_text())
    live = LiveSession(seed=0, name="fig2-buttons-on", learner=TaskLearner(mode="paper"))

    # Trial 1: one press, a most specific hypothesis with a low confidence.
    turn = live.new_trial(buttons("red:OFF,green:ON"), goal=GOAL)
    assert states(turn) == ["OFF", "ON"] and turn.beliefs.best is None
    turn = live.say("Let's learn buttons-on")
    assert said(turn, "cue") == ["perks ears", "subtle nod"]
    turn = live.say("Press the red button")
    assert "press button 0 (red)" in said(turn, "action") and states(turn) == ["ON", "ON"]
    turn = live.say("buttons-on is done")
    first = turn.beliefs
    assert first.task == "buttons-on"
    assert first.best["goal"] == {"type": "button", "color": "red", "location": "left",
                                  "state": "ON"}
    assert first.confidence == pytest.approx(0.1603, abs=1e-4)
    assert len(first.top) == 5
    posteriors = [p for _, p in first.top]
    assert posteriors == sorted(posteriors, reverse=True) and sum(posteriors) <= 1.0
    assert first.top[0] == ({k: v for k, v in first.best.items()
                             if k not in ("coverage", "subtasks")}, first.confidence)
    assert live.end_trial()["posterior_share"] == pytest.approx(0.1603, abs=1e-4)

    # Trial 2: the teacher presses both; the goal generalises over colour and place.
    live.new_trial(buttons("red:OFF,green:OFF"), goal=GOAL)
    for text in ("Let's learn buttons-on", "Press the red button", "Press the green button"):
        live.say(text)
    turn = live.say("buttons-on is done")
    assert turn.beliefs.best["goal"] == {"type": "button", "state": "ON"}
    live.end_trial()

    # Trials 3 and 4: Leo does it, solicits feedback, the teacher says "Good!" and Leo nods.
    for layout, presses in (("red:OFF,green:OFF,blue:OFF", 3), ("red:ON,green:OFF,blue:OFF", 3)):
        faults = [1] if layout.startswith("red:ON") else []
        live.new_trial(buttons(layout), goal=GOAL, fail_presses=faults)
        turn = live.say("Do buttons-on")
        assert len(said(turn, "action")) == presses
        assert states(turn) == ["ON", "ON", "ON"]
        assert said(turn, "cue")[-1] == "perks ears, leans forward" and live.feedback_pending
        turn = live.say("Good!")
        assert "nods" in said(turn, "cue") and not live.feedback_pending
        live.end_trial()

    report = live.report()
    for key in ("wall_time_s", "real_time_factor"):
        report.pop(key)
        scripted.pop(key)
    assert report == scripted
    assert [t["posterior_share"] for t in report["trials"]] == [0.1603, 0.1932, 0.2465, 0.2842]


@pytest.fixture(scope="module")
def session() -> LiveSession:
    """A session with one open trial of three buttons in which Leo has pressed red."""
    live = LiveSession(seed=1)
    live.new_trial(buttons("red:OFF,green:OFF,blue:ON"))
    live.say("Press the red button")
    return live


def snapshot(live: LiveSession) -> tuple:
    return (len(live.events), live.time, live.trial_index, live.in_trial,
            [b["state"] for b in live.buttons()], len(live.report()["trials"]))


@pytest.mark.parametrize(("kwargs", "field"), [
    ({"text": ""}, "text"),
    ({"text": "   "}, "text"),
    ({"text": "x" * (MAX_TEXT + 1)}, "text"),
    ({"text": 42}, "text"),
    ({"text": "Press this", "point": 3}, "point"),
    ({"text": "Press this", "point": -1}, "point"),
    ({"text": "Press this", "point": True}, "point"),
    ({"text": "Press this", "point": "1"}, "point"),
    ({"text": "Press this", "heard": "y" * (MAX_TEXT + 1)}, "heard"),
])
def test_bad_say_names_the_field_and_changes_nothing(session, kwargs, field) -> None:
    before = snapshot(session)
    with pytest.raises(LiveSessionError) as error:
        session.say(**kwargs)
    assert error.value.field == field and str(error.value).startswith(f"{field}: ")
    assert snapshot(session) == before


@pytest.mark.parametrize(("args", "kwargs", "field"), [
    ((buttons("red:OFF"),), {}, "buttons"),
    ((buttons("red:OFF,red:OFF,red:OFF,red:OFF,red:OFF,red:OFF"),), {}, "buttons"),
    (("red:OFF,green:ON",), {}, "buttons"),
    (([ButtonSpec("red", "OFF"), "green:ON"],), {}, "buttons[1]"),
    ((buttons("red:OFF,mauve:ON"),), {}, "buttons[1].color"),
    ((buttons("red:OFF,green:LIT"),), {}, "buttons[1].state"),
    ((buttons("red:OFF,green:ON"),), {"task": "two words"}, "task"),
    ((buttons("red:OFF,green:ON"),), {"goal": {"state": "ON"}}, "goal"),
    ((buttons("red:OFF,green:ON"),), {"fault_rate": 1.5}, "fault_rate"),
    ((buttons("red:OFF,green:ON"),), {"speech_failure_rate": -0.1}, "speech_failure_rate"),
    ((buttons("red:OFF,green:ON"),), {"fail_presses": [0]}, "fail_presses"),
])
def test_bad_new_trial_names_the_field_and_keeps_the_open_trial(
    session, args, kwargs, field
) -> None:
    before = snapshot(session)
    with pytest.raises(LiveSessionError) as error:
        session.new_trial(*args, **kwargs)
    assert error.value.field == field
    assert snapshot(session) == before and session.in_trial


def test_say_and_end_trial_need_an_open_trial() -> None:
    live = LiveSession()
    for call in (lambda: live.say("Press the red button"), live.end_trial):
        with pytest.raises(LiveSessionError, match="no trial is open") as error:
            call()
        assert error.value.field == "trial"
    assert live.events == [] and live.time == 0.0
    with pytest.raises(LiveSessionError) as error:
        LiveSession(pace=0)
    assert error.value.field == "pace"


def test_a_new_trial_ends_the_open_one_and_keeps_its_entry() -> None:
    live = LiveSession(seed=2)
    live.new_trial(buttons("red:OFF,green:OFF"))
    live.say("Let's learn red-on")
    live.say("Press the red button")
    live.say("red-on is done")
    turn = live.new_trial(buttons("red:OFF,green:OFF,blue:OFF"))
    assert [e.kind for e in turn.events][:2] == ["result", "trial"]
    entry = live.report()["trials"][0]
    assert (entry["index"], entry["task"], [b["state"] for b in entry["buttons_after"]]) == (
        1, "red-on", ["ON", "OFF"])
    assert turn.beliefs.task == "red-on"
    turn = live.say("Do red-on")
    assert said(turn, "action") == ["press button 0 (red)"]
    # One example, but green was left OFF: every hypothesis left presses red alone.
    assert "glances to teacher" not in said(turn, "cue")
    assert live.end_trial()["confidence"] > 0.99
    assert states(turn) == ["ON", "OFF", "OFF"] and live.trial_index == 2


def test_on_step_sees_the_state_at_least_every_chunk() -> None:
    steps: list[float] = []
    live = LiveSession(on_step=lambda model, data: steps.append(data.time))
    live.new_trial(buttons("red:OFF,green:OFF"))
    start = live.time
    live.say("Look at the green button")
    gaps = [b - a for a, b in itertools.pairwise([start, *[t for t in steps if t > start]])]
    assert steps[-1] == live.time
    assert max(gaps) <= CHUNK_STEPS * live.world.model.opt.timestep + 1e-9 and min(gaps) > 0


def test_pace_one_keeps_sim_time_behind_wall_time() -> None:
    live = LiveSession(pace=1.0)
    start_sim, start_wall = live.time, time.perf_counter()
    live.new_trial(buttons("red:OFF,green:OFF"))
    sim = live.time - start_sim
    assert sim > 0.3  # the settling time, and Leo's eye contact
    assert time.perf_counter() - start_wall >= sim


def test_beliefs_give_the_confidence_leo_then_acts_on_beside_the_posterior_share() -> None:
    live = LiveSession(seed=0)  # the default learner
    assert live.beliefs("buttons-on").confidence is None  # no such task, no trial yet
    for layout in ("red:OFF,green:ON", "red:OFF,green:OFF"):
        live.new_trial(buttons(layout), goal=GOAL)
        live.say("Let's learn buttons-on")
        for colour in ("red", "green"):
            if f"{colour}:OFF" in layout:
                live.say(f"Press the {colour} button")
        live.say("buttons-on is done")
    live.new_trial(buttons("red:OFF,green:OFF,blue:OFF"), goal=GOAL)
    beliefs = live.beliefs("buttons-on")
    assert beliefs.posterior_share < 0.6 < beliefs.confidence  # sure what to do, not of which rule
    live.say("Do buttons-on")
    entry = live.end_trial()
    assert entry["confidence"] == pytest.approx(beliefs.confidence, abs=1e-4)
    assert entry["posterior_share"] == pytest.approx(beliefs.posterior_share, abs=1e-4)
    assert [b["state"] for b in live.buttons()] == ["ON", "ON", "ON"]


def test_a_learner_that_explores_presses_on_through_the_teachers_silence() -> None:
    """The Q-learner: "Do X" of a task never taught is one press, each silent turn another,
    "Good!" the reward; it shows no hypotheses, and the web panel says what it acts on."""
    from learning.qlearning.qlearner import QLearner
    from leo.web.panel import hypothesis_bars

    learner = QLearner(0)
    live = LiveSession(seed=0, learner=learner)
    live.new_trial([ButtonSpec("red", "OFF"), ButtonSpec("green", "ON")], task="buttons-on")
    live.say("Do buttons-on")
    presses = [e for e in live.events if e.kind == "action"]
    assert len(presses) == 1 and live.feedback_pending
    live.pass_turn()
    assert len([e for e in live.events if e.kind == "action"]) == 2
    assert learner.presses == 2
    beliefs = live.beliefs()
    assert beliefs.top == [] and beliefs.best["executable"] == "greedy Q-policy"
    assert "acts on [greedy Q-policy]" in hypothesis_bars(beliefs)
    for _ in range(20):
        if live.buttons() == [{"color": "red", "state": "ON"}, {"color": "green", "state": "ON"}]:
            break
        live.pass_turn()
    live.say("Good!")
    assert learner.examples("buttons-on") == 1
    assert learner.best("buttons-on")[0].goal == 0b11


def test_words_leo_cannot_parse_get_one_hand_to_ear_and_the_turn_back_with_suggestions() -> None:
    """A person rephrases: one hand-to-ear, the teacher's words once, and the nearest phrases
    of this session (its colours, its task) offered; the scripted teacher still repeats."""
    live = LiveSession()
    live.new_trial(buttons("red:OFF,blue:OFF"))
    live.say("Let's learn blue-on")
    start = live.time
    turn = live.say("Prss the blu buton")
    assert said(turn, "cue").count("hand to ear") == 1
    assert [e.text for e in turn.events if e.who == "teacher"] == ["Prss the blu buton"]
    assert turn.suggestions[0] == "Press the blue button" and len(turn.suggestions) <= 3
    assert said(turn, "speech") == [
        f"I didn't understand 'Prss the blu buton'. Did you mean "
        f"{' or '.join(', '.join(repr(s) for s in turn.suggestions).rsplit(', ', 1))}?"]
    assert live.time - start < 6.0  # five repeats took 23 s or more
    assert states(turn) == ["OFF", "OFF"]
    turn = live.say("Do it")
    assert "Do blue-on" in turn.suggestions
    assert live.say("Press the blue button").suggestions == ()


def test_a_negation_is_acknowledged_and_never_pressed() -> None:
    live = LiveSession()
    live.new_trial(buttons("red:OFF,blue:OFF"))
    turn = live.say("Don't press the red button")
    assert said(turn, "speech") == ["All right, I won't press the red button."]
    assert said(turn, "action") == [] and states(turn) == ["OFF", "OFF"]
    assert live.world.presses == []


def test_a_paced_session_publishes_each_event_when_its_sim_time_comes() -> None:
    """Pace 1: every event reaches the log within 0.2 s of its sim time on the (stall-adjusted)
    wall clock, one by one as Leo acts, not at the end of the turn."""
    published: list[tuple[float, float, float]] = []  # (wall, sim, lag)

    def log(event) -> None:
        published.append((time.perf_counter(), event.time, live.lag()))

    live = LiveSession(pace=1.0, log=log)
    live.new_trial(buttons("red:OFF,green:OFF"))
    start, first = time.perf_counter(), len(published)
    live.say("Press the red button")
    during = published[first:]
    assert len(during) >= 5 and max(lag for _, _, lag in during) <= 0.2, during
    walls = [wall for wall, _, _ in during]
    assert walls[-1] - walls[0] >= 3.0  # spread over the press, not bunched at its end
    assert time.perf_counter() - walls[-1] < 1.0 and walls[0] - start < 1.0


def test_a_bare_done_ends_the_lesson_being_taught() -> None:
    live = LiveSession()
    live.new_trial(buttons("red:OFF,green:ON"))
    live.say("I'm going to teach you red-on")
    live.say("Turn on the red button")
    turn = live.say("Done!")
    assert turn.beliefs.task == "red-on" and turn.beliefs.best is not None
    assert live.learner.task("red-on").examples == 1 and live.learner.teaching is None
