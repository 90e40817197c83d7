"""Choosing the best task hypothesis: P(h|D) proportional to P(D|h) P(h) (paper, section IV-C).

Likelihood. ``P(D|h) = coverage(h) / n``: the share of the task's ``n`` examples consistent
with ``h``. An example is consistent with ``h`` when its own expansion contains ``h`` (for a
generalized hypothesis: every object the example changed meets ``h``'s criteria and came to
show its expectation), which is the coverage count the paper keeps.

Prior. ``P(h) proportional to (1 + 1/n) ** (s(h) / S)``, where ``s(h)`` is the number of goal
features ``h`` constrains (criteria plus expectation) and ``S`` the largest ``s`` among the
task's hypotheses. Why this one:

* It prefers the more specific hypothesis, as the paper asks: with equal coverage the one with
  more features wins, so after a single example the most specific hypothesis is chosen.
* It never overrides the data. Coverages are whole numbers of examples, so two different
  likelihoods differ by a factor of at least ``n / (n - 1)``; the prior's whole spread,
  ``(1 + 1/n) ** 1``, is strictly less than that. One more consistent example therefore always
  beats any amount of specificity: after Fig. 2's second trial "press any button until ON"
  (covers both examples) beats the first trial's most specific hypothesis (covers one).
* Its spread shrinks as examples accumulate: the prior only breaks ties, and the more data the
  less it needs to lean.

Confidence is the best hypothesis's posterior share; below .5 the caller should act
tentatively. Ties in the posterior go to the hypothesis seen first.
"""

from __future__ import annotations

from collections.abc import Mapping

from learning.hypotheses.hypothesis import Hypothesis

TENTATIVE_BELOW = 0.5


def weights(coverage: Mapping[Hypothesis, int], examples: int) -> dict[Hypothesis, float]:
    """Unnormalised posteriors ``P(D|h) P(h)`` of every hypothesis."""
    if examples < 1:
        raise ValueError(f"a posterior needs at least one example, got {examples}")
    largest = max((h.specificity for h in coverage), default=0) or 1
    base = 1.0 + 1.0 / examples
    return {
        h: (count / examples) * base ** (h.specificity / largest)
        for h, count in coverage.items()
    }


def posterior(coverage: Mapping[Hypothesis, int], examples: int) -> dict[Hypothesis, float]:
    """``P(h|D)`` of every hypothesis, summing to one."""
    scores = weights(coverage, examples)
    total = sum(scores.values())
    return {h: score / total for h, score in scores.items()}


def choose(coverage: Mapping[Hypothesis, int], examples: int) -> tuple[Hypothesis, float]:
    """The best hypothesis and its confidence (posterior share)."""
    scores = weights(coverage, examples)
    if not scores:
        raise ValueError("no hypotheses to choose from")
    best = max(scores, key=scores.__getitem__)
    return best, scores[best] / sum(scores.values())
