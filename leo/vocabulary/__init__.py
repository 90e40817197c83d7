"""The floor of ``leo/``: the value types every room shares, importing no room above it.

Buttons (:mod:`~leo.vocabulary.buttons`), the features and their words
(:mod:`~leo.vocabulary.features`), the ground-truth goal and how a table is judged
(:mod:`~leo.vocabulary.goal`), the dialog acts (:mod:`~leo.vocabulary.acts`), the teacher's
words as dialog acts (:mod:`~leo.vocabulary.dialog`, after the everyday phrasings of
:mod:`~leo.vocabulary.phrasing`), an utterance (:mod:`~leo.vocabulary.utterance`) and the
transcript's events (:mod:`~leo.vocabulary.transcript`). The scene's names of a button's parts
come from ``description.scene.button_part``, since ``control/`` needs them too.
"""

from leo.vocabulary.buttons import (
    BUTTON_COUNTS,
    COLORS,
    MAX_BUTTONS,
    MIN_BUTTONS,
    STATES,
    ButtonSpec,
    parse_button,
)
from leo.vocabulary.features import (
    FEATURE_WORDS,
    GOAL_FEATURES,
    LOCATIONS,
    OBJECT_TYPES,
    feature_word,
    location_word,
)
from leo.vocabulary.goal import GoalSpec
from leo.vocabulary.transcript import Event, HypothesisSummary, Kind, Who
from leo.vocabulary.utterance import Utterance

__all__ = [
    "BUTTON_COUNTS", "COLORS", "FEATURE_WORDS", "GOAL_FEATURES", "LOCATIONS", "MAX_BUTTONS",
    "MIN_BUTTONS", "OBJECT_TYPES", "STATES", "ButtonSpec", "Event", "GoalSpec",
    "HypothesisSummary", "Kind", "Utterance", "Who", "feature_word", "location_word",
    "parse_button",
]
