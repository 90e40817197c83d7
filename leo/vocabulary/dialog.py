"""The teacher's words as dialog acts: the phrase families of Table I and the primitive commands.

Utterances are plain text, read case- and punctuation-insensitively. :func:`parse` turns one into
a frozen dialog act or raises :class:`ParseError`; :class:`Recognizer` puts a simulated speech
recogniser in front of it that fails at a seeded rate with :class:`RecognitionError`. Both errors
derive from :class:`UtteranceError`, the one thing the agent catches to give the hand-to-ear cue
and let the teacher repeat.

Everyday phrasings ("turn on the blue button", "show me buttons-on", "nice!") are first
rewritten into the grammar's canonical words by :mod:`leo.vocabulary.phrasing`; a negation
("don't press the red button") is a :class:`Refrain`, never an action.

Task names are single words of letters, digits and hyphens (``buttons-on``) and are normalised to
lower case; labels (``button A``) are normalised to upper case. A referent that says "this" or
"that" is deictic: perception resolves it from the teacher's pointing ray, not from the words.
"""

from __future__ import annotations

import random
import re
from collections.abc import Mapping
from dataclasses import dataclass

from leo.errors import LeoError
from leo.vocabulary.buttons import COLORS
from leo.vocabulary.features import LOCATIONS, SPOKEN_FEATURES, feature_word
from leo.vocabulary.phrasing import NOT_LABELS, canonical, negated

TASK_NAME = re.compile(r"[a-z0-9]+(?:-[a-z0-9]+)*")
"""A task name (after lower-casing): letters, digits and inner hyphens."""

_LOCATION_WORDS = {**{word: word for word in LOCATIONS}, "center": "middle", "centre": "middle"}
_ARTICLES = frozenset({"the", "a"})
_DEICTIC = frozenset({"this", "that"})
_NOUNS = frozenset({"button", "one"})
_LEADING_FILLERS = frozenset({"ok", "okay", "now", "so", "and", "then", "please", "leo"})
_TRAILING_FILLERS = frozenset({"please", "now", "leo"})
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
_GRAMMAR_WORDS = _DEICTIC | _NOUNS | set(COLORS) | set(_LOCATION_WORDS) | {"task", "is", "it", "on"}
_RESERVED_TASKS = _GRAMMAR_WORDS | _ARTICLES | {"again", "me", "something", "more", "that"}
_RESERVED_LABELS = _GRAMMAR_WORDS | {"the"} | NOT_LABELS  # "a" is fine: "button A"
_BUTTON_WORDS = frozenset(COLORS) | frozenset(_LOCATION_WORDS)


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


@dataclass(frozen=True)
class Referent:
    """An object as the teacher names it; ``deictic`` ("this", "that") defers to the pointing."""

    color: str | None = None
    label: str | None = None
    location: str | None = None
    deictic: bool = False

    def matches(self, belief: Mapping[str, str]) -> bool:
        """Whether an object belief has every feature named here (deixis is not a feature)."""
        named = {"color": self.color, "label": self.label, "location": self.location}
        return all(belief.get(key) == value for key, value in named.items() if value is not None)

    def describe(self) -> str:
        """The canonical words for this referent, e.g. "the red button", "button A", "this"."""
        if self.label is not None and not (self.deictic or self.color or self.location):
            return f"button {self.label}"
        modifiers = [word for word in (self.location, self.color) if word is not None]
        if self.deictic and not modifiers and self.label is None:
            return "this"
        words = ["this" if self.deictic else "the", *modifiers, "button"]
        if self.label is not None:
            words.append(self.label)
        return " ".join(words)


@dataclass(frozen=True)
class BeginTask:
    """ "Let's learn X": start (or add an example to) task X."""

    task: str


@dataclass(frozen=True)
class EndTask:
    """ "X is done" / "Task X is done": the demonstration of X is complete; a bare "Done"
    (``task`` None) ends the lesson being taught, whatever its name."""

    task: str | None = None


@dataclass(frozen=True)
class DoTask:
    """ "Do X" / "Do task X": perform the known task X."""

    task: str


@dataclass(frozen=True)
class NotQuite:
    """ "Not quite": the task is not achieved; Leo expects to be led through the rest."""


@dataclass(frozen=True)
class Good:
    """ "Good!": positive feedback; the task is complete."""


@dataclass(frozen=True)
class Press:
    """ "Press the red button": the primitive press action."""

    referent: Referent


@dataclass(frozen=True)
class LookAt:
    """ "Look at the blue button": the primitive gaze action."""

    referent: Referent


@dataclass(frozen=True)
class PointAt:
    """ "Point at the green button": the primitive pointing action."""

    referent: Referent


@dataclass(frozen=True)
class Label:
    """ "This is button A": give the pointed-at object the label ``name``."""

    name: str
    referent: Referent


@dataclass(frozen=True)
class Answer:
    """An answer to one of Leo's questions: "yes" (``agree``), "no", "the colour matters"
    (``feature``, ``matters``), "no, only the red ones" (``only``: a feature name and value)."""

    agree: bool | None = None
    feature: str | None = None
    matters: bool | None = None
    only: tuple[str, str] | None = None


@dataclass(frozen=True)
class Refrain:
    """ "Don't press the red button": a negation, never an action; Leo acknowledges it.
    ``words`` are the words negated, in canonical form where the grammar knows them."""

    words: str


Request = Press | LookAt | PointAt | DoTask
"""What "Can you ...?" may ask about."""


@dataclass(frozen=True)
class CanYou:
    """ "Can you X?": answered by doing X, or by a nod or a shake."""

    act: Request


DialogAct = (
    BeginTask | EndTask | DoTask | CanYou | NotQuite | Good | Press | LookAt | PointAt | Label
    | Answer | Refrain
)
"""Every dialog act :func:`parse` can return."""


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


def phrase(act: DialogAct) -> str:
    """Canonical words for an act, such that ``parse(phrase(act)) == act``."""
    match act:
        case BeginTask(task):
            return f"Let's learn {task}"
        case EndTask(task):
            return "Done" if task is None else f"{task} is done"
        case DoTask(task):
            return f"Do {task}"
        case CanYou(inner):
            words = phrase(inner)
            return f"Can you {words[0].lower()}{words[1:]}?"
        case NotQuite():
            return "Not quite"
        case Good():
            return "Good!"
        case Press(referent):
            return f"Press {referent.describe()}"
        case LookAt(referent):
            return f"Look at {referent.describe()}"
        case PointAt(referent):
            return f"Point at {referent.describe()}"
        case Label(name, _):
            return f"This is button {name}"
        case Answer(agree, feature, matters, only):
            return _answer_words(agree, feature, matters, only)
        case Refrain(words):
            return f"Don't {words}"
    raise TypeError(f"not a dialog act: {act!r}")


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
    for word in words:
        if joined and joined[-1] == "far" and word in ("left", "right"):
            joined[-1] = f"far-{word}"
        else:
            joined.append(word)
    joined = [word for word in joined if word != "please"]  # never meaningful, anywhere
    while joined and joined[0] in _LEADING_FILLERS:
        joined.pop(0)
    while joined and joined[-1] in _TRAILING_FILLERS:
        joined.pop()
    return joined


def _act(words: list[str]) -> DialogAct:
    """The act of a non-empty list of words: a negation, else the act of its canonical words."""
    refrained = negated(words)
    if refrained is not None:
        return Refrain(_refrained(refrained))
    words = canonical(words, _BUTTON_WORDS)
    if words == ["done"]:
        return EndTask()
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
    if tuple(words) in _GOOD:
        return Good()
    if head in ("press", "push"):
        return Press(_referent(rest))
    if head in ("look", "point"):
        if rest[:1] not in (["at"], ["to"]):
            raise _GrammarError(f"expected '{head} at ...'")
        referent = _referent(rest[1:])
        return LookAt(referent) if head == "look" else PointAt(referent)
    if head in _DEICTIC:
        return _label(rest)
    raise _GrammarError(f"no phrase starts with {head!r}")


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
    """A task name from "[the] [task] NAME"."""
    if words[:1] == ["the"]:
        words = words[1:]
    if words[:1] == ["task"]:
        words = words[1:]
    if len(words) != 1:
        raise _GrammarError(
            "a task name is one word of letters, digits and hyphens, like buttons-on"
        )
    name = words[0]
    if name in _RESERVED_TASKS:
        raise _GrammarError(f"{name!r} cannot be a task name")
    return name


def _request(words: list[str]) -> Request:
    """The act asked about by "Can you ...?": a command, or a bare task name."""
    if not words:
        raise _GrammarError("'Can you ...?' without an action or task")
    if len(words) == 1 and words[0] not in ("press", "push", "look", "point", "do"):
        return DoTask(_task(words))
    act = _act(words)
    if not isinstance(act, Press | LookAt | PointAt | DoTask):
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
    """An object reference: "this", "the red button", "button A", "the button on the left"."""
    if not words:
        raise _GrammarError("which one? the object is missing")
    deictic = words[0] in _DEICTIC
    if deictic or words[0] in _ARTICLES:
        words = words[1:]
    words, location = _location_suffix(words)
    color = label = None
    noun = None
    for word in words:
        if noun == "button" and label is None:
            label = _label_name(word)
        elif noun is not None:
            raise _GrammarError(f"unexpected {word!r} after {noun!r}")
        elif word in COLORS and color is None:
            color = word
        elif word in _LOCATION_WORDS and location is None:
            location = _LOCATION_WORDS[word]
        elif word in _NOUNS:
            noun = word
        else:
            raise _GrammarError(f"{word!r} is not a colour, place or label of an object")
    if not (deictic or color or label or location):
        raise _GrammarError("which one? name a colour, a place or a label, or point and say 'this'")
    return Referent(color=color, label=label, location=location, deictic=deictic)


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


_YES = frozenset({"yes", "yeah", "yep", "yup", "sure", "correct", "exactly"})
_NO = frozenset({"no", "nope", "nah"})
_YES_TAILS = frozenset({(), ("please",), ("that", "too"), ("that", "one", "too"), ("too",),
                        ("it", "does"), ("press", "it"), ("do", "it"), ("forget", "it")})
_NO_TAILS = frozenset({(), ("thanks",), ("not", "that", "one"), ("it", "doesnt"),
                       ("it", "does", "not"), ("dont",), ("keep", "it")})


def _answer(words: list[str]) -> Answer | None:
    """ "yes", "yes, that too", "no", "no, only the red ones", "the colour matters", "the
    colour doesn't matter" and close variants; None if the words are no answer."""
    head, rest = words[0], tuple(words[1:])
    agree = True if head in _YES else False if head in _NO else None
    tail = rest if agree is not None else tuple(words)
    if agree is not None and tail in (_YES_TAILS if agree else _NO_TAILS):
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
    words = [w for w in words[1:] if w not in ("the", "ones", "one", "buttons", "button")]
    if len(words) == 1 and words[0] in COLORS:
        return ("color", words[0])
    if len(words) == 1 and words[0] in _LOCATION_WORDS:
        return ("location", _LOCATION_WORDS[words[0]])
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


def _answer_words(agree, feature, matters, only) -> str:
    """Canonical words for an answer."""
    words = [] if agree is None else ["yes" if agree else "no"]
    if only is not None:
        value = only[1]
        words.append(f"only the {value} ones" if only[0] == "color" else f"only the {value} one")
    elif feature is not None:
        matter = "matters" if matters else "doesn't matter"
        words.append(f"the {feature_word(feature)} {matter}")
    return ", ".join(words).capitalize()
