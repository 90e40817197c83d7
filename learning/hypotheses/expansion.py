"""Expanding one task example into the hypotheses it supports (paper, section IV-C).

For a state-change example whose actions are all the same primitive (on different objects),
that primitive is the generalized task action (GTA); the changed objects' goal beliefs give a
Common Goal Belief (CGB), and every combination of its features that keeps an expectation
becomes a hypothesis "apply the GTA until this belief holds". Otherwise (just-do-it, mixed
actions or sub-tasks, or nothing in common to expect) the example yields one hypothesis: its
steps as recorded, with the goal observed.

A CGB of k features stands for up to 2^k hypotheses, so an :class:`Expansion` keeps the GTA and
the CGB and lets the task (:meth:`learning.tasks.task.Task.add_example`) build only the
hypotheses it does not have yet.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

from learning.hypotheses.hypothesis import Hypothesis
from learning.representation.executable import AbstractAction, PrimitiveStep, SubtaskStep
from learning.representation.goal import (
    Goal,
    GoalBelief,
    GoalKind,
    combinations,
    common_goal_belief,
    infer_goal,
)
from learning.representation.world import World


@dataclass(frozen=True)
class Example:
    """One demonstration of a task: the world at its start and end, and the steps done."""

    start: World
    end: World
    steps: tuple[PrimitiveStep | SubtaskStep, ...]


@dataclass(frozen=True)
class Expansion:
    """The hypotheses one example supports: the GTA over each combination of the CGB's
    features, or else the single ``literal`` hypothesis."""

    literal: Hypothesis | None = None
    action: str | None = None
    cgb: GoalBelief | None = None

    def hypotheses(self) -> list[Hypothesis]:
        """Every hypothesis of the expansion, built (the most specific first)."""
        if self.literal is not None:
            return [self.literal]
        executables = (AbstractAction(self.action),)
        return [generalized(executables, GoalBelief(c, e)) for c, e in combinations(self.cgb)]


def generalized(executables: tuple[AbstractAction], belief: GoalBelief) -> Hypothesis:
    """The hypothesis "apply the abstract action until ``belief`` holds"."""
    return Hypothesis(executables, Goal(GoalKind.STATE_CHANGE, frozenset((belief,))))


def generalized_action(steps: Sequence[PrimitiveStep | SubtaskStep]) -> str | None:
    """The GTA: the primitive all steps share, if every step is that primitive on an object.

    Objects may repeat (a press retried after it failed to light is still the same action).
    """
    if not all(isinstance(s, PrimitiveStep) and s.target is not None for s in steps):
        return None
    names = {s.action for s in steps}
    return names.pop() if len(names) == 1 else None


def expand(example: Example) -> Expansion:
    """The hypotheses consistent with one example."""
    goal = infer_goal(example.start, example.end)
    action = generalized_action(example.steps)
    if goal.kind is GoalKind.STATE_CHANGE and action is not None:
        cgb = common_goal_belief(goal.beliefs)
        if cgb.expectation:
            return Expansion(action=action, cgb=cgb)
    return Expansion(literal=Hypothesis(example.steps, goal))
