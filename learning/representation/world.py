"""World states: object beliefs as feature dicts, keyed by object id, and their differences.

A world maps an object id to that object's features, e.g. ``{"button0": {"type": "button",
"color": "red", "location": "left", "state": "OFF"}}``. Ids are only stable within one trial, so
everything learned is expressed in features; ids are used only to act within the current world.
Feature values are JSON scalars (str, int, float, bool) so that what is learned can be saved.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass

FeatureValue = str | int | float | bool
ObjectBelief = Mapping[str, FeatureValue]
World = Mapping[str, ObjectBelief]
Feature = tuple[str, FeatureValue]
Features = frozenset[Feature]

LABEL = "label"


def features(belief: ObjectBelief) -> Features:
    """An object's features as a hashable set of (name, value) pairs."""
    return frozenset(belief.items())


def has(belief: ObjectBelief, wanted: Features) -> bool:
    """Whether the object shows every wanted feature with the wanted value."""
    return all(name in belief and belief[name] == value for name, value in wanted)


def snapshot(world: World) -> dict[str, dict[str, FeatureValue]]:
    """A private copy of a world, so later changes by the caller do not alter what was seen."""
    return {object_id: dict(belief) for object_id, belief in world.items()}


@dataclass(frozen=True)
class Change:
    """How one object changed: the features that held constant and those it changed to."""

    object_id: str
    constant: Features
    changed: Features


def changes(before: World, after: World) -> list[Change]:
    """The objects (present in both worlds) whose features differ, in the order of ``before``.

    A feature that appears counts as changed; a feature that disappears is not expressible as an
    expectation and is ignored.
    """
    found = []
    for object_id, old in before.items():
        new = after.get(object_id)
        if new is None:
            continue
        old_features, new_features = features(old), features(new)
        changed = new_features - old_features
        if changed:
            found.append(Change(object_id, old_features & new_features, changed))
    return found


def label(world: World, object_id: str, name: FeatureValue) -> dict[str, dict[str, FeatureValue]]:
    """The world with ``object_id`` named ``name`` ("This is button A"), as a new world.

    The name becomes the object's ``label`` feature, so it can serve as a goal criterion
    ("Press button A"). A name refers to one object: any other object holding it loses it.
    """
    if object_id not in world:
        raise KeyError(f"cannot label {object_id!r}: no such object in {sorted(world)}")
    named = snapshot(world)
    for other_id, belief in named.items():
        if other_id != object_id and belief.get(LABEL) == name:
            del belief[LABEL]
    named[object_id][LABEL] = name
    return named


def resolve(world: World, wanted: Features) -> str | None:
    """The id of the object most like ``wanted``, or None if none shares a feature with it.

    Used to find again, in a new world, the object a recorded action was done on. Each equal
    feature scores one, except an equal ``label``, which outweighs all the others together: a
    name the teacher gave refers to one object. Ties go to the object listed first.
    """
    label_weight = len(wanted) + 1
    best_id, best_score = None, 0
    for object_id, belief in world.items():
        score = sum(
            label_weight if name == LABEL else 1
            for name, value in wanted
            if name in belief and belief[name] == value
        )
        if score > best_score:
            best_id, best_score = object_id, score
    return best_id
