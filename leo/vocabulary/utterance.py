"""One thing the teacher says: the words, the pointing, and the dialog act they mean."""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property

from leo.vocabulary.dialog import DialogAct, ParseError, parse

MAX_TEXT = 500
"""The longest utterance (its ``text`` or ``heard``) a session accepts, in characters."""
MAX_UTTERANCES = 100
"""The most utterances a trial's ``say`` list may hold."""


@dataclass(frozen=True)
class Utterance:
    """One thing the teacher says, optionally pointing at slot ``point`` while saying it.

    ``heard``, if set, is what the recogniser makes of the first attempt; the teacher's repeat of
    ``text`` after the hand-to-ear cue is heard as said.
    """

    text: str
    point: int | None = None
    heard: str | None = None

    @cached_property
    def act(self) -> DialogAct | None:
        """The dialog act of the words as said (None: they are in no phrase family), read once
        here so that no consumer parses the text again."""
        try:
            return parse(self.text)
        except ParseError:
            return None
