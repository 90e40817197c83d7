"""Everyday phrasings rewritten into the grammar's canonical words, before the grammar reads them.

People say "turn on the blue button", "show me buttons-on", "nice!" and "we're done with
buttons-on"; the grammar (:mod:`leo.vocabulary.dialog`) reads "press the blue button", "do
buttons-on", "good" and "buttons-on is done". :func:`canonical` maps the first onto the second
with a fixed table of whole-utterance synonyms, prefixes and suffixes (documented in
docs/dialog.md), so the grammar stays one small deterministic parser and every rewrite is a line
here. :func:`negated` finds "don't ...", which is never an action. Words come in lower case,
apostrophes dropped ("let's" = "lets"), fillers already removed.
"""

from __future__ import annotations

from collections.abc import Sequence

Words = tuple[str, ...]

PRAISE: frozenset[Words] = frozenset(
    tuple(phrase.split()) for phrase in (
        "nice", "nice job", "nice work", "nice one", "perfect", "excellent", "awesome",
        "great work", "good boy", "very nice", "well done", "thats right", "that is right",
        "thats it", "that is it", "thats correct", "that is correct", "thats perfect",
        "perfect thanks", "thank you", "thanks", "bravo", "yes thats right", "yes good",
        "yes perfect", "good one", "that was good", "that was great", "that was perfect",
        "you got it", "you did it", "exactly right",
    )
)
"""Said as a whole, these are "Good!"."""

NOT_QUITE: frozenset[Words] = frozenset(
    tuple(phrase.split()) for phrase in (
        "not yet", "almost", "almost there", "nearly", "nearly there", "not really",
        "thats not right", "that is not right", "thats not it", "that is not it",
        "thats wrong", "that is wrong", "wrong", "not right", "not like that",
        "no thats not right", "no thats wrong", "no not yet", "no thats not it", "not exactly",
        "thats not quite it", "close", "close but not quite", "so close", "keep going",
        "not done yet", "you are not done", "youre not done",
    )
)
"""Said as a whole, these are "Not quite"."""

BEGIN = ("lets learn", "let us learn", "im going to teach you", "i am going to teach you",
         "i will teach you", "ill teach you", "let me teach you", "lets teach you",
         "now you will learn", "you will learn", "we will learn", "were going to learn",
         "we are going to learn", "lets start", "start learning", "learn")
"""Prefixes that begin a task: canonical "lets learn"."""
TASK_INTRO = ("a new task called", "a new task named", "the task called", "the task named",
              "a task called", "a task named", "a new task", "new task", "something called",
              "how to do", "how to")
"""Words between a begin prefix and the task name, dropped ("a new task called X")."""

END_PREFIX = ("were done with", "we are done with", "were finished with",
              "we are finished with", "im done with", "i am done with", "done with",
              "finished with", "thats the end of", "that is the end of", "thats all for",
              "that is all for", "thats it for", "that is it for", "end of", "finish")
"""Prefixes that end the task named after them: canonical "X is done"."""
END_SUFFIX = ("is done", "is finished", "is complete", "is completed", "is over", "is all done",
              "is done now", "is finished now", "done", "finished", "complete")
"""Suffixes after a task name that end it."""

DO_PREFIX = ("do", "show me", "show me how to", "show me how you", "try", "perform",
             "go ahead and do", "lets see", "lets see you do", "you do", "now you do",
             "your turn to do", "run")
"""Prefixes that ask for a task: canonical "do X"."""
DO_SUFFIX = ("again", "once more", "now", "for me", "on your own", "yourself", "by yourself",
             "please")
"""Words after "do X" that do not change it."""

PRESS = ("press", "push", "hit", "tap", "click", "press down", "push down", "turn on",
         "switch on", "turn off", "switch off", "light up", "toggle", "activate")
"""Verbs that press a button: canonical "press"."""
PRESS_PARTICLES = ("on", "off", "up")
"""Particles of a split verb at the end ("turn the red one on"): "turn X on" = "turn on X"."""
SPLIT_VERBS = ("turn", "switch", "light")
LOOK = ("look at", "look to", "look over at", "look toward", "look towards", "see",
        "check", "watch", "check out", "have a look at", "take a look at", "find")
"""Verbs that look at a button: canonical "look at"."""
POINT = ("point at", "point to", "point toward", "point towards", "show me", "where is",
         "wheres", "which one is", "show")
"""Verbs that point at a button: canonical "point at"."""
REFERENT_START = frozenset({"this", "that", "the", "a", "button", "one", "it"})
"""A first word that makes "show me ..." name a button rather than a task."""

LABEL_PREFIX = ("call this button", "call this one", "call this", "call that button",
                "call that one", "call that", "lets call this one", "lets call this",
                "lets call that one", "lets call that", "name this button", "name this one",
                "name this", "name that one", "name that", "this one is called",
                "this one is named", "this is called", "this is named", "this button is called",
                "this ones called", "this ones name is", "this ones", "thats called",
                "that one is called", "that is called", "this is button", "this is")
"""Prefixes that label the pointed-at button: canonical "this is button NAME"."""
NOT_LABELS = frozenset({"done", "finished", "complete", "right", "wrong", "correct", "good",
                        "it", "perfect", "great", "nice"})
"""Words that end "this is ..." as feedback, never as a label ("this is done")."""
LABEL_MIDDLE = ("button", "the button")
"""Words allowed between a label prefix and the name ("call this one button B")."""

NEGATIONS = ("dont", "do not", "never", "please dont", "no dont", "no do not", "stop",
             "dont you", "you shouldnt", "do not ever", "dont ever")
"""Prefixes that negate what follows: never an action."""


def canonical(words: Sequence[str], button_words: frozenset[str]) -> list[str]:
    """The grammar's words for an everyday phrasing (the words unchanged if no rule applies);
    ``button_words`` are the colours and places that make "show me ..." name a button."""
    words = tuple(words)
    if words in PRAISE:
        return ["good"]
    if words in NOT_QUITE:
        return ["not", "quite"]
    rewrites = (_begin, _end, _label, lambda w: _command(w, button_words), _do)
    for rewrite in rewrites:
        found = rewrite(words)
        if found is not None:
            return list(found)
    return list(words)


def negated(words: Sequence[str]) -> list[str] | None:
    """The words after a negation ("don't press the red button" -> "press the red button"),
    or None if the utterance is not one; a bare "no, don't" is an answer, not a negation."""
    words = tuple(words)
    rest = _after(words, NEGATIONS)
    if rest is None or not rest:
        return None
    return list(rest)


def _begin(words: Words) -> Words | None:
    rest = _after(words, BEGIN)
    if rest is None or not rest:
        return None
    intro = _after(rest, TASK_INTRO)
    return ("lets", "learn", *(intro if intro else rest))


def _end(words: Words) -> Words | None:
    rest = _after(words, END_PREFIX)
    if rest is not None and len(rest) == 1:
        return (rest[0], "is", "done")
    for suffix in sorted(END_SUFFIX, key=len, reverse=True):
        tail = tuple(suffix.split())
        head = words[: len(words) - len(tail)]
        if words[len(head):] == tail and head and head[-1] not in ("not", "isnt", "arent"):
            if head[:1] == ("task",) or head[:2] == ("the", "task"):
                head = head[2:] if head[0] == "the" else head[1:]
            if len(head) == 1 and head[0] not in ("it", "that", "this", "we", "i", "you"):
                return (head[0], "is", "done")
    return None


def _label(words: Words) -> Words | None:
    rest = _after(words, LABEL_PREFIX)
    if rest is None:
        return None
    middle = _after(rest, LABEL_MIDDLE)
    if middle is not None and len(middle) == 1:
        rest = middle
    if len(rest) != 1 or rest[0] in NOT_LABELS:
        return None
    return ("this", "is", "button", *rest)


def _command(words: Words, button_words: frozenset[str]) -> Words | None:
    """Press, look and point phrasings; "show me" only before a button ("show me the red one")."""
    for verbs, canonical_verb in ((PRESS, ("press",)), (LOOK, ("look", "at")),
                                  (POINT, ("point", "at"))):
        rest = _after(words, verbs)
        if rest is None or not rest:
            continue
        if verbs is POINT and rest[0] not in REFERENT_START and not button_words & set(rest):
            continue
        return (*canonical_verb, *_it(rest))
    if len(words) > 2 and words[0] in SPLIT_VERBS and words[-1] in PRESS_PARTICLES:
        return ("press", *_it(words[1:-1]))
    return None


def _do(words: Words) -> Words | None:
    rest = _after(words, DO_PREFIX)
    if rest is None or not rest:
        return None
    while len(rest) > 1:
        trimmed = _before(rest, DO_SUFFIX)
        if trimmed is None:
            break
        rest = trimmed
    if rest[:1] == ("it",) and len(rest) == 1:
        return ("do", "it")  # the grammar says why: 'it' cannot be a task name
    return ("do", *rest)


def _it(words: Words) -> Words:
    """ "it" as an object is "this" (the teacher points at it)."""
    return ("this", *words[1:]) if words[:1] == ("it",) else words


def _after(words: Words, prefixes: Sequence[str]) -> Words | None:
    """The words after the longest of the prefixes they start with, or None."""
    for prefix in sorted(prefixes, key=lambda p: len(p.split()), reverse=True):
        head = tuple(prefix.split())
        if words[: len(head)] == head:
            return words[len(head):]
    return None


def _before(words: Words, suffixes: Sequence[str]) -> Words | None:
    """The words before the longest of the suffixes they end with, or None."""
    for suffix in sorted(suffixes, key=lambda p: len(p.split()), reverse=True):
        tail = tuple(suffix.split())
        if len(words) > len(tail) and words[-len(tail):] == tail:
            return words[: -len(tail)]
    return None
