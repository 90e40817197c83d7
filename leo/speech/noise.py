"""Noise at a signal-to-noise ratio: the room the teacher speaks in.

The noise is white Gaussian, scaled so that the speech's power over its active part (samples
above -40 dB of its peak, so the silence around the words does not count) over the noise's power
is the SNR asked for. Seeded, so the same session hears the same noise.
"""

from __future__ import annotations

import numpy as np

from leo.speech.audio import Audio

ACTIVE_DB = -40.0
"""Samples within this many dB of the peak count as speech for the signal's power."""


def speech_power(audio: Audio) -> float:
    """Mean power of the speech in a clip (its samples above :data:`ACTIVE_DB` of the peak)."""
    samples = audio.samples.astype(np.float64)
    peak = float(np.max(np.abs(samples))) if samples.size else 0.0
    if peak == 0.0:
        return 0.0
    active = samples[np.abs(samples) >= peak * 10 ** (ACTIVE_DB / 20)]
    return float(np.mean(active**2))


def add_noise(audio: Audio, snr_db: float | None, rng: np.random.Generator) -> Audio:
    """The clip with white noise at ``snr_db`` (None: the clip unchanged)."""
    if snr_db is None:
        return audio
    power = speech_power(audio)
    noise = rng.standard_normal(len(audio.samples)) * np.sqrt(power / 10 ** (snr_db / 10))
    return Audio((audio.samples + noise).astype(np.float32))
