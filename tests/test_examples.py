"""Every example runs: each lesson template in physics, and each script in examples/."""

import json
import runpy
import sys
from pathlib import Path

import pytest

from leo.cli import main

EXAMPLES = Path(__file__).resolve().parents[1] / "examples"
LESSONS = sorted((EXAMPLES / "lessons").glob("*.toml"))
CHECKED_ELSEWHERE = {"live_session.py", "custom_teacher.py"}
"""Run, with their numbers checked, by tests/test_live_examples.py."""
SCRIPTS = sorted(p for p in EXAMPLES.glob("*.py") if p.name not in CHECKED_ELSEWHERE)


def _said(report: dict, who: str, kind: str) -> list[str]:
    return [e["text"] for e in report["transcript"] if e["who"] == who and e["kind"] == kind]


def _presses(trial: dict) -> list[tuple[int, bool]]:
    return [(a["button"], a["lit"]) for a in trial["leo_actions"] if a["action"] == "press"]


CHECKS = {
    "first-lesson": lambda r: _presses(r["trials"][2]) == [(2, True)],  # green, on a new table
    "auto-feedback": lambda r: "Good!" in _said(r, "teacher", "speech"),
    "pointing-and-labels": lambda r: _presses(r["trials"][0]) == [(1, True), (0, True)],
    "faults": lambda r: _presses(r["trials"][1]) == [(0, False), (0, True)]
    and "button 0 did not light; trying again" in _said(r, "leo", "speech"),
    "speech-failures": lambda r: "hand to ear" in _said(r, "leo", "cue")
    and _presses(r["trials"][0]) == [(1, True)],
    "perceptual-trouble": lambda r: _presses(r["trials"][0]) == [(1, True), (0, True)]
    and [b["state"] for b in r["trials"][1]["buttons_after"]] == ["ON"] * 4,
    "subtasks": lambda r: [s["name"] for s in
                           r["tasks"]["red-then-green"]["best_hypothesis"]["subtasks"]]
    == ["red-on"],
}
"""What each lesson shows, read off its report."""


def test_every_lesson_has_a_check() -> None:
    assert sorted(CHECKS) == [lesson.stem for lesson in LESSONS]


@pytest.mark.parametrize("lesson", LESSONS, ids=lambda p: p.stem)
def test_every_lesson_template_runs_and_shows_its_feature(lesson: Path, tmp_path: Path) -> None:
    out = tmp_path / "report.json"
    assert main(["teach", str(lesson), "--quiet", "--report", str(out)]) == 0  # goals reached
    report = json.loads(out.read_text())
    assert report["scenario"] == lesson.stem
    assert all(not t["not_understood"] for t in report["trials"])
    assert CHECKS[lesson.stem](report)


@pytest.mark.parametrize("script", SCRIPTS, ids=lambda p: p.name)
def test_every_example_script_runs(
    script: Path, monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture
) -> None:
    arguments = {"run_session.py": [str(EXAMPLES / "lessons" / "speech-failures.toml")]}
    monkeypatch.setattr(sys, "argv", [str(script), *arguments.get(script.name, [])])
    runpy.run_path(str(script), run_name="__main__")
    out = capsys.readouterr().out
    if script.name == "run_session.py":
        assert "teacher  Press the blue button" in out
        assert "trial 1: task None, pressed ['blue'], goal achieved: None" in out
    if script.name == "my_learner.py":  # Fig. 2's third trial: all three, one press each
        assert "trial 3: pressed ['red', 'green', 'blue'], goal achieved: True" in out
        assert out.strip().splitlines()[-1].split()[:5] == [
            "examples.my_learner:make", "all-on", "2", "2/2", "4.0"]
    if script.name == "learner_on_a_kitchen_table.py":
        assert "cups: {'a': 'clean', 'b': 'clean', 'c': 'clean'}" in out and "lamp: on" in out
    assert out.strip()
