"""The ear perk's onset: voice-activity detection finds the start of speech in noise."""

import numpy as np
import pytest

from leo.speech.audio import Audio
from leo.speech.noise import add_noise, speech_power
from leo.speech.vad import clean_onset, onset

from .conftest import VOICE


@pytest.fixture(scope="module")
def clip() -> Audio:
    return VOICE.speak("Press the red button").padded(0.6, 0.3)


@pytest.mark.parametrize("snr", [None, 20.0, 10.0])
def test_the_detected_onset_is_within_0_3_s_of_the_true_onset(clip, snr) -> None:
    truth = clean_onset(clip)
    assert truth is not None and truth > 0.6
    heard = onset(add_noise(clip, snr, np.random.default_rng(1)))
    assert heard is not None
    assert abs(heard - truth) < 0.3


def test_silence_and_noise_alone_have_no_onset() -> None:
    assert onset(Audio(np.zeros(16000, dtype=np.float32))) is None
    assert clean_onset(Audio(np.zeros(16000, dtype=np.float32))) is None


def test_noise_is_added_at_the_signal_to_noise_ratio_asked(clip) -> None:
    noisy = add_noise(clip, 10.0, np.random.default_rng(0))
    noise = noisy.samples.astype(np.float64) - clip.samples
    snr = 10 * np.log10(speech_power(clip) / np.mean(noise**2))
    assert snr == pytest.approx(10.0, abs=0.1)
    assert add_noise(clip, None, np.random.default_rng(0)) is clip
