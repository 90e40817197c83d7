"""The JSGF grammar of what Leo can hear, generated from the dialog grammar and the session.

The phrase families of docs/dialog.md (the ones :func:`leo.vocabulary.dialog.parse` reads) are
written out as JSGF rules over the session's words: its task names, the scene's colours, the
place words and the labels (letters A to H and any learned ones). A task or label learned later
makes a new grammar (:class:`Vocabulary` is its key). The grammar is tight on purpose: every
sentence it accepts parses to the act its words mean. (Out-of-grammar speech is rejected by the
recogniser's confidence, :mod:`leo.speech.recognizer`: a garbage loop of phones inside the
grammar was measured twelve times slower to decode.)
"""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass

from leo.vocabulary.dialog import COLORS, TASK_NAME

LETTERS = tuple("ABCDEFGH")
"""Labels the grammar always knows ("button A" to "button H"), beside the learned ones."""
PLACES = ("far left", "left", "middle", "center", "centre", "right", "far right")
COUNTS = ("first", "second", "third", "last", "second last", "leftmost", "rightmost")
"""Counting words of a spoken button ("the second one", "the last red button")."""


@dataclass(frozen=True)
class Vocabulary:
    """The session's words a grammar is made for; equal vocabularies give the same grammar."""

    tasks: frozenset[str] = frozenset()
    labels: frozenset[str] = frozenset()

    @classmethod
    def of(cls, tasks: Iterable[str] = (), labels: Iterable[str] = ()) -> Vocabulary:
        """A vocabulary of task names (lower case) and labels (upper case, single words)."""
        names = {task.lower() for task in tasks}
        bad = sorted(name for name in names if not TASK_NAME.fullmatch(name))
        if bad:
            raise ValueError(f"not task names: {', '.join(bad)}")
        return cls(frozenset(names), frozenset(label.upper() for label in labels))

    def with_task(self, task: str) -> Vocabulary:
        return Vocabulary.of(self.tasks | {task}, self.labels)

    def with_label(self, label: str) -> Vocabulary:
        return Vocabulary.of(self.tasks, self.labels | {label})

    def words(self) -> set[str]:
        """Every word of the grammar made from this vocabulary (dictionary entries needed)."""
        return {word for line in _rules(self).values() for word in _tokens(line)}


def jsgf(vocabulary: Vocabulary) -> str:
    """The grammar's JSGF text; its public rule is ``<utterance>``."""
    lines = ["#JSGF V1.0;", "grammar leo;", "public <utterance> = <said>;"]
    lines += [f"<{name}> = {body};" for name, body in _rules(vocabulary).items()]
    return "\n".join(lines) + "\n"


def _alternatives(words: Iterable[str]) -> str:
    return " | ".join(sorted(words))


def _rules(vocabulary: Vocabulary) -> dict[str, str]:
    tasks = sorted(vocabulary.tasks) or ["task"]  # "task" is no task name: it never parses
    labels = sorted({*LETTERS, *vocabulary.labels})
    return {
        "said": "[<lead>] <act> [<trail>]",
        "lead": "ok | okay | now | so | and | then | please | leo",
        "trail": "please | now | leo",
        "act": "<begin> | <end> | <done> | <do> | <again> | <can> | <good> | <notquite> "
               "| <instead> | <command> | <attend> | <label> | <answer>",
        "task": _alternatives(tasks),
        "named": "[the task] <task>",
        "begin": "(let's | let us) learn (<named> | a new task called <task>)",
        "end": "<named> is (done | finished | complete) | we're done with <task>",
        "done": "all done",
        "do": "do <named> | show me <task>",
        "again": "do (it | that) again | one more time | once more",
        "can": "(can | could | would) you [please] (<task> | <do> | <command>)",
        "good": "(good | nice) [job | work] | very good | well done | great [job] | perfect "
                "| excellent",
        "notquite": "[no | that's] not (quite [right | yet | it] | yet) | almost [there]",
        "instead": "(no | nope | not that one | no not that one) <object>",
        "command": "<press> <object> | (turn | switch) <object> (on | off) "
                   "| (look | point) (at | to) <object> | show me <object>",
        "press": "press | push | hit | tap | touch | (turn | switch) (on | off)",
        "attend": "look at me | watch me",
        "object": "(this | that) [button | one] [<where>] "
                  "| [the] <colour> [button | one] [<where>] "
                  "| [the] <place> <colour> [button | one] "
                  "| [the] <place> (button | one) "
                  "| [the] <count> [<colour>] (button | one) "
                  "| [the] button <name> "
                  "| [the] (button | one) <where>",
        "where": "(on | in | at) the <place> [side | end]",
        "place": _alternatives(PLACES),
        "count": _alternatives(COUNTS),
        "colour": _alternatives(COLORS),
        "name": _alternatives(label.lower() for label in labels),
        "label": "(this | that) [button | one] is [called | named] [button] <name> "
                 "| call (this [button | one] | it) <name>",
        "answer": "<yes> [<yestail>] | <no> [<notail>] | [<yes> | <no>] <only> "
                  "| [<yes> | <no>] <matters> | that too",
        "yes": "yes | yeah | yep | yup | sure | correct | exactly",
        "yestail": "please | that too | that one too | too | it does | press it | do it "
                   "| forget it | sure | of course",
        "no": "no | nope | nah",
        "notail": "thanks | thank you | not that one | it doesn't | it does not | don't "
                  "| keep it",
        "only": "(only | just) the (<colour> | <place>) (ones | one | buttons | button)",
        "matters": "the <feature> (matters | does matter | is important | doesn't matter "
                   "| does not matter | is not important | isn't important)",
        "feature": "colour | color | place | location | position | side | label | name",
    }


def _tokens(body: str) -> Iterable[str]:
    for token in body.replace("(", " ").replace(")", " ").replace("[", " ").replace("]", " ")\
            .replace("|", " ").split():
        if not token.startswith("<"):
            yield token
