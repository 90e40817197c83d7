"""The dialog acts: canonical words that parse back to the same act, counts among them."""

import pytest

from leo.vocabulary.acts import ordinal_word
from leo.vocabulary.dialog import (
    CanYou,
    DoAgain,
    DoTask,
    LookAtMe,
    ParseError,
    Press,
    Referent,
    parse,
    phrase,
)


@pytest.mark.parametrize(("ordinal", "words"), [
    (1, "first"), (2, "second"), (5, "fifth"), (-1, "last"), (-2, "second last"),
    (-3, "third last"),
])
def test_a_count_has_words_that_parse_back(ordinal: int, words: str) -> None:
    assert ordinal_word(ordinal) == words
    act = Press(Referent(ordinal=ordinal))
    assert phrase(act) == f"Press the {words} button"
    assert parse(phrase(act)) == act


@pytest.mark.parametrize("act", [
    DoAgain(), LookAtMe(), CanYou(DoAgain()), CanYou(LookAtMe()), DoTask("turn-everything-on"),
    Press(Referent(color="red", ordinal=2)), Press(Referent(location="left", ordinal=-1)),
])
def test_the_new_acts_parse_back(act) -> None:
    assert parse(phrase(act)) == act


@pytest.mark.parametrize(("text", "ordinal"), [
    ("press the 2nd button", 2), ("press the leftmost one", 1), ("press the right-most one", -1),
    ("press the next to last button", -2), ("press the third from the right", -3),
    ("press the second button from the left", 2), ("press the one furthest to the left", 1),
])
def test_counting_words(text: str, ordinal: int) -> None:
    assert parse(text) == Press(Referent(ordinal=ordinal))


@pytest.mark.parametrize(("text", "reason"), [
    ("press the next one", "count them"), ("press this second one", "point at it or count it"),
    ("press the second one from the top", "from the left"), ("the second", "the second what?"),
])
def test_counts_that_do_not_parse(text: str, reason: str) -> None:
    with pytest.raises(ParseError, match=reason):
        parse(text)
