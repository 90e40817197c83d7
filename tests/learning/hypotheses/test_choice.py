import pytest

from learning.hypotheses.choice import choose, posterior, weights
from learning.hypotheses.expansion import generalized
from learning.representation.executable import AbstractAction
from learning.representation.goal import GoalBelief


def press_until(belief: GoalBelief):
    return generalized((AbstractAction("press"),), belief)


def belief(criteria: int, name: str = "f") -> GoalBelief:
    """A belief with ``criteria`` criteria features and the expectation state=ON."""
    return GoalBelief(
        frozenset((f"{name}{i}", "x") for i in range(criteria)), frozenset({("state", "ON")})
    )


def test_equal_coverage_prefers_the_most_specific():
    general, specific = press_until(belief(0)), press_until(belief(3))
    best, _ = choose({general: 1, specific: 1}, examples=1)
    assert best == specific


def test_one_more_consistent_example_always_beats_specificity():
    general, specific = press_until(belief(0)), press_until(belief(40))
    for n in range(2, 40):
        for c in range(1, n):
            best, _ = choose({specific: c, general: c + 1}, examples=n)
            assert best == general, (n, c)


def test_fig2_trial1_confidence_is_the_most_specific_share():
    hypotheses = {press_until(GoalBelief(frozenset(c), frozenset({("state", "ON")}))): 1
                  for c in ([], [("t", 1)], [("c", 1)], [("l", 1)], [("t", 1), ("c", 1)],
                            [("t", 1), ("l", 1)], [("c", 1), ("l", 1)],
                            [("t", 1), ("c", 1), ("l", 1)])}
    best, confidence = choose(hypotheses, examples=1)
    assert best.specificity == 4
    expected = 2 / (2**0.25 + 3 * 2**0.5 + 3 * 2**0.75 + 2)
    assert confidence == pytest.approx(expected)
    assert confidence == pytest.approx(0.1603, abs=1e-4)


def test_weights_are_likelihood_times_prior():
    a, b = press_until(belief(1)), press_until(belief(3))
    w = weights({a: 2, b: 1}, examples=2)
    assert w[a] == pytest.approx(1.0 * 1.5 ** (2 / 4))
    assert w[b] == pytest.approx(0.5 * 1.5)
    assert sum(posterior({a: 2, b: 1}, 2).values()) == pytest.approx(1.0)


def test_ties_go_to_the_first_seen_and_empty_is_refused():
    a, b = press_until(belief(1, "a")), press_until(belief(1, "b"))
    assert choose({a: 1, b: 1}, 1)[0] == a
    assert choose({b: 1, a: 1}, 1)[0] == b
    with pytest.raises(ValueError, match="no hypotheses"):
        choose({}, 1)
    with pytest.raises(ValueError, match="at least one example"):
        choose({a: 1}, 0)
