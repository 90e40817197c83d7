"""The `leo` command under deep, oversized and foreign inputs: each is refused in one line with
exit 2 before anything runs, never with a traceback, and no file is touched."""

import hashlib
import json
import signal
import subprocess
import sys

import pytest
from PIL import Image

from learning import TaskLearner
from leo import chat
from leo.cli import main
from leo.vocabulary.transcript import printable

LEO = [sys.executable, "-c", "import sys; from leo.cli import main; sys.exit(main())"]
"""The `leo` command in a process of its own."""


def refused(capsys, argv: list[str], error: str) -> None:
    assert main(argv) == 2
    err = capsys.readouterr().err
    assert error in err and "Traceback" not in err and err.count("\n") == 1, err


@pytest.mark.parametrize("suffix", [".png", ".jpg", ".gif"])
def test_strip_of_an_image_says_it_is_not_a_video(tmp_path, capsys, suffix):
    image = tmp_path / f"picture{suffix}"
    Image.new("RGB", (64, 48), (200, 30, 30)).save(image)
    out = tmp_path / "strip.png"
    refused(capsys, ["strip", str(image), "--out", str(out)],
            f"VIDEO {image}: not a video (it has no frame rate: an image?)")
    assert not out.exists()


@pytest.mark.parametrize("command", ["teach", "chat", "serve"])
def test_a_tasks_file_nested_too_deep_exits_2(tmp_path, capsys, command):
    tasks = tmp_path / "tasks.json"
    content = "[" * 100_000 + "]" * 100_000
    tasks.write_text(content)
    refused(capsys, [command, "--tasks", str(tasks)], f"{tasks}: nested more than 64 deep")
    assert tasks.read_text() == content


INJECTED = "\x1b]0;pwned\x07\x1b[2J\u202e"
"""A new terminal title, the bell, a cleared screen and a right-to-left override."""


def test_words_of_a_lesson_file_reach_the_terminal_escaped(tmp_path, capsys):
    lesson = tmp_path / "lesson.toml"
    text = json.dumps("Blorp" + INJECTED)  # heard as "Look at the red button"
    lesson.write_text('name = "inject"\n[[trials]]\nbuttons = ["red:OFF", "green:ON"]\n'
                      f'say = [{{ text = {text}, heard = "Look at the red button" }}]\n',
                      encoding="utf-8")
    assert main(["teach", str(lesson)]) == 0
    out = capsys.readouterr().out
    assert not any(c in out for c in "\x1b\x07\u202e")
    assert "teacher  Blorp\\x1b]0;pwned\\x07\\x1b[2J\\u202e" in out


def test_leo_chat_escapes_every_line_it_prints_but_keeps_its_line_breaks(capsys):
    chat._print(f"learned tasks: x{INJECTED}\n(interrupted)")
    assert capsys.readouterr().out == ("learned tasks: x\\x1b]0;pwned\\x07\\x1b[2J\\u202e\n"
                                       "(interrupted)\n")


@pytest.mark.parametrize(("text", "shown"), [
    ("Press the red button", "Press the red button"),
    ("naïve 日本 ✓", "naïve 日本 ✓"),
    ("a\rb\nc\td\x00", "a\\rb\\nc\\td\\x00"),
])
def test_printable_escapes_only_what_a_terminal_acts_on(text, shown):
    assert printable(text) == shown


@pytest.mark.parametrize(("stop", "named"), [
    (signal.SIGINT, "Ctrl-C (SIGINT)"), (signal.SIGTERM, "kill (SIGTERM)"),
    (signal.SIGHUP, "the terminal closed (SIGHUP)"),
])
def test_ctrl_c_kill_or_a_hang_up_of_leo_teach_stop_it_cleanly_saving_what_was_learned(
        tmp_path, stop, named):
    """Sent mid-session (trial 2 of 4 started, trial 1 taught buttons-on): exit 128 + the
    signal's number (Ctrl-C: 130), one line on stderr, no traceback, no report, and the tasks
    file holds the one example taught."""
    tasks = tmp_path / "tasks.json"
    report = tmp_path / "report.json"
    process = subprocess.Popen(
        [*LEO, "teach", "fig2-buttons-on", "--tasks", str(tasks), "--report", str(report)],
        stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        for line in process.stdout:
            if "trial 2:" in line:  # trial 1 taught buttons-on
                break
        process.send_signal(stop)
        out, err = process.communicate(timeout=120)
    finally:
        process.kill()
    assert process.returncode == 128 + stop == {2: 130, 15: 143, 1: 129}[stop]
    assert "Traceback" not in err and "KeyboardInterrupt" not in err
    assert err == f"leo teach: stopped by {named}; learned tasks: {tasks} (1 task)\n"
    assert "sim " not in out and "report:" not in out and not report.exists()
    assert TaskLearner.load(tasks).task("buttons-on").examples == 1


def test_the_other_learner_saving_first_into_a_new_file_leaves_it_loadable(
        tmp_path, capsys, monkeypatch):
    """Two runs start on one new task file, the paper learner's and the default one's; the
    paper run saves first (here: while the default run teaches); the default run's save is
    refused in a line, exit 2, and the file still loads with the paper learner."""
    from leo.interaction.session import Session

    tasks = tmp_path / "tasks.json"
    paper = tmp_path / "paper.json"
    assert main(["teach", "just-do-it", "--quiet", "--learner", "paper",
                 "--tasks", str(paper)]) == 0
    document = json.loads(paper.read_text())
    document["tasks"][0]["name"] = "taught-on-paper"  # another task than the default run's
    paper.write_text(json.dumps(document))
    run = Session.run

    def paper_saves_meanwhile(session):
        report = run(session)
        tasks.write_bytes(paper.read_bytes())
        return report

    monkeypatch.setattr(Session, "run", paper_saves_meanwhile)
    capsys.readouterr()
    assert main(["teach", "just-do-it", "--quiet", "--tasks", str(tasks)]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "not saved, the next run could not load it" in err
    assert "a task file keeps the tasks of one learner" in err
    assert tasks.read_bytes() == paper.read_bytes()
    assert TaskLearner.load(tasks, mode="paper").tasks


def _digest(path) -> str:
    return hashlib.sha256(path.read_bytes()).hexdigest()


@pytest.fixture(scope="module")
def taught_files(tmp_path_factory) -> dict:
    """A tasks file of each learner, each holding the task of the just-do-it lesson."""
    folder = tmp_path_factory.mktemp("taught")
    files = {}
    for learner in ("default", "paper"):
        files[learner] = folder / f"{learner}.json"
        assert main(["teach", "just-do-it", "--quiet", "--learner", learner,
                     "--tasks", str(files[learner])]) == 0
    return files


@pytest.mark.parametrize("command", ["teach", "chat", "serve"])
@pytest.mark.parametrize(("owner", "learner"), [("paper", "default"), ("default", "paper")])
def test_a_tasks_file_of_the_other_learner_is_refused_before_anything_runs(
        tmp_path, taught_files, command, owner, learner):
    tasks = tmp_path / "tasks.json"
    tasks.write_bytes(taught_files[owner].read_bytes())
    before = _digest(tasks)
    report = tmp_path / "report.json"
    extra = {"teach": ["just-do-it", "--report", str(report)], "chat": ["--fast"],
             "serve": ["--port", "0"]}[command]
    done = subprocess.run([*LEO, command, *extra, "--learner", learner, "--tasks", str(tasks)],
                          input=":quit\n", capture_output=True, text=True, timeout=120)
    assert done.returncode == 2
    assert done.stderr == (f"leo {command}: {tasks}: task 'show-blue' was learned by the "
                           f"{owner} learner, not the {learner} one (use the same --learner)\n")
    assert done.stdout == ""  # no transcript, no banner, no address: nothing ran
    assert _digest(tasks) == before and not report.exists()


def test_a_run_of_the_other_learner_on_a_new_file_is_refused_at_its_start(tmp_path):
    """A paper run starts on a new tasks file and claims it; a default run on the same file
    while the first teaches is refused before it runs; the first saves its task."""
    tasks = tmp_path / "tasks.json"
    first = subprocess.Popen([*LEO, "teach", "fig2-buttons-on", "--learner", "paper",
                              "--tasks", str(tasks)],
                             stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        line = first.stdout.readline()  # the first line of the transcript: it runs
        assert "teacher" in line or "system" in line, line
        claimed = _digest(tasks)
        report = tmp_path / "report.json"
        second = subprocess.run([*LEO, "teach", "just-do-it", "--report", str(report),
                                 "--tasks", str(tasks)], capture_output=True, text=True,
                                timeout=120)
        assert first.poll() is None  # the second was refused while the first still ran
        out, err = first.communicate(timeout=300)
    finally:
        first.kill()
    assert second.returncode == 2 and second.stdout == "" and not report.exists()
    assert second.stderr == (
        f"leo teach: {tasks}: $.learner: the file is the paper learner's (no tasks yet: a "
        "paper-learner session may be teaching into it), not the default one's (use "
        "--learner paper, or another file)\n")
    assert json.loads(tasks.read_text()) != {} and claimed != _digest(tasks)
    assert first.returncode == 0, err
    assert f"learned tasks: {tasks} (1 task)" in out
    assert TaskLearner.load(tasks, mode="paper").task("buttons-on").examples == 4
