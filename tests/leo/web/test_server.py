"""The server's slots under tabs that come and go at once, in any order, and its bounded stop."""

import time

import pytest
import viser

from learning import TaskLearner
from leo.web.server import LeoServer

CYCLES = 300


def settled(server: LeoServer, timeout: float = 120.0) -> None:
    """Wait until viser and the server have handled every connect and disconnect (a slot
    that leaked never frees: the wait then fails)."""
    deadline = time.monotonic() + timeout
    while (server.viser.get_clients() or server.tabs or server.waiting or server._present
           or server._gone):
        assert time.monotonic() < deadline, (server.tabs, server.waiting, server._present)
        time.sleep(0.1)


def test_hundreds_of_tabs_opened_and_closed_at_once_leak_no_slot(server, connect):
    for _ in range(CYCLES):
        connect().close()  # the camera message (the connect), then at once the close
    settled(server)
    peers = [connect() for _ in range(server.max_sessions)]
    for peer in peers:
        peer.hears("your turn", timeout=60)
    assert len(server.tabs) == server.max_sessions and not server.waiting


class Client:
    """Stands in for viser's handle of a tab that went before the server handled it."""

    def __init__(self, client_id: int) -> None:
        self.client_id = client_id

    @property
    def gui(self) -> viser.GuiApi:
        raise AssertionError("the server drew into a tab that is gone")


@pytest.mark.parametrize("count", [1, 50])
def test_a_disconnect_handled_before_its_connect_opens_no_session(server, count):
    clients = [Client(1000 + k) for k in range(count)]
    for client in clients:
        server._disconnect(client)
    for client in clients:
        server._connect(client)
    assert server.tabs == {} and server.waiting == {}
    assert not server._present and not server._gone


@pytest.mark.parametrize("closed_first", [False, True])
def test_a_stop_waits_a_bounded_time_for_a_session_that_does_not_stop(server, connect,
                                                                      closed_first):
    peer = connect()
    peer.hears("your turn")
    (tab,) = server.tabs.values()
    release = []
    tab._worker.submit(lambda: [time.sleep(0.05) for _ in iter(lambda: release, [1])])
    if closed_first:  # the tab went away, its session is still busy
        peer.close()
        settled(server)
    started = time.monotonic()
    late = server.stop(timeout=1.0)
    assert late == [tab] and time.monotonic() - started < 10.0
    release.append(1)
    assert tab.finished(30.0)


def test_a_crash_in_one_session_keeps_what_it_and_the_others_learned(tmp_path, peer_to,
                                                                      monkeypatch):
    tasks = tmp_path / "tasks.json"
    server = LeoServer(port=0, tasks=tasks)
    try:
        victim, other = peer_to(server.port), peer_to(server.port)
        for peer in (victim, other):
            peer.hears("your turn")
        tabs = sorted(server.tabs.values(), key=lambda tab: tab.number)
        for peer, slot, task in ((victim, 0, "look-red"), (other, 1, "look-green")):
            peer.say(f"Let's learn {task}")
            peer.say(f"@{slot} Look at this")
            peer.say(f"{task} is done")

        def crash(*args, **kwargs):
            raise RuntimeError("simulated fault")

        monkeypatch.setattr(tabs[0].session, "say", crash)
        victim.type_and_click("Good!")
        victim.hears("This session crashed (RuntimeError: simulated fault)")
        other.say("Do look-green")
        assert tabs[0].finished(30.0) and len(server.tabs) == 1
    finally:
        assert server.stop() == []
    learner = TaskLearner.load(tasks)
    assert sorted(learner.tasks) == ["look-green", "look-red"]


def test_a_task_file_broken_while_serving_is_shown_in_the_new_tab(tmp_path, peer_to):
    tasks = tmp_path / "tasks.json"
    server = LeoServer(port=0, tasks=tasks)
    try:
        tasks.write_text("[" * 100_000)  # another program wrote over it
        peer = peer_to(server.port)
        peer.hears(f"This session could not start:</b> {tasks}: nested more than 64 deep")
        assert server.tabs == {}
    finally:
        server.stop()
