"""The `leo` command under hostile input, one test per class of issue 15.

Every refusal exits 2 with a message naming the argument or file, before the first sim step, and
leaves every existing file as it was (bytes and modification time). Only the classes that need a
session to show their fix run physics, on short scenarios.
"""

import json
import os
import signal
import stat
from pathlib import Path

import pytest

from control import gestures
from control.errors import UnreachableTargetError
from learning import TaskLearner
from leo.cli import main
from leo.interaction.session import Session

SHORT = """\
name = "short"
seed = 0

[[trials]]
buttons = ["red:OFF", "green:ON"]
say = ["Press the red button"]
"""

LESSON = """\
name = "lesson"
seed = 0

[[trials]]
buttons = ["red:OFF", "green:OFF", "blue:OFF", "red:ON", "yellow:OFF"]
say = ["Let's learn yellow-on", "Press the yellow button",
       {{ text = "yellow-on is done", heard = "{heard}" }}]
"""

OPEN_LESSONS = """\
name = "open-lessons"
seed = 0

[goals.red-on]
where = { label = "Q" }
state = "ON"

[[trials]]
buttons = ["red:OFF", "green:OFF"]
say = ["Let's learn red-on", "Press the red button"]

[[trials]]
buttons = ["red:OFF", "green:OFF"]
say = ["Let's learn red-on", "Press the red button", "red-on is done",
       "Let's learn green-on", "Press the green button"]
"""

BAD_LINE_6 = """\
name = "bad"
description = "one button only"
seed = 0

[[trials]]
buttons = ["red:OFF"]
say = ["Do buttons-on"]
"""


def files(folder: Path) -> dict[str, tuple[bytes, int]]:
    """Every file under ``folder`` with its bytes and modification time (ns)."""
    return {
        str(path.relative_to(folder)): (path.read_bytes(), path.stat().st_mtime_ns)
        for path in sorted(folder.rglob("*")) if path.is_file() and not path.is_symlink()
    }


def refused(args: list[str], folder: Path, capsys: pytest.CaptureFixture) -> str:
    """Run ``leo args``; assert exit 2, nothing run, nothing in ``folder`` changed; the error."""
    before = files(folder)
    assert main(args) == 2
    captured = capsys.readouterr()
    assert "teacher" not in captured.out  # not one sim step
    assert files(folder) == before
    return captured.err


@pytest.fixture
def scenario(tmp_path: Path) -> Path:
    path = tmp_path / "short.toml"
    path.write_text(SHORT)
    return path


# -- class 1: a cue that cannot be performed falls back, the lesson goes on -----------------


@pytest.mark.parametrize("reachable", [True, False])
def test_1_a_misheard_word_after_a_right_hand_press_does_not_end_the_lesson(
    tmp_path: Path, capsys: pytest.CaptureFixture, monkeypatch: pytest.MonkeyPatch,
    reachable: bool,
) -> None:
    if not reachable:  # no hand reaches an ear from anywhere: the cue goes on without the arm
        def unreachable(*args, **kwargs):
            raise UnreachableTargetError("hand to ear", {"palm_r": "position off by 46.63 mm"})
        monkeypatch.setattr(gestures, "hand_to_ear", unreachable)
    lesson = tmp_path / "lesson.toml"
    lesson.write_text(LESSON.format(heard="Blorp"))
    tasks, report = tmp_path / "tasks.json", tmp_path / "report.json"
    assert main(["teach", str(lesson), "--tasks", str(tasks), "--report", str(report)]) == 0
    out = capsys.readouterr().out
    assert "did not understand 'Blorp'" in out and "[hand to ear]" in out
    if reachable:  # the far-right press leaves the head turned away: the head turns back
        assert "hand to ear with the right hand, facing the teacher" in out
    else:
        assert "hand to ear without the arm" in out
    assert TaskLearner.load(tasks).task("yellow-on").examples == 1  # the lesson was kept
    trial = json.loads(report.read_text())["trials"][0]
    assert trial["buttons_after"][4] == {"color": "yellow", "state": "ON"}


def test_1_a_session_that_stops_midway_keeps_what_was_learned(
    tmp_path: Path, capsys: pytest.CaptureFixture, monkeypatch: pytest.MonkeyPatch
) -> None:
    lesson = tmp_path / "lesson.toml"
    lesson.write_text(LESSON.format(heard="yellow-on is done"))
    tasks = tmp_path / "tasks.json"
    run = Session.run

    def run_then_interrupt(session):
        run(session)
        raise KeyboardInterrupt

    monkeypatch.setattr(Session, "run", run_then_interrupt)
    assert main(["teach", str(lesson), "--tasks", str(tasks), "--quiet"]) == 130
    assert capsys.readouterr().err == (f"leo teach: stopped by Ctrl-C (SIGINT); learned tasks: "
                                       f"{tasks} (1 task)\n")
    assert list(TaskLearner.load(tasks).tasks) == ["yellow-on"]


# -- class 2: every loop that fits text ends -------------------------------------------------


@pytest.mark.parametrize("size", ["160x120", "32x16"])
def test_2_a_small_video_ends(
    tmp_path: Path, scenario: Path, capsys: pytest.CaptureFixture, size: str
) -> None:
    def hang(signum, frame):
        raise TimeoutError(f"leo teach --size {size} did not end in 120 s")

    video = tmp_path / "v.mp4"
    previous = signal.signal(signal.SIGALRM, hang)
    signal.alarm(120)
    try:
        assert main(["teach", str(scenario), "--video", str(video), "--size", size,
                     "--fps", "5", "--quiet"]) == 0
    finally:
        signal.alarm(0)
        signal.signal(signal.SIGALRM, previous)
    assert video.stat().st_size > 0
    assert f"video: {video} (" in capsys.readouterr().out


# -- class 3: two sessions saving into one tasks file lose nothing --------------------------


@pytest.mark.parametrize("other_task", ["green-on", "red-on"])
def test_3_a_session_saving_over_another_keeps_both_sessions_tasks(
    tmp_path: Path, capsys: pytest.CaptureFixture, monkeypatch: pytest.MonkeyPatch,
    other_task: str,
) -> None:
    (tmp_path / "teach.toml").write_text(SHORT.replace(
        'say = ["Press the red button"]',
        'say = ["Let\'s learn red-on", "Press the red button", "red-on is done"]'))
    tasks = tmp_path / "tasks.json"
    run = Session.run

    def run_while_another_session_saves(session):
        report = run(session)
        other = TaskLearner()
        world = {"b0": {"type": "button", "color": "green", "state": "OFF"}}
        other.begin(other_task, world)
        other.end(world)
        other.save(tasks)  # saved while this session was still running
        return report

    monkeypatch.setattr(Session, "run", run_while_another_session_saves)
    assert main(["teach", str(tmp_path / "teach.toml"), "--tasks", str(tasks), "--quiet"]) == 0
    out = capsys.readouterr().out
    saved = TaskLearner.load(tasks)
    if other_task == "green-on":
        assert sorted(saved.tasks) == ["green-on", "red-on"]
        assert "kept from another session: green-on" in out
    else:
        assert saved.task("red-on").examples == 2
        assert "merged with another session's examples: red-on" in out


# -- class 4: outputs never write over what is not theirs ------------------------------------


def test_4_an_output_that_is_an_input_another_output_or_not_a_file_is_refused(
    tmp_path: Path, scenario: Path, capsys: pytest.CaptureFixture
) -> None:
    report = tmp_path / "x.json"
    report.write_text("{}")
    fifo = tmp_path / "pipe"
    os.mkfifo(fifo)
    cases = [
        (["teach", str(scenario), "--report", str(scenario)],
         f"--report {scenario}: is the input SCENARIO"),
        (["teach", str(scenario), "--report", str(report), "--tasks", str(report)],
         f"--tasks {report}: the same file as --report"),
        (["teach", str(scenario), "--report", "/dev/null"],
         "--report /dev/null: is not a regular file"),
        (["teach", str(scenario), "--report", "/dev/stdout"],
         "--report /dev/stdout: is not a regular file"),
        (["teach", str(scenario), "--video", str(fifo.with_suffix(".mp4"))], None),
        (["teach", str(scenario), "--report", str(fifo)], "is not a regular file"),
        (["teach", str(scenario), "--report", str(tmp_path)], "is a folder, not a file"),
    ]
    fifo.with_suffix(".mp4").symlink_to(fifo)  # a link to a pipe is refused as the pipe
    for args, message in cases:
        err = refused(args, tmp_path, capsys)
        assert (message or "is not a regular file") in err
    assert stat.S_ISFIFO(os.stat(fifo).st_mode) and os.path.exists("/dev/null")


def test_4_a_symlinked_output_writes_its_target_and_keeps_its_mode(
    tmp_path: Path, scenario: Path, capsys: pytest.CaptureFixture
) -> None:
    target = tmp_path / "kept" / "report.json"
    target.parent.mkdir()
    target.write_text("old")
    os.chmod(target, 0o644)
    link = tmp_path / "report.json"
    link.symlink_to(target)
    old_umask = os.umask(0o022)
    try:
        assert main(["teach", str(scenario), "--report", str(link), "--quiet",
                     "--tasks", str(tmp_path / "new-tasks.json")]) == 0
    finally:
        os.umask(old_umask)
    assert link.is_symlink() and link.resolve() == target
    assert json.loads(target.read_text())["scenario"] == "short"
    assert stat.S_IMODE(target.stat().st_mode) == 0o644
    assert stat.S_IMODE((tmp_path / "new-tasks.json").stat().st_mode) == 0o644  # not 0600
    assert sorted(p.name for p in target.parent.iterdir()) == ["report.json"]


# -- class 5: every check before the first sim step; nothing existing touched ---------------


def test_5_unusable_outputs_and_ignored_options_are_refused_before_the_run(
    tmp_path: Path, scenario: Path, capsys: pytest.CaptureFixture
) -> None:
    keep = tmp_path / "keep.mp4"
    keep.write_bytes(b"a video made earlier")
    blocker = tmp_path / "file"
    blocker.write_text("not a folder")
    cases = [
        (["--video", str(keep), "--size", "641x481"], "argument --size: '641x481'"),
        (["--video", str(keep), "--size", "640x480", "--fps", "500"], "argument --fps: 500"),
        (["--camera", "top"], "argument --camera: 'top' is not one of"),
        (["--size", "0x0"], "argument --size: '0x0' is out of range"),
        (["--tasks", str(blocker / "t.json")], f"--tasks {blocker / 't.json'}: cannot write"),
        (["--report", str(blocker / "deeper" / "r.json")], "cannot write there (Not a directory)"),
        (["--report", str(tmp_path)], "is a folder"),
        (["--video", str(tmp_path / "v.avi")], "must end in .mp4"),
    ]
    for args, message in cases:
        assert message in refused(["teach", str(scenario), *args], tmp_path, capsys)


# -- class 6: every number has a range, stated and enforced ----------------------------------


def test_6_numbers_out_of_range_exit_2_and_the_help_states_the_ranges(
    tmp_path: Path, capsys: pytest.CaptureFixture
) -> None:
    video = tmp_path / "v.mp4"
    video.write_bytes(b"not a video")
    out = tmp_path / "strip.png"
    out.write_bytes(b"an older strip")
    json_folder = tmp_path / "folder"
    json_folder.mkdir()
    cases = [
        (["teach", "--seed", "-1"], "argument --seed: -1 is out of range (0 to 4294967295)"),
        (["qlearning", "--seed", "-1"], "argument --seed: -1 is out of range"),
        (["qlearning", "--runs", "0"], "argument --runs: 0 is out of range (1 to 1000)"),
        (["qlearning", "--runs", "ten"], "argument --runs: 'ten' is not a whole number"),
        (["qlearning", "--json", str(json_folder)], "is a folder, not a file"),
        (["strip", str(video), "--out", str(out), "--width", "100000"],
         "argument --width: 100000 is out of range (16 to 1280)"),
        (["strip", str(video), "--out", str(out), "--width", "0"], "argument --width: 0"),
        (["strip", str(video), "--out", str(out), "--times", "nan"], "argument --times: nan"),
        (["strip", str(video), "--out", str(out), "--times", "1,inf"], "inf is out of range"),
        (["strip", str(video), "--out", str(out), "--times", ",".join(["1"] * 13)],
         "13 values, at most 12"),
        (["strip", str(video), "--out", str(video)], "not an image file name"),
        (["strip", str(video), "--out", str(out)], f"VIDEO {video}: not a video this build"),
        (["strip", str(tmp_path / "none.mp4"), "--out", str(out)], "none.mp4: no such file"),
        (["snapshot", "--out", str(out), "--size", "100000x100000"], "is out of range"),
    ]
    for args, message in cases:
        assert message in refused(args, tmp_path, capsys)
    for command, range_text in (("teach", "0 to 4294967295"), ("qlearning", "1 to 1000"),
                                ("strip", "16 to 1280"), ("snapshot", "width 16 to 1920")):
        assert main([command, "--help"]) == 0
        assert range_text in " ".join(capsys.readouterr().out.split())


# -- class 7: a tasks file is validated completely on load -----------------------------------


def _tasks_file(path: Path, change) -> None:
    learner = TaskLearner(mode="paper")
    world = {"b0": {"type": "button", "color": "red", "state": "OFF"}}
    learner.begin("red-look", world)
    learner.end(world)
    learner.save(path)
    document = json.loads(path.read_text())
    change(document["tasks"][0])
    path.write_text(json.dumps(document))


@pytest.mark.parametrize(("change", "message"), [
    (lambda t: t.update(examples=0), "$.tasks[0].examples: 0 is less than the minimum of 1"),
    (lambda t: t.update(hypotheses=[]), "$.tasks[0].hypotheses: [] should be non-empty"),
    (lambda t: t["hypotheses"][0].update(coverage=10**400),
     "$.tasks[0].hypotheses[0].coverage: 100000…(401 digits) is greater than the maximum"),
    (lambda t: t["hypotheses"][0].update(coverage=-3),
     "$.tasks[0].hypotheses[0].coverage: -3 is less than the minimum of 0"),
    (lambda t: t["hypotheses"][0].update(executables=[{"subtask": "nope"}]),
     "$.tasks[0].hypotheses[0].executables[0].subtask: unknown sub-task 'nope'"),
    (lambda t: t["hypotheses"][0].update(executables=[
        {"primitive": "explode", "target": None,
         "goal": {"kind": "just-do-it", "beliefs": [{"criteria": {}, "expectation": {}}]}}]),
     "$.tasks[0].hypotheses[0].executables[0].primitive: unknown primitive 'explode' "
     "(this robot's: look, point, press)"),
])
def test_7_a_bad_tasks_file_is_refused_with_the_json_path_before_the_run(
    tmp_path: Path, scenario: Path, capsys: pytest.CaptureFixture, change, message: str
) -> None:
    tasks = tmp_path / "tasks.json"
    _tasks_file(tasks, change)
    err = refused(["teach", str(scenario), "--tasks", str(tasks), "--learner", "paper"],
                  tmp_path, capsys)
    assert f"{tasks}: {message}" in err


# -- class 8 and the goal of class 9: a session's end closes what it left open ---------------


@pytest.fixture(scope="module")
def open_lessons(tmp_path_factory: pytest.TempPathFactory) -> tuple[dict, dict]:
    folder = tmp_path_factory.mktemp("open")
    (folder / "open.toml").write_text(OPEN_LESSONS)
    tasks, report = folder / "tasks.json", folder / "report.json"
    assert main(["teach", str(folder / "open.toml"), "--quiet", "--report", str(report),
                 "--tasks", str(tasks)]) == 0
    return json.loads(report.read_text()), json.loads(tasks.read_text())


def test_8_a_lesson_left_open_is_dropped_at_the_trial_end_and_said(open_lessons) -> None:
    report, tasks = open_lessons
    said = [e["text"] for e in report["transcript"] if e["who"] == "leo"]
    assert [t["abandoned_lessons"] for t in report["trials"]] == [["red-on"], ["green-on"]]
    assert "I stop learning red-on: nobody said it was done, so I keep nothing of it." in said
    assert "I stop learning green-on: nobody said it was done, so I keep nothing of it." in said
    assert not any("already teaching" in text for text in said)
    assert [t["name"] for t in tasks["tasks"]] == ["red-on"]
    assert len(tasks["tasks"][0]["history"]) == 1  # the default learner keeps its examples


def test_9_a_goal_that_selects_nothing_is_not_judged_but_warned(open_lessons) -> None:
    report, _ = open_lessons
    warnings = [e["text"] for e in report["transcript"] if e["kind"] == "warning"]
    assert warnings == ["the goal of red-on selects no object here (label=Q): it is not judged"] * 2
    assert [t["goal_achieved"] for t in report["trials"]] == [None, None]


# -- class 9: the small ones ---------------------------------------------------------------


def test_9_a_byte_order_mark_and_a_pipe_are_read_as_scenario_files(
    tmp_path: Path, capsys: pytest.CaptureFixture
) -> None:
    bom = tmp_path / "bom.toml"
    bom.write_bytes(b"\xef\xbb\xbf" + BAD_LINE_6.encode())
    err = refused(["teach", str(bom)], tmp_path, capsys)
    assert f"{bom}:6: trials[0].buttons" in err and "Invalid statement" not in err
    read, write = os.pipe()
    os.write(write, BAD_LINE_6.encode())
    os.close(write)
    try:
        err = refused(["teach", f"/dev/fd/{read}"], tmp_path, capsys)
    finally:
        os.close(read)
    assert f"/dev/fd/{read}:6: trials[0].buttons" in err and "built-in" not in err


def test_9_snapshot_reads_buttons_as_scenarios_do(
    tmp_path: Path, capsys: pytest.CaptureFixture
) -> None:
    out = tmp_path / "s.png"
    assert main(["snapshot", "--out", str(out), "--size", "64x48",
                 "--buttons", "RED:ON,Blue:off"]) == 0
    assert out.read_bytes().startswith(b"\x89PNG")
    err = refused(["snapshot", "--out", str(out), "--buttons", "RED:DIM,blue"], tmp_path, capsys)
    assert "argument --buttons: item 0 'RED:DIM': unknown state 'DIM'" in err


def test_one_place_maps_every_error_to_the_exit_status() -> None:
    """Refused input exits 2 (usage, paths, scenario and study files, render and video
    settings, a tasks file the learner refuses), another of leo's errors 1, anything else is
    raised; the docs' error is one of leo's."""
    from learning.errors import TaskFileError, TeachingError
    from leo.docs import DocsError
    from leo.errors import LeoError, UsageError, exit_status
    from leo.paths import PathError
    from leo.scenarios.errors import ScenarioError
    from leo.sim.render import RenderError
    from leo.sim.video import VideoError
    from leo.studies.study import StudyError

    refused = [UsageError("x"), PathError("x"), ScenarioError("f.toml", "bad"),
               StudyError("s.toml", "bad"), RenderError("x"), VideoError("x"),
               TaskFileError("t.json", "bad")]
    assert [exit_status(error) for error in refused] == [2] * len(refused)
    assert exit_status(DocsError("x")) == 1 and issubclass(DocsError, LeoError)
    assert exit_status(TeachingError("x")) is None and exit_status(ValueError()) is None
