"""Beliefs merged by location: confirmed after a few frames, kept while unseen, decaying."""

import numpy as np
import pytest

from leo.perception.beliefs import CONFIRM_FRAMES, HALF_LIFE, MERGE_RADIUS, BeliefStore
from leo.perception.percepts import ButtonPercept


def _percept(y: float, color: str = "red", state: str = "OFF", x: float = 0.2) -> ButtonPercept:
    return ButtonPercept(np.array([x, y, 0.694]), color, state, 0.0, 100, 50)


def test_a_new_object_is_believed_only_after_it_is_seen_in_a_few_frames() -> None:
    store = BeliefStore()
    store.merge([_percept(0.08)], time=0.0)
    assert store.beliefs == [] and CONFIRM_FRAMES == 2
    store.merge([_percept(0.081)], time=0.1)
    (belief,) = store.beliefs
    assert belief.frames == 2 and belief.position[1] == pytest.approx(0.0805)
    assert (belief.color, belief.location, belief.state) == ("red", "left", "OFF")


def test_percepts_update_the_belief_they_fall_on_and_nothing_else() -> None:
    store = BeliefStore()
    for t in (0.0, 0.1):
        store.merge([_percept(0.08, "red"), _percept(0.0, "blue")], time=t)
    store.merge([_percept(0.0 + MERGE_RADIUS * 0.9, "blue", "ON")], time=1.0)
    left, middle = store.beliefs
    assert (left.color, left.state, left.frames) == ("red", "OFF", 2)
    assert (middle.color, middle.state, middle.frames) == ("blue", "ON", 3)
    store.merge([_percept(0.0 + MERGE_RADIUS * 1.1, "green")], time=1.1)  # too far: a candidate
    assert len(store.beliefs) == 2


def test_an_unseen_belief_keeps_its_state_with_decaying_certainty() -> None:
    store = BeliefStore()
    for t in (0.0, 0.1):
        store.merge([_percept(0.08, state="ON")], time=t)
    store.merge([], time=0.1 + HALF_LIFE)  # hidden by Leo's arm for a while
    (belief,) = store.beliefs
    assert belief.state == "ON"
    assert belief.certainty(0.1) == 1.0
    assert belief.certainty(0.1 + HALF_LIFE) == pytest.approx(0.5)
    assert belief.certainty(0.1 + 3 * HALF_LIFE) == pytest.approx(0.125)


def test_a_candidate_seen_once_is_forgotten() -> None:
    store = BeliefStore()
    store.merge([_percept(0.16, "white")], time=0.0)
    store.merge([], time=5.0)
    store.merge([_percept(0.16, "white")], time=5.1)
    assert store.beliefs == []  # the first sighting was dropped: only one frame again
