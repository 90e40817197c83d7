"""The teacher's words to dialog acts: Table I's phrase families and the primitive commands."""

import pytest

from leo.errors import LeoError
from leo.vocabulary.dialog import (
    COLORS,
    LOCATIONS,
    Answer,
    BeginTask,
    CanYou,
    DoTask,
    EndTask,
    Good,
    Instead,
    Label,
    LookAt,
    NotQuite,
    ParseError,
    PointAt,
    Press,
    RecognitionError,
    Recognizer,
    Referent,
    UtteranceError,
    parse,
    phrase,
)

RED = Referent(color="red")
THIS = Referent(deictic=True)


@pytest.mark.parametrize(
    ("text", "act"),
    [
        ("Let's learn buttons-on", BeginTask("buttons-on")),
        ("let's learn task buttons-on.", BeginTask("buttons-on")),
        ("Let us learn on-then-off", BeginTask("on-then-off")),
        ("Let\u2019s learn Buttons-ON!", BeginTask("buttons-on")),
        ("buttons-on is done", EndTask("buttons-on")),
        ("Task buttons-on is done.", EndTask("buttons-on")),
        ("RED-ON is finished", EndTask("red-on")),
        ("Do buttons-on", DoTask("buttons-on")),
        ("do task buttons-on", DoTask("buttons-on")),
        ("Now do on-then-off, please", DoTask("on-then-off")),
        ("Not quite", NotQuite()),
        ("Not quite...", NotQuite()),
        ("No, not quite right.", NotQuite()),
        ("Good!", Good()),
        ("Good job", Good()),
        ("Good job, Leo!", Good()),
        ("Well done", Good()),
        ("No, this one", Instead(THIS)),
        ("Not that one, this one!", Instead(THIS)),
        ("No, not that one, that one", Instead(THIS)),
        ("Nope, the red one", Instead(RED)),
        ("No, the button on the right", Instead(Referent(location="right"))),
        ("No, not that one", Answer(agree=False)),  # to a question, still "no"
        ("No, only the red ones", Answer(agree=False, only=("color", "red"))),
    ],
)
def test_table_one_phrase_families(text, act):
    assert parse(text) == act


def test_task_names_ignore_case():
    assert parse("Let's learn Buttons-ON").task == parse("do buttons-on").task == "buttons-on"


@pytest.mark.parametrize(
    ("text", "inner"),
    [
        ("Can you press the red button?", Press(RED)),
        ("Can you do buttons-on?", DoTask("buttons-on")),
        ("can you buttons-on", DoTask("buttons-on")),
        ("Could you look at this?", LookAt(THIS)),
        ("Can you point at the green button?", PointAt(Referent(color="green"))),
    ],
)
def test_can_you_wraps_the_act_asked_about(text, inner):
    assert parse(text) == CanYou(inner)


@pytest.mark.parametrize(
    ("text", "act"),
    [
        ("Press the red button", Press(RED)),
        ("press the RED button.", Press(RED)),
        ("Push red", Press(RED)),
        ("Press button A", Press(Referent(label="A"))),
        ("Press this", Press(THIS)),
        ("Press that one", Press(THIS)),
        ("Press the left button", Press(Referent(location="left"))),
        ("Press the button in the center", Press(Referent(location="middle"))),
        ("Press the button on the far left", Press(Referent(location="far-left"))),
        ("Press the far-right blue button", Press(Referent(color="blue", location="far-right"))),
        ("Press this red button", Press(Referent(color="red", deictic=True))),
        ("Press the red button B", Press(Referent(color="red", label="B"))),
        ("Look at the blue button", LookAt(Referent(color="blue"))),
        ("Look at this", LookAt(THIS)),
        ("Point at the green button", PointAt(Referent(color="green"))),
        ("Point to this", PointAt(THIS)),
        ("This is button A", Label("A", THIS)),
        ("that is button b", Label("B", THIS)),
        ("This button is called A2", Label("A2", THIS)),
    ],
)
def test_primitive_commands(text, act):
    assert parse(text) == act


@pytest.mark.parametrize(
    ("text", "reason"),
    [
        ("Blorp the flibber", "no phrase starts with 'blorp'"),
        ("", "nothing was said"),
        ("?!", "nothing was said"),
        ("Press the button", "which one?"),
        ("Press the pink button", "'pink' is not a colour"),
        ("Press", "which one?"),
        ("Look the red button", "expected 'look at ...'"),
        ("Let's learn to turn the buttons on", "a task name is one word"),
        ("Do this", "'this' cannot be a task name"),
        ("This is red", "'red' cannot be a label"),
        ("Can you be good?", "no phrase starts with 'be'"),
        ("Can you say good?", "no phrase starts with 'say'"),
        ("Press the red button on the ceiling", "expected a place after 'on'"),
        ("Good grief", "no phrase starts with 'good'"),
    ],
)
def test_unparseable_sentences_raise_parse_error(text, reason):
    with pytest.raises(ParseError) as raised:
        parse(text)
    assert raised.value.utterance == text
    assert reason in raised.value.reason
    assert reason in str(raised.value)


def test_parse_and_recognition_errors_share_one_base():
    assert issubclass(ParseError, UtteranceError)
    assert issubclass(RecognitionError, UtteranceError)
    assert issubclass(UtteranceError, LeoError)


@pytest.mark.parametrize(
    "act",
    [
        BeginTask("buttons-on"),
        EndTask("on-then-off"),
        DoTask("red-on"),
        CanYou(DoTask("buttons-on")),
        CanYou(Press(RED)),
        NotQuite(),
        Good(),
        Press(Referent(label="A")),
        Press(Referent(color="red", label="A", location="left", deictic=True)),
        LookAt(THIS),
        PointAt(Referent(color="blue", location="middle")),
        Label("A", THIS),
        Instead(THIS),
        Instead(Referent(color="green", location="left")),
    ],
)
def test_phrase_round_trips(act):
    assert parse(phrase(act)) == act


def test_canonical_phrases_read_naturally():
    assert phrase(CanYou(Press(RED))) == "Can you press the red button?"
    assert phrase(Press(Referent(label="A"))) == "Press button A"
    assert phrase(PointAt(THIS)) == "Point at this"


def test_referent_matches_named_features_only():
    belief = {"type": "button", "color": "red", "location": "left", "state": "OFF"}
    assert Referent(color="red").matches(belief)
    assert Referent(color="red", location="left", deictic=True).matches(belief)
    assert not Referent(color="green").matches(belief)
    assert not Referent(label="A").matches(belief)


def test_colours_and_locations_are_exported():
    assert set(COLORS) == {"red", "green", "blue", "yellow", "white", "orange", "purple"}
    for rgb in COLORS.values():
        assert len(rgb) == 3
        assert all(0.0 <= channel <= 1.0 for channel in rgb)
    assert LOCATIONS == ("far-left", "left", "middle", "right", "far-right")


def _failures(recognizer: Recognizer, samples: int) -> list[bool]:
    failed = []
    for _ in range(samples):
        try:
            recognizer.hear("Press the red button")
        except RecognitionError:
            failed.append(True)
        else:
            failed.append(False)
    return failed


def test_recognizer_fails_at_its_rate():
    failed = _failures(Recognizer(failure_rate=0.2, seed=7), 2000)
    assert abs(sum(failed) / len(failed) - 0.2) < 0.03


def test_recognizer_is_reproducible_by_seed():
    first = _failures(Recognizer(0.3, seed=11), 200)
    assert first == _failures(Recognizer(0.3, seed=11), 200)
    assert first != _failures(Recognizer(0.3, seed=12), 200)


def test_recognizer_parses_what_it_hears():
    assert Recognizer(0.0).hear("Press the red button") == Press(RED)
    with pytest.raises(ParseError):
        Recognizer(0.0).hear("Blorp the flibber")
    with pytest.raises(RecognitionError) as raised:
        Recognizer(1.0).hear("Good!")
    assert raised.value.utterance == "Good!"


@pytest.mark.parametrize("rate", [-0.1, 1.5])
def test_recognizer_refuses_a_rate_outside_zero_one(rate):
    with pytest.raises(ValueError, match="failure_rate"):
        Recognizer(rate)


@pytest.mark.parametrize(
    ("text", "answer"),
    [
        ("yes", Answer(agree=True)),
        ("Yes, that too", Answer(agree=True)),
        ("yeah please", Answer(agree=True)),
        ("that too", Answer(agree=True)),
        ("no", Answer(agree=False)),
        ("Nope, not that one", Answer(agree=False)),
        ("No, only the red ones", Answer(agree=False, only=("color", "red"))),
        ("only the blue buttons", Answer(only=("color", "blue"))),
        ("just the red ones", Answer(only=("color", "red"))),
        ("The colour matters", Answer(feature="color", matters=True)),
        ("the color does matter", Answer(feature="color", matters=True)),
        ("The colour doesn't matter", Answer(feature="color", matters=False)),
        ("No, the place does not matter", Answer(agree=False, feature="location", matters=False)),
    ],
)
def test_answers_to_leos_questions(text, answer):
    assert parse(text) == answer
    assert parse(phrase(answer)) == answer


@pytest.mark.parametrize("text", ["yes maybe", "only the big ones", "the colour is blue"])
def test_an_answer_that_does_not_parse_gets_a_parse_error(text):
    with pytest.raises(ParseError):
        parse(text)


def test_no_not_quite_is_still_feedback_not_an_answer():
    assert parse("No, not quite") == NotQuite()
