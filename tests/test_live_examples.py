"""The live-session examples run, do what docs/live-session.md says, and are quoted in it whole."""

import runpy
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
EXAMPLES = ROOT / "examples"
DOC = ROOT / "docs" / "live-session.md"


def run_example(name: str) -> dict:
    return runpy.run_path(str(EXAMPLES / name))["main"]()


def test_live_session_example_teaches_in_one_demonstration(capsys) -> None:
    report = run_example("live_session.py")
    out = capsys.readouterr().out
    assert "best: {'state': 'ON', 'type': 'button'}, posterior share 0.59" in out
    assert "confidence with these buttons: 1.00" in out  # sure what to do: press the OFF ones
    assert "after 'Do buttons-on': ['ON', 'ON', 'ON']" in out
    second = report["trials"][1]
    assert [a["color"] for a in second["leo_actions"] if a["action"] == "press"] == [
        "blue", "green"]  # red was ON already
    assert report["tasks"]["buttons-on"]["examples"] == 2


def test_custom_teacher_example_demonstrates_by_pointing(capsys) -> None:
    report = run_example("custom_teacher.py")
    out = capsys.readouterr().out
    assert "demonstrated in 3 turns: ['ON', 'ON']" in out  # green was ON: one press
    assert "demonstrated in 4 turns: ['ON', 'ON']" in out
    assert "feedback: ['Good!']" in out  # Leo did it alone, no leading needed
    assert [t["goal_achieved"] for t in report["trials"]] == [True, True, True]
    teacher = [e["text"] for e in report["transcript"] if e["who"] == "teacher"]
    assert teacher.count("Press this") == 3


@pytest.mark.parametrize("name", ["live_session.py", "custom_teacher.py"])
def test_the_doc_quotes_each_example_whole(name: str) -> None:
    assert (EXAMPLES / name).read_text() in DOC.read_text()
