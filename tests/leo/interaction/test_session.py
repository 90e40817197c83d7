"""Learner in the loop, in physics: every built-in scenario, its report and its transcript."""

import json
from pathlib import Path

import jsonschema
import pytest

from learning import TaskLearner
from leo.interaction.agent import CUES
from leo.interaction.session import Session
from leo.scenarios.format import builtin_names, load_scenario, parse_scenario

_REPORTS: dict[str, dict] = {}


def report(name: str) -> dict:
    """The report of a built-in scenario, run once per test session."""
    if name not in _REPORTS:
        _REPORTS[name] = Session(load_scenario(name)).run()
    return _REPORTS[name]


def presses(trial: dict) -> list[tuple[int, bool]]:
    return [(a["button"], a["lit"]) for a in trial["leo_actions"] if a["action"] == "press"]


def states(buttons: list[dict]) -> list[str]:
    return [b["state"] for b in buttons]


def spoken(name: str, who: str) -> list[str]:
    return [e["text"] for e in report(name)["transcript"] if e["who"] == who]


def cues(name: str) -> list[dict]:
    return [e for e in report(name)["transcript"] if e["kind"] == "cue"]


# -- Fig. 2 ------------------------------------------------------------------------------


def test_fig2_trial_1_chooses_the_most_specific_hypothesis() -> None:
    trial = report("fig2-buttons-on")["trials"][0]
    assert presses(trial) == [(0, True)]
    assert trial["best_hypothesis"]["executable"] == "press"
    assert trial["best_hypothesis"]["goal"] == {
        "type": "button", "color": "red", "location": "left", "state": "ON"}
    assert trial["confidence"] is None  # a lesson: Leo did not act on a hypothesis
    assert trial["posterior_share"] < 0.5


def test_fig2_trial_2_resolves_the_ambiguity() -> None:
    trial = report("fig2-buttons-on")["trials"][1]
    assert trial["best_hypothesis"]["goal"] == {"type": "button", "state": "ON"}


def test_fig2_trial_3_turns_a_new_third_button_on() -> None:
    trial = report("fig2-buttons-on")["trials"][2]
    assert states(trial["buttons_before"]) == ["OFF", "OFF", "OFF"]
    assert sorted(presses(trial)) == [(0, True), (1, True), (2, True)]
    assert states(trial["buttons_after"]) == ["ON", "ON", "ON"]
    assert trial["goal_achieved"] is True


def test_fig2_trial_4_completes_a_partly_done_state_and_retries_the_failed_press() -> None:
    trial = report("fig2-buttons-on")["trials"][3]
    before = states(trial["buttons_before"])
    off = {i for i, s in enumerate(before) if s == "OFF"}
    done = presses(trial)
    assert {b for b, _ in done} == off  # the lit button is left alone
    first = done[0]
    assert first[1] is False  # fault: the first press does not light ...
    assert done[1] == (first[0], True)  # ... and the same button is pressed again
    assert states(trial["buttons_after"]) == ["ON", "ON", "ON"]
    assert trial["goal_achieved"] is True
    assert f"button {first[0]} did not light; trying again" in spoken("fig2-buttons-on", "leo")
    assert all(t["not_understood"] == [] for t in report("fig2-buttons-on")["trials"])


def test_fig2_confidence_acted_on_rises_past_one_half() -> None:
    """The confidence of what Leo does in trials 3 and 4 (none in the lessons): the mass of
    the hypotheses that would do the same, no longer split between "every button" and
    "every object"; so Leo does not glance at the teacher as if unsure."""
    trials = report("fig2-buttons-on")["trials"]
    confidence = [t["confidence"] for t in trials]
    assert confidence[:2] == [None, None]
    assert 0.5 <= confidence[2] < confidence[3]
    assert confidence[2] == pytest.approx(0.937, abs=1e-3)
    assert all(t["questions"] == [] for t in trials)
    assert "glances to teacher" not in {c["text"] for c in cues("fig2-buttons-on")}
    assert report("fig2-buttons-on")["tasks"]["buttons-on"]["examples"] == 4


def test_fig2_transcript_holds_every_table_1_cue_at_a_sim_time() -> None:
    shown = {c["text"]: c["time"] for c in cues("fig2-buttons-on")}
    expected = {
        "looks at object", "subtle nod", "perks ears", "perks ears, leans forward", "nods",
        "performs", "makes eye contact", "breaks eye contact",
    }
    assert expected <= set(shown)
    assert all(name in CUES for name in shown)
    times = [e["time"] for e in report("fig2-buttons-on")["transcript"]]
    assert times == sorted(times)
    assert report("fig2-buttons-on")["sim_time_s"] == pytest.approx(times[-1], abs=2.0)


def test_fig2_nods_after_good_and_solicits_feedback_after_each_demonstration() -> None:
    transcript = report("fig2-buttons-on")["transcript"]
    for i, event in enumerate(transcript):
        if event["who"] == "teacher" and event["text"] == "Good!":
            following = [e["text"] for e in transcript[i + 1:i + 4] if e["kind"] == "cue"]
            assert "nods" in following
    solicit = [c for c in cues("fig2-buttons-on") if c["text"] == "perks ears, leans forward"]
    assert len(solicit) == 2  # after the demonstrations of trials 3 and 4


# -- every built-in scenario ---------------------------------------------------------------


@pytest.mark.parametrize("name", builtin_names())
def test_every_builtin_scenario_runs_green(name: str) -> None:
    result = report(name)
    assert result["scenario"] == name
    assert result["trials"]
    assert all(t["goal_achieved"] in (True, None) for t in result["trials"])
    assert result["sim_time_s"] > 0
    assert not [e for e in result["transcript"] if e["text"].startswith("I cannot")]


SCHEMA = json.loads((Path(__file__).parents[3] / "docs" / "report.schema.json").read_text())


@pytest.mark.parametrize("name", builtin_names())
def test_every_builtin_report_matches_the_documented_schema(name: str) -> None:
    jsonschema.validate(report(name), SCHEMA)  # docs/report.schema.json, told in docs/report.md


def test_the_report_schema_refuses_what_it_does_not_document() -> None:
    good = report("fig2-buttons-on")
    for bad in ({**good, "extra": 1}, {k: v for k, v in good.items() if k != "tasks"},
                {**good, "trials": [{**good["trials"][0], "goal_achieved": "yes"}]}):
        with pytest.raises(jsonschema.ValidationError):
            jsonschema.validate(bad, SCHEMA)


def test_on_then_off_learns_a_hierarchy_of_two_subtasks() -> None:
    result = report("on-then-off")
    best = result["tasks"]["on-then-off"]["best_hypothesis"]
    subtasks = {s["name"]: s["goal"] for s in best["subtasks"]}
    assert subtasks == {
        "buttons-on": {"type": "button", "state": "ON"},
        "buttons-off": {"type": "button", "state": "OFF"},
    }
    last = result["trials"][-1]
    assert sorted(b for b, _ in presses(last)) == [0, 0, 1, 1]
    assert states(last["buttons_after"]) == ["OFF", "OFF"]


def test_button_on_as_a_subtask_is_only_completed() -> None:
    result = report("button-on-subtask")
    best = result["tasks"]["red-and-blue"]["best_hypothesis"]
    assert [s["name"] for s in best["subtasks"]] == ["red-on"]
    assert best["subtasks"][0]["goal"]["color"] == "red"
    last = result["trials"][-1]
    assert states(last["buttons_before"])[0] == "ON"
    assert presses(last) == [(2, True)]  # red already ON: only blue is pressed


def test_just_do_it_points_and_looks_without_changing_the_world() -> None:
    for trial in report("just-do-it")["trials"]:
        actions = [(a["action"], a["color"]) for a in trial["leo_actions"]]
        assert actions == [("point", "blue"), ("look", "blue")]
        assert trial["buttons_before"] == trial["buttons_after"]
    best = report("just-do-it")["tasks"]["show-blue"]["best_hypothesis"]
    assert best["kind"] == "just-do-it"


def test_labelling_uses_the_label_as_criterion() -> None:
    result = report("labelling")
    assert result["tasks"]["a-on"]["best_hypothesis"]["goal"] == {
        "type": "button", "label": "A", "state": "ON"}
    for trial in result["trials"][1:]:
        assert len(presses(trial)) == 1  # only button A, wherever it stands


def test_parse_failure_gets_hand_to_ear_and_the_teacher_repeats() -> None:
    transcript = report("parse-failure")["transcript"]
    for i, event in enumerate(transcript):
        if event["kind"] == "cue" and event["text"] == "hand to ear":
            before = [e["text"] for e in transcript[:i] if e["who"] == "teacher"]
            after = [e["text"] for e in transcript[i:] if e["who"] == "teacher"]
            assert after[0] == before[-1]
    assert len([c for c in cues("parse-failure") if c["text"] == "hand to ear"]) >= 2


def test_narrow_goal_keeps_colour_and_leaves_the_distractor_alone() -> None:
    result = report("narrow-goal")
    assert result["tasks"]["reds-on"]["best_hypothesis"]["goal"] == {
        "type": "button", "color": "red", "state": "ON"}
    for trial in result["trials"]:
        pressed = {trial["buttons_before"][b]["color"] for b, _ in presses(trial)}
        assert pressed == {"red"}
        greens = [b for b in trial["buttons_after"] if b["color"] == "green"]
        assert states(greens) == ["OFF"]


def test_can_you_shakes_for_an_unknown_task_then_performs() -> None:
    texts = [c["text"] for c in cues("can-you")]
    assert texts.index("shakes head") < texts.index("performs")
    assert "I don't know buttons-on yet." in spoken("can-you", "leo")


def test_refinement_after_not_quite_generalises() -> None:
    """The paper's learner acts on "the red button ON" and is refined; the default learner
    asks instead (ask-first)."""
    result = Session(load_scenario("refinement"), learner=TaskLearner(mode="paper")).run()
    teacher = [e["text"] for e in result["transcript"] if e["who"] == "teacher"]
    assert "Not quite" in teacher
    led = teacher[teacher.index("Not quite") + 1:]
    assert led[0] == "Press this"
    assert result["tasks"]["buttons-on"]["best_hypothesis"]["goal"] == {
        "type": "button", "state": "ON"}
    assert states(result["trials"][-1]["buttons_after"]) == ["ON", "ON"]


def test_the_same_seed_gives_the_same_report() -> None:
    first = Session(load_scenario("just-do-it"), seed=3).run()
    second = Session(load_scenario("just-do-it"), seed=3).run()
    for key in ("wall_time_s", "real_time_factor"):
        first.pop(key)
        second.pop(key)
    assert first == second


def test_every_press_touched_only_the_button_it_meant() -> None:
    for name in ("fig2-buttons-on", "narrow-goal", "on-then-off"):
        for trial in report(name)["trials"]:
            for action in trial["leo_actions"]:
                if action["action"] == "press":
                    assert action["touched"] == [action["button"]], (name, trial["index"])


GIVE_UP = """\
name = "stuck-button"
description = "the green button fails three presses in a row"
seed = 0

[goals.buttons-on]
where = { type = "button" }
state = "ON"

[[trials]]
buttons = ["red:OFF", "green:OFF"]
say = ["Let's learn buttons-on", "Press the red button", "Press the green button",
       "buttons-on is done"]

[[trials]]
buttons = ["red:ON", "green:OFF"]
say = ["Do buttons-on"]
feedback = "auto"
faults = { fail_presses = [1, 2, 3] }
"""


def test_commitment_is_bounded_and_leo_says_when_it_gives_up() -> None:
    session = Session(parse_scenario(GIVE_UP, "stuck.toml"))
    result = session.run()
    trial = result["trials"][1]
    assert presses(trial)[:3] == [(1, False)] * 3  # three attempts on the stuck button
    said = [e.text for e in session.events if e.who == "leo" and e.kind == "speech"]
    assert any("gave up on button1" in s and "3 attempts" in s for s in said)
    teacher = [e.text for e in session.events if e.who == "teacher"]
    assert teacher[-3:] == ["Not quite", "Press this", "Good!"]  # the teacher helps out
    assert presses(trial)[3] == (1, True)
    assert states(trial["buttons_after"]) == ["ON", "ON"]


# -- the default learner beyond the paper (issue 9) -------------------------------------------


def trial_events(name: str, index: int) -> list[dict]:
    """The transcript events of one trial (from its "trial" line to the next)."""
    found, number = [], 0
    for event in report(name)["transcript"]:
        if event["kind"] == "trial":
            number += 1
        if number == index:
            found.append(event)
    return found


def trial_cues(name: str, index: int) -> list[str]:
    return [e["text"] for e in trial_events(name, index) if e["kind"] == "cue"]


def test_two_colours_lesson_presses_those_two_only() -> None:
    lesson, task = report("two-colours")["trials"]
    assert [(a["button"], a["led"]) for a in lesson["leo_actions"]] == [(0, True), (1, True)]
    assert lesson["best_hypothesis"]["goal"] == [{"color": "blue", "state": "ON"},
                                                 {"color": "red", "state": "ON"}]
    assert sorted((a["color"], a["lit"], a["led"]) for a in task["leo_actions"]) == [
        ("blue", True, False), ("red", True, False)]
    assert states(task["buttons_after"]) == ["OFF", "ON", "OFF", "ON"]
    assert task["confidence"] > 0.95 and task["questions"] == []
    assert "glances to teacher" not in trial_cues("two-colours", 2)


def test_a_one_colour_task_in_a_new_layout_presses_that_colour_by_itself() -> None:
    trial = report("new-layout")["trials"][1]
    assert [(a["button"], a["color"], a["led"]) for a in trial["leo_actions"]] == [
        (1, "red", False)]
    assert trial["goal_achieved"] is True
    assert trial["confidence"] == pytest.approx(0.330, abs=1e-3)  # tentative: it glances
    assert "glances to teacher" in trial_cues("new-layout", 2)
    assert trial["questions"] == [{"text": "Should I press the red button?", "answer": None}]
    question = next(e for e in trial_events("new-layout", 2) if e["kind"] == "question")
    assert question["who"] == "leo"
    after = [e["text"] for e in trial_events("new-layout", 2) if e["time"] >= question["time"]]
    assert after[1:3] == ["makes eye contact", "perks ears"]  # it waits looking, ears perked
    assert "no answer: acting on my best guess" in after


def test_after_one_ambiguous_example_leo_asks_and_needs_no_leading() -> None:
    _, asked, alone = report("ask-first")["trials"]
    assert asked["questions"] == [{"text": "Should I press the green button?",  # nothing
                                   "answer": "Yes"}]  # pressed yet: no "too"
    assert [(a["button"], a["led"]) for a in asked["leo_actions"]] == [
        (0, False), (1, False), (2, False)]
    assert asked["confidence"] == pytest.approx(0.932, abs=1e-3)
    teacher = [e["text"] for e in trial_events("ask-first", 3) if e["who"] == "teacher"]
    assert teacher == ["Do buttons-on", "Good!"]
    assert alone["questions"] == [] and not any(a["led"] for a in alone["leo_actions"])
    assert alone["goal_achieved"] is True


def test_two_lessons_that_contradict_are_noticed_and_resolved() -> None:
    result = report("contradiction")
    question = result["trials"][1]["questions"]
    assert question == [{"text": "That does not fit what you showed me before. Should I forget "
                                 "the earlier example?", "answer": "No"}]
    last = result["trials"][2]
    assert [(a["color"], a["led"]) for a in last["leo_actions"]] == [("red", False)]
    assert result["tasks"]["lights-on"]["examples"] == 1 + 1  # the lesson and the confirmed try
    assert result["tasks"]["lights-on"]["best_hypothesis"]["goal"] == {
        "type": "button", "color": "red", "state": "ON"}
