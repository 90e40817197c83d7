"""Everyday phrasings: at least 90 % of a set of 80+ understood as meant, none as another act,
and a negation never an action."""

import tomllib
from pathlib import Path

import pytest

from leo.vocabulary.dialog import (
    DoTask,
    LookAt,
    ParseError,
    PointAt,
    Press,
    Referent,
    Refrain,
    parse,
    phrase,
)
from leo.vocabulary.phrasing import canonical

SET = Path(__file__).parent / "data" / "everyday-phrasings.toml"
PHRASES = [(p["say"], p["means"]) for p in tomllib.loads(SET.read_text())["phrase"]]
UNDERSTOOD = 0.9
"""The least share of the set understood as meant."""


def _heard(text: str):
    try:
        return parse(text)
    except ParseError:
        return None


def test_the_set_is_large_and_every_meaning_is_the_grammars() -> None:
    assert len(PHRASES) >= 80
    for _, means in PHRASES:
        parse(means)  # a canonical phrase the grammar reads


def test_most_everyday_phrasings_are_understood_and_none_as_another_act() -> None:
    heard = [(say, parse(means), _heard(say)) for say, means in PHRASES]
    wrong = [(say, got) for say, meant, got in heard if got is not None and got != meant]
    missed = [say for say, _, got in heard if got is None]
    assert not wrong, wrong
    assert 1 - len(missed) / len(heard) >= UNDERSTOOD, missed


@pytest.mark.parametrize("text", [
    "Don't press the red button", "do not press this", "never push the blue one",
    "No, don't turn on the green one", "please don't do buttons-on", "dont look at that",
    "don't point at the one on the left", "Do not press button A",
])
def test_a_negation_is_never_an_action(text: str) -> None:
    act = parse(text)
    assert isinstance(act, Refrain)
    assert not isinstance(act, Press | LookAt | PointAt | DoTask)
    assert parse(phrase(act)) == act


@pytest.mark.parametrize(("text", "act"), [
    ("turn the button on the left on", Press(Referent(location="left"))),
    ("switch off the one in the middle", Press(Referent(location="middle"))),
    ("show me the red one", PointAt(Referent(color="red"))),
    ("show me buttons-on", DoTask("buttons-on")),
    ("turn it on", Press(Referent(deictic=True))),
])
def test_phrasings_that_share_words_with_places_and_tasks(text: str, act) -> None:
    assert parse(text) == act


@pytest.mark.parametrize(("text", "reason"), [
    ("Do it", "'it' cannot be a task name"),
    ("this is done", "'this' cannot be a task name"),
    ("Good grief", "no phrase starts with 'good'"),
    ("turn on", "no phrase starts with 'turn'"),
])
def test_what_stays_not_understood(text: str, reason: str) -> None:
    with pytest.raises(ParseError, match=reason):
        parse(text)


def test_canonical_leaves_grammar_words_alone() -> None:
    words = ["press", "the", "red", "button"]
    assert canonical(words, frozenset({"red"})) == words
    assert canonical(["nice"], frozenset()) == ["good"]
