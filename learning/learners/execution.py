"""Executing a task on a focus stack (paper, section IV-D), one primitive action at a time.

The task's executables are expanded onto a stack and worked through from the top. A (sub-)task
is tested before its executables are pushed: an achieved goal needs nothing. An abstract action
is applied to each object that meets its goal's criteria but not yet the expectation, so a
partly done world is only completed. Every call of :meth:`Execution.next` looks at the world
anew and hands out a single primitive action request.

Commitment: an action whose expectation did not come about (a press that did not light) is
done again on the same object, up to ``max_attempts`` times; then the execution gives up on that
object, records why in :attr:`Execution.gave_up`, and carries on with the rest.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field

from learning.errors import ExecutionError
from learning.hypotheses.choice import TENTATIVE_BELOW
from learning.hypotheses.expansion import Example
from learning.hypotheses.hypothesis import Hypothesis
from learning.hypotheses.space import find
from learning.representation.action import Action
from learning.representation.executable import (
    AbstractAction,
    Executable,
    PrimitiveStep,
    SubtaskStep,
    primitive_step,
)
from learning.representation.goal import Goal, GoalKind
from learning.representation.world import World, resolve, snapshot

MAX_ATTEMPTS = 3


@dataclass(frozen=True)
class GiveUp:
    """An object the execution stopped trying to change, and why."""

    target: str | None
    action: str
    attempts: int
    message: str


@dataclass
class _TaskFrame:
    """A task or sub-task: tests its goal, then pushes its executables once."""

    depth: int
    name: str
    hypothesis: Hypothesis
    lineage: tuple[str, ...]
    expanded: bool = False

    def advance(self, world: World, execution: Execution) -> Result:
        if self.expanded:
            return None
        if execution.strict and not self.hypothesis.selects(world):
            execution.give_up(None, self.hypothesis.executable, 0, self.hypothesis.goal)
            return None
        if self.hypothesis.achieved(world, strict=execution.strict):
            return None
        self.expanded = True
        return [execution.frame_for(e, self) for e in self.hypothesis.executables]


@dataclass
class _AbstractFrame:
    """The generalized action, applied to every object still short of the goal."""

    depth: int
    action: str
    goal: Goal
    attempts: dict[str, int] = field(default_factory=dict)
    abandoned: set[str] = field(default_factory=set)
    last: str | None = None

    def advance(self, world: World, execution: Execution) -> Result:
        pending = [
            object_id
            for belief in self.goal.beliefs
            for object_id in belief.pending(world)
            if object_id not in self.abandoned
        ]
        while pending:
            target = self.last if self.last in pending else pending[0]
            tried = self.attempts.get(target, 0)
            if tried < execution.max_attempts:
                self.attempts[target] = tried + 1
                self.last = target
                return Action(self.action, target)
            execution.give_up(target, self.action, tried, self.goal)
            self.abandoned.add(target)
            pending = [object_id for object_id in pending if object_id != target]
        return None


@dataclass
class _PrimitiveFrame:
    """A recorded primitive action, re-aimed at the object most like the one it was done on."""

    depth: int
    step: PrimitiveStep
    target: str | None = None
    attempts: int = 0

    def advance(self, world: World, execution: Execution) -> Result:
        goal = self.step.goal
        holds = goal.holds if execution.strict else goal.holds_for_referents
        if self.attempts == 0:
            if holds(world):
                return None
            if self.step.target is not None:
                self.target = execution.find(world, self.step)
                if self.target is None:
                    execution.give_up(None, self.step.action, 0, goal)
                    return None
        elif goal.kind is GoalKind.JUST_DO_IT or holds(world):
            return None
        elif self.attempts >= execution.max_attempts:
            execution.give_up(self.target, self.step.action, self.attempts, goal)
            return None
        self.attempts += 1
        return Action(self.step.action, self.target)


_Frame = _TaskFrame | _AbstractFrame | _PrimitiveFrame
Result = Action | list[_Frame] | None
"""What a frame yields: an action to hand out, frames to push, or None when it is finished."""


class Execution:
    """One execution of a task's best hypothesis; call :meth:`next` with each new world."""

    def __init__(
        self,
        task: str,
        hypothesis: Hypothesis,
        confidence: float,
        world: World,
        resolve_task: Callable[[str], Hypothesis],
        max_attempts: int = MAX_ATTEMPTS,
        strict: bool = False,
    ) -> None:
        self.task = task
        self.strict = strict
        """Default learner: a recorded step's object must show every feature it was taught by,
        and a (sub-)task that selects nothing here gives up instead of passing as done."""
        self.hypothesis = hypothesis
        self.confidence = confidence
        self.max_attempts = max_attempts
        self.start = snapshot(world)
        self.world = self.start
        self.actions: list[Action] = []
        self.gave_up: list[GiveUp] = []
        self.steps: list[PrimitiveStep | SubtaskStep] = []
        self.targets: list[str | None] = []
        """The object id each of :attr:`steps` was done on (None: a sub-task)."""
        self.done = False
        self._resolve_task = resolve_task
        self._stack: list[_Frame] = [_TaskFrame(0, task, hypothesis, (task,))]
        self._pending: tuple[Action, World, bool] | None = None

    @property
    def tentative(self) -> bool:
        """Whether confidence is low (< .5) and the robot should act tentatively."""
        return self.confidence < TENTATIVE_BELOW

    @property
    def achieved(self) -> bool:
        """Whether the last world seen meets the goal (for just-do-it: all was done)."""
        if self.hypothesis.goal.kind is GoalKind.JUST_DO_IT:
            return self.done and not self.gave_up
        return self.hypothesis.achieved(self.world)

    def next(self, world: World) -> Action | None:
        """The next primitive action request for ``world``, or None when the task is done."""
        self.observe(world)
        while self._stack and not self.done:
            frame = self._stack[-1]
            result = frame.advance(self.world, self)
            if result is None:
                self._stack.pop()
                if isinstance(frame, _TaskFrame) and frame.depth == 1:
                    self.steps.append(SubtaskStep(frame.name))
                    self.targets.append(None)
            elif isinstance(result, list):
                self._stack.extend(reversed(result))
            else:
                self._pending = (result, self.world, frame.depth == 1)
                self.actions.append(result)
                return result
        self.done = True
        return None

    def observe(self, world: World) -> None:
        """Take in the world after the last action handed out (done by :meth:`next` itself)."""
        self.world = snapshot(world)
        if self._pending is not None:
            action, before, top_level = self._pending
            if top_level:
                self.steps.append(primitive_step(action, before, self.world))
                self.targets.append(action.target)
            self._pending = None

    def example(self) -> Example:
        """The attempt so far as a task example: start world, last world, top-level steps."""
        return Example(self.start, self.world, tuple(self.steps))

    def find(self, world: World, step: PrimitiveStep) -> str | None:
        """The object a recorded step is to be done on in ``world``: the most alike (paper),
        or one showing all of its taught features (strict)."""
        if not self.strict:
            return resolve(world, step.target)
        expectation = frozenset().union(*(b.expectation for b in step.goal.beliefs))
        return find(world, step.target, expectation)

    def frame_for(self, executable: Executable, parent: _TaskFrame) -> _Frame:
        """The stack frame that carries out one executable of ``parent``'s hypothesis."""
        depth = parent.depth + 1
        if isinstance(executable, AbstractAction):
            return _AbstractFrame(depth, executable.action, parent.hypothesis.goal)
        if isinstance(executable, PrimitiveStep):
            return _PrimitiveFrame(depth, executable)
        if executable.name in parent.lineage:
            cycle = " -> ".join((*parent.lineage, executable.name))
            raise ExecutionError(f"task {executable.name!r} contains itself: {cycle}")
        hypothesis = self._resolve_task(executable.name)
        return _TaskFrame(depth, executable.name, hypothesis, (*parent.lineage, executable.name))

    def give_up(self, target: str | None, action: str, attempts: int, goal: Goal) -> None:
        """Record that ``target`` is abandoned, with a message saying what did not work."""
        wanted = goal.describe()["expectation"]
        if target is None and self.strict:
            message = f"{action}: no object here is like {_shown(goal)}"
        elif target is None:
            message = f"{action}: no object in this world is like the one it was done on"
        else:
            message = (
                f"gave up on {target}: {action} did not bring about {wanted} "
                f"after {attempts} attempts"
            )
        self.gave_up.append(GiveUp(target, action, attempts, message))


def _shown(goal: Goal) -> str:
    """The objects a goal is about, in words ("the one with color=red, location=right")."""
    criteria = sorted({f for b in goal.beliefs for f in b.criteria}, key=str)
    if not criteria:
        return "the one it was done on"
    return "the one with " + ", ".join(f"{name}={value}" for name, value in criteria)
