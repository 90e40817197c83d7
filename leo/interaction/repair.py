"""Repair, not repetition: the phrases Leo understands that lie nearest to words it did not.

When a person (not a scripted teacher) says something Leo cannot parse, Leo gives one
hand-to-ear and hands the turn back with up to three nearest phrases it does understand ("did
you mean 'Press the blue button'?"). The candidates are built from the grammar
(:func:`leo.vocabulary.dialog.phrase` of acts) with this session's words: the buttons' colours,
places and labels in front of Leo, the tasks it knows or is being taught, and the answers a
question Leo waits on takes. They are ranked by difflib's similarity to the words said, so the
same words in the same session give the same suggestions.
"""

from __future__ import annotations

import difflib
from collections.abc import Iterable, Mapping

from learning.learners.protocol import Learner
from leo.vocabulary.dialog import (
    Answer,
    BeginTask,
    CanYou,
    DoTask,
    EndTask,
    Good,
    Instead,
    Label,
    LookAt,
    NotQuite,
    PointAt,
    Press,
    Referent,
    phrase,
)

MOST = 3
"""The most suggestions given."""
CUTOFF = 0.3
"""The least similarity (0..1, see :func:`nearest`) of a suggestion to the words said."""
WORD_CUTOFF = 0.7
"""The least difflib ratio at which a word said is taken for a word of the phrases."""


def candidates(beliefs: Mapping[str, Mapping[str, str]], tasks: Iterable[str],
               asking: bool = False) -> list[str]:
    """Every phrase Leo would understand here, in the grammar's words: commands on each button
    by colour, place and label, and on "this"; each task begun, ended, done and asked for;
    feedback; and, while Leo waits on a question, the answers."""
    referents = [Referent(deictic=True)]
    for belief in beliefs.values():
        referents += [Referent(color=belief.get("color")),
                      Referent(location=belief.get("location"))]
        if belief.get("label"):
            referents.append(Referent(label=belief["label"]))
    acts: list = [Good(), NotQuite(), Instead(Referent(deictic=True)),
                  Label("A", Referent(deictic=True))]
    for referent in dict.fromkeys(r for r in referents if r != Referent()):
        acts += [Press(referent), LookAt(referent), PointAt(referent)]
    for task in sorted(set(tasks)):
        acts += [BeginTask(task), EndTask(task), DoTask(task), CanYou(DoTask(task))]
    if asking:
        acts += [Answer(agree=True), Answer(agree=False)]
        colors = sorted({b["color"] for b in beliefs.values() if b.get("color")})
        acts += [Answer(agree=False, only=("color", color)) for color in colors]
    return list(dict.fromkeys(phrase(act) for act in acts))


def nearest_phrases(text: str, beliefs: Mapping[str, Mapping[str, str]], learner: Learner,
                    asking: bool = False) -> list[str]:
    """The nearest phrases to ``text`` among :func:`candidates` of this table and the tasks
    the learner knows or is being taught."""
    tasks = [*learner.tasks, *([learner.teaching] if learner.teaching else [])]
    return nearest(text, candidates(beliefs, tasks, asking))


def nearest(text: str, phrases: Iterable[str]) -> list[str]:
    """Up to ``MOST`` of the phrases nearest to ``text``, best first; ties keep the phrases'
    order. The score is the mean of two difflib ratios: of the letters, and of the words once
    each word said is replaced by the nearest word of the phrases ("blu" -> "blue")."""
    phrases = list(phrases)
    vocabulary = sorted({word for p in phrases for word in _words(p)})
    said = " ".join(_words(text))
    fixed = [(difflib.get_close_matches(word, vocabulary, n=1, cutoff=WORD_CUTOFF) or [word])[0]
             for word in _words(text)]
    scored = []
    for order, candidate in enumerate(phrases):
        letters = difflib.SequenceMatcher(None, said, " ".join(_words(candidate))).ratio()
        words = difflib.SequenceMatcher(None, fixed, _words(candidate)).ratio()
        score = (letters + words) / 2
        if score >= CUTOFF:
            scored.append((-score, order, candidate))
    return [candidate for _, _, candidate in sorted(scored)[:MOST]]


def _words(text: str) -> list[str]:
    return [word.strip(".,!?'\"") for word in text.lower().split() if word.strip(".,!?'\"")]


def repair_line(text: str, suggestions: list[str]) -> str:
    """What Leo says after the hand-to-ear: the words it missed and what it would understand."""
    if not suggestions:
        return (f"I didn't understand {text!r}. Try 'Press the red button', "
                "\"Let's learn TASK\" or 'Do TASK'.")
    quoted = [f"'{s}'" for s in suggestions]
    options = quoted[0] if len(quoted) == 1 else ", ".join(quoted[:-1]) + " or " + quoted[-1]
    return f"I didn't understand {text!r}. Did you mean {options}?"
