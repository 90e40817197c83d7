"""The vocabulary floor: typed transcript events, utterances that know their act, hypotheses as
typed values, and the old import paths kept for one release."""

import json

import pytest

from leo.vocabulary import ButtonSpec, Event, GoalSpec, HypothesisSummary, Kind, Utterance, Who
from leo.vocabulary.dialog import Answer, CanYou, DoTask, Press, Referent, phrase
from leo.vocabulary.features import FEATURE_WORDS, feature_word, location_word


def test_an_event_types_who_and_kind_and_prints_as_before() -> None:
    event = Event(1.5, "leo", "cue", "nods")
    assert event.who is Who.LEO and event.kind is Kind.CUE
    assert str(event) == "   1.50 s  leo      [nods]"
    assert json.dumps({"who": event.who, "kind": event.kind}) == '{"who": "leo", "kind": "cue"}'
    with pytest.raises(ValueError, match="'robot' is not a valid Who"):
        Event(0.0, "robot", "cue", "nods")


def test_an_utterance_knows_its_dialog_act() -> None:
    assert Utterance("Press this", point=1).act == Press(Referent(deictic=True))
    assert Utterance("Can you do buttons-on?").act == CanYou(DoTask("buttons-on"))
    assert Utterance("mumble mumble").act is None
    assert Utterance("Press this", point=1) == Utterance("Press this", point=1)


def test_a_hypothesis_summary_reads_one_or_several_goal_beliefs() -> None:
    one = HypothesisSummary.of({"executable": "press", "goal": {"color": "red", "state": "ON"},
                                "expectation": {"state": "ON"}})
    assert one.goal_words() == "{color=red, state=ON}"
    assert one.expectation == ({"state": "ON"},)
    two = HypothesisSummary.of({"executable": "seq", "goal": [{"state": "ON"}, {"state": "OFF"}],
                                "expectation": [{"state": "ON"}, {"state": "OFF"}]})
    assert two.goal_words() == "{state=ON} and {state=OFF}"
    assert HypothesisSummary.of({"executable": "point", "goal": {}}).goal_words() == (
        "{just do it}")


def test_one_feature_word_map_serves_the_dialog() -> None:
    assert feature_word("color") == "colour" and feature_word("type") == "type"
    for feature, word in FEATURE_WORDS.items():
        said = phrase(Answer(agree=True, feature=feature, matters=True))
        assert said == f"Yes, the {word} matters"
    assert [location_word(y) for y in (0.16, 0.08, 0.0, -0.08, -0.16)] == [
        "far-left", "left", "middle", "right", "far-right"]


def test_the_old_import_paths_name_the_same_objects() -> None:
    from leo.interaction import agent, dialog
    from leo.scenarios import format as old
    from leo.vocabulary import dialog as new_dialog

    assert (old.ButtonSpec, old.GoalSpec, old.Utterance) == (ButtonSpec, GoalSpec, Utterance)
    assert agent.Event is Event and dialog.parse is new_dialog.parse
    assert agent.describe_goal({"goal": {"color": "red"}}) == "{color=red}"
