"""How well and how fast Leo hears: sentence accuracy over every phrase family of
docs/dialog.md (in the grammar's own words, and the everyday phrasings said aloud), in several
voices and rates, at several SNRs; and decoding speed.

A phrase is heard right when the recogniser's act equals ``parse`` of the words said (the act
the grammar means; the words may differ, "good job" for "good work" is wrong, "center" for
"middle" is right). A failure is a :class:`RecognitionError` (the hand-to-ear cue: the teacher
repeats); a wrong act is worse, Leo acts on words nobody said. Out-of-grammar phrases measure
the other side: how often nonsense is taken for an act. ``python -m leo.speech.bench --json
FILE`` runs the whole sweep (minutes); ``leo bench`` runs :func:`speed_rows`.
"""

from __future__ import annotations

import argparse
import json
import time
from collections.abc import Iterable, Sequence
from dataclasses import asdict, dataclass

import numpy as np

from leo.speech.audio import Audio
from leo.speech.grammar import Vocabulary
from leo.speech.noise import add_noise
from leo.speech.recognizer import Settings, SpeechRecognizer
from leo.speech.voice import RATES, VOICES, Voice
from leo.vocabulary.dialog import parse

PAD = 0.3
"""Silence (then noise) before and after each utterance, as in a lesson (s)."""
TASKS = ("buttons-on", "red-on", "on-then-off", "zorp-on")
"""The sweep's task names: "zorp" is in no dictionary (espeak-ng's letter-to-sound reads it)."""
LABELS = ("A", "B")
FAMILIES: dict[str, tuple[str, ...]] = {
    "begin a task": ("Let's learn buttons-on", "Let us learn red-on",
                     "Let's learn the task zorp-on"),
    "end a task": ("buttons-on is done", "red-on is finished", "on-then-off is complete",
                   "The task buttons-on is done"),
    "do a task": ("Do buttons-on", "Do the task red-on", "Do zorp-on"),
    "ask": ("Can you buttons-on?", "Can you do red-on?", "Could you press the red button?",
            "Can you look at the blue button?"),
    "good": ("Good!", "Good job", "Good work", "Very good", "Well done", "Great", "Great job"),
    "not quite": ("Not quite", "No, not quite", "That's not quite right", "Not quite yet"),
    "answer yes": ("Yes", "Yeah", "Sure", "Correct", "Yes, that too", "That too", "Yes please",
                   "Yes, it does"),
    "answer no": ("No", "Nope", "No, not that one", "No, it doesn't"),
    "answer only": ("No, only the red ones", "Only the blue buttons", "Just the left one"),
    "answer feature": ("The colour matters", "The color does matter", "Yes, the place matters",
                       "The colour doesn't matter", "No, the place does not matter"),
    "press": ("Press the red button", "Push the green button", "Press this", "Press this button",
              "Press button A", "Press the button on the left", "Press the blue one",
              "Press the red button on the left"),
    "look": ("Look at the blue button", "Look at the one in the middle", "Look at that one"),
    "point": ("Point at the green button", "Point to the right button",
              "Point at the button on the far right"),
    "label": ("This is button A", "That is button B", "This one is called B",
              "This button is named button A"),
    "fillers": ("Okay, press the yellow button", "Now do buttons-on please"),
}
"""Phrases of every family of docs/dialog.md in the grammar's own words, with the session's tasks
and labels."""
EVERYDAY: dict[str, tuple[str, ...]] = {
    "press, everyday verbs": ("Turn on the red button", "Switch on the blue button",
                              "Hit the red button", "Turn the green button on",
                              "Tap the yellow button"),
    "counts": ("Press the first button", "Press the second one", "Press the leftmost button",
               "Press the rightmost one", "Press the last one", "Press the one on the left"),
    "do it again": ("Do it again", "Do that again", "One more time"),
    "look at me": ("Look at me", "Watch me"),
    "no, this one": ("No, this one", "Nope, that one"),
    "begin, called": ("Let's learn a new task called zorp-on",
                      "Let's learn a new task called red-on"),
    "end, done with": ("We're done with buttons-on", "We're done with red-on", "All done"),
    "show me": ("Show me buttons-on", "Show me the red button"),
    "praise": ("Nice", "Perfect", "Nice job", "Excellent"),
    "not yet, almost": ("Not yet", "Almost", "Almost there"),
    "answers, everyday": ("Yeah, sure", "Yes, of course", "No thank you"),
    "call this one": ("Call this one A", "Call it B"),
    "politeness": ("Could you please press the blue button", "Would you press the green button",
                   "Please turn on the red button"),
}
"""Everyday phrasings of docs/dialog.md a person says aloud (its "Everyday phrasings"), which the
speech grammar hears too."""
OUT_OF_GRAMMAR = ("Do it", "What a lovely day", "Turn on the lights", "How are you today",
                  "Pick up the cup", "Let's learn two words", "Look the red button")
"""Things a teacher may say that are no act: each should be a failure, never an act."""
SPEED_GOAL = 3.0
"""Audio seconds decoded per second at least (a lesson heard through sound runs faster than
real time)."""
SNRS: tuple[float | None, ...] = (None, 20.0, 10.0, 5.0)
"""Clean, then 20, 10 and 5 dB."""


@dataclass(frozen=True)
class Outcome:
    """One utterance heard: in which voice and noise, and how it went."""

    family: str
    said: str
    voice: str
    snr_db: float | None
    heard: str
    confidence: float
    result: str
    """"right", "failed" (the hand-to-ear cue) or "wrong" (another act)."""


def sweep(voices: Sequence[Voice], snrs: Sequence[float | None] = SNRS,
          settings: Settings | None = None, seed: int = 0) -> list[Outcome]:
    """Every phrase (and every out-of-grammar phrase) in every voice at every SNR."""
    recognizer = SpeechRecognizer(Vocabulary.of(TASKS, LABELS), settings)
    rng = np.random.default_rng(seed)
    phrases = [(family, text) for families in (FAMILIES, EVERYDAY)
               for family, texts in families.items() for text in texts]
    phrases += [("out of grammar", text) for text in OUT_OF_GRAMMAR]
    outcomes = []
    for voice in voices:
        for family, text in phrases:
            clean = voice.speak(text).padded(PAD, PAD)
            for snr in snrs:
                outcomes.append(_hear(recognizer, family, text, voice, snr,
                                      add_noise(clean, snr, rng)))
    return outcomes


def _hear(recognizer: SpeechRecognizer, family: str, text: str, voice: Voice,
          snr: float | None, audio: Audio) -> Outcome:
    hearing = recognizer.recognise(audio, text)
    if hearing.act is None:
        result = "failed"
    elif family != "out of grammar" and hearing.act == parse(text):
        result = "right"
    else:
        result = "wrong"
    return Outcome(family, text, str(voice), snr, hearing.hypothesis,
                   round(hearing.confidence, 3), result)


def summary(outcomes: Iterable[Outcome]) -> dict:
    """Shares right / failed / wrong per SNR and voice, of the grammar's own words and of the
    everyday phrasings apart (clean), and nonsense accepted per SNR."""
    outcomes = list(outcomes)
    table: dict = {"by_snr": {}, "by_voice": {}, "out_of_grammar_accepted": {}, "clean": {}}
    clean = [o for o in outcomes if o.snr_db is None]
    table["clean"]["grammar's words"] = _shares([o for o in clean if o.family in FAMILIES])
    table["clean"]["everyday"] = _shares([o for o in clean if o.family in EVERYDAY])
    for snr in sorted({o.snr_db for o in outcomes}, key=lambda s: -1 if s is None else -s):
        shown = "clean" if snr is None else f"{snr:g} dB"
        table["by_snr"][shown] = _shares([o for o in outcomes
                                          if o.snr_db == snr and o.family != "out of grammar"])
        nonsense = [o for o in outcomes if o.snr_db == snr and o.family == "out of grammar"]
        table["out_of_grammar_accepted"][shown] = round(
            sum(o.result != "failed" for o in nonsense) / max(1, len(nonsense)), 3)
    for voice in dict.fromkeys(o.voice for o in outcomes):
        table["by_voice"][voice] = _shares([o for o in outcomes if o.voice == voice
                                            and o.snr_db is None
                                            and o.family != "out of grammar"])
    return table


def _shares(outcomes: list[Outcome]) -> dict:
    n = max(1, len(outcomes))
    return {"n": len(outcomes),
            **{kind: round(sum(o.result == kind for o in outcomes) / n, 3)
               for kind in ("right", "failed", "wrong")}}


def speed_rows(utterances: int = 12) -> list[dict]:
    """`leo bench`'s rows: audio seconds decoded per wall second and per CPU second (both
    decoders and the onset), beside the audio's mean duration; goal 3x, so a scripted lesson
    heard through sound stays faster than real time."""
    recognizer = SpeechRecognizer(Vocabulary.of(TASKS, LABELS))
    texts = [text for texts in FAMILIES.values() for text in texts][::4][:utterances]
    clips = [VOICES[0].speak(text).padded(PAD, PAD) for text in texts]
    wall, cpu = [], []
    for clip in clips:
        start, clock = time.perf_counter(), time.process_time()
        recognizer.recognise(clip)
        wall.append(clip.duration / (time.perf_counter() - start))
        cpu.append(clip.duration / max(time.process_time() - clock, 1e-6))
    duration = float(np.mean([clip.duration for clip in clips]))
    rows = []
    for name, speeds in (("speech decoding, audio s / wall s", wall),
                         ("speech decoding, audio s / CPU s", cpu)):
        median, slow = float(np.median(speeds)), float(np.percentile(speeds, 5))
        rows.append({"name": name, "median": median, "p95": slow, "unit": "x",
                     "goal": f"at least {SPEED_GOAL:g}x", "met": median >= SPEED_GOAL,
                     "reference": "the utterance's mean duration (s)",
                     "reference_value": duration, "ratio": None})
    return rows


def main(argv: Sequence[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m leo.speech.bench", description=__doc__)
    parser.add_argument("--json", help="write every outcome and the summary here")
    parser.add_argument("--clean-only", action="store_true", help="no noise, clean speech only")
    args = parser.parse_args(argv)
    voices = [Voice(v.engine, v.name, rate) for v in VOICES for rate in RATES]
    outcomes = sweep(voices, (None,) if args.clean_only else SNRS)
    table = summary(outcomes)
    print(json.dumps(table, indent=1))
    if args.json:
        with open(args.json, "w", encoding="utf-8") as out:
            json.dump({"summary": table, "outcomes": [asdict(o) for o in outcomes]}, out,
                      indent=1)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
