"""Everyday phrasings rewritten into the grammar's canonical words, before the grammar reads them.

People say "turn on the blue button", "show me buttons-on", "nice!" and "we're done with
buttons-on"; the grammar (:mod:`leo.vocabulary.dialog`) reads "press the blue button", "do
buttons-on", "good" and "buttons-on is done". :func:`canonical` maps the first onto the second
with fixed tables of synonyms, lead-ins, prefixes and suffixes (documented in docs/dialog.md), so
the grammar stays one small deterministic parser and every rewrite is a line here.
:func:`negated` finds "don't ...", which is never an action. Words come in lower case,
apostrophes dropped ("let's" = "lets"), fillers already removed.
"""

from __future__ import annotations

import itertools
from collections.abc import Sequence

Words = tuple[str, ...]


def _phrases(*phrases: str) -> frozenset[Words]:
    return frozenset(tuple(phrase.split()) for phrase in phrases)


PRAISE_WORDS = frozenset({
    "good", "great", "nice", "perfect", "excellent", "awesome", "wonderful", "fantastic",
    "brilliant", "super", "amazing", "bravo", "terrific", "superb", "outstanding", "cool",
    "yay", "hooray", "splendid", "lovely", "beautiful", "marvellous", "marvelous", "sweet",
})
"""Words that make an utterance of praise words "Good!" ("wonderful", "nice job, Leo")."""
PRAISE_FILLERS = frozenset({
    "yes", "yeah", "yep", "oh", "wow", "very", "really", "so", "that", "thats", "was", "is",
    "a", "job", "work", "one", "thanks", "thank", "you", "it", "just", "boy", "girl", "going",
    "stuff", "all", "right", "done", "well", "now", "indeed", "totally", "absolutely",
    "exactly", "correct",
})
"""Words praise may carry besides its praise words ("yes, very good work")."""
PRAISE_PAIRS = (("well", "done"), ("thats", "right"), ("thats", "it"), ("exactly", "right"),
                ("thats", "correct"))
"""Word pairs that are praise among praise fillers ("well done, that's right")."""
PRAISE: frozenset[Words] = _phrases(
    "well done", "thats right", "that is right", "thats it", "that is it", "thats correct",
    "that is correct", "thank you", "thanks", "you got it", "you did it", "exactly right",
    "way to go", "there you go", "there you are", "yes thats right", "yes thats it",
    "thats the one", "good job", "you did well", "well played", "correct well done",
)
"""Other phrases that are "Good!" as a whole."""

NOT_QUITE_WORDS = frozenset({"almost", "nearly", "close", "wrong"})
"""Words that make an utterance of not-quite words "Not quite" ("almost, but not quite")."""
NOT_QUITE_TAILS = frozenset({"quite", "yet", "right", "it", "exactly", "done", "finished",
                             "good", "correct"})
"""After "not", these make it "Not quite" ("not yet", "that's not right")."""
NOT_QUITE_FILLERS = frozenset({
    "but", "not", "quite", "yet", "there", "so", "no", "nope", "nah", "oh", "thats", "that",
    "is", "it", "right", "very", "button", "one", "the", "done", "still", "exactly", "really",
    "hmm", "sorry", "you", "are", "youre", "finished", "close", "almost", "nearly", "wrong",
    "a", "bit", "little", "pretty", "keep", "going", "good", "correct",
})
"""Words a not-quite may carry besides its own."""
NOT_QUITE: frozenset[Words] = _phrases(
    "keep going", "not like that", "not there yet", "not that one", "not this one",
    "not that button", "not this button", "no not this one", "thats the wrong one",
    "that is the wrong one", "the wrong one", "wrong one", "not the right one",
    "thats not the one", "that is not the one", "not the one",
)
"""Other phrases that are "Not quite" as a whole: "not that one" corrects a press."""
"""Other phrases that are "Not quite" as a whole."""

LEAD_IN = frozenset({
    "i", "im", "am", "id", "ill", "will", "would", "like", "want", "going", "gonna", "to",
    "we", "were", "are", "well", "lets", "let", "us", "me", "you", "youre", "youll", "now",
    "today", "time", "its", "next", "first", "then", "so", "ok", "try",
    "and", "is", "it", "your", "turn", "go", "ahead", "see", "how", "a",
})
"""Words that may come before the verb of a task phrase ("I'd like to teach you X", "it's
time to learn X", "now it's your turn to do X")."""
BEGIN_VERBS = _phrases("learn", "teach you", "show you", "start", "new task", "next task",
                       "a new task", "start learn", "start to learn", "begin", "begin learn",
                       "begin to learn", "start teach you", "begin teach you")
"""A task lesson's verbs after a lead-in: canonical "lets learn"."""
TASK_INTRO = (
    "a new task called", "a new task named", "the task called", "the task named",
    "a task called", "a task named", "a new task", "new task", "something called",
    "something new called", "something named", "a new one called", "one called",
    "a thing called", "something new", "the new task", "how to do", "how to", "the task",
    "task", "about", "with", "with the task", "on", "a new task called how to",
    "a task called how to",
)
"""Words between a lesson's verb and the task name, dropped ("a new task called X")."""
BEGIN_SUFFIX = ("today", "now", "next", "then", "together", "with me", "first")
"""Words after a lesson's task name that do not change it ("let's learn X today")."""

END_PREFIX = (
    "were done with", "we are done with", "were finished with", "we are finished with",
    "im done with", "i am done with", "done with", "finished with", "all done with",
    "thats the end of", "that is the end of", "thats all for", "that is all for",
    "thats it for", "that is it for", "end of", "finish", "you learned", "youve learned",
    "now you know", "you know", "thats how you do", "that is how you do", "thats how to do",
)
"""Prefixes that end the task named after them: canonical "X is done" ("that is X" stays a
label: "That is A")."""
END_SUFFIX = ("is done", "is finished", "is complete", "is completed", "is over", "is all done",
              "all done", "all finished",
              "is done now", "is finished now", "done", "finished", "complete", "is learned")
"""Suffixes after a task name that end it."""
END_BARE = _phrases("done", "all done", "finished", "were done", "we are done", "im done",
                    "i am done", "that is all", "thats all", "were finished", "we are finished",
                    "im finished", "done now", "ok done", "and done", "the end", "lesson over",
                    "thats the end", "end of lesson", "that was it")
"""Said as a whole, these end the lesson being taught: canonical "done"."""
END_LEAD_IN = ("ok", "okay", "and", "so", "now", "all right", "alright", "right", "good",
               "great", "thats", "that", "it", "is", "then", "well", "there", "thats it")
"""Words that may come before "X is done" or "done with X" ("that's it, buttons-on is done";
"all" is not one: "all on is done" ends all-on)."""
NOT_TASKS = frozenset({"it", "that", "this", "we", "i", "you", "me", "all", "right", "good"})
"""Words that are never the task of "X is done" here ("that's done" is not a task ending)."""
TASK_STOP = frozenset({
    "i", "im", "we", "were", "you", "youre", "it", "its", "this", "that", "thats", "me", "my",
    "your", "and", "or", "not", "dont", "no", "yes", "again", "one", "ones", "is", "are",
    "was", "think", "lesson", "done", "to",
})
"""Words no task name said in several words may hold ("it", "and": "press it and ...")."""
LESSON = _phrases("youre", "you are", "were", "we are", "im", "i am", "the task", "this task",
                  "the lesson", "this lesson", "lesson", "the demonstration", "our lesson",
                  "todays lesson", "the task is", "the lesson is")
"""Said before "is done" or after "done with", these end the lesson being taught: "Done"."""

DO_VERBS = _phrases("do", "show me", "show me how to", "show me how to do", "show me how you do",
                    "try", "perform", "run", "see you do", "you do", "do it", "your turn",
                    "your turn to do", "see")
"""A task request's verbs after a lead-in: canonical "do"."""
DO_SUFFIX = ("again", "once more", "now", "for me", "on your own", "yourself", "by yourself",
             "one more time", "again for me", "today", "then", "next", "please")
"""Words after "do X" that do not change it."""

PRESS = ("press", "push", "hit", "tap", "click", "press down", "push down", "turn on",
         "switch on", "turn off", "switch off", "light up", "toggle", "activate", "touch",
         "press on", "push on", "click on", "tap on")
"""Verbs that press a button: canonical "press"."""
PRESS_PARTICLES = ("on", "off", "up")
"""Particles of a split verb at the end ("turn the red one on"): "turn X on" = "turn on X"."""
SPLIT_VERBS = ("turn", "switch", "light")
LOOK = ("look at", "look to", "look over at", "look toward", "look towards", "check",
        "watch", "check out", "have a look at", "take a look at", "find")
"""Verbs that look at a button: canonical "look at"."""
POINT = ("point at", "point to", "point toward", "point towards", "show me", "where is",
         "wheres", "which one is", "which is", "show")
"""Verbs that point at a button: canonical "point at"."""
COMMAND_SUFFIX = ("again", "too", "as well", "for me", "now", "also", "once more", "next",
                  "first", "then", "down", "in")
"""Words after a command's object that do not change it ("press the red button too")."""
COMMAND_LEAD_IN = frozenset({"go", "ahead", "and", "i", "want", "you", "to", "id", "would",
                             "like", "just", "now", "then", "next", "try", "lets", "should",
                             "need", "first"})
"""Words that may come before a command's verb ("go ahead and press", "I want you to hit")."""
REFERENT_START = frozenset({"this", "that", "the", "a", "button", "one", "it"})
"""A first word that makes "show me ..." name a button rather than a task."""

LABEL_PREFIX = (
    "call this button", "call this one", "call this", "call that button", "call that one",
    "call that", "call it", "lets call this one", "lets call this", "lets call that one",
    "lets call that", "lets call it", "lets name this one", "lets name this",
    "lets name it", "name this button", "name this one", "name this",
    "name that one", "name that", "name it", "this one is called", "this one is named",
    "this is called", "this is named", "this button is called", "this ones called",
    "this ones name is", "this ones", "thats called", "that one is called", "that is called",
    "its called", "it is called", "this is button", "this is",
)
"""Prefixes that label the pointed-at button: canonical "this is button NAME"."""
NOT_LABELS = frozenset({"done", "finished", "complete", "right", "wrong", "correct", "good",
                        "it", "perfect", "great", "nice"})
"""Words that end "this is ..." as feedback, never as a label ("this is done")."""
LABEL_MIDDLE = ("button", "the button")
"""Words allowed between a label prefix and the name ("call this one button B")."""

GERUNDS = {"pressing": "press", "pushing": "push", "hitting": "hit", "tapping": "tap",
           "touching": "touch", "clicking": "click", "turning": "turn", "switching": "switch",
           "looking": "look", "pointing": "point", "doing": "do", "showing": "show",
           "learning": "learn", "teaching": "teach"}
"""Verbs said as "-ing" ("try pressing", "would you mind turning on ..."): the verb."""
POLITE_ASK = ("would you", "will you", "would you mind", "could you maybe", "can you maybe",
              "would you be able to", "could you be able to", "are you able to",
              "do you think you could", "do you think you can", "i wonder if you could",
              "can you go ahead and", "could you go ahead and", "can you try to",
              "could you try to", "can you try", "could you try", "would you like to")
"""Requests put as a question: canonical "can you" ("would you press ...?")."""
AGAIN = _phrases(
    "do it again", "do that again", "do this again", "again", "once more", "one more time",
    "do it once more", "do it one more time", "do that once more", "do that one more time",
    "repeat", "repeat that", "repeat it", "same again", "do the same", "do the same again",
    "do the same thing", "do the same thing again", "do it over", "go again", "again for me",
    "do it again for me", "show me again", "show me that again", "show me once more",
    "see that again", "see it again", "let me see that again", "let me see it again",
    "show me one more time", "do that one again", "do the last one again", "same thing again",
    "do that for me again", "do it all again", "let me see you do it again",
)
"""After lead-in words, these are "Do it again": the task Leo last did or was taught."""
ATTEND = _phrases(
    "look at me", "eyes on me", "eyes here", "eyes up here", "look this way", "look up",
    "watch me", "pay attention", "pay attention to me", "attention please", "look at my face",
    "look me in the eye", "look me in the eyes", "face me", "turn to me", "look over at me",
    "look towards me", "look toward me", "can you see me", "over here look at me",
)
"""After lead-in words, these are "Look at me": Leo turns its gaze to the teacher's face."""

NEGATIONS = ("dont", "do not", "never", "no dont", "no do not", "dont you", "you shouldnt",
             "do not ever", "dont ever", "stop", "no stop")
"""Prefixes that negate what follows: never an action."""
HALT = _phrases("stop", "stop it", "wait", "hold on", "no stop", "stop that", "dont do that",
                "dont", "never mind", "nevermind")
"""Said as a whole, these are a negation of whatever Leo would do ("Don't do that")."""


def canonical(words: Sequence[str], button_words: frozenset[str]) -> list[str]:
    """The grammar's words for an everyday phrasing (the words unchanged if no rule applies);
    ``button_words`` are the colours and places that make "show me ..." name a button."""
    words = tuple(GERUNDS.get(word, word) for word in words)
    polite = _after(words, POLITE_ASK)
    if polite:
        return ["can", "you", *polite]
    for phrases, meant in ((AGAIN, ("do", "it", "again")), (ATTEND, ("look", "at", "me"))):
        if _lead_in_then(words, phrases):
            return list(meant)
    if _is_praise(words):
        return ["good"]
    if _is_not_quite(words):
        return ["not", "quite"]
    if words in END_BARE:
        return ["done"]
    rewrites = (_end, _begin, _label, lambda w: _command(w, button_words), _do)
    for rewrite in rewrites:
        found = rewrite(words)
        if found is not None:
            return list(found)
    return list(words)


def negated(words: Sequence[str]) -> list[str] | None:
    """The words after a negation ("don't press the red button" -> "press the red button"),
    ``do that`` for a bare "stop", or None if the utterance is no negation; a bare "no, don't"
    is an answer, not a negation."""
    words = tuple(words)
    if words in HALT:
        return ["do", "that"]
    rest = _after(words, NEGATIONS)
    if not rest:
        return None
    return list(rest)


def _is_praise(words: Words) -> bool:
    if words in PRAISE:
        return True
    pairs = set(itertools.pairwise(words))
    return ((bool(PRAISE_WORDS & set(words)) or any(p in pairs for p in PRAISE_PAIRS))
            and all(w in PRAISE_WORDS or w in PRAISE_FILLERS for w in words))


def _is_not_quite(words: Words) -> bool:
    if words in NOT_QUITE:
        return True
    if not all(w in NOT_QUITE_WORDS or w in NOT_QUITE_FILLERS for w in words):
        return False
    nots = [i for i, w in enumerate(words) if w == "not"]
    return (bool(NOT_QUITE_WORDS & set(words))
            or any(words[i + 1:i + 2] and words[i + 1] in NOT_QUITE_TAILS for i in nots))


def _begin(words: Words) -> Words | None:
    rest = _after_lead_in(words, BEGIN_VERBS)
    if not rest:
        return None
    intro = _after(rest, TASK_INTRO)
    return ("lets", "learn", *_trimmed(intro if intro else rest, BEGIN_SUFFIX))


def _end(words: Words) -> Words | None:
    for said in (words, _without_end_lead_in(words)):
        rest = _after(said, END_PREFIX)
        if rest in LESSON:
            return ("done",)
        if rest is not None and _could_name(rest):
            return (*rest, "is", "done")
    for suffix in sorted(END_SUFFIX, key=lambda s: len(s.split()), reverse=True):
        tail = tuple(suffix.split())
        head = words[: len(words) - len(tail)]
        if not head or words[len(head):] != tail:
            continue
        head = _without_end_lead_in(head)
        if head in LESSON:
            return ("done",)
        if head[:2] == ("the", "task"):
            head = head[2:]
        elif head[:1] == ("task",):
            head = head[1:]
        if _could_name(head):
            return (*head, "is", "done")
    return None


def _without_end_lead_in(words: Words) -> Words:
    while len(words) > 1 and (rest := _after(words, END_LEAD_IN)):
        words = rest
    return words


def _could_name(words: Words) -> bool:
    """Whether the words may name a task: a word not in :data:`NOT_TASKS`, or up to five
    without a word of :data:`TASK_STOP` (the grammar checks the name itself)."""
    if len(words) == 1:
        return words[0] not in NOT_TASKS
    return 1 < len(words) <= 5 and not TASK_STOP & set(words)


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
    """Press, look and point phrasings, after lead-in words ("go ahead and press ...", "I want
    you to press ..."); "show me" only before a button ("show me the red one")."""
    start = 0
    while start < len(words) - 1 and words[start] in COMMAND_LEAD_IN:
        start += 1
    if start and words[start - 1] == "you" and words[start] in ("can", "could", "may"):
        start += 1  # "you can press the red one now"
    words = words[start:]
    for verbs, canonical_verb in ((PRESS, ("press",)), (LOOK, ("look", "at")),
                                  (POINT, ("point", "at"))):
        rest = _after(words, verbs)
        if not rest:
            continue
        if verbs is POINT and rest[0] not in REFERENT_START and not button_words & set(rest):
            continue
        return (*canonical_verb, *_object(rest))
    if len(words) > 2 and words[0] in SPLIT_VERBS and words[-1] in PRESS_PARTICLES:
        return ("press", *_object(words[1:-1]))
    if len(words) > 3 and words[0] == "give" and words[-2:-1] == ("a",) and words[-1] in PRESS:
        return ("press", *_object(words[1:-2]))  # "give the red button a push"
    return None


def _do(words: Words) -> Words | None:
    rest = _after_lead_in(words, DO_VERBS)
    if not rest:
        return None
    if rest[0] == "do" and len(rest) > 1:  # "your turn, do X"
        rest = rest[1:]
    return ("do", *_trimmed(rest, DO_SUFFIX))


def _trimmed(words: Words, suffixes: Sequence[str]) -> Words:
    """The words without any of ``suffixes`` at their end, keeping one word at least."""
    while len(words) > 1:
        trimmed = _before(words, suffixes)
        if trimmed is None:
            break
        words = trimmed
    return words


def _object(words: Words) -> Words:
    """A command's object: "it" is "this" (the teacher points at it); "too", "again" dropped,
    and a button ruled out after it ("the green one, not the red one")."""
    for cut in ("not", "instead"):
        if cut in words[1:]:
            words = words[: words.index(cut, 1)]
            words = words[:-1] if words[-1:] in (("but",), ("and",)) else words
    while len(words) > 1:
        trimmed = _before(words, COMMAND_SUFFIX)
        if trimmed is None:
            break
        words = trimmed
    return ("this", *words[1:]) if words[:1] == ("it",) else words


def _lead_in_then(words: Words, phrases: frozenset[Words]) -> bool:
    """Whether the words are one of ``phrases`` after lead-in words only ("now do it again")."""
    for start in range(len(words)):
        if words[start:] in phrases:
            return True
        if words[start] not in LEAD_IN:
            return False
    return False


def _after_lead_in(words: Words, verbs: frozenset[Words]) -> Words | None:
    """The words after the first of ``verbs`` that only lead-in words come before, or None."""
    for start in range(len(words)):
        for verb in sorted(verbs, key=len, reverse=True):
            if words[start:start + len(verb)] == verb:
                return words[start + len(verb):]
        if words[start] not in LEAD_IN:
            return None
    return None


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
