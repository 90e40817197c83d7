"""Task executables (paper, section IV-A): a primitive action, a sub-task, or an abstract action.

Executables are expressed in features, never in object ids, so that a task learned in one trial
can be carried out in the next, where the ids may differ.
"""

from __future__ import annotations

from dataclasses import dataclass

from learning.representation.action import Action
from learning.representation.goal import Goal, infer_goal
from learning.representation.world import Features, World, features


@dataclass(frozen=True)
class PrimitiveStep:
    """A primitive action on the object described by ``target`` (features seen when it was done),
    with the goal inferred from its effect."""

    action: str
    target: Features | None
    goal: Goal


@dataclass(frozen=True)
class SubtaskStep:
    """A known task used by name inside another; its goal is that task's current best."""

    name: str


@dataclass(frozen=True)
class AbstractAction:
    """The generalized task action: ``action`` applied to every object that meets the goal's
    criteria but not yet its expectation."""

    action: str


Executable = PrimitiveStep | SubtaskStep | AbstractAction


def primitive_step(action: Action, before: World, after: World) -> PrimitiveStep:
    """What a performed action teaches: its target's features and the goal it achieved."""
    if action.target is None:
        return PrimitiveStep(action.name, None, infer_goal(before, after))
    if action.target not in before:
        known = sorted(before)
        raise KeyError(f"{action.name} target {action.target!r} is not in the world {known}")
    target = features(before[action.target])
    return PrimitiveStep(action.name, target, infer_goal(before, after, target))


def describe(executable: Executable) -> dict:
    """An executable for reports."""
    if isinstance(executable, AbstractAction):
        return {"abstract": executable.action}
    if isinstance(executable, SubtaskStep):
        return {"subtask": executable.name}
    target = None if executable.target is None else dict(sorted(executable.target))
    return {"action": executable.action, "target": target, **executable.goal.describe()}
