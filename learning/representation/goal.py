"""Goals: what must hold for an action or a task to count as achieved (paper, section IV-B).

A state-change goal has one goal belief per object that changed; a belief's criteria are the
object's features that held constant (they pick the object out), its expectation the features it
changed to. A just-do-it goal (the world did not change) has a single belief naming the object
of attention, no expectation, and never holds in advance: it is done regardless of its effect.

Evaluation follows the paper: for each goal belief, find the objects with the criteria features
and check that the expectation features hold. A belief over a class of objects (few criteria)
asks it of every object of the class; one that picks out a single object asks it of that one.
A goal observed in one example (not generalized) describes particular objects, which in another
trial may differ a little (a button moved); :meth:`Goal.holds_for_referents` asks it of the
objects most like the criteria instead.
"""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass, field
from enum import StrEnum
from itertools import combinations as subsets

from learning.representation.world import Features, ObjectBelief, World, changes, has, resolve


class GoalKind(StrEnum):
    """The two kinds of goal of the paper."""

    STATE_CHANGE = "state-change"
    JUST_DO_IT = "just-do-it"


@dataclass(frozen=True, slots=True)
class GoalBelief:
    """Criteria features that pick objects out, expectation features they must come to show."""

    criteria: Features
    expectation: Features = frozenset()
    specificity: int = field(init=False, repr=False, compare=False)
    """How many features the belief constrains; the prior prefers more."""
    _hash: int = field(init=False, repr=False, compare=False)

    def __post_init__(self) -> None:
        # Up to 2^k beliefs per example are built and merged in dicts: count and hash once.
        object.__setattr__(self, "specificity", len(self.criteria) + len(self.expectation))
        object.__setattr__(self, "_hash", hash((self.criteria, self.expectation)))

    def __hash__(self) -> int:
        return self._hash

    def matches(self, belief: ObjectBelief) -> bool:
        """Whether one object meets the criteria."""
        return has(belief, self.criteria)

    def met_by(self, belief: ObjectBelief) -> bool:
        """Whether one object shows the expectation."""
        return has(belief, self.expectation)

    def pending(self, world: World) -> list[str]:
        """The objects that meet the criteria but not yet the expectation, in world order."""
        return [
            object_id
            for object_id, belief in world.items()
            if self.matches(belief) and not self.met_by(belief)
        ]

    def holds(self, world: World) -> bool:
        """Whether some object meets the criteria and every such object shows the expectation."""
        matching = [belief for belief in world.values() if self.matches(belief)]
        return bool(matching) and all(self.met_by(belief) for belief in matching)

    def describe(self) -> dict:
        """Criteria and expectation together as one feature dict, sorted by feature name."""
        return dict(sorted(self.criteria | self.expectation))


@dataclass(frozen=True, slots=True)
class Goal:
    """A goal: its kind and its goal beliefs (one per changed object, or one for just-do-it)."""

    kind: GoalKind
    beliefs: frozenset[GoalBelief]
    specificity: int = field(init=False, repr=False, compare=False)
    """The number of features constrained over all beliefs; the prior prefers more."""
    _hash: int = field(init=False, repr=False, compare=False)

    def __post_init__(self) -> None:
        object.__setattr__(self, "specificity", sum([b.specificity for b in self.beliefs]))
        object.__setattr__(self, "_hash", hash((self.kind, self.beliefs)))

    def __hash__(self) -> int:
        return self._hash

    @classmethod
    def state_change(cls, beliefs: Iterable[GoalBelief]) -> Goal:
        """A state-change goal made of the given beliefs."""
        return cls(GoalKind.STATE_CHANGE, frozenset(beliefs))

    @classmethod
    def just_do_it(cls, attention: Features = frozenset()) -> Goal:
        """A just-do-it goal on the object of attention (none for a whole task)."""
        return cls(GoalKind.JUST_DO_IT, frozenset({GoalBelief(attention)}))

    def holds(self, world: World) -> bool:
        """Whether the whole goal is achieved in ``world`` (a just-do-it goal never is, ahead)."""
        return self.kind is GoalKind.STATE_CHANGE and all(b.holds(world) for b in self.beliefs)

    def holds_for_referents(self, world: World) -> bool:
        """Whether, for each belief, the object most like its criteria shows its expectation
        (a just-do-it goal never holds in advance)."""
        if self.kind is GoalKind.JUST_DO_IT:
            return False
        for belief in self.beliefs:
            referent = resolve(world, belief.criteria)
            if referent is None or not belief.met_by(world[referent]):
                return False
        return True

    def describe(self) -> dict:
        """The goal for reports: ``goal`` (criteria and expectation features) and ``expectation``.

        Each is a feature dict when the goal has one belief, else a list of them.
        """
        beliefs = sorted(self.beliefs, key=lambda b: sorted(b.describe().items(), key=str))
        goal = [b.describe() for b in beliefs]
        expectation = [dict(sorted(b.expectation)) for b in beliefs]
        if len(beliefs) == 1:
            goal, expectation = goal[0], expectation[0]
        return {"kind": str(self.kind), "goal": goal, "expectation": expectation}


def infer_goal(before: World, after: World, attention: Features = frozenset()) -> Goal:
    """The goal an action or task had, read off the world before and after it.

    No change means just-do-it (on the object of attention, if any); otherwise a state-change goal
    with a belief per changed object.
    """
    found = changes(before, after)
    if not found:
        return Goal.just_do_it(attention)
    return Goal.state_change(GoalBelief(c.constant, c.changed) for c in found)


def common_goal_belief(beliefs: Iterable[GoalBelief]) -> GoalBelief:
    """The Common Goal Belief: the criteria and the expectation features all beliefs share."""
    beliefs = list(beliefs)
    if not beliefs:
        raise ValueError("a common goal belief needs at least one goal belief")
    criteria = frozenset.intersection(*(b.criteria for b in beliefs))
    expectation = frozenset.intersection(*(b.expectation for b in beliefs))
    return GoalBelief(criteria, expectation)


def _all_subsets(items: Features) -> list[Features]:
    ordered = sorted(items, key=str)
    return [
        frozenset(chosen)
        for size in range(len(ordered), -1, -1)
        for chosen in subsets(ordered, size)
    ]


def combinations(belief: GoalBelief) -> list[tuple[Features, Features]]:
    """Every sub-belief of ``belief`` that keeps an expectation feature, as (criteria,
    expectation) pairs, ``belief`` itself first; ``GoalBelief(*pair)`` makes one a belief.

    Of the 2^k subsets of the k features, those without an expectation feature are left out: they
    expect no change, so they cannot be the goal of a state change (and would hold everywhere).
    With c criteria and e expectation features that leaves 2^c * (2^e - 1) sub-beliefs. Pairs, not
    beliefs, so that a task can count coverage without building the beliefs it already has.
    """
    criteria = _all_subsets(belief.criteria)
    expectations = [e for e in _all_subsets(belief.expectation) if e]
    return [(c, e) for e in expectations for c in criteria]
