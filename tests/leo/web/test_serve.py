"""``leo serve`` on the command line: its arguments checked before it starts, a loud warning off
the loopback, Ctrl-C stops it cleanly; and the task file it shares between tabs."""

import json
import socket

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


class CtrlC:
    """Stands in for the wait in which ``leo serve`` serves: the person presses Ctrl-C."""

    class Event:
        def wait(self) -> None:
            raise KeyboardInterrupt


def test_another_host_is_announced_loudly_and_ctrl_c_stops_it(capsys, monkeypatch):
    monkeypatch.setattr(serve, "threading", CtrlC)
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
