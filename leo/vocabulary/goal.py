"""The teacher's ground truth of a task, and how a table is judged against it."""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass


@dataclass(frozen=True)
class GoalSpec:
    """The teacher's ground truth of a task: every object matching ``where`` ends in ``state``."""

    where: Mapping[str, str]
    state: str

    def matches(self, belief: Mapping[str, str]) -> bool:
        """Whether an object (a feature dict) is one this goal is about."""
        return all(belief.get(key) == value for key, value in self.where.items())

    def remaining(self, beliefs: Sequence[Mapping[str, str]]) -> list[int]:
        """Indices of the objects the goal is about that are not yet in its state."""
        return [
            index
            for index, belief in enumerate(beliefs)
            if self.matches(belief) and belief.get("state") != self.state
        ]

    def selects(self, beliefs: Sequence[Mapping[str, str]]) -> bool:
        """Whether some object is one the goal is about (else it cannot be judged here)."""
        return any(self.matches(belief) for belief in beliefs)

    def achieved(self, beliefs: Sequence[Mapping[str, str]]) -> bool:
        """Whether every object the goal is about is in its state."""
        return not self.remaining(beliefs)

    def changed_wrongly(
        self, beliefs: Sequence[Mapping[str, str]], start: Sequence[str]
    ) -> list[int]:
        """Indices of the objects the goal is not about whose state is no longer ``start``'s
        (a button Leo should have left alone): the teacher leads Leo to undo them."""
        return [
            index
            for index, belief in enumerate(beliefs)
            if not self.matches(belief) and index < len(start)
            and belief.get("state") != start[index]
        ]
