"""The `leo` command: its outputs, its stable report keys, and its refusals of bad input."""

import json
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

from leo.cli import main

BAD_SCENARIO = """\
name = "bad"
description = "one button only"
seed = 0

[[trials]]
buttons = ["red:OFF"]
say = ["Do buttons-on"]
"""

SHORT_SCENARIO = """\
name = "short"
description = "one press"
seed = 0

[[trials]]
buttons = ["red:OFF", "green:ON"]
say = ["Press the red button"]
"""


def test_describe_reads_the_joint_table_off_the_model(capsys: pytest.CaptureFixture) -> None:
    assert main(["describe"]) == 0
    out = capsys.readouterr().out
    assert "65 joints, 65 actuators" in out
    assert "mouth     12" in out and "hands     16" in out and "total     65" in out
    assert "URDF check (leo.urdf): ok" in out


def test_scenarios_lists_every_builtin(capsys: pytest.CaptureFixture) -> None:
    assert main(["scenarios"]) == 0
    lines = capsys.readouterr().out.splitlines()
    assert lines[0].startswith("fig2-buttons-on")
    assert len(lines) == 16


def test_snapshot_writes_a_frame_of_the_asked_size(tmp_path: Path) -> None:
    out = tmp_path / "leo.png"
    assert main(["snapshot", "--out", str(out), "--camera", "leo_eye", "--size", "320x240",
                 "--buttons", "red:ON,blue:OFF,green:OFF"]) == 0
    image = Image.open(out)
    assert image.size == (320, 240)
    assert len(np.unique(np.asarray(image).reshape(-1, 3), axis=0)) > 100  # not a blank


@pytest.mark.parametrize(("args", "reason"), [
    (["snapshot", "--out", "x.png", "--camera", "top"],
     "argument --camera: 'top' is not one of front, close, leo_eye"),
    (["snapshot", "--out", "x.png", "--buttons", "red"], "1 button, a scene holds 2 to 5"),
    (["snapshot", "--out", "x.png", "--buttons", "red,mauve"], "unknown colour 'mauve'"),
    (["snapshot", "--out", "x.png", "--buttons", "red:DIM,blue"], "unknown state 'DIM'"),
    (["snapshot", "--out", "x.png", "--buttons", ",".join(["red"] * 6)], "6 buttons"),
    (["snapshot", "--out", "x.png", "--size", "big"],
     "argument --size: 'big': expected WIDTHxHEIGHT"),
    (["teach", "--video", "out.avi"], "must end in .mp4"),
    (["teach", "--video", "x.mp4", "--size", "0x0"], "argument --size: '0x0' is out of range"),
    (["teach", "--video", "x.mp4", "--camera", "top"], "argument --camera: 'top'"),
    (["teach", "--video", "x.mp4", "--size", "321x240"], "needs an even width and height"),
    (["teach", "--video", "x.mp4", "--fps", "0"], "argument --fps: 0 is out of range (1 to 120)"),
    (["teach", "no-such-scenario"], "no such file or built-in scenario"),
    (["teach", "--perception", "eyes"], "argument --perception: 'eyes' is not one of state, "
     "vision"),
    (["chat", "--perception", "sonar"], "argument --perception: 'sonar'"),
    (["serve", "--perception", "x"], "argument --perception: 'x'"),
])
def test_bad_arguments_exit_2_naming_the_argument(
    args: list[str], reason: str, capsys: pytest.CaptureFixture, tmp_path: Path,
    monkeypatch: pytest.MonkeyPatch,
) -> None:
    monkeypatch.chdir(tmp_path)
    assert main(args) == 2
    assert reason in capsys.readouterr().err
    assert not list(tmp_path.glob("*.png"))


def test_teach_with_vision_reports_what_leos_eyes_believed(tmp_path: Path) -> None:
    report = tmp_path / "vision.json"
    assert main(["teach", "just-do-it", "--perception", "vision", "--quiet",
                 "--report", str(report)]) == 0
    trials = json.loads(report.read_text())["trials"]
    assert all(t["vision"]["wrong"] == [] and t["vision"]["frames"] >= 4 for t in trials)


def test_a_bad_scenario_file_is_refused_before_anything_runs(
    tmp_path: Path, capsys: pytest.CaptureFixture
) -> None:
    path = tmp_path / "bad.toml"
    path.write_text(BAD_SCENARIO)
    report = tmp_path / "report.json"
    assert main(["teach", str(path), "--report", str(report)]) == 2
    err = capsys.readouterr().err
    assert "bad.toml:6" in err and "trials[0].buttons" in err and "2 to 5" in err
    assert not report.exists()


def test_an_unwritable_output_fails_before_the_simulation(
    tmp_path: Path, capsys: pytest.CaptureFixture
) -> None:
    blocker = tmp_path / "file"
    blocker.write_text("not a folder")
    assert main(["teach", "--video", str(blocker / "v.mp4")]) == 2
    assert main(["teach", "--report", str(blocker / "r.json")]) == 2
    captured = capsys.readouterr()
    assert "cannot write there" in captured.err
    assert "teacher" not in captured.out  # nothing ran


def test_teach_writes_the_report_with_the_stable_keys(
    tmp_path: Path, capsys: pytest.CaptureFixture
) -> None:
    scenario = tmp_path / "short.toml"
    scenario.write_text(SHORT_SCENARIO)
    report_path = tmp_path / "out" / "report.json"
    assert main(["teach", str(scenario), "--seed", "4", "--report", str(report_path)]) == 0
    out = capsys.readouterr().out
    assert "teacher  Press the red button" in out and "[perks ears]" in out
    report = json.loads(report_path.read_text())
    assert {"scenario", "seed", "sim_time_s", "wall_time_s", "trials", "tasks"} <= set(report)
    assert report["seed"] == 4
    trial = report["trials"][0]
    assert {"index", "task", "buttons_before", "buttons_after", "leo_actions", "goal_achieved",
            "best_hypothesis", "confidence"} <= set(trial)
    assert trial["buttons_after"] == [{"color": "red", "state": "ON"},
                                      {"color": "green", "state": "ON"}]
    assert trial["leo_actions"] == [  # the teacher asked for it: led
        {"action": "press", "button": 0, "color": "red", "led": True, "lit": True,
         "touched": [0]}]
    assert trial["goal_achieved"] is None


def test_qlearning_json_has_the_stable_keys(tmp_path: Path) -> None:
    path = tmp_path / "q.json"
    assert main(["qlearning", "--runs", "5", "--json", str(path)]) == 0
    table = json.loads(path.read_text())
    assert {"alpha", "gamma", "runs", "configurations"} <= set(table)
    assert table["runs"] == 5
    configs = {(c["buttons"], c["seeded"]): c for c in table["configurations"]}
    assert set(configs) == {(2, False), (3, False), (3, True)}
    assert configs[(3, False)]["paper"]["trials"]["mean"] == 12
    assert set(configs[(2, False)]["trials"]) == {"mean", "min", "max"}


TEACH = """\
name = "teach-red"
description = "learn red-on"
seed = 0

[[trials]]
buttons = ["red:OFF", "green:OFF"]
say = ["Let's learn red-on", "Press the red button", "red-on is done"]
"""

DO = """\
name = "do-red"
description = "do red-on, learned in another session"
seed = 0

[[trials]]
buttons = ["red:OFF", "blue:OFF"]
say = ["Do red-on"]
"""


def test_learned_tasks_carry_over_between_sessions(tmp_path: Path) -> None:
    tasks = tmp_path / "tasks.json"
    (tmp_path / "teach.toml").write_text(TEACH)
    (tmp_path / "do.toml").write_text(DO)
    assert main(["teach", str(tmp_path / "teach.toml"), "--tasks", str(tasks), "--quiet"]) == 0
    assert "red-on" in tasks.read_text()
    report = tmp_path / "do.json"
    assert main(["teach", str(tmp_path / "do.toml"), "--tasks", str(tasks), "--quiet",
                 "--report", str(report)]) == 0
    trial = json.loads(report.read_text())["trials"][0]
    assert trial["leo_actions"] == [
        {"action": "press", "button": 0, "color": "red", "led": False, "lit": True,
         "touched": [0]}]


def test_a_corrupt_task_file_is_refused(tmp_path: Path, capsys: pytest.CaptureFixture) -> None:
    tasks = tmp_path / "tasks.json"
    tasks.write_text("{not json")
    assert main(["teach", "just-do-it", "--tasks", str(tasks), "--quiet"]) == 2
    assert "tasks.json: corrupt, not valid JSON" in capsys.readouterr().err
    assert tasks.read_text() == "{not json"


MISSED = """\
name = "missed"
description = "the teacher's goal is red ON; Leo is shown green"
seed = 0

[goals.red-on]
where = { color = "red" }
state = "ON"

[[trials]]
buttons = ["red:OFF", "green:OFF"]
say = ["Let's learn red-on", "Press the green button", "red-on is done"]
"""


def test_a_missed_goal_exits_3_unless_the_check_is_off(
    tmp_path: Path, capsys: pytest.CaptureFixture
) -> None:
    scenario = tmp_path / "missed.toml"
    scenario.write_text(MISSED)
    report = tmp_path / "r.json"
    assert main(["teach", str(scenario), "--quiet", "--report", str(report)]) == 3
    err = capsys.readouterr().err
    assert "trial 1: the goal of red-on was not achieved (buttons after: red:OFF, green:ON)" in err
    assert json.loads(report.read_text())["trials"][0]["goal_achieved"] is False  # still written
    assert main(["teach", str(scenario), "--quiet", "--no-goal-check"]) == 0


def test_no_progress_bar_off_a_terminal_and_a_strip_inside_the_video(
    tmp_path: Path, capsys: pytest.CaptureFixture
) -> None:
    scenario = tmp_path / "short.toml"
    scenario.write_text(SHORT_SCENARIO)
    video = tmp_path / "v.mp4"
    assert main(["teach", str(scenario), "--video", str(video), "--size", "160x120",
                 "--fps", "5"]) == 0
    captured = capsys.readouterr()
    assert "rendering" not in captured.err and "frame/s" not in captured.err
    assert "teacher  Press the red button" in captured.out
    strip = tmp_path / "strip.png"
    assert main(["strip", str(video), "--out", str(strip), "--width", "40"]) == 0
    assert Image.open(strip).size == (6 * 40, 30)
    assert main(["strip", str(video), "--out", str(strip), "--times", "999"]) == 2
    assert "no frame at 999.0 s of sim time" in capsys.readouterr().err


@pytest.mark.parametrize("backend", ["glfw", "vulkan"])
def test_a_bad_mujoco_gl_is_reported_in_one_line(backend: str, tmp_path: Path) -> None:
    env = {k: v for k, v in os.environ.items() if k not in ("DISPLAY", "WAYLAND_DISPLAY")}
    env["MUJOCO_GL"] = backend
    result = subprocess.run(
        [sys.executable, "-m", "leo.cli", "snapshot", "--out", str(tmp_path / "x.png")],
        env=env, capture_output=True, text=True, timeout=120, check=False,
    )
    assert result.returncode == 2
    assert len(result.stderr.splitlines()) == 1, result.stderr
    assert f"MUJOCO_GL={backend}" in result.stderr.replace("'", "")
    assert "set MUJOCO_GL=egl" in result.stderr
    assert not (tmp_path / "x.png").exists()


@pytest.mark.parametrize(("quiet", "shown"), [([], True), (["--quiet"], False)])
def test_a_progress_bar_on_a_terminal_unless_quiet(
    quiet: list[str], shown: bool, tmp_path: Path, capsys: pytest.CaptureFixture,
    monkeypatch: pytest.MonkeyPatch,
) -> None:
    scenario = tmp_path / "short.toml"
    scenario.write_text(SHORT_SCENARIO)
    monkeypatch.setattr(sys.stderr, "isatty", lambda: True)
    assert main(["teach", str(scenario), "--video", str(tmp_path / "v.mp4"), "--size", "64x48",
                 "--fps", "2", *quiet]) == 0
    assert ("rendering" in capsys.readouterr().err) is shown


def test_the_paper_learner_reproduces_the_2004_fig2_report(tmp_path: Path) -> None:
    """`leo teach --learner paper`: the hypotheses and confidences of the report recorded before
    the default learner existed, to the digit."""
    recorded = json.loads((Path(__file__).parent / "data" / "fig2-paper-report.json").read_text())
    report = tmp_path / "fig2.json"
    assert main(["teach", "fig2-buttons-on", "--learner", "paper", "--quiet",
                 "--report", str(report)]) == 0
    result = json.loads(report.read_text())
    assert [{"index": t["index"], "best_hypothesis": t["best_hypothesis"],
             "confidence": t["posterior_share"]} for t in result["trials"]] == recorded["trials"]
    assert result["tasks"] == recorded["tasks"]
    # The confidence acted on: none in a lesson, the posterior share before each execution.
    assert [t["confidence"] for t in result["trials"]] == [None, None, 0.1932, 0.2465]
    assert all(t["questions"] == [] for t in result["trials"])


def test_a_bad_learner_is_refused(capsys: pytest.CaptureFixture) -> None:
    assert main(["teach", "--learner", "clever", "--quiet"]) == 2
    assert "'clever' is not one of default, paper" in capsys.readouterr().err


def test_tasks_of_one_learner_are_refused_by_the_other(tmp_path: Path,
                                                       capsys: pytest.CaptureFixture) -> None:
    tasks = tmp_path / "tasks.json"
    (tmp_path / "teach.toml").write_text(TEACH)
    assert main(["teach", str(tmp_path / "teach.toml"), "--tasks", str(tasks), "--quiet",
                 "--learner", "paper"]) == 0
    before = tasks.read_text()
    assert main(["teach", "just-do-it", "--tasks", str(tasks), "--quiet"]) == 2
    assert "learned by the paper learner, not the default one" in capsys.readouterr().err
    assert tasks.read_text() == before
