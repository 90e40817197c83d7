"""The recogniser: the words of a synthesised utterance become the act parse gives them; speech
outside the grammar is a failure (the hand-to-ear cue), never an act."""

import pytest

from leo.speech.grammar import Vocabulary
from leo.speech.recognizer import SpeechRecognizer, _agreement
from leo.vocabulary.dialog import (
    BeginTask,
    DoAgain,
    EndTask,
    Good,
    LookAtMe,
    NotQuite,
    Press,
    RecognitionError,
    Referent,
    parse,
)

from .conftest import VOICE


@pytest.mark.parametrize(("said", "act"), [
    ("Press the red button", Press(Referent(color="red"))),
    ("Let's learn buttons-on", BeginTask("buttons-on")),
    ("Good job", Good()),
])
def test_a_phrase_of_the_grammar_is_heard_as_its_act(recognizer, said, act) -> None:
    hearing = recognizer.recognise(VOICE.speak(said).padded(0.3, 0.3), said)
    assert hearing.act == act == parse(said)
    assert hearing.error is None
    assert hearing.confidence >= recognizer.settings.min_confidence


@pytest.mark.parametrize(("said", "act"), [
    ("Turn on the red button", Press(Referent(color="red"))),
    ("Press the second one", Press(Referent(ordinal=2))),
    ("Do it again", DoAgain()),
    ("Look at me", LookAtMe()),
    ("We're done with red-on", EndTask("red-on")),
    ("Almost there", NotQuite()),
])
def test_an_everyday_phrasing_said_aloud_is_heard_as_its_act(recognizer, said, act) -> None:
    hearing = recognizer.recognise(VOICE.speak(said).padded(0.3, 0.3), said)
    assert hearing.act == act == parse(said)
    assert hearing.confidence >= recognizer.settings.min_confidence


def test_speech_outside_the_grammar_is_a_recognition_failure(recognizer) -> None:
    hearing = recognizer.recognise(VOICE.speak("What a lovely day").padded(0.3, 0.3))
    assert hearing.act is None
    assert isinstance(hearing.error, RecognitionError)
    assert "speech recognition" in hearing.error.reason


def test_a_task_learned_later_is_heard_once_the_grammar_has_it() -> None:
    clip = VOICE.speak("Do zorp-on").padded(0.3, 0.3)
    recognizer = SpeechRecognizer(Vocabulary.of(["buttons-on"]))
    assert recognizer.recognise(clip).hypothesis != "do zorp-on"
    recognizer.use(recognizer.vocabulary.with_task("zorp-on"))
    assert recognizer.recognise(clip).hypothesis == "do zorp-on"


def test_agreement_is_one_minus_the_edit_distance_of_the_phone_classes() -> None:
    assert _agreement(["G", "UH", "D"], ["G", "UH", "D"]) == 1.0
    assert _agreement(["G", "UH", "D"], ["B", "IH", "D"]) == 1.0  # neighbours: same classes
    assert _agreement(["G", "UH", "D"], ["K", "UH", "D"]) == pytest.approx(2 / 3)
    assert _agreement(["G", "UH", "D"], ["G", "UH", "D", "S"]) == pytest.approx(3 / 4)
    assert _agreement(["G", "UH", "D"], ["S", "IH", "L", "AE", "M"]) == pytest.approx(1 / 5)
    assert _agreement([], ["G"]) == 0.0
