"""A learned task: its hypothesis space with coverage counts (paper, sections IV-A, IV-D)."""

from __future__ import annotations

from collections import Counter
from dataclasses import dataclass, field

from learning.hypotheses.choice import TENTATIVE_BELOW, choose, posterior
from learning.hypotheses.expansion import Expansion, generalized
from learning.hypotheses.hypothesis import Hypothesis
from learning.representation.executable import AbstractAction
from learning.representation.goal import GoalBelief, combinations
from learning.representation.world import Features


@dataclass
class Task:
    """A named task: how many examples it has had, and for each hypothesis how many of them
    were consistent with it (its coverage), in the order the hypotheses were first seen."""

    name: str
    examples: int = 0
    coverage: Counter[Hypothesis] = field(default_factory=Counter)
    _generalized: dict[str, dict[tuple[Features, Features], Hypothesis]] = field(
        init=False, repr=False, compare=False
    )

    def __post_init__(self) -> None:
        # Generalized hypotheses by action, then by (criteria, expectation): merging the 2^k
        # combinations of an expansion then looks each up without building it first.
        self.coverage = Counter(self.coverage)
        self._generalized = {}
        for hypothesis in self.coverage:
            if hypothesis.generalized:
                (belief,) = hypothesis.goal.beliefs
                index = self._generalized.setdefault(hypothesis.executables[0].action, {})
                index[belief.criteria, belief.expectation] = hypothesis

    def add_example(self, expansion: Expansion) -> None:
        """Merge one example's expansion: known hypotheses gain coverage, new ones join."""
        self.examples += 1
        if expansion.literal is not None:
            self.coverage[expansion.literal] += 1
            return
        index = self._generalized.setdefault(expansion.action, {})
        pairs = combinations(expansion.cgb)
        found = list(map(index.get, pairs))
        if None in found:
            executables = (AbstractAction(expansion.action),)
            for position, pair in enumerate(pairs):
                if found[position] is None:
                    found[position] = index[pair] = generalized(executables, GoalBelief(*pair))
        self.coverage.update(found)

    def best(self) -> tuple[Hypothesis, float]:
        """The hypothesis to execute next and its confidence."""
        if not self.coverage:
            raise ValueError(f"task {self.name!r} has no hypotheses yet")
        return choose(self.coverage, self.examples)

    def posterior(self) -> dict[Hypothesis, float]:
        """Every hypothesis's posterior probability."""
        return posterior(self.coverage, self.examples)

    def summary(self) -> dict:
        """The task for reports: best hypothesis, confidence, tentativeness and counts."""
        best, confidence = self.best()
        return {
            "task": self.name,
            "best_hypothesis": {**best.describe(), "coverage": self.coverage[best]},
            "confidence": confidence,
            "tentative": confidence < TENTATIVE_BELOW,
            "examples": self.examples,
            "hypotheses": len(self.coverage),
        }
