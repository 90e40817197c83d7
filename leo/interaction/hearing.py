"""Hearing through sound: what the agent needs of an ear (``leo.speech.ear.Ear``).

Without an ear the agent reads the teacher's words as typed, behind the seeded coin flip of
``Recognizer``; with one (``--speech asr``) each utterance is heard by it: when speech began
(the ears perk then), how long it took (the act comes at its end), and the act or the failure.
The protocols keep ``leo.interaction`` free of the speech room that implements them.
"""

from collections.abc import Iterable
from typing import Protocol

from leo.vocabulary.dialog import DialogAct, UtteranceError
from leo.vocabulary.utterance import Utterance


class Listened(Protocol):
    """What an ear made of one utterance (``leo.speech.ear.Listening``)."""

    onset: float | None
    """Seconds from the start of the utterance to the detected start of speech (None: none)."""
    duration: float
    """Seconds the utterance took."""
    act: DialogAct | None
    error: UtteranceError | None
    record: dict
    """What was said beside what was heard, for the report."""


class Ear(Protocol):
    """Hearing through sound instead of the words as typed."""

    def listen(self, words: str, time: float, tasks: Iterable[str] = (),
               labels: Iterable[str] = ()) -> Listened:
        """The teacher says ``words`` at sim ``time``; the session knows ``tasks`` and
        ``labels``."""
        ...


class Hearing:
    """The agent's hearing (a base of ``leo.interaction.agent.Agent``): through its ``ear`` when
    it has one, else the words as typed behind its recogniser's coin flip."""

    ear: Ear | None = None
    """Hearing through sound when set (``--speech asr``, :func:`give_ears`)."""
    heard: list[dict]
    """The utterances as the ear heard them since the list was last taken (the report's)."""

    def missed(self, reason: str) -> None:
        """Something was said that Leo's ears could not make out (a person's microphone): the
        hand-to-ear cue, once; the person repeats if they like."""
        self.note(f"did not understand what was said: {reason}")
        self._hand_to_ear()
        self._relax()

    def _listen(self, utterance: Utterance, words: str) -> DialogAct:
        """The teacher says ``words`` (meaning ``utterance``); their act, or an UtteranceError.
        Through an ear, the ears perk at the detected onset and the act comes at the end."""
        if self.ear is None:
            self._teacher_speaks(utterance)
            return self.recognizer.hear(words)
        labels = set(getattr(self._perception, "labels", {}).values())
        listened = self.ear.listen(words, self._body.time, self.learner.tasks, labels)
        self.heard.append(listened.record)
        self._teacher_speaks(utterance, listened.onset, listened.duration)
        self.note(f"heard {listened.record['heard']!r}")
        if listened.act is None:
            raise listened.error
        return listened.act


def give_ears(agent: Hearing, ear: Ear, video=None) -> None:
    """Let an agent hear through ``ear``; its clips go into the video's soundtrack, if any."""
    agent.ear, agent.heard = ear, []
    if video is not None:
        ear.listeners.append(video.add_sound)
