"""The teacher's words as dialog acts: the phrase families of Table I and the primitive commands.

Utterances are plain text, read case- and punctuation-insensitively. :func:`parse` turns one into
a frozen dialog act or raises :class:`ParseError`; :class:`Recognizer` puts a simulated speech
recogniser in front of it that fails at a seeded rate with :class:`RecognitionError`. Both errors
derive from :class:`UtteranceError`, the one thing the agent catches to give the hand-to-ear cue
and let the teacher repeat.

Everyday phrasings ("turn on the blue button", "show me buttons-on", "nice!") are first
rewritten into the grammar's canonical words by :mod:`leo.vocabulary.phrasing`; a negation
("don't press the red button") is a :class:`Refrain`, never an action.

Task names are words of letters, digits and hyphens (``buttons-on``; up to five words said
apart are joined by hyphens: "turn everything on" is ``turn-everything-on``), normalised to
lower case; labels (``button A``) are normalised to upper case. A referent that says "this" or
"that" is deictic: perception resolves it from the teacher's pointing ray, not from the words;
one that counts ("the second button") is resolved against the table in view. The acts
themselves are :mod:`leo.vocabulary.acts`.
"""

from __future__ import annotations

import random
import re

from leo.errors import LeoError
from leo.vocabulary.acts import (
    ORDINALS,
    Answer,
    BeginTask,
    CanYou,
    DialogAct,
    DoAgain,
    DoTask,
    EndTask,
    Good,
    Instead,
    Label,
    LookAt,
    LookAtMe,
    NotQuite,
    PointAt,
    Press,
    Referent,
    Refrain,
    Request,
    phrase,
)
from leo.vocabulary.buttons import COLORS
from leo.vocabulary.features import LOCATIONS, SPOKEN_FEATURES
from leo.vocabulary.phrasing import (
    COMMAND_SUFFIX,
    NOT_LABELS,
    NOT_QUITE_WORDS,
    PRAISE_WORDS,
    TASK_STOP,
    canonical,
    negated,
)

__all__ = [
    "COLORS", "LOCATIONS", "TASK_NAME", "Answer", "BeginTask", "CanYou", "DialogAct", "DoAgain",
    "DoTask", "EndTask", "Good", "Instead", "Label", "LookAt", "LookAtMe", "NotQuite", "ParseError",
    "PointAt", "Press", "RecognitionError", "Recognizer", "Referent", "Refrain", "Request",
    "UtteranceError", "parse", "phrase",
]

TASK_NAME = re.compile(r"[a-z0-9]+(?:-[a-z0-9]+)*")
"""A task name (after lower-casing): letters, digits and inner hyphens."""

_LOCATION_WORDS = {**{word: word for word in LOCATIONS}, "center": "middle", "centre": "middle"}
_ARTICLES = frozenset({"the", "a"})
_DEICTIC = frozenset({"this", "that"})
_NOUNS = frozenset({"button", "one", "light"})
_SHORT = {"u": "you", "ur": "your", "pls": "please", "plz": "please", "thx": "thanks",
          "ty": "thanks", "yea": "yeah", "ya": "yeah"}
"""Words as people text them: the words."""
_NUMBERS = frozenset({"two", "three", "four", "five", "six", "zero"}) | frozenset("0123456789")
"""Numbers are no labels: "button three" may mean the third; say "the third button"."""
_HANDED = {"left-hand": "left", "right-hand": "right", "lefthand": "left", "righthand": "right"}
"""The "right hand one" is the right one: "hand" after a side is dropped."""
_EXTREMES = ("all the way on the", "all the way to the", "all the way at the", "furthest to the",
             "farthest to the", "furthest on the", "farthest on the", "furthest", "farthest",
             "all the way")
"""Words before "left"/"right" that make it the end of the row: "the one furthest to the
right" is the last."""
_ORDINALS = {**{word: n for n, word in enumerate(ORDINALS, 1)},
             **{f"{n}{end}": n for n, end in enumerate(("st", "nd", "rd", "th", "th"), 1)},
             "leftmost": 1, "left-most": 1, "rightmost": -1, "right-most": -1, "last": -1,
             "penultimate": -2}
"""Counting words -> the count from Leo's left (from its right when negative)."""
MAX_TASK_WORDS = 5
"""The most words a task name said apart may have ("turn everything on")."""
_LEADING_FILLERS = frozenset({"ok", "okay", "now", "so", "and", "then", "please", "leo", "hey",
                              "hi", "um", "uh", "erm", "alright", "oh"})
_TRAILING_FILLERS = frozenset({"please", "now", "leo", "thanks", "ok", "okay"})
_DONE_WORDS = frozenset({"done", "finished", "complete"})
_GOOD = frozenset(
    {
        ("good",),
        ("good", "job"),
        ("good", "work"),
        ("very", "good"),
        ("well", "done"),
        ("great",),
        ("great", "job"),
    }
)
_NOT_QUITE_TAILS = frozenset({(), ("right",), ("yet",), ("it",)})
_INSTEAD_LEADS = frozenset({("no", "not", "that", "one"), ("not", "that", "one"), ("no",),
                            ("nope",)})
_GRAMMAR_WORDS = (_DEICTIC | _NOUNS | set(COLORS) | set(_LOCATION_WORDS) | set(_ORDINALS)
                  | {"task", "is", "it", "on"})
_RESERVED_TASKS = (_GRAMMAR_WORDS | _ARTICLES | PRAISE_WORDS | NOT_QUITE_WORDS
                   | {"again", "me", "something", "more", "that", "same", "thing", "stuff",
                      "everything", "all", "dont", "never", "done"})
"""Words no task is named (feedback words among them: "nice is done" would read as praise)."""
_RESERVED_LABELS = (_GRAMMAR_WORDS | {"the", "here", "there"} | NOT_LABELS  # "button A" is fine
                    | _NUMBERS | set(COMMAND_SUFFIX) | _TRAILING_FILLERS | {"again"})
_BUTTON_WORDS = frozenset(COLORS) | frozenset(_LOCATION_WORDS) | frozenset(_ORDINALS)
_REFERENT_START = _ARTICLES | _DEICTIC | _BUTTON_WORDS | {"button"}
"""First words of a button named alone ("the red one", "red button", "that one on the left")."""


class UtteranceError(LeoError):
    """Leo did not understand an utterance; the answer is the hand-to-ear cue and a repeat."""

    def __init__(self, utterance: str, reason: str) -> None:
        self.utterance = utterance
        self.reason = reason
        super().__init__(f"not understood: {utterance!r}: {reason}")


class ParseError(UtteranceError):
    """The words were heard but are in none of the known phrase families."""


class RecognitionError(UtteranceError):
    """The (simulated) speech recogniser failed to hear the words at all."""


class _GrammarError(LeoError):
    """Internal: the words do not parse, for ``reason``."""

    def __init__(self, reason: str) -> None:
        super().__init__(reason)
        self.reason = reason


def parse(text: str) -> DialogAct:
    """The dialog act of an utterance; raises :class:`ParseError` when it is in no phrase family."""
    words = _words(text)
    if not words:
        raise ParseError(text, "nothing was said")
    try:
        return _act(words)
    except _GrammarError as error:
        raise ParseError(text, error.reason) from None


class Recognizer:
    """Simulated speech recognition: fails at ``failure_rate`` (seeded), otherwise parses.

    One random draw is made per utterance heard, so the sequence of failures depends only on the
    seed and the number of utterances, not on their words.
    """

    def __init__(self, failure_rate: float = 0.0, seed: int | None = 0) -> None:
        if not 0.0 <= failure_rate <= 1.0:
            raise ValueError(f"failure_rate must be in [0, 1], got {failure_rate}")
        self.failure_rate = failure_rate
        self._rng = random.Random(seed)

    def hear(self, text: str) -> DialogAct:
        """The act of ``text``; raises :class:`RecognitionError` or :class:`ParseError`."""
        if self._rng.random() < self.failure_rate:
            raise RecognitionError(text, "speech recognition failed")
        return parse(text)


def _words(text: str) -> list[str]:
    """Lower-case word tokens (hyphenated words kept whole, "far left" joined), fillers dropped."""
    text = text.lower().replace("'", "").replace("\u2019", "")
    words = re.findall(r"[a-z0-9]+(?:-[a-z0-9]+)*", text)
    joined: list[str] = []
    for word in (_SHORT.get(word, word) for word in words):
        if joined and joined[-1] == "far" and word in ("left", "right"):
            joined[-1] = f"far-{word}"
        elif joined and joined[-1] in ("left", "right") and word == "most":
            joined[-1] = f"{joined[-1]}most"
        elif not (joined and joined[-1] in ("left", "right") and word == "hand"):
            joined.append(_HANDED.get(word, word))
    joined = [word for word in joined if word != "please"]  # never meaningful, anywhere
    while joined and joined[0] in _LEADING_FILLERS:
        joined.pop(0)
    while len(joined) > 1 and joined[-1] in _TRAILING_FILLERS:
        joined.pop()
    if len(joined) > 2 and joined[-2:] == ["thank", "you"]:
        joined = joined[:-2]
    return joined


def _act(words: list[str]) -> DialogAct:
    """The act of a non-empty list of words: a negation, else the act of its canonical words."""
    refrained = negated(words)
    if refrained is not None:
        return Refrain(_refrained(refrained))
    words = canonical(words, _BUTTON_WORDS)
    if words == ["done"]:
        return EndTask()
    if words in (["do", "it", "again"], ["look", "at", "me"]):
        return DoAgain() if words[0] == "do" else LookAtMe()
    head, rest = words[0], words[1:]
    if words[:2] == ["lets", "learn"] or words[:3] == ["let", "us", "learn"]:
        return BeginTask(_task(words[3:] if head == "let" else words[2:]))
    if len(words) >= 2 and words[-2] == "is" and words[-1] in _DONE_WORDS:
        return EndTask(_task(words[:-2]))
    if head == "do":
        return DoTask(_task(rest))
    if head in ("can", "could") and rest[:1] == ["you"]:
        return CanYou(_request(rest[1:]))
    if _is_not_quite(words):
        return NotQuite()
    answer = _answer(words)
    if answer is not None:
        return answer
    lead = next((n for n in (4, 3, 1) if tuple(words[:n]) in _INSTEAD_LEADS), None)
    if lead is not None and words[lead:]:  # "No, this one", "Not that one, the red one"
        return Instead(_referent(words[lead:]))
    if tuple(words) in _GOOD:
        return Good()
    if head in ("press", "push"):
        return Press(_referent(rest))
    if head in ("look", "point"):
        if rest[:1] not in (["at"], ["to"]):
            raise _GrammarError(f"expected '{head} at ...'")
        referent = _referent(rest[1:])
        return LookAt(referent) if head == "look" else PointAt(referent)
    if head in _DEICTIC and "is" in rest:
        return _label(rest)
    if head in _REFERENT_START:
        return _bare(words)
    raise _GrammarError(f"no phrase starts with {head!r}")


def _bare(words: list[str]) -> Press:
    """A button named alone ("the red one", "that red button", "red", "the second one") is a
    press; "this" alone (what to do with it?) and "the red" (cut off?) are not understood."""
    referent = _referent(words)
    if referent == Referent(deictic=True):
        raise _GrammarError("press, look at or point at this? say what to do with it")
    if words[0] in _ARTICLES and not _NOUNS & set(words) and referent.location is None:
        raise _GrammarError(f"the {words[-1]} what? say 'the {words[-1]} button'")
    return Press(referent)


def _refrained(words: list[str]) -> str:
    """The canonical words of what is not to be done, or the words as said."""
    try:
        act = _act(words)
    except _GrammarError:
        return " ".join(words)
    if isinstance(act, Refrain):
        return act.words
    shown = phrase(act)
    return shown[0].lower() + shown[1:]


def _task(words: list[str]) -> str:
    """A task name from "[the] [task] NAME"; a name said in up to five words is joined by
    hyphens ("turn everything on" -> turn-everything-on) unless its words name a button or
    hold a word no name may ("it", "again", "and", ...: :data:`TASK_STOP`)."""
    if words[:1] == ["the"]:
        words = words[1:]
    if words[:1] == ["task"]:
        words = words[1:]
    if len(words) == 1:
        if words[0] in _RESERVED_TASKS:
            raise _GrammarError(f"{words[0]!r} cannot be a task name")
        return words[0]
    if 1 < len(words) <= MAX_TASK_WORDS and not TASK_STOP & set(words) and not _names_button(
            words):
        return "-".join(words)
    raise _GrammarError("a task name is one word of letters, digits and hyphens, like "
                        "buttons-on, or up to five words without 'it', 'to', 'and' ...")


def _names_button(words: list[str]) -> bool:
    try:
        _referent(words)
    except _GrammarError:
        return False
    return True


def _request(words: list[str]) -> Request:
    """The act asked about by "Can you ...?": a command, or a bare task name."""
    if not words:
        raise _GrammarError("'Can you ...?' without an action or task")
    if len(words) == 1 and words[0] not in ("press", "push", "look", "point", "do"):
        return DoTask(_task(words))
    act = _act(words)
    if not isinstance(act, Press | LookAt | PointAt | DoTask | DoAgain | LookAtMe):
        raise _GrammarError("'Can you ...?' asks for an action or a task")
    return act


def _is_not_quite(words: list[str]) -> bool:
    """ "Not quite", "No, not quite", "That's not quite right", ..."""
    if words[:1] in (["no"], ["thats"]):
        words = words[1:]
    return words[:2] == ["not", "quite"] and tuple(words[2:]) in _NOT_QUITE_TAILS


def _label(words: list[str]) -> Label:
    """ "This is button A" after the "this"/"that": "[button|one] is [called] [button] NAME"."""
    if words[:1] in (["button"], ["one"]):
        words = words[1:]
    if words[:1] != ["is"]:
        raise _GrammarError("expected 'this is button NAME'")
    words = words[1:]
    if words[:1] in (["called"], ["named"]):
        words = words[1:]
    if words[:1] == ["button"]:
        words = words[1:]
    if len(words) != 1:
        raise _GrammarError("a label is one word, like 'button A'")
    return Label(_label_name(words[0]), Referent(deictic=True))


def _label_name(word: str) -> str:
    """A label word, upper-cased; the words of the grammar cannot be labels."""
    if word in _RESERVED_LABELS:
        raise _GrammarError(f"{word!r} cannot be a label")
    return word.upper()


def _referent(words: list[str]) -> Referent:
    """An object reference: "this", "the red button", "button A", "the button on the left",
    "the second red one", "the one second from the right", "the last button"."""
    if not words:
        raise _GrammarError("which one? the object is missing")
    deictic = words[0] in _DEICTIC
    if deictic or words[0] in _ARTICLES:
        words = words[1:]
    words = [w for w in words if w != "very" and not (deictic and w in ("here", "there"))]
    for which in (["that", "is"], ["thats"], ["which", "is"]):  # "the button that is red"
        at = next((i for i in range(len(words)) if words[i:i + len(which)] == which), None)
        if at is not None and at > 0:
            words = words[:at] + words[at + len(which):]
    words, ordinal = _extreme(words)
    if ordinal is None:
        words, ordinal = _ordinal(words)
    if deictic and ordinal is not None:
        raise _GrammarError("point at it or count it, not both")
    words, location = _location_suffix(words)
    color = label = None
    noun = None
    for word in words:
        if word in COLORS and color is None:
            color = word
        elif word in _LOCATION_WORDS and location is None:
            location = _LOCATION_WORDS[word]
        elif noun == "button" and label is None:
            label = _label_name(word)
        elif noun is not None:
            raise _GrammarError(f"unexpected {word!r} after {noun!r}")
        elif word in _NOUNS:
            noun = word
        else:
            raise _GrammarError(f"{word!r} is not a colour, place or label of an object")
    if not (deictic or color or label or location or ordinal):
        raise _GrammarError("which one? name a colour, a place or a label, or point and say 'this'")
    return Referent(color, label, location, deictic, ordinal)


def _extreme(words: list[str]) -> tuple[list[str], int | None]:
    """Split off "furthest to the right", "all the way on the left": the last, the first."""
    for start in range(len(words)):
        for extreme in _EXTREMES:
            said = extreme.split()
            side = words[start + len(said):start + len(said) + 1]
            if words[start:start + len(said)] == said and side in (["left"], ["right"]):
                rest = words[:start] + words[start + len(said) + 1:]
                return rest, 1 if side == ["left"] else -1
    return words, None


def _ordinal(words: list[str]) -> tuple[list[str], int | None]:
    """Split off a count: "second", "2nd", "leftmost", "last", "second (to) last", "next to
    last", "third from the right" (a count from the left is the default)."""
    side = 1
    if "from" in words:
        index = words.index("from")
        place = [w for w in words[index + 1:] if w not in ("the", "side", "end")]
        if place not in (["left"], ["right"]):
            raise _GrammarError("expected 'from the left' or 'from the right'")
        words, side = words[:index], 1 if place == ["left"] else -1
    words = [w for w in words if w != "to"] if "last" in words else words
    counts = [i for i, w in enumerate(words) if w in _ORDINALS or w == "next"]
    if not counts:
        return words, None
    first = counts[0]
    pair = words[first:first + 2]
    if len(pair) == 2 and pair[1] == "last" and pair[0] != "last":
        ordinal = -(2 if pair[0] == "next" else _ORDINALS[pair[0]])
        return words[:first] + words[first + 2:], ordinal
    if words[first] == "next" or len(counts) > 1:
        raise _GrammarError("which one? count them as first, second, ... or last")
    ordinal = _ORDINALS[words[first]]
    if words[first] not in ("leftmost", "left-most", "rightmost", "right-most", "last"):
        ordinal *= side
    return words[:first] + words[first + 1:], ordinal


def _location_suffix(words: list[str]) -> tuple[list[str], str | None]:
    """Split off "on the left (side)", "in the middle" from the end of a reference."""
    for index, word in enumerate(words):
        if word in ("on", "in", "at"):
            place = words[index + 1 :]
            if place[:1] == ["the"]:
                place = place[1:]
            if place[-1:] in (["side"], ["end"]):
                place = place[:-1]
            if len(place) != 1 or place[0] not in _LOCATION_WORDS:
                raise _GrammarError(f"expected a place after {word!r}: {', '.join(LOCATIONS)}")
            return words[:index], _LOCATION_WORDS[place[0]]
    return words, None


_YES = frozenset({"yes", "yeah", "yep", "yup", "sure", "correct", "exactly", "certainly",
                  "definitely", "absolutely"})
_NO = frozenset({"no", "nope", "nah"})
_YES_TAILS = frozenset({(), ("please",), ("that", "too"), ("that", "one", "too"), ("too",),
                        ("it", "does"), ("press", "it"), ("do", "it"), ("forget", "it")})
_NO_TAILS = frozenset({(), ("thanks",), ("not", "that", "one"), ("it", "doesnt"),
                       ("it", "does", "not"), ("dont",), ("keep", "it")})
_YES_FILLERS = _YES | {"of", "course", "definitely", "absolutely", "ok", "okay", "indeed", "go",
                       "ahead", "thanks", "thank", "you"}
_NO_FILLERS = _NO | {"thanks", "thank", "you", "way", "sorry", "not", "really"}
"""Words a bare yes or no may carry ("yeah, sure", "yes of course", "no thank you")."""


def _answer(words: list[str]) -> Answer | None:
    """ "yes", "yes, that too", "no", "no, only the red ones", "the colour matters", "the
    colour doesn't matter" and close variants; None if the words are no answer."""
    if words[:2] == ["of", "course"]:
        words = ["yes", *words[2:]]
    head, rest = words[0], tuple(words[1:])
    agree = True if head in _YES else False if head in _NO else None
    tail = rest if agree is not None else tuple(words)
    if agree is not None and tail in (_YES_TAILS if agree else _NO_TAILS):
        return Answer(agree=agree)
    if agree is not None and set(tail) <= (_YES_FILLERS if agree else _NO_FILLERS):
        return Answer(agree=agree)
    if tail == ("that", "too"):
        return Answer(agree=True)
    only = _only(list(tail))
    if only is not None:  # "only the red ones" means what it says, whatever came before it
        return Answer(agree=agree, only=only)
    feature = _feature_matters(list(tail))
    if feature is not None:
        return Answer(agree=agree, feature=feature[0], matters=feature[1])
    return None


def _only(words: list[str]) -> tuple[str, str] | None:
    """ "only the red ones", "just the red buttons", "only red" -> ("color", "red")."""
    if words[:1] not in (["only"], ["just"]):
        return None
    words = [{"ones": "one", "buttons": "button"}.get(w, w) for w in words[1:]]
    try:
        referent = _referent(words)
    except _GrammarError:
        return None
    if referent == Referent(color=referent.color) and referent.color:
        return ("color", referent.color)
    if referent == Referent(location=referent.location) and referent.location:
        return ("location", referent.location)
    return None


def _feature_matters(words: list[str]) -> tuple[str, bool] | None:
    """ "the colour matters", "colour does not matter", "the place doesn't matter"."""
    if words[:1] == ["the"]:
        words = words[1:]
    if not words or words[0] not in SPOKEN_FEATURES:
        return None
    feature, verb = SPOKEN_FEATURES[words[0]], tuple(words[1:])
    if verb in (("matters",), ("does", "matter"), ("is", "important")):
        return feature, True
    if verb in (("doesnt", "matter"), ("does", "not", "matter"), ("is", "not", "important"),
                ("isnt", "important")):
        return feature, False
    return None
