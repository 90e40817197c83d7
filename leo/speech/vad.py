"""Voice-activity onset: when the teacher begins to speak, the moment Leo's ears perk.

A 30 ms frame is speech when PocketSphinx's voice-activity detector (a WebRTC-style classifier)
says so *and* its energy stands :data:`GATE_DB` above the room's noise floor, the mean energy of
the first :data:`FLOOR_SECONDS` (the classifier alone takes loud white noise for speech). The
onset is the start of the first run of :data:`RUN` speech frames in a row, so a single click
does not count. Both look only backwards, so the onset can be found as the audio streams in.
:func:`clean_onset` is the reference it is tested against: the first sample of a noiseless clip
within -40 dB of its peak.
"""

from __future__ import annotations

import numpy as np
from pocketsphinx import Vad

from leo.speech.audio import RATE, Audio
from leo.speech.noise import ACTIVE_DB

RUN = 3
"""Speech frames in a row that make an onset (90 ms)."""
MODE = Vad.LOOSE
"""The classifier's aggressiveness (0 loose to 3 strict); the energy gate does the rest."""
FLOOR_SECONDS = 0.15
"""The start of a clip taken as the room's noise (a clip starts before the words)."""
GATE_DB = 4.0
"""How far above the noise floor a frame's energy must be to count as speech (dB)."""
SILENT = 1e-5
"""The lowest noise floor (mean squared amplitude, -50 dB of full scale): the faint hum
before a synthesised voice starts is no speech."""


def onset(audio: Audio) -> float | None:
    """Seconds from the clip's start to the detected start of speech; None if none is found."""
    vad = Vad(MODE, RATE)
    step = vad.frame_bytes // 2
    frames = len(audio.samples) // step
    if frames == 0:
        return None
    pcm = audio.pcm16()
    energy = np.mean(audio.samples[: frames * step].astype(np.float64).reshape(frames, step) ** 2,
                     axis=1)
    head = max(1, round(FLOOR_SECONDS * RATE / step))
    gate = max(float(np.mean(energy[:head])), SILENT) * 10 ** (GATE_DB / 10)
    run = 0
    for index in range(frames):
        loud = energy[index] > gate
        run = run + 1 if loud and vad.is_speech(pcm[index * step * 2 : (index + 1) * step * 2]) \
            else 0
        if run == RUN:
            return (index - RUN + 1) * step / RATE
    return None


def clean_onset(audio: Audio) -> float | None:
    """The true onset of a noiseless clip: its first sample within -40 dB of the peak."""
    magnitude = np.abs(audio.samples)
    if not magnitude.size or magnitude.max() == 0:
        return None
    first = int(np.argmax(magnitude >= magnitude.max() * 10 ** (ACTIVE_DB / 20)))
    return first / RATE
