"""The teacher's voice: text synthesised by Festival or espeak-ng (Debian packages, offline).

A :class:`Voice` is an engine, one of its voices and a speaking rate; :func:`voice_for` picks one
from a seed so that a scripted teacher keeps one voice through a session and different seeds
hear different teachers. Synthesis runs the engine's command-line program (``text2wave`` or
``espeak-ng``) and reads the WAV it writes; the same words in the same voice are synthesised once.
"""

from __future__ import annotations

import functools
import random
import shutil
import subprocess
import tempfile
from dataclasses import dataclass
from pathlib import Path

from leo.errors import LeoError
from leo.speech.audio import Audio, parse_wav

ESPEAK_WPM = 165
"""espeak-ng's words per minute at rate 1."""
RATES = (1.0, 1.2)
"""The speaking rates a seeded teacher uses (1 = the voice's own pace; 1.2 a fifth faster)."""


class VoiceError(LeoError):
    """A voice that cannot speak here: its program is missing or failed."""


@dataclass(frozen=True)
class Voice:
    """One way of saying things: ``engine`` ("festival" or "espeak-ng"), its voice, a rate."""

    engine: str
    name: str
    rate: float = 1.0

    def __str__(self) -> str:
        return f"{self.engine}:{self.name}@{self.rate:g}"

    def speak(self, text: str) -> Audio:
        """The words as audio at 16 kHz (punctuation and hyphens read as pauses)."""
        return _synthesise(self, _speakable(text))


FESTIVAL_VOICES = ("cmu_us_slt_arctic_hts", "kal_diphone", "ked_diphone")
"""Debian's US-English Festival voices (festvox-us-slt-hts, -kallpc16k, -kdlpc16k)."""
ESPEAK_VOICES = ("en-us", "en-us+f3")
"""espeak-ng's US-English voice, male and a female variant."""
VOICES = tuple(Voice("festival", name) for name in FESTIVAL_VOICES) + tuple(
    Voice("espeak-ng", name) for name in ESPEAK_VOICES)
"""Every voice (at rate 1) the accuracy sweep measures."""
TEACHER_VOICES = tuple(Voice("festival", name, rate) for name in FESTIVAL_VOICES for rate in RATES)
"""The voices a scripted teacher is given (the ones the recogniser hears best, docs/speech.md)."""


def voice_for(seed: int) -> Voice:
    """The scripted teacher's voice for a session seed."""
    return random.Random(f"voice:{seed}").choice(TEACHER_VOICES)


def _speakable(text: str) -> str:
    """Text as a teacher would read it aloud: "buttons-on" as two words, "button A" as a letter."""
    words = text.replace("-", " ").split()
    return " ".join(f"{word}." if len(word) == 1 and word.isupper() else word for word in words)


@functools.lru_cache(maxsize=512)
def _synthesise(voice: Voice, text: str) -> Audio:
    if voice.engine == "festival":
        return _festival(voice, text)
    if voice.engine == "espeak-ng":
        return _espeak(voice, text)
    raise VoiceError(f"unknown speech engine {voice.engine!r} (festival or espeak-ng)")


def _program(name: str, package: str) -> str:
    path = shutil.which(name)
    if path is None:
        raise VoiceError(f"{name} is not installed (Debian package {package}; .ci/run installs it)")
    return path


def _festival(voice: Voice, text: str) -> Audio:
    program = _program("text2wave", "festival")
    with tempfile.TemporaryDirectory() as folder:
        out = Path(folder) / "speech.wav"
        command = [program, "-F", "16000", "-o", str(out), "-eval", f"(voice_{voice.name})",
                   "-eval", _festival_rate(voice)]
        done = subprocess.run(command, input=text.encode(), capture_output=True, check=False)
        if done.returncode != 0 or not out.exists():
            reason = done.stderr.decode(errors="replace").strip().splitlines()[-1:] or ["no output"]
            raise VoiceError(f"festival voice {voice.name} failed: {reason[0]}")
        return parse_wav(out.read_bytes(), f"festival {voice.name}")


def _festival_rate(voice: Voice) -> str:
    """The Scheme that sets a Festival voice's rate: HTS voices take hts_engine's speed
    option ``-r``, diphone voices the duration stretch."""
    if voice.name.endswith("_hts"):
        speed = f'(list (list "-r" {voice.rate:g}))'
        return f"(set! hts_engine_params (append hts_engine_params {speed}))"
    return f"(Parameter.set 'Duration_Stretch {1.0 / voice.rate:.3f})"


def _espeak(voice: Voice, text: str) -> Audio:
    program = _program("espeak-ng", "espeak-ng")
    command = [program, "-v", voice.name, "-s", str(round(ESPEAK_WPM * voice.rate)), "--stdout",
               text]
    done = subprocess.run(command, capture_output=True, check=False)
    if done.returncode != 0 or not done.stdout:
        reason = done.stderr.decode(errors="replace").strip() or "no output"
        raise VoiceError(f"espeak-ng voice {voice.name} failed: {reason}")
    return parse_wav(done.stdout, f"espeak-ng {voice.name}")
