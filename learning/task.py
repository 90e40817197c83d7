"""A learned task: its hypothesis space with coverage counts (paper, sections IV-A, IV-D)."""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass, field

from learning.choice import TENTATIVE_BELOW, choose, posterior
from learning.hypothesis import Hypothesis


@dataclass
class Task:
    """A named task: how many examples it has had, and for each hypothesis how many of them
    were consistent with it (its coverage)."""

    name: str
    examples: int = 0
    coverage: dict[Hypothesis, int] = field(default_factory=dict)

    def add_example(self, hypotheses: Iterable[Hypothesis]) -> None:
        """Merge one example's expansion: known hypotheses gain coverage, new ones join."""
        self.examples += 1
        for hypothesis in dict.fromkeys(hypotheses):
            self.coverage[hypothesis] = self.coverage.get(hypothesis, 0) + 1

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
