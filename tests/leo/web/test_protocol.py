"""The server against bad input on the wire, without a browser: each gets its error, the server
stays up, and nothing in a session changes."""

import numpy as np
import pytest

from leo.web.server import LeoServer
from leo.web.tab import Tab

READY = "your turn"


def only_tab(server: LeoServer) -> Tab:
    (tab,) = server.tabs.values()
    return tab


def ready(peer):
    peer.wait_for(lambda: peer.said("trial 1: red:OFF, green:ON") and peer.said(READY))
    return peer


def snapshot(tab: Tab) -> tuple:
    tab.wait()
    session = tab.session
    return len(session.events), session.trial_index, session.buttons(), tab._point


@pytest.mark.filterwarnings("ignore:.*does not match annotation:UserWarning")  # the 2-vector
def test_long_text_unknown_buttons_and_bad_clicks_change_nothing(server, connect):
    peer = ready(connect())
    tab = only_tab(server)
    before = snapshot(tab)
    refusals = [
        (lambda: peer.type_and_click("x" * 501), "501 characters; at most 500"),
        (lambda: peer.type_and_click("   "), "the text box is empty"),
        (lambda: peer.type_and_click("@7 Press this"), "there is no button 7 here (0 to 1)"),
        (lambda: peer.type_and_click("red:OFF,mauve:ON", "Buttons", "New trial"),
         "unknown colour 'mauve'"),
        (lambda: peer.type_and_click("red:OFF", "Buttons", "New trial"),
         "1 button, a scene holds 2 to 5"),
        (lambda: click(peer, (0.95, -0.7, 1.25), (0.0, 0.0, 1.0)), "the click hit no button"),
        (lambda: click(peer, (np.nan, 0.0, 1.0), (0.0, 0.0, -1.0)),
         "a click must be a ray of two finite 3-vectors"),
        (lambda: click(peer, (0.0, 0.0), (0.0, 0.0, -1.0)),
         "a click must be a ray of two finite 3-vectors"),
        (lambda: click(peer, (0.0, 0.0, 1.0), (1e308, 1e308, -1e308)),
         "a click's ray must have a unit direction"),  # MuJoCo's ray cast would end the process
        (lambda: click(peer, (0.0, 0.0, 1.0), (1e-300, 0.0, 0.0)),
         "a click's ray must have a unit direction"),
        (lambda: click(peer, (0.0, 0.0, 1.0), (0.0, 0.0, -2.0)),
         "a click's ray must have a unit direction"),
        (lambda: click(peer, (1e6, 0.0, 1.0), (-1.0, 0.0, 0.0)),
         "a click's ray must start within 100 m of the scene"),
    ]
    for send, error in refusals:
        send()
        peer.hears(error)
        assert tab.last_error is not None and error in tab.last_error
        assert snapshot(tab) == before
    assert server.tabs and tab.crashed is None


def test_a_click_on_a_cap_points_at_it_and_the_words_go_with_it(server, connect):
    peer = ready(connect())
    tab = only_tab(server)
    world = tab.session.world
    cap = world.data.geom_xpos[world.model.geom("button1_cap").id]
    click(peer, np.add(cap, (0.0, 0.0, 0.3)).tolist(), (0.0, 0.0, -1.0))
    peer.hears("Pointing at button 1 (green)")
    assert tab._point == 1 and tab.view.marked == 1  # a ring in 3D around the green cap
    peer.type_and_click("Look at this")
    peer.hears("look button 1 (green)", timeout=40)
    assert tab._point is None and tab.view.marked == 1  # through the words that point
    tab.wait()
    peer.type_and_click("Let's learn buttons-on")
    peer.hears("teacher  Let's learn buttons-on", timeout=40)
    assert tab.view.marked is None  # gone with the next utterance


def test_hints_follow_the_session_and_words_leo_missed_offer_what_it_understands(server,
                                                                                 connect):
    peer = ready(connect())
    tab = only_tab(server)
    peer.hears("Say “Let's learn buttons-on” to start a lesson.")
    peer.say("Let's learn buttons-on")
    tab.wait()
    peer.hears("Teaching buttons-on: show it")
    assert "No task yet" not in repr(peer.messages[-20:])
    peer.type_and_click("Prss the rd buton")
    peer.hears("Did you mean &#x27;Press the red button&#x27;", timeout=40)
    tab.wait()
    assert tab.session.suggestions[0] == "Press the red button"
    peer.gui("GuiButtonGroupMessage", "Did you mean")  # the suggestions, as buttons
    peer.hears("Leo did not catch that")


def test_events_reach_the_page_while_leo_acts(server, connect):
    """A press: its events are sent one by one as they happen, before the turn ends."""
    peer = ready(connect())
    tab = only_tab(server)
    tab.wait()
    peer.type_and_click("Press the red button")
    peer.hears("press button 0 (red)", timeout=40)
    assert tab._queued == 1  # the turn is still running: Leo has only started to press
    assert not peer.said("button 0 is ON")
    peer.hears("button 0 is ON", timeout=40)


MALFORMED = {"a text frame": "{bad json", "not msgpack": b"\x93\xc1garbage",
             "an unknown message": b"\x81\xa4type\xa4Nope"}


def test_a_malformed_frame_closes_only_its_own_connection(server, connect):
    good = ready(connect())
    bad = {what: ready(connect()) for what in MALFORMED}
    assert len(server.tabs) == 1 + len(MALFORMED)
    for what, frame in MALFORMED.items():
        bad[what].send_raw(frame)
    for what, peer in bad.items():
        peer.wait_for(lambda peer=peer: peer.closed is not None, timeout=20)
        assert peer.closed == 1011, what  # viser's answer to a frame it cannot decode
    good.wait_for(lambda: len(server.tabs) == 1, timeout=20)
    good.say("Let's learn buttons-on")
    good.hears("perks ears", timeout=40)
    ready(connect())
    assert len(server.tabs) == 2


def test_a_frame_nested_too_deep_or_a_huge_text_harms_no_other_tab(server, connect):
    good, deep = ready(connect()), ready(connect())
    deep.send_raw(b"\x91" * 100_000 + b"\xc0")  # arrays in arrays, 100000 deep
    deep.wait_for(lambda: deep.closed is not None, timeout=20)
    good.wait_for(lambda: len(server.tabs) == 1, timeout=20)
    good.type_and_click("x" * 1_000_000)
    good.hears("1000000 characters; at most 500", timeout=20)
    good.say("Let's learn buttons-on")
    good.hears("perks ears", timeout=40)


def test_a_fifth_tab_waits_for_a_free_session(server, connect):
    peers = [ready(connect()) for _ in range(4)]
    fifth = connect()
    fifth.hears("All 4 teaching sessions are in use")
    assert len(server.tabs) == 4 and len(server.waiting) == 1
    peers[0].close()
    fifth.hears("Session 5 · trial 1", timeout=40)
    assert len(server.tabs) == 4 and not server.waiting


def test_a_crash_in_one_session_frees_it_and_spares_the_others(server, connect, monkeypatch):
    first = ready(connect())
    (victim,) = server.tabs.values()
    other = ready(connect())

    def crash(*args, **kwargs):
        raise RuntimeError("simulated fault")

    monkeypatch.setattr(victim.session, "say", crash)
    first.type_and_click("Let's learn buttons-on")
    first.hears("This session crashed (RuntimeError: simulated fault)")
    other.wait_for(lambda: len(server.tabs) == 1)
    other.type_and_click("Let's learn buttons-on")
    other.hears("perks ears", timeout=40)
    first.type_and_click("Good!")
    assert victim.crashed is not None and len(server.tabs) == 1


def click(peer, origin, direction) -> None:
    peer.send({"type": "ScenePointerMessage", "event_type": "click", "ray_origin": origin,
               "ray_direction": direction, "screen_pos": ((0.5, 0.5),), "modifier": None})
