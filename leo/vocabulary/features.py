"""The features of an object belief and the words for them: the one feature-word map.

A belief is the learner's feature dict (``type``, ``color``, ``location``, ``state``, ``label``);
the teacher says "colour" and "place" where the learner says ``color`` and ``location``.
"""

from __future__ import annotations

from collections.abc import Mapping
from types import MappingProxyType

GOAL_FEATURES: tuple[str, ...] = ("type", "color", "location", "label")
"""The features a ground-truth goal may select objects by."""
OBJECT_TYPES: tuple[str, ...] = ("button",)
"""The kinds of object on the table."""

LOCATIONS: tuple[str, ...] = ("far-left", "left", "middle", "right", "far-right")
"""The location words, from Leo's left to right."""
_MIDDLE = 0.02
"""Lateral offset (m) within which a button is in the middle."""
_FAR = 0.1
"""Lateral offset (m) beyond which a button is far left or far right."""

FEATURE_WORDS: Mapping[str, str] = MappingProxyType(
    {"color": "colour", "location": "place", "label": "label"}
)
"""The word the teacher says for each feature the dialog can talk about."""
SPOKEN_FEATURES: Mapping[str, str] = MappingProxyType(
    {"colour": "color", "color": "color", "place": "location", "location": "location",
     "position": "location", "side": "location", "label": "label", "name": "label"}
)
"""Every word the teacher may say for a feature -> the feature (what :data:`FEATURE_WORDS`
says, and synonyms)."""


def feature_word(feature: str) -> str:
    """The teacher's word for a feature ("colour" for ``color``); other names as they are."""
    return FEATURE_WORDS.get(feature, feature)


def location_word(y: float) -> str:
    """A location word for a lateral offset from Leo's midline (+y is Leo's left)."""
    side = "left" if y > 0 else "right"
    if abs(y) < _MIDDLE:
        return "middle"
    return f"far-{side}" if abs(y) > _FAR else side
