"""Leo's ear for scripted lessons: the teacher's words synthesised, noised and recognised.

:class:`Ear` is what the agent listens through with ``--speech asr``: each utterance is spoken
in the session's seeded voice (:func:`leo.speech.voice.voice_for`), framed by :data:`LEAD` and
:data:`TAIL` seconds of room, noised at the scenario's SNR and decoded with the grammar of the
session's tasks and labels (regenerated when a new one is learned). The result says when speech
began (the ear perk), how long the utterance took (the act comes at its end), what was heard
beside what was said, and the act or the failure. Every clip goes to the ear's listeners with its
sim time (the video's soundtrack). Words said again right after they were not understood are
said more slowly, as a person repeats to a listener who did not catch them.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable
from dataclasses import dataclass, replace

import numpy as np

from leo.scenarios.scenario import Scenario
from leo.speech.audio import Audio
from leo.speech.grammar import Vocabulary
from leo.speech.noise import add_noise
from leo.speech.recognizer import SpeechRecognizer
from leo.speech.voice import Voice, voice_for
from leo.vocabulary.dialog import (
    BeginTask,
    CanYou,
    DialogAct,
    DoTask,
    EndTask,
    ParseError,
    UtteranceError,
    parse,
)

LEAD = 0.25
"""Room before the words start (s): the onset is found inside the clip, not at its start."""
TAIL = 0.25
"""Room after the words end, before the recogniser closes the utterance (s)."""
SLOWER = 0.15
"""A teacher who repeats words Leo did not understand says them this much slower each time."""


@dataclass(frozen=True)
class Listening:
    """One utterance as Leo's ear took it."""

    onset: float | None
    """Seconds from the start of the utterance to the detected start of speech."""
    duration: float
    """Seconds the utterance took (the act is understood at its end)."""
    heard: str
    act: DialogAct | None
    error: UtteranceError | None
    record: dict
    """The report's entry: what was said, what was heard, when, how sure."""


class Ear:
    """The scripted teacher's voice through noise into the recogniser.

    Args:
        seed: Picks the voice and seeds the noise.
        snr_db: Signal-to-noise ratio of the room (None: no noise).
        tasks: Task names the grammar knows from the start (the lesson's, the learner's).
        voice: A voice to use instead of the seeded one.
    """

    def __init__(self, seed: int = 0, snr_db: float | None = None, tasks: Iterable[str] = (),
                 voice: Voice | None = None) -> None:
        self.voice = voice or voice_for(seed)
        self.snr_db = snr_db
        self.recognizer = SpeechRecognizer(Vocabulary.of(tasks))
        self.listeners: list[Callable[[Audio, float], None]] = []
        self._rng = np.random.default_rng(seed)
        self._last = ""
        self._missed = False
        self._repeats = 0

    def listen(self, words: str, time: float, tasks: Iterable[str] = (),
               labels: Iterable[str] = ()) -> Listening:
        """The teacher says ``words`` at sim ``time``; ``tasks`` and ``labels`` are what the
        session knows now (a new one regenerates the grammar)."""
        vocabulary = self.recognizer.vocabulary
        grown = Vocabulary.of(vocabulary.tasks | set(tasks), vocabulary.labels | set(labels))
        self.recognizer.use(grown)
        again = words == self._last and self._missed
        self._repeats = self._repeats + 1 if again else 0
        self._last = words
        voice = replace(self.voice, rate=self.voice.rate / (1 + SLOWER * self._repeats))
        clean = voice.speak(words).padded(LEAD, TAIL)
        audio = add_noise(clean, self.snr_db, self._rng)
        for listener in self.listeners:
            listener(audio, time)
        hearing = self.recognizer.recognise(audio, words)
        self._missed = hearing.act is None
        record = {"time": round(time, 3), "said": words, "heard": hearing.hypothesis,
                  "confidence": round(hearing.confidence, 3),
                  "onset_s": None if hearing.onset is None else round(hearing.onset, 3),
                  "duration_s": round(audio.duration, 3), "understood": hearing.act is not None}
        return Listening(hearing.onset, audio.duration, hearing.hypothesis, hearing.act,
                         hearing.error, record)


def lesson_tasks(scenario: Scenario) -> set[str]:
    """Every task name a lesson's words or goals use (the grammar's tasks for it)."""
    names = set(scenario.goals)
    for trial in scenario.trials:
        if trial.task is not None:
            names.add(trial.task)
        for utterance in trial.say:
            try:
                act = parse(utterance.text)
            except ParseError:
                continue
            act = act.act if isinstance(act, CanYou) else act
            if isinstance(act, BeginTask | EndTask | DoTask):
                names.add(act.task)
    return names
