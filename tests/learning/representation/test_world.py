import pytest

from learning.representation.world import Change, changes, features, has, label, resolve, snapshot

RED = {"type": "button", "color": "red", "state": "OFF"}


def test_features_and_has():
    assert features(RED) == {("type", "button"), ("color", "red"), ("state", "OFF")}
    assert has(RED, frozenset({("color", "red")}))
    assert not has(RED, frozenset({("color", "green")}))
    assert not has(RED, frozenset({("label", "A")}))


def test_snapshot_is_a_private_copy():
    world = {"b0": dict(RED)}
    copy = snapshot(world)
    world["b0"]["state"] = "ON"
    assert copy["b0"]["state"] == "OFF"


def test_changes_split_constant_and_changed_features():
    before = {"b0": dict(RED), "b1": {"type": "button", "color": "green", "state": "ON"}}
    after = {"b0": {**RED, "state": "ON"}, "b1": before["b1"]}
    assert changes(before, after) == [
        Change("b0", frozenset({("type", "button"), ("color", "red")}),
               frozenset({("state", "ON")}))
    ]


def test_changes_count_appearing_features_and_skip_missing_objects():
    before = {"b0": dict(RED), "gone": dict(RED)}
    after = {"b0": {**RED, "label": "A"}, "new": dict(RED)}
    (change,) = changes(before, after)
    assert change.object_id == "b0"
    assert change.changed == {("label", "A")}


def test_label_names_one_object_only():
    world = {"b0": dict(RED), "b1": {**RED, "label": "A"}}
    named = label(world, "b0", "A")
    assert named["b0"]["label"] == "A"
    assert "label" not in named["b1"]
    assert "label" not in world["b0"]


def test_label_unknown_object_says_which():
    with pytest.raises(KeyError, match="b9"):
        label({"b0": RED}, "b9", "A")


def test_resolve_finds_most_similar_object():
    world = {
        "x": {"type": "button", "color": "green", "location": "left"},
        "y": {"type": "button", "color": "red", "location": "right"},
    }
    moved_red = frozenset({("type", "button"), ("color", "red"), ("location", "middle")})
    assert resolve(world, moved_red) == "y"
    assert resolve(world, frozenset({("type", "button")})) == "x", "ties go to the first"
    assert resolve(world, frozenset({("type", "toy")})) is None
