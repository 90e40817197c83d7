"""The held-out sets of everyday phrasings (tests/leo/vocabulary/data/heldout-phrasings*.toml):
each at least 90 % understood as meant, none turned into a wrong act, and every ambiguous one
sent to repair."""

import tomllib
from pathlib import Path

import pytest

from leo.vocabulary.dialog import DialogAct, ParseError, Refrain, parse

DATA = Path(__file__).parent / "data"
SETS = {
    "first": (DATA / "heldout-phrasings.toml", 150),
    "second": (DATA / "heldout-phrasings-2.toml", 80),
    "third": (DATA / "heldout-phrasings-3.toml", 80),
}
"""Each set and the least number of phrasings it must hold."""
UNDERSTOOD = 0.9


def _phrasings(name: str) -> list[dict]:
    path, _ = SETS[name]
    return tomllib.loads(path.read_text())["phrase"]


def _heard(text: str) -> DialogAct | None:
    try:
        return parse(text)
    except ParseError:
        return None


def score(phrasings: list[dict]) -> tuple[list[str], list[str], list[str]]:
    """The phrasings understood as meant, not understood, and turned into a wrong act (an act
    other than the one meant, or any action for words that must go to repair)."""
    meant, missed, wrong = [], [], []
    for phrasing in phrasings:
        said, got = phrasing["say"], _heard(phrasing["say"])
        if phrasing.get("repair"):
            (meant if got is None or isinstance(got, Refrain) else wrong).append(said)
        elif got is None:
            missed.append(said)
        else:
            (meant if got == parse(phrasing["means"]) else wrong).append(said)
    return meant, missed, wrong


@pytest.mark.parametrize("name", SETS)
def test_the_set_is_large_spans_the_families_and_means_the_grammars_words(name) -> None:
    phrasings = _phrasings(name)
    assert len(phrasings) >= SETS[name][1]
    assert sum(bool(p.get("repair")) for p in phrasings) >= 5
    meanings = [parse(p["means"]) for p in phrasings if not p.get("repair")]
    kinds = {type(act).__name__ for act in meanings}
    assert kinds >= {"Press", "LookAt", "PointAt", "BeginTask", "EndTask", "DoTask", "DoAgain",
                     "CanYou", "Label", "Answer", "Good", "NotQuite", "Refrain", "LookAtMe"}
    assert any(getattr(act, "referent", None) and act.referent.ordinal for act in meanings)


@pytest.mark.parametrize("name", SETS)
def test_most_are_understood_as_meant_and_none_as_a_wrong_act(name) -> None:
    phrasings = _phrasings(name)
    meant, missed, wrong = score(phrasings)
    assert not wrong, wrong
    assert len(meant) / len(phrasings) >= UNDERSTOOD, missed


def test_the_scorer_counts_a_wrong_act_and_an_action_for_ambiguous_words() -> None:
    phrasings = [{"say": "press the red one", "means": "Press the blue button"},
                 {"say": "red button", "repair": True}, {"say": "blorp", "means": "Good!"},
                 {"say": "do it", "repair": True}, {"say": "nice", "means": "Good!"}]
    assert score(phrasings) == (["do it", "nice"], ["blorp"], ["press the red one", "red button"])
