"""The lessons a step off the script (issue 21): examples/lessons/social/ and three built-ins
(only-the-red-ones, undo-a-press, already-done), each run in physics with both learners: what
a user expects to see, and the teacher's turns until Leo does the task by itself."""

import functools
import json
from pathlib import Path

import pytest

from leo.cli import main
from leo.studies.turns import turns_to_alone

LESSONS = Path(__file__).resolve().parents[1] / "examples" / "lessons" / "social"
BUILTIN = ("only-the-red-ones", "undo-a-press", "already-done")
"""The lessons kept with the built-in scenarios: run by name."""


@functools.cache
def report(lesson: str, learner: str, tmp: Path) -> dict:
    out = tmp / f"{lesson}-{learner}.json"
    scenario = lesson if lesson in BUILTIN else str(LESSONS / f"{lesson}.toml")
    assert main(["teach", scenario, "--learner", learner, "--quiet", "--no-goal-check",
                 "--report", str(out)]) == 0
    return json.loads(out.read_text())


@pytest.fixture(scope="module")
def run(tmp_path_factory: pytest.TempPathFactory):
    tmp = tmp_path_factory.mktemp("social")
    return lambda lesson, learner="default": report(lesson, learner, tmp)


def events(report: dict, trial: int) -> list[dict]:
    """The transcript of one trial (1-based)."""
    found, index = [], 0
    for event in report["transcript"]:
        if event["who"] == "system" and event["kind"] == "trial":
            index += 1
        elif index == trial:
            found.append(event)
    return found


def said(report: dict, trial: int, who: str = "leo", kind: str = "speech") -> list[str]:
    return [e["text"] for e in events(report, trial) if e["who"] == who and e["kind"] == kind]


def acts(report: dict, trial: int, action: str = "press") -> list[int]:
    return [a["button"] for a in report["trials"][trial - 1]["leo_actions"]
            if a["action"] == action and a.get("lit", True)]


def questions(report: dict, trial: int) -> list[tuple[str, str | None]]:
    return [(q["text"], q["answer"]) for q in report["trials"][trial - 1]["questions"]]


def test_every_lesson_is_tested() -> None:
    assert sorted([*(p.stem for p in LESSONS.glob("*.toml")), *BUILTIN]) == sorted(TURNS)


TURNS = {
    # lesson: (default: examples, leading, answers, questions, alone from), (paper: ...)
    "ask-again": ((1, 13, 0, 0, None), (1, 13, 0, 0, None)),  # trial 2 asks for every slot
    "next-trial": ((1, 1, 0, 1, 2), (2, 4, 0, 0, None)),
    "only-the-red-ones": ((1, 1, 1, 1, 2), (2, 3, 0, 0, 3)),
    "no-only-the-red-ones": ((1, 1, 1, 1, 2), (2, 3, 0, 0, 3)),
    "just-the-red-ones": ((1, 1, 1, 1, 2), (1, 1, 0, 0, 2)),
    "undo-a-press": ((2, 2, 0, 1, 3), (4, 5, 0, 0, None)),
    "undo-by-pointing": ((2, 2, 1, 1, 3), (1, 1, 0, 0, 2)),
    "no-this-one": ((2, 1, 0, 1, 3), (2, 1, 0, 0, 3)),  # paper: alone in trial 3 by doing
    # nothing ("red AND left" selects nothing), and led again in trial 4
    "already-done": ((1, 2, 0, 0, 2), (1, 2, 0, 0, 2)),
    "already-done-auto": ((1, 1, 1, 1, 2), (1, 1, 0, 0, 2)),
    "no-question-twice": ((2, 5, 1, 2, 3), (4, 9, 0, 0, None)),
    "answered-once": ((1, 1, 1, 1, 2), (1, 1, 0, 0, 2)),
}
"""The teacher's turns until Leo does the lesson's task by itself (docs/learner.md)."""


@pytest.mark.parametrize("learner", ["default", "paper"])
@pytest.mark.parametrize("lesson", sorted(TURNS))
def test_the_teachers_turns_until_leo_does_it_alone(run, lesson, learner) -> None:
    measured = turns_to_alone(run(lesson, learner))
    expected = TURNS[lesson][learner == "paper"]
    assert (measured.examples, measured.leading, measured.answers, measured.questions,
            measured.alone) == expected, measured.row()


@pytest.mark.parametrize("learner", ["default", "paper"])
def test_ask_again_leaves_every_slot_within_reach(run, learner) -> None:
    """Four requests without feedback: four leans, each from upright; then every slot is
    pressed (and lights), pointed at and looked at."""
    result = run("ask-again", learner)
    cues = said(result, 2, kind="cue")
    assert cues.count("perks ears, leans forward") == 4
    assert acts(result, 2) == [0, 1, 2, 3, 4]
    assert acts(result, 2, "point")[-5:] == [0, 1, 2, 3, 4]
    assert acts(result, 2, "look") == [0, 4]
    assert not [s for s in said(result, 2) if s.startswith("I cannot")]


@pytest.mark.parametrize("learner", ["default", "paper"])
def test_next_trial_starts_upright_and_reaches_the_outer_buttons(run, learner) -> None:
    result = run("next-trial", learner)
    assert said(result, 2, kind="cue")[-1] == "perks ears, leans forward"  # no feedback came
    assert acts(result, 3, "point") == [0] and acts(result, 3, "look") == [4]
    assert not [s for s in said(result, 3) if s.startswith("I cannot")]


def test_next_trial_default_presses_the_red_one_on_the_far_right(run) -> None:
    result = run("next-trial")
    assert acts(result, 3) == [4] and result["trials"][2]["goal_achieved"]


@pytest.mark.parametrize("lesson", ["only-the-red-ones", "no-only-the-red-ones"])
def test_only_the_red_ones_settles_the_task(run, lesson) -> None:
    """One question, answered "(No,) only the red ones": both reds pressed confidently, no
    second question, no correction; then the same alone on a new table."""
    result = run(lesson)
    [(_, answer)] = questions(result, 2)
    assert "only the red ones" in answer.lower()
    assert result["trials"][1]["confidence"] >= 0.9
    assert acts(result, 2) == [1, 2] and "Not quite" not in said(result, 2, "teacher")
    assert questions(result, 3) == [] and acts(result, 3) == [0, 2]
    paper = run(lesson, "paper")
    assert "Not quite" in said(paper, 2, "teacher")  # the paper learner presses one red


def test_just_the_red_ones_to_a_feature_query(run) -> None:
    result = run("just-the-red-ones")
    assert questions(result, 2) == [("Does the place matter?", "Just the red ones")]
    assert said(result, 2) == ["red-on is already done"] and acts(result, 2) == []
    assert result["trials"][1]["confidence"] >= 0.9
    assert acts(result, 3) == [1] and result["trials"][2]["confidence"] >= 0.9


@pytest.mark.parametrize("lesson", ["undo-a-press", "undo-by-pointing"])
def test_an_undone_press_is_not_made_again(run, lesson) -> None:
    """Leo presses green, the teacher has it undone; on the same table Leo presses nothing
    and says so, on a new one it presses only red."""
    result = run(lesson)
    assert acts(result, 2) == [0, 0]  # Leo's press and the teacher's undoing of it
    assert acts(result, 3) == [] and said(result, 3) == ["red-on is already done"]
    assert acts(result, 4) == [2] and result["trials"][3]["goal_achieved"]


def test_the_paper_learner_presses_the_undone_button_again(run) -> None:
    result = run("undo-a-press", "paper")
    assert acts(result, 3) == [0, 0]  # green again, and the teacher undoes it again


def test_no_this_one_pointing_at_red_is_a_correction_that_sticks(run) -> None:
    """Leo presses green (the one on the left); "No, this one", pointing at red: Leo looks at
    red, nothing changes state, and on the same table it presses nothing and says so, on a new
    one it presses only red. The paper's learner presses nothing on that table from the start
    ("red AND left" selects nothing there), and is led to red on the new one."""
    result = run("no-this-one")
    assert acts(result, 2) == [0] and result["trials"][1]["confidence"] == pytest.approx(0.45,
                                                                                         abs=0.01)
    after = [b["state"] for b in result["trials"][1]["buttons_after"]]
    assert after == ["ON", "ON"]  # Leo's press of green; the correction changed nothing
    trial = events(result, 2)
    said_at = next(i for i, e in enumerate(trial) if e["text"] == "No, this one")
    cues = [e["text"] for e in trial[said_at + 1:] if e["kind"] == "cue"]
    assert cues[:3] == ["perks ears", "looks at object", "subtle nod"]
    assert "not press the green button" in said(result, 2, kind="note")
    assert acts(result, 3) == [] and said(result, 3) == ["red-on is already done"]
    assert acts(result, 4) == [2] and result["trials"][3]["goal_achieved"]
    paper = run("no-this-one", "paper")
    assert acts(paper, 2) == acts(paper, 3) == [] and said(paper, 3) == []
    assert "Not quite" in said(paper, 4, "teacher") and acts(paper, 4) == [2]


@pytest.mark.parametrize("lesson", ["already-done", "already-done-auto"])
def test_already_done_is_said(run, lesson) -> None:
    """A nod and the words, no press and no lean; the teacher's "Good!" follows."""
    result = run(lesson)
    task = result["trials"][1]["task"]
    trial = [e for e in events(result, 2) if e["who"] == "leo"]
    spoken = [i for i, e in enumerate(trial) if e["kind"] == "speech"]
    assert [trial[i]["text"] for i in spoken] == [f"{task} is already done"]
    assert trial[spoken[0] - 1]["text"] == "nods"
    assert acts(result, 2) == [] and "perks ears, leans forward" not in said(result, 2, kind="cue")
    assert said(result, 2, "teacher")[-1] == "Good!"
    assert result["trials"][2]["goal_achieved"] and acts(result, 3)


def test_no_question_twice_in_a_trial(run) -> None:
    result = run("no-question-twice")
    forget = "That does not fit what you showed me before. Should I forget the earlier example?"
    assert questions(result, 2) == [(forget, None)]  # after the lesson, not again for "Do"
    assert questions(result, 3) == [(forget, "No")]  # once more in a new trial, answered
    assert acts(result, 3) == [2] and questions(result, 4) == [] and acts(result, 4) == [0]


def test_an_answered_question_is_not_asked_again(run) -> None:
    result = run("answered-once")
    assert questions(result, 2) == [("Should I press the green button?", "No")]  # no "too":
    # nothing was pressed yet
    assert questions(result, 3) == [] and acts(result, 3) == [0]
