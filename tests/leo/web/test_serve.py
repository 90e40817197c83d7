"""``leo serve`` on the command line: its arguments checked before it starts, a loud warning off
the loopback, Ctrl-C stops it cleanly; and the task file it shares between tabs."""

import json
import os
import pty
import re
import signal
import socket
import subprocess
import sys

import pytest

from learning import TaskLearner
from leo.cli import main
from leo.web import serve
from leo.web.serve import is_loopback
from leo.web.server import LeoServer


@pytest.mark.parametrize(("argv", "error"), [
    (["--port", "70000"], "argument --port: 70000 is out of range (0 to 65535)"),
    (["--port", "eighty"], "argument --port: 'eighty' is not a whole number"),
    (["--host", "no-such-host.invalid"], "--host no-such-host.invalid: cannot listen there"),
])
def test_bad_arguments_exit_2_naming_them(argv, error, capsys):
    assert main(["serve", *argv]) == 2
    assert error in capsys.readouterr().err


def test_a_taken_port_exits_2(capsys):
    with socket.socket() as taken:
        taken.bind(("127.0.0.1", 0))
        taken.listen()
        port = taken.getsockname()[1]
        assert main(["serve", "--port", str(port)]) == 2
    assert f"--port {port}: cannot listen there (the port is in use)" in capsys.readouterr().err


@pytest.mark.parametrize(("content", "error"), [
    ("{not json", "not valid JSON"),
    (json.dumps({"format": "something else"}), "tasks.json"),
])
def test_a_bad_task_file_exits_2_and_stays_as_it_was(tmp_path, capsys, content, error):
    tasks = tmp_path / "tasks.json"
    tasks.write_text(content)
    assert main(["serve", "--port", "0", "--tasks", str(tasks)]) == 2
    assert error in capsys.readouterr().err
    assert tasks.read_text() == content


def test_loopback_hosts():
    assert is_loopback("127.0.0.1") and is_loopback("localhost") and is_loopback("::1")
    assert not is_loopback("0.0.0.0")


def ctrl_c(stop: serve.StopSignals) -> int:
    """Stands in for the wait in which ``leo serve`` serves: the person presses Ctrl-C."""
    os.kill(os.getpid(), signal.SIGINT)
    return WAIT(stop)


WAIT = serve.StopSignals.wait


def test_another_host_is_announced_loudly_and_ctrl_c_stops_it(capsys, monkeypatch):
    monkeypatch.setattr(serve.StopSignals, "wait", ctrl_c)
    assert main(["serve", "--host", "0.0.0.0", "--port", "0"]) == 0
    out, err = capsys.readouterr()
    assert "WARNING: leo serve listens on 0.0.0.0, not only on this machine" in err
    assert "leo serve: http://0.0.0.0:" in out


def test_two_tabs_saving_into_one_task_file_keep_both_tasks(tmp_path, peer_to):
    tasks = tmp_path / "tasks.json"
    server = LeoServer(port=0, tasks=tasks)
    peers = [peer_to(server.port), peer_to(server.port)]
    try:
        for peer in peers:
            peer.hears("your turn")
        for peer, task in zip(peers, ("look-red", "look-green"), strict=True):
            peer.say(f"Let's learn {task}")
        for peer, slot in zip(peers, (0, 1), strict=True):
            peer.say(f"@{slot} Look at this")
        for peer, task in zip(peers, ("look-red", "look-green"), strict=True):
            peer.say(f"{task} is done")
            peer.click("Save tasks")
        for peer in peers:
            peer.hears("Tasks saved")
        peers[1].click("Download tasks")
        peers[1].hears("leo-tasks.json")
    finally:
        server.stop()
    learner = TaskLearner.load(tasks)
    assert sorted(learner.tasks) == ["look-green", "look-red"]
    assert all(learner.task(name).examples == 1 for name in learner.tasks)


def ignore_ctrl_c() -> None:
    """What a parent may leave a child with (a shell's background job, some test runners)."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    signal.pthread_sigmask(signal.SIG_BLOCK, {signal.SIGINT})


@pytest.mark.parametrize(("stop", "parent"), [
    (signal.SIGTERM, None), (signal.SIGHUP, None), (signal.SIGINT, None),
    (signal.SIGINT, ignore_ctrl_c)])
def test_a_signal_stops_it_saving_what_the_open_tabs_learned(tmp_path, peer_to, stop, parent):
    """A fresh process: three tabs connect at once (each session gets the IK stack whole), one
    teaches look-red, then SIGTERM, SIGHUP or Ctrl-C stops the server and its task is saved."""
    tasks = tmp_path / "tasks.json"
    process = subprocess.Popen(
        [sys.executable, "-c", "import sys; from leo.cli import main; sys.exit(main())",
         "serve", "--port", "0", "--tasks", str(tasks)],
        stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, preexec_fn=parent)
    try:
        port = next(int(found.group(1)) for line in process.stdout
                    if (found := re.match(r"leo serve: http://127.0.0.1:(\d+)/", line)))
        peers = [peer_to(port) for _ in range(3)]
        for peer in peers:
            peer.hears("your turn")
        peers[0].say("Let's learn look-red")
        peers[0].say("@0 Look at this")
        peers[0].say("look-red is done")
        process.send_signal(stop)
        out, err = process.communicate(timeout=60)
    finally:
        process.kill()
    assert process.returncode == 0, err
    if stop != signal.SIGHUP:  # after a hang-up nothing more is printed
        assert "leo serve: stopping" in out
    assert "crashed" not in out + err
    assert not any(peer.said("crashed") for peer in peers)
    assert TaskLearner.load(tasks).task("look-red").examples == 1


def test_a_closed_terminal_stops_it_saving_what_the_open_tab_learned(tmp_path, peer_to):
    """The terminal goes away (its writes fail from then on) and SIGHUP comes: the server
    still stops and saves, printing nothing more."""
    tasks = tmp_path / "tasks.json"
    leader, terminal = pty.openpty()
    process = subprocess.Popen(
        [sys.executable, "-c", "import sys; from leo.cli import main; sys.exit(main())",
         "serve", "--port", "0", "--tasks", str(tasks)],
        stdin=subprocess.DEVNULL, stdout=terminal, stderr=terminal)
    os.close(terminal)
    try:
        shown = b""
        while (found := re.search(rb"leo serve: http://127.0.0.1:(\d+)/", shown)) is None:
            shown += os.read(leader, 1024)
        peer = peer_to(int(found.group(1)))
        peer.hears("your turn")
        for line in ("Let's learn look-red", "@0 Look at this", "look-red is done"):
            peer.say(line)
        os.close(leader)  # the terminal is gone
        process.send_signal(signal.SIGHUP)
        assert process.wait(timeout=60) == 0
    finally:
        process.kill()
    assert TaskLearner.load(tasks).task("look-red").examples == 1
