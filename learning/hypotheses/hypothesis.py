"""Task hypotheses (paper, section IV-A): executables and a goal.

A task keeps many hypotheses about what it is, each with the count of examples consistent with
it (see :mod:`learning.tasks.task`); the best one is used for execution.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from learning.representation.executable import (
    AbstractAction,
    Executable,
    PrimitiveStep,
    SubtaskStep,
    describe,
)
from learning.representation.goal import Goal, GoalKind
from learning.representation.world import World


@dataclass(frozen=True, slots=True)
class Hypothesis:
    """One candidate representation of a task: what to execute and what must hold after."""

    executables: tuple[Executable, ...]
    goal: Goal
    _hash: int = field(init=False, repr=False, compare=False)

    def __post_init__(self) -> None:
        # A task's hypotheses live in a dict keyed by hypothesis: hash once, not per lookup.
        object.__setattr__(self, "_hash", hash((self.executables, self.goal)))

    def __hash__(self) -> int:
        return self._hash

    @property
    def specificity(self) -> int:
        """How many goal features the hypothesis constrains; the prior prefers more."""
        return self.goal.specificity

    @property
    def generalized(self) -> bool:
        """Whether this is a generalized hypothesis: one abstract action over a class goal."""
        return len(self.executables) == 1 and isinstance(self.executables[0], AbstractAction)

    def achieved(self, world: World, strict: bool = False) -> bool:
        """Whether the goal already holds: over its class for a generalized hypothesis, on the
        objects most like those observed otherwise (never, for a just-do-it goal). ``strict``
        (the default learner's literal hypotheses, named by distinguishing features): over the
        class its criteria select, like a generalized one."""
        if self.generalized or strict:
            return self.goal.holds(world)
        return self.goal.holds_for_referents(world)

    def selects(self, world: World) -> bool:
        """Whether every goal belief's criteria select some object of ``world`` (a just-do-it
        goal, or a sequence of sub-tasks, needs none)."""
        if self.goal.kind is GoalKind.JUST_DO_IT or self.subtasks:
            return True
        return all(any(b.matches(o) for o in world.values()) for b in self.goal.beliefs)

    @property
    def executable(self) -> str:
        """A short name for what is executed: the primitive's name when all executables are one
        primitive (e.g. "press"), else "sequence"."""
        names = {
            e.action for e in self.executables if isinstance(e, AbstractAction | PrimitiveStep)
        }
        if len(names) == 1 and not self.subtasks:
            return names.pop()
        return "sequence"

    @property
    def subtasks(self) -> list[str]:
        """The names of the tasks used inside this one, in order."""
        return [e.name for e in self.executables if isinstance(e, SubtaskStep)]

    def describe(self) -> dict:
        """The hypothesis for reports: ``executable``, ``kind``, ``goal``, ``expectation`` and,
        unless it is a single abstract action, its ``steps``."""
        summary = {"executable": self.executable, **self.goal.describe()}
        if not self.generalized:
            summary["steps"] = [describe(e) for e in self.executables]
        return summary
