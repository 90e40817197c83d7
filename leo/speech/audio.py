"""A mono clip of sound at the recogniser's rate, and WAV files in and out.

Everything in :mod:`leo.speech` works on 16 kHz mono (PocketSphinx's US-English model is trained
at that rate); other rates are resampled with SciPy's polyphase filter on the way in.
"""

from __future__ import annotations

import io
import wave
from dataclasses import dataclass
from math import gcd
from pathlib import Path

import numpy as np
from scipy.signal import resample_poly

from leo.errors import UsageError

RATE = 16000
"""Samples per second of every clip (the acoustic model's rate)."""


class AudioError(UsageError):
    """A sound file that cannot be read as audio (exit 2): the message names the file and why."""


@dataclass(frozen=True)
class Audio:
    """Mono samples in [-1, 1] at :data:`RATE`."""

    samples: np.ndarray

    @property
    def duration(self) -> float:
        """Length in seconds."""
        return len(self.samples) / RATE

    def pcm16(self) -> bytes:
        """The samples as 16-bit signed little-endian PCM (what the decoder reads)."""
        clipped = np.clip(self.samples, -1.0, 1.0)
        return (clipped * 32767.0).astype("<i2").tobytes()

    def padded(self, before: float, after: float) -> Audio:
        """The clip with ``before`` and ``after`` seconds of silence around it."""
        head = np.zeros(round(before * RATE), dtype=np.float32)
        tail = np.zeros(round(after * RATE), dtype=np.float32)
        return Audio(np.concatenate([head, self.samples, tail]))


def from_pcm16(data: bytes, rate: int) -> Audio:
    """A clip from 16-bit mono PCM at any rate (resampled to :data:`RATE`)."""
    samples = np.frombuffer(data, dtype="<i2").astype(np.float32) / 32768.0
    return Audio(resample(samples, rate))


def resample(samples: np.ndarray, rate: int) -> np.ndarray:
    """Mono float samples at ``rate`` brought to :data:`RATE`."""
    if rate == RATE:
        return samples.astype(np.float32)
    step = gcd(RATE, rate)
    return resample_poly(samples, RATE // step, rate // step).astype(np.float32)


def read_wav(path: Path) -> Audio:
    """A WAV file (PCM, 8 to 32 bit, any rate; channels averaged) as a clip."""
    try:
        data = path.read_bytes()
    except OSError as error:
        raise AudioError(f"{path}: cannot read ({error.strerror or error})") from None
    return parse_wav(data, str(path))


def parse_wav(data: bytes, name: str) -> Audio:
    """The bytes of a WAV file as a clip; ``name`` is what an error calls it."""
    try:
        with wave.open(io.BytesIO(data)) as reader:
            width, channels = reader.getsampwidth(), reader.getnchannels()
            rate, frames = reader.getframerate(), reader.readframes(reader.getnframes())
    except (wave.Error, EOFError) as error:
        raise AudioError(f"{name}: not a PCM WAV file ({error or 'truncated'})") from None
    if width not in (1, 2, 4):
        raise AudioError(f"{name}: {8 * width}-bit samples; expected 8, 16 or 32-bit PCM")
    if not frames:
        raise AudioError(f"{name}: no samples")
    kind = {1: np.uint8, 2: "<i2", 4: "<i4"}[width]
    raw = np.frombuffer(frames[: len(frames) - len(frames) % (width * channels)], dtype=kind)
    samples = raw.astype(np.float64)
    samples = (samples - 128.0) / 128.0 if width == 1 else samples / float(2 ** (8 * width - 1))
    mono = samples.reshape(-1, channels).mean(axis=1)
    return Audio(resample(mono, rate))


def write_wav(audio: Audio, path: Path) -> None:
    """Write a clip as 16-bit mono PCM at :data:`RATE`."""
    with wave.open(str(path), "wb") as writer:
        writer.setnchannels(1)
        writer.setsampwidth(2)
        writer.setframerate(RATE)
        writer.writeframes(audio.pcm16())
