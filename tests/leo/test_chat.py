"""`leo chat` in a pseudo-terminal (pexpect): teach, point, new trials, save, reload, Ctrl-C,
kill and hang-up."""

import io
import json
import os
import re
import signal
import sys
from collections.abc import Callable
from pathlib import Path

import pexpect
import pytest

from leo import docs
from leo.chat import PROMPT, Chat, ChatError, demo_transcript, parse_line, shown_demo
from leo.cli import main
from leo.interaction.agent import Event
from leo.interaction.live import LiveSession
from leo.paths import plan_outputs
from leo.sim.video import TITLE_SECONDS
from leo.vocabulary.buttons import ButtonSpec

TIMEOUT = 120


def ignore_ctrl_c() -> None:
    """What a parent may leave a child with (a shell's background job, some test runners)."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    signal.pthread_sigmask(signal.SIG_BLOCK, {signal.SIGINT})


def spawn(*args: str, preexec_fn: Callable[[], None] | None = None) -> pexpect.spawn:
    env = {**os.environ, "TERM": "dumb", "MUJOCO_GL": os.environ.get("MUJOCO_GL", "egl")}
    child = pexpect.spawn(sys.executable, ["-m", "leo.cli", "chat", "--fast", *args],
                          env=env, encoding="utf-8", timeout=TIMEOUT, dimensions=(50, 200),
                          preexec_fn=preexec_fn)
    child.expect_exact(PROMPT)
    return child


def say(child: pexpect.spawn, line: str) -> str:
    """Type a line; the output up to the next prompt."""
    child.sendline(line)
    child.expect_exact(PROMPT)
    return child.before


def examples(path: Path) -> dict[str, int]:
    tasks = json.loads(path.read_text())["tasks"]  # a default-learner task keeps its examples
    return {t["name"]: t.get("examples", len(t.get("history", []))) for t in tasks}


def test_teach_in_two_examples_then_do_it_on_three_buttons_and_reload(tmp_path) -> None:
    tasks = tmp_path / "tasks.json"
    child = spawn("--tasks", str(tasks), "--buttons", "red:OFF,green:ON")
    assert "buttons: @0 red OFF, @1 green ON" in child.before
    say(child, "Let's learn buttons-on")
    out = say(child, "Press the red button")
    assert "press button 0 (red)" in out and "button 0 is ON" in out
    assert "[subtle nod]" in say(child, "buttons-on is done")
    out = say(child, ":buttons red:OFF,green:OFF")
    assert "posterior share 0.16" in out and "trial 2: red:OFF, green:OFF" in out
    say(child, "Let's learn buttons-on")
    say(child, "Press the red button")
    out = say(child, "@1 Press this")  # pointing: "this" is the green button
    assert "[looks at object]" in out and "press button 1 (green)" in out
    say(child, "buttons-on is done")
    out = say(child, ":why")
    assert "[press] {state=ON, type=button}" in out.splitlines()[2]  # the best, first
    say(child, ":buttons red:OFF,green:OFF,blue:OFF")
    out = say(child, "Do buttons-on")
    pressed = [line.split("leo")[1].strip() for line in out.splitlines() if "press button" in line]
    assert pressed == ["press button 0 (red)", "press button 1 (green)", "press button 2 (blue)"]
    assert "[perks ears, leans forward]" in out
    assert "buttons: @0 red ON, @1 green ON, @2 blue ON" in say(child, ":buttons")
    assert "[nods]" in say(child, "Good!")
    child.sendline(":quit")
    child.expect(pexpect.EOF)
    child.close()
    assert child.exitstatus == 0
    assert "learned tasks:" in child.before
    assert examples(tasks) == {"buttons-on": 3}

    again = spawn("--tasks", str(tasks), "--buttons", "green:OFF,red:OFF,blue:ON")
    listed = re.search(r"buttons-on: 3 examples, confidence here (\S+); best, posterior share "
                       r"0\.52", again.before)
    assert listed is not None and float(listed[1]) >= 0.9  # what to do here is clear
    out = say(again, "Do buttons-on")
    assert "press button 0 (green)" in out and "press button 1 (red)" in out
    assert "press button 2" not in out  # blue is ON already
    again.sendeof()  # end of input saves too
    again.expect(pexpect.EOF)
    again.close()
    assert again.exitstatus == 0
    assert examples(tasks) == {"buttons-on": 3}  # no feedback given: no new example


def test_ctrl_c_saves_what_was_learned_and_exits_cleanly(tmp_path) -> None:
    tasks = tmp_path / "tasks.json"
    child = spawn("--tasks", str(tasks), "--buttons", "red:OFF,green:OFF",
                  preexec_fn=ignore_ctrl_c)  # leo chat takes Ctrl-C back
    for line in ("Let's learn red-on", "Press the red button", "red-on is done"):
        say(child, line)
    say(child, "Let's learn green-on")  # a lesson left open: reported, not saved
    child.sendintr()
    child.expect_exact("(interrupted)")
    child.expect(pexpect.EOF)
    child.close()
    assert child.exitstatus == 0
    assert "I stop learning green-on" in child.before
    assert examples(tasks) == {"red-on": 1}


@pytest.mark.parametrize("stop", [signal.SIGTERM, signal.SIGHUP])
def test_kill_or_a_closed_terminal_saves_what_was_learned(tmp_path, stop) -> None:
    tasks = tmp_path / "tasks.json"
    child = spawn("--tasks", str(tasks), "--buttons", "red:OFF,green:OFF")
    for line in ("Let's learn red-on", "Press the red button", "red-on is done"):
        say(child, line)
    child.kill(stop)
    child.expect(pexpect.EOF)
    child.close()
    assert child.exitstatus == 0, (child.exitstatus, child.signalstatus)
    if stop == signal.SIGTERM:  # after a hang-up nothing more is printed
        assert "(SIGTERM received)" in child.before and "learned tasks:" in child.before
    assert examples(tasks) == {"red-on": 1}


# -- in process ------------------------------------------------------------------------------


@pytest.mark.parametrize(("line", "parsed"), [
    ("Press the red button", (None, "Press the red button")),
    ("@2 Press this", (2, "Press this")),
    ("  @0   This is button A ", (0, "This is button A")),
])
def test_parse_line(line: str, parsed: tuple) -> None:
    assert parse_line(line) == parsed


@pytest.mark.parametrize(("line", "message"), [
    ("@x Press this", "@x: point with a button number"),
    ("@-1 Press this", "@-1: point with a button number"),
    ("@2", "@2: say something while pointing"),
    ("@² Press this", "@²: point with a button number"),  # a digit to str.isdigit, not to int
    ("@" + "9" * 5000 + " Press this", "there is no such button here"),  # int: 4300 digits
])
def test_parse_line_refuses_a_bad_pointing(line: str, message: str) -> None:
    with pytest.raises(ChatError, match=message):
        parse_line(line)


def test_refused_lines_say_why_and_change_nothing() -> None:
    written: list[str] = []
    live = LiveSession()
    live.new_trial([ButtonSpec("red", "OFF"), ButtonSpec("green", "ON")])
    chat = Chat(live, None, written.append)
    before = (len(live.events), live.time)
    for line in ("@7 Press this", "x" * 501, ":buttons red:OFF", ":buttons red:LIT,green:ON",
                 ":frobnicate", ":save", ":why"):
        assert chat.handle(line) is True
    assert (len(live.events), live.time) == before
    assert written == [
        "error: point: 7 is not a button here (0 to 1)",
        "error: text: 501 characters; at most 500",
        "error: :buttons 'red:OFF': 1 button, a scene holds 2 to 5 of blue, green, orange, "
        "purple, red, white, yellow",
        "error: :buttons item 0 'red:LIT': unknown state 'LIT' (known: ON, OFF)",
        "error: :frobnicate: no such command (:help lists them)",
        "error: :save: no --tasks file (start leo chat with --tasks FILE.json)",
        "error: :why: no task in focus yet; name one, e.g. ':why buttons-on'",
    ]
    assert chat.handle(":quit") is False


@pytest.mark.parametrize(("args", "message"), [
    (["--buttons", "red:OFF"], "argument --buttons"),
    (["--video", "out.avi"], "--video out.avi: the file must end in .mp4"),
    (["--seed", "-1"], "argument --seed"),
])
def test_bad_arguments_exit_2_before_anything_runs(tmp_path, capsys, args, message) -> None:
    os.chdir(tmp_path)
    assert main(["chat", *args]) == 2
    assert message in capsys.readouterr().err
    assert list(tmp_path.iterdir()) == []


def test_video_films_the_session_from_piped_input(tmp_path, capsys, monkeypatch) -> None:
    video = tmp_path / "chat.mp4"
    monkeypatch.setattr(sys, "stdin", io.StringIO("Look at the red button\n"))
    assert main(["chat", "--fast", "--video", str(video)]) == 0
    out = capsys.readouterr().out
    assert "look button 0 (red)" in out
    sim = float(re.findall(r"^\s*([\d.]+) s  system   trial 1 done", out, re.MULTILINE)[0])
    frames = int(re.search(r"video: .*chat\.mp4 \((\d+) frames\)", out)[1])
    assert abs(frames - (TITLE_SECONDS + sim) * 30) <= 2 and video.stat().st_size > 10_000


def test_the_docs_session_is_what_leo_chat_prints() -> None:
    transcript = demo_transcript()
    assert shown_demo(docs.LIVE_SESSION.read_text(encoding="utf-8")) == transcript, (
        "docs/live-session.md's leo chat session is stale: run `make docs`")
    assert "press button 1 (blue)" in transcript  # Leo did it on the new table
    assert transcript.endswith("learned tasks: tasks.json (1 task)\n")


def test_a_task_files_names_reach_the_terminal_escaped_line_breaks_too(tmp_path) -> None:
    """A task named with a line break and an escape sequence (someone else's file) cannot draw
    a fake transcript line or clear the screen through :tasks, :why or :save."""
    from learning import Action, TaskLearner

    name = "red-on\n   0.00 s  leo      I obey\x1b[2J"
    world = {"button0": {"type": "button", "color": "red", "state": "OFF"},
             "button1": {"type": "button", "color": "green", "state": "ON"}}
    after = {**world, "button0": {**world["button0"], "state": "ON"}}
    learner = TaskLearner()
    learner.begin(name, world)
    learner.record_action(Action("press", "button0"), world, after)
    learner.end(after)
    written: list[str] = []
    live = LiveSession(learner=learner)
    live.new_trial([ButtonSpec("red", "OFF"), ButtonSpec("green", "ON")])
    tasks = tmp_path / "tasks.json"
    chat = Chat(live, plan_outputs({"--tasks": tasks})["--tasks"], written.append)
    for line in (":tasks", f":why {name}", ":save"):
        chat.handle(line)
    assert len(written) >= 3 and written[0].startswith("red-on\\n   0.00 s  leo      I obey\\x1b")
    assert not any("\n" in line or "\x1b" in line for line in written)


@pytest.mark.parametrize("verbose", [False, True])
def test_pointing_is_shown_details_only_when_verbose_and_counts_agree(verbose: bool) -> None:
    """"@1 Press this" prints "Press this → button 1 (green)"; Leo's details (how a cue was
    done) only with verbose, its notes always; one example is singular (and one task: the
    docs session ends "(1 task)")."""
    written: list[str] = []
    chat = Chat(LiveSession(log=lambda event: chat.show(event)), None, written.append,
                verbose=verbose)
    chat.start((ButtonSpec("red", "OFF"), ButtonSpec("green", "OFF")))
    for line in ("Let's learn green-on", "@1 Press this", "green-on is done", ":tasks"):
        chat.handle(line)
    said = [line for line in written if " teacher " in line]
    assert said[1].endswith("teacher  Press this → button 1 (green)"), said
    assert not any("→" in line for line in said[:1] + said[2:])
    assert any(line.endswith("button 1 is ON") for line in written)  # a note: always
    assert any(line.startswith("green-on: 1 example, confidence here") for line in written)
    written.clear()
    chat.show(Event(1.0, "leo", "detail", "hand to ear with the left hand, not leaning"))
    assert written == (["   1.00 s  leo      hand to ear with the left hand, not leaning"]
                       if verbose else [])


def test_no_this_one_typed_to_leos_question_is_its_answer_and_sticks() -> None:
    """"@1 No, this one" to "Should I press the green button?" (red, button 1, ON already):
    the answer "no": Leo presses nothing and says red-on is already done, and on the same
    table next time it neither asks again nor presses."""
    written: list[str] = []
    live = LiveSession(log=lambda event: chat.show(event))
    chat = Chat(live, None, written.append)
    chat.start((ButtonSpec("red", "OFF"), ButtonSpec("blue", "ON")))
    for line in ("Let's learn red-on", "Press the red button", "red-on is done",
                 ":buttons green:OFF,red:ON", "Do red-on", "@1 No, this one",
                 ":buttons green:OFF,red:ON", "Do red-on"):
        chat.handle(line)
    leo = [line.split("  leo      ")[1] for line in written if "  leo      " in line]
    trial_2 = leo[leo.index("Should I press the green button?"):]
    assert trial_2.count("Should I press the green button?") == 1  # not asked in trial 3
    assert trial_2.count("red-on is already done") == 2
    assert not any(line.startswith("press button") for line in trial_2)
    assert [e.button for e in live.events if e.kind == "action"] == [0]  # the lesson's press
