"""The dialog acts: what the teacher's words mean, one frozen value per phrase family.

:func:`leo.vocabulary.dialog.parse` makes them from words, :func:`phrase` gives an act's
canonical words back (``parse(phrase(act)) == act``). A :class:`Referent` names one button as
the teacher does: by colour, label, place, pointing ("this") or count ("the second button",
"the last one"), the count resolved against the table in view when Leo acts.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass

from leo.vocabulary.features import feature_word

ORDINALS = ("first", "second", "third", "fourth", "fifth")
"""The counting words, from Leo's left: ``ordinal`` 1 to 5 ("last" is -1, "second last" -2)."""


def ordinal_word(ordinal: int) -> str:
    """The words for a count from Leo's left (1: "first") or right (-1: "last")."""
    if ordinal > 0:
        return ORDINALS[ordinal - 1]
    return "last" if ordinal == -1 else f"{ORDINALS[-ordinal - 1]} last"


@dataclass(frozen=True)
class Referent:
    """An object as the teacher names it; ``deictic`` ("this", "that") defers to the pointing;
    ``ordinal`` counts the buttons that match the rest from Leo's left (1: "the first", "the
    leftmost") or right (-1: "the last", "the rightmost")."""

    color: str | None = None
    label: str | None = None
    location: str | None = None
    deictic: bool = False
    ordinal: int | None = None

    def matches(self, belief: Mapping[str, str]) -> bool:
        """Whether an object belief has every feature named here (deixis and the count are
        no features: they need the pointing and the whole table)."""
        named = {"color": self.color, "label": self.label, "location": self.location}
        return all(belief.get(key) == value for key, value in named.items() if value is not None)

    def describe(self) -> str:
        """The canonical words for this referent, e.g. "the red button", "button A", "this",
        "the second button"."""
        if self.label is not None and not (self.deictic or self.color or self.location
                                           or self.ordinal):
            return f"button {self.label}"
        count = None if self.ordinal is None else ordinal_word(self.ordinal)
        modifiers = [word for word in (count, self.location, self.color) if word is not None]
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
class Instead:
    """ "No, this one" (pointing), "Not that one, this one", "No, the red one": "Not quite",
    and the object named is the one the robot should have acted on instead of the others."""

    referent: Referent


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


@dataclass(frozen=True)
class DoAgain:
    """ "Do it again": the task Leo last did or was last taught, again (the agent resolves it
    into a :class:`DoTask`, or asks which task when there is none)."""


@dataclass(frozen=True)
class LookAtMe:
    """ "Look at me": Leo's attention to the teacher, its gaze on the teacher's face."""


Request = Press | LookAt | PointAt | DoTask | DoAgain | LookAtMe
"""What "Can you ...?" may ask about."""


@dataclass(frozen=True)
class CanYou:
    """ "Can you X?": answered by doing X, or by a nod or a shake."""

    act: Request


DialogAct = (
    BeginTask | EndTask | DoTask | CanYou | NotQuite | Instead | Good | Press | LookAt | PointAt
    | Label | Answer | Refrain | DoAgain | LookAtMe
)
"""Every dialog act :func:`parse` can return."""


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
        case Instead(referent):
            words = referent.describe()
            return f"No, {'this one' if words == 'this' else words}"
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
        case DoAgain():
            return "Do it again"
        case LookAtMe():
            return "Look at me"
    raise TypeError(f"not a dialog act: {act!r}")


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
