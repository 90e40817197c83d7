"""Shared by the speech tests: one recogniser for the lessons' words, and a clear voice."""

import pytest

from leo.speech.grammar import Vocabulary
from leo.speech.recognizer import SpeechRecognizer
from leo.speech.voice import Voice

VOICE = Voice("festival", "cmu_us_slt_arctic_hts")
"""The voice the tests speak in (Debian's festvox-us-slt-hts)."""


@pytest.fixture(scope="session")
def recognizer() -> SpeechRecognizer:
    return SpeechRecognizer(Vocabulary.of(["buttons-on", "red-on"]))
