"""The literal hypothesis of one example: its steps as taught, each object found by what set it
apart when it was taught (the default learner's fallback where nothing general survives).

"Press the blue button, press the red button" with a green one left OFF is the task "those two",
not "every button": the literal hypothesis keeps exactly those objects. It names each by the
features that distinguished it among the objects of the example's start world, preferring what
an object is (its label, then its other features) to where it is, so that the task carries over
to a new layout; place is used only where it was needed to tell the object apart.
"""

from __future__ import annotations

from learning.hypotheses.expansion import Example
from learning.hypotheses.hypothesis import Hypothesis
from learning.representation.executable import PrimitiveStep, SubtaskStep
from learning.representation.goal import Goal, GoalBelief, GoalKind
from learning.representation.world import LABEL, Features, ObjectBelief, World, changes, has

LOCATION = "location"


def _preference(name: str) -> tuple[int, str]:
    """Label first, then features by name, place last."""
    return (0 if name == LABEL else 2 if name == LOCATION else 1, name)


def distinguishing(target: Features, world: World, varying: frozenset[str]) -> Features:
    """The fewest preferred features of ``target`` that together set it apart from every other
    object of ``world``; ``varying`` names features that change (e.g. ``state``), which cannot
    identify an object. A feature no other object lacks (e.g. ``type``) is not needed."""
    stable = sorted((f for f in target if f[0] not in varying), key=lambda f: _preference(f[0]))
    others = [b for b in world.values() if not has(b, frozenset(stable))]
    chosen = []
    for feature in stable:
        if not others:
            break
        sharing = [b for b in others if has(b, frozenset((feature,)))]
        if len(sharing) < len(others):
            chosen.append(feature)
            others = sharing
    return frozenset(chosen)


def varying_features(example: Example) -> frozenset[str]:
    """The names of the features any object changed during the example (e.g. ``state``), over
    the whole example or in any one step (a press undone later changed ``state`` too)."""
    overall = {name for c in changes(example.start, example.end) for name, _ in c.changed}
    stepwise = {
        name
        for step in example.steps
        if isinstance(step, PrimitiveStep)
        for belief in step.goal.beliefs
        for name, _ in belief.expectation
    }
    return frozenset(overall | stepwise)


def literal(example: Example) -> Hypothesis:
    """The example's literal hypothesis: its steps re-aimed at distinguishing features, its goal
    the changed objects' expectations on those features."""
    varying = varying_features(example)
    steps = tuple(_step(step, example.start, varying) for step in example.steps)
    found = changes(example.start, example.end)
    if not found:
        return Hypothesis(steps, Goal.just_do_it())
    beliefs = []
    for change in found:
        identity = _identity(example.start[change.object_id])
        beliefs.append(GoalBelief(distinguishing(identity, example.start, varying), change.changed))
    return Hypothesis(steps, Goal.state_change(beliefs))


def _identity(belief: ObjectBelief) -> Features:
    return frozenset(belief.items())


def _step(step: PrimitiveStep | SubtaskStep, start: World, varying: frozenset[str]):
    if isinstance(step, SubtaskStep) or step.target is None:
        return step
    goal = step.goal
    expected = {name for b in goal.beliefs for name, _ in b.expectation}
    # A feature the step's goal changes cannot also name its object: that goal could not hold.
    target = distinguishing(step.target, start, varying | expected)
    if goal.kind is GoalKind.JUST_DO_IT:
        return PrimitiveStep(step.action, target, Goal.just_do_it(target))
    (belief, *rest) = goal.beliefs
    if rest or not has(dict(step.target), belief.criteria):
        # The step changed other objects than its target: keep the goal it observed.
        return PrimitiveStep(step.action, target, goal)
    return PrimitiveStep(
        step.action, target, Goal.state_change([GoalBelief(target, belief.expectation)])
    )

