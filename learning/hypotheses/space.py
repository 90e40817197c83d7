"""The default learner's hypothesis space, summed exactly without listing every hypothesis.

A task's generalized hypotheses are "apply action A until (C, E) holds" for every criteria set C
and non-empty expectation set E inside some example's Common Goal Belief: up to 2^k of them.
Everything the evidence and the current world can say about such a hypothesis (which examples
it explains, which answers it agrees with, which objects it would act on here) depends only on
which objects carry each of its features. Features carried by exactly the same objects (and
standing in the same examples' CGBs) form a *block*; a hypothesis matters only through which
blocks it draws on, so the space is summed block by block: a block of m features stands for
its 2^m - 1 non-empty subsets at once, with their prior mass in closed form. The space is exact;
only the enumeration is over blocks, not features (k = 16 features in two blocks: 3 sums).

Posterior weight of a hypothesis h (unnormalised)::

    P(h) * EPSILON ** misses(h),   P(h) = (1 + 1/n) ** (s(h) / S)

with the paper's specificity prior (``s`` weighted: a place feature counts ``PLACE_WEIGHT``,
since a layout changes between trials and what an object *is* carries over) and a likelihood
that lets an inconsistent example or answer count against h with the odds of a teacher's slip,
``EPSILON``, instead of the paper's coverage share (which keeps inconsistent hypotheses at
``(n - 1) / n`` forever).
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from dataclasses import dataclass
from itertools import product

from learning.hypotheses.expansion import generalized
from learning.hypotheses.hypothesis import Hypothesis
from learning.representation.executable import AbstractAction, PrimitiveStep, SubtaskStep
from learning.representation.goal import GoalBelief, GoalKind
from learning.representation.world import Feature, Features, World, features, has

EPSILON = 0.02
"""Odds that one example or answer of the teacher's is a slip (counts against a hypothesis)."""
PLACE_WEIGHT = 0.5
"""How much a place feature counts in a hypothesis's specificity, beside 1 for any other."""
PLACE = "location"

DONE = "done"
"""The behaviour of a hypothesis whose goal already holds here."""
NOWHERE = "nowhere"
"""The behaviour of a hypothesis that selects no object here."""
Behaviour = frozenset | str
"""What a hypothesis would do in a world: the (action, object id) pairs, DONE or NOWHERE."""


def feature_weight(feature: Feature) -> float:
    """One feature's share of a hypothesis's specificity."""
    return PLACE_WEIGHT if feature[0] == PLACE else 1.0


def specificity(items: Iterable[Feature]) -> float:
    """The weighted number of features."""
    return sum(feature_weight(f) for f in items)


@dataclass(frozen=True)
class GeneralEvidence:
    """One generalizable example: its action, its CGB and its end state, ``count`` times."""

    action: str
    criteria: Features
    expectation: Features
    end: tuple[Features, ...]
    count: int


@dataclass(frozen=True)
class LabelEvidence:
    """An answer to "Should I <action> <object>?": whether that object is one to act on."""

    action: str
    subject: Features
    world: tuple[tuple[str, Features], ...]
    subject_id: str
    pending: bool


@dataclass(frozen=True)
class FeatureEvidence:
    """An answer to "Does the <name> matter?" (``value``: "only the red ones")."""

    name: str
    matters: bool
    value: object = None

    def agrees(self, criteria: Features) -> bool:
        """Whether a hypothesis with these criteria agrees with the answer."""
        if self.value is not None:
            return (self.name, self.value) in criteria
        return any(name == self.name for name, _ in criteria) == self.matters


Answer = LabelEvidence | FeatureEvidence


@dataclass(frozen=True)
class Still:
    """An example in which nothing was done and nothing changed, ``count`` times: the teacher
    saying the task already held in its end state (a correction that undid all Leo did). A
    generalized hypothesis explains it if its criteria select some object there and its goal
    holds; a literal one if its goal holds there."""

    end: tuple[Features, ...]
    literal: Hypothesis
    count: int


@dataclass(frozen=True)
class Atom:
    """Hypotheses that agree on everything the evidence and the world can show: their summed
    weight, their most specific member and what they would do here."""

    mass: float
    best: Hypothesis
    best_weight: float
    behaviour: Behaviour
    criteria: Features
    coverage: int
    members: int


@dataclass
class _Block:
    features: list[Feature]
    objects: int
    groups: int

    def sums(self, r: float) -> tuple[float, float]:
        """Prior mass of the block's non-empty subsets, and of the whole block."""
        mass = whole = 1.0
        for f in self.features:
            mass *= 1.0 + r ** feature_weight(f)
            whole *= r ** feature_weight(f)
        return mass - 1.0, whole


def _blocks(
    universe: set[Feature],
    objects: Sequence[Features],
    groups: Sequence[Features],
    split: frozenset[str],
) -> list[_Block]:
    by_signature: dict[tuple, _Block] = {}
    for feature in sorted(universe, key=str):
        present = sum(1 << i for i, o in enumerate(objects) if feature in o)
        member = sum(1 << i for i, g in enumerate(groups) if feature in g)
        key = (present, member, feature[0] if feature[0] in split else None)
        block = by_signature.setdefault(key, _Block([], present, member))
        block.features.append(feature)
    return list(by_signature.values())


def _subsets(blocks: list[_Block], r: float, nonempty: bool):
    """Every choice of blocks: (features, mass, whole weight, objects, groups)."""
    sums = [b.sums(r) for b in blocks]
    for chosen in product((False, True), repeat=len(blocks)):
        if nonempty and not any(chosen):
            continue
        items: list[Feature] = []
        mass = whole = 1.0
        objects = groups = -1
        for take, block, (m, w) in zip(chosen, blocks, sums, strict=True):
            if take:
                items.extend(block.features)
                mass *= m
                whole *= w
                objects &= block.objects
                groups &= block.groups
        yield frozenset(items), mass, whole, objects, groups


def general_atoms(
    action: str,
    evidence: Sequence[GeneralEvidence],
    answers: Sequence[Answer],
    examples: int,
    base: float,
    largest: float,
    world: World | None,
    names: frozenset[str] = frozenset(),
    still: Sequence[Still] = (),
) -> list[Atom]:
    """The atoms of the generalized hypotheses of one action (``names``: feature names whose
    features are kept in blocks of their own, e.g. to list hypotheses one by one; ``still``:
    the examples in which nothing was done)."""
    evidence = [e for e in evidence if e.action == action]
    labels = [a for a in answers if isinstance(a, LabelEvidence) and a.action == action]
    named = [a for a in answers if isinstance(a, FeatureEvidence)]
    ids = list(world) if world is not None else []
    objects: list[Features] = [features(world[i]) for i in ids] if world is not None else []
    here = (1 << len(objects)) - 1
    ends = []
    for e in evidence:
        start = len(objects)
        objects.extend(e.end)
        ends.append(((1 << len(objects)) - 1) ^ ((1 << start) - 1))
    still_ends = []
    for s in still:
        start = len(objects)
        objects.extend(s.end)
        still_ends.append(((1 << len(objects)) - 1) ^ ((1 << start) - 1))
    subject_bits = []
    for a in labels:
        subject_bits.append(1 << len(objects))
        objects.append(a.subject)
    split = frozenset(a.name for a in named) | _splitting_names(evidence, world) | names
    r = base ** (1.0 / largest)
    c_blocks = _blocks({f for e in evidence for f in e.criteria}, objects,
                       [e.criteria for e in evidence], split)
    e_blocks = _blocks({f for e in evidence for f in e.expectation}, objects,
                       [e.expectation for e in evidence], frozenset())
    expectations = list(_subsets(e_blocks, r, nonempty=True))
    atoms = []
    for criteria, c_mass, c_whole, matched, c_groups in _subsets(c_blocks, r, nonempty=False):
        answer_misses = sum(not a.agrees(criteria) for a in named)
        for expected, e_mass, e_whole, shows, e_groups in expectations:
            inside = c_groups & e_groups
            if not inside:
                continue  # in no example's CGB: not a hypothesis of this task
            coverage = sum(
                e.count
                for g, e in enumerate(evidence)
                if inside >> g & 1 and not matched & ends[g] & ~shows
            ) + sum(
                s.count
                for s, bits in zip(still, still_ends, strict=True)
                if matched & bits and not matched & bits & ~shows
            )
            misses = examples - coverage + answer_misses + sum(
                bool(matched & bit and not shows & bit) != a.pending
                for a, bit in zip(labels, subject_bits, strict=True)
            )
            odds = EPSILON**misses
            behaviour = _behaviour(action, ids, matched & here, matched & here & ~shows)
            belief = GoalBelief(criteria, expected)
            atoms.append(Atom(
                c_mass * e_mass * odds, generalized((AbstractAction(action),), belief),
                c_whole * e_whole * odds, behaviour, criteria, coverage,
                _members(c_blocks, criteria) * _members(e_blocks, expected),
            ))
    return atoms


def _members(blocks: list[_Block], chosen: Features) -> int:
    count = 1
    for block in blocks:
        if block.features[0] in chosen:
            count *= 2 ** len(block.features) - 1
    return count


def _splitting_names(evidence: Sequence[GeneralEvidence], world: World | None) -> frozenset[str]:
    """Feature names of the criteria that tell some objects of ``world`` from others: the
    subjects of the feature queries worth asking there."""
    if world is None:
        return frozenset()
    beliefs = list(world.values())
    names = set()
    for e in evidence:
        for feature in e.criteria:
            carriers = sum(has(b, frozenset((feature,))) for b in beliefs)
            if 0 < carriers < len(beliefs) or carriers == 0:
                names.add(feature[0])
    return frozenset(names)


def _behaviour(action: str, ids: list[str], matched: int, pending: int) -> Behaviour:
    if not matched:
        return NOWHERE
    if not pending:
        return DONE
    return frozenset((action, ids[i]) for i in range(len(ids)) if pending >> i & 1)


def find(world: World, target: Features, expectation: Features = frozenset()) -> str | None:
    """The object showing every feature of ``target`` (one still short of ``expectation``
    first), or None."""
    found = [i for i, b in world.items() if has(b, target)]
    waiting = [i for i in found if not has(world[i], expectation)]
    return (waiting or found or [None])[0]


def literal_behaviour(hypothesis: Hypothesis, world: World) -> Behaviour:
    """What a literal hypothesis would do in ``world``."""
    goal = hypothesis.goal
    if goal.kind is GoalKind.STATE_CHANGE and goal.holds(world):
        return DONE
    done = set()
    for step in hypothesis.executables:
        if isinstance(step, SubtaskStep):
            done.add(("do", step.name))
            continue
        if not isinstance(step, PrimitiveStep):
            continue
        if step.goal.kind is GoalKind.STATE_CHANGE and step.goal.holds(world):
            continue
        if step.target is None:
            done.add((step.action, None))
            continue
        expectation = frozenset().union(*(b.expectation for b in step.goal.beliefs))
        target = find(world, step.target, expectation)
        if target is None:
            return NOWHERE
        done.add((step.action, target))
    return frozenset(done) if done else DONE


def literal_atom(
    hypothesis: Hypothesis,
    coverage: int,
    answers: Sequence[Answer],
    examples: int,
    base: float,
    largest: float,
    world: World | None,
) -> Atom:
    """The atom of one literal hypothesis (a hypothesis of its own)."""
    criteria = frozenset().union(*(b.criteria for b in hypothesis.goal.beliefs))
    misses = examples - coverage
    for answer in answers:
        if isinstance(answer, FeatureEvidence):
            misses += not answer.agrees(criteria)
        else:
            acted = literal_behaviour(hypothesis, {i: dict(f) for i, f in answer.world})
            on = isinstance(acted, frozenset) and (answer.action, answer.subject_id) in acted
            misses += on != answer.pending
    weight = base ** (literal_specificity(hypothesis) / largest) * EPSILON**misses
    behaviour = NOWHERE if world is None else literal_behaviour(hypothesis, world)
    return Atom(weight, hypothesis, weight, behaviour, criteria, coverage, 1)


def literal_specificity(hypothesis: Hypothesis) -> float:
    """The weighted number of features a literal hypothesis's goal constrains."""
    return sum(specificity(b.criteria | b.expectation) for b in hypothesis.goal.beliefs)
