"""A task learned by the default learner: its examples and answers as evidence (issue 9).

Beyond the paper's task (:mod:`learning.tasks.task`):

* An example is consistent with a generalized hypothesis only if every object it changed meets
  the criteria and came to show the expectation (the paper's coverage) *and* the goal holds in
  the example's end state: an object the criteria select that ended without the expectation,
  while the teacher said the task was done, counts against the hypothesis.
* Where no generalized hypothesis survives an example, its literal hypothesis
  (:func:`learning.hypotheses.literal.literal`) stands for it.
* The teacher's answers to questions are evidence too, kept with the task.
* The confidence Leo acts on in a world is the posterior mass of the hypotheses that would do
  the same thing there (:meth:`EvidenceTask.choice`).
* Examples that no hypothesis explains together are noticed (:attr:`EvidenceTask.contradiction`).
"""

from __future__ import annotations

from collections import Counter
from dataclasses import dataclass, field

from learning.hypotheses.choice import TENTATIVE_BELOW
from learning.hypotheses.expansion import Example, expand
from learning.hypotheses.hypothesis import Hypothesis
from learning.hypotheses.literal import literal
from learning.hypotheses.space import (
    DONE,
    NOWHERE,
    Answer,
    Atom,
    Behaviour,
    GeneralEvidence,
    LabelEvidence,
    Still,
    general_atoms,
    literal_atom,
    literal_behaviour,
    literal_specificity,
    specificity,
)
from learning.representation.goal import Goal, GoalBelief
from learning.representation.world import World, changes, features

REAL_MASS = 0.1
"""The posterior share a behaviour needs to count as a real alternative (to act on, or to ask
about)."""


@dataclass(frozen=True)
class Choice:
    """What to do for a task in one world: the hypothesis to execute, the confidence of item 2
    (posterior mass of the hypotheses that would do the same here), its behaviour, and every
    behaviour with its mass (summing to one)."""

    hypothesis: Hypothesis
    confidence: float
    behaviour: Behaviour
    behaviours: dict[Behaviour, float]
    atoms: tuple[Atom, ...]

    @property
    def tentative(self) -> bool:
        return self.confidence < TENTATIVE_BELOW


_LISTED = 24
"""Up to how many CGB features (over all examples) :meth:`EvidenceTask.posterior` lists
hypotheses with features of different names apart."""
_CACHED = 8
"""How many worlds' atoms a task keeps until its evidence changes."""


def _frozen(world: World) -> frozenset:
    return frozenset((i, features(b)) for i, b in world.items())


def _key(example: Example) -> tuple:
    return _frozen(example.start), _frozen(example.end), example.steps


@dataclass
class EvidenceTask:
    """A named task of the default learner: its examples, answers and the questions asked."""

    name: str
    history: list[Example] = field(default_factory=list)
    answers: list[Answer] = field(default_factory=list)
    asked: list[tuple] = field(default_factory=list)
    _cache: dict = field(default_factory=dict, init=False, repr=False, compare=False)
    _evidence: tuple | None = field(default=None, init=False, repr=False, compare=False)

    @property
    def examples(self) -> int:
        """How many examples the task has had."""
        return len(self.history)

    def add_example(self, example: Example) -> None:
        """One more example (taught, or a confirmed or refined attempt)."""
        self.history.append(example)
        self._forget_sums()

    def add_answer(self, answer: Answer) -> None:
        """What the teacher said (an answer) or undid (a correction), as evidence."""
        self.answers.append(answer)
        self._forget_sums()

    def note_asked(self, asked: tuple) -> None:
        """Remember an answered question (its key), so it is never asked again."""
        if asked not in self.asked:
            self.asked.append(asked)

    def forget(self, keep: list[int]) -> None:
        """Keep only the examples at these positions (after a contradiction is resolved)."""
        self.history = [self.history[i] for i in keep]
        self._forget_sums()

    def _forget_sums(self) -> None:
        self._cache = {}
        self._evidence = None

    # -- the space ----------------------------------------------------------------------

    def atoms(self, world: World | None = None) -> list[Atom]:
        """Every atom of the hypothesis space, with its behaviour in ``world`` if given."""
        key = None if world is None else _frozen(world)
        if key in self._cache:
            return self._cache[key]
        general, literals, fallback, base, largest, still = self._prepared()
        n = self.examples
        atoms = []
        for action in sorted({e.action for e in general}):
            atoms += general_atoms(action, general, self.answers, n, base, largest, world,
                                   still=still)
        for hypothesis in fallback:
            atoms.append(literal_atom(hypothesis, _literal_coverage(hypothesis, literals, still),
                                      self.answers, n, base, largest, world))
        if len(self._cache) >= _CACHED:
            self._cache.clear()
        self._cache[key] = atoms
        return atoms

    def _prepared(self) -> tuple:
        """What the examples say, whatever the world: the generalizable examples (identical
        ones counted once), the literal hypotheses, the prior's base and largest specificity,
        and the examples in which nothing was done (:class:`Still`). Kept until the evidence
        changes."""
        if self._evidence is not None:
            return self._evidence
        if not self.history:
            raise ValueError(f"task {self.name!r} has no examples yet")
        groups: Counter = Counter()
        first: dict[tuple, Example] = {}
        for example in self.history:
            key = _key(example)
            groups[key] += 1
            first.setdefault(key, example)
        general: list[GeneralEvidence] = []
        literals: Counter[Hypothesis] = Counter()
        fallback: list[Hypothesis] = []
        still: list[Still] = []
        for key, count in groups.items():
            example = first[key]
            own = literal(example)
            literals[own] += count
            expansion = expand(example)
            if expansion.cgb is None:
                fallback.append(own)
                if not example.steps and not changes(example.start, example.end):
                    end = tuple(features(b) for b in example.end.values())
                    still.append(Still(end, own, count))
                continue
            end = tuple(features(b) for b in example.end.values())
            evidence = GeneralEvidence(expansion.action, expansion.cgb.criteria,
                                       expansion.cgb.expectation, end, count)
            general.append(evidence)
            if not _survives(evidence):
                fallback.append(own)
        fallback = list(dict.fromkeys(fallback))
        largest = max(
            [specificity(e.criteria | e.expectation) for e in general]
            + [literal_specificity(h) for h in fallback]
        ) or 1.0
        self._evidence = (general, literals, fallback, 1.0 + 1.0 / self.examples, largest,
                          tuple(still))
        return self._evidence

    def best(self) -> tuple[Hypothesis, float]:
        """The most probable hypothesis and its posterior share."""
        atoms = self.atoms()
        top = max(atoms, key=lambda a: a.best_weight)
        return top.best, top.best_weight / sum(a.mass for a in atoms)

    def posterior(self) -> dict[Hypothesis, float]:
        """The posterior share of each atom's most specific member, features of different
        names kept apart (so that "red" and "left" are listed apart even where every red object
        was on the left) when there are few enough features to list them."""
        general, literals, fallback, base, largest, still = self._prepared()
        names = frozenset(f[0] for e in general for f in e.criteria)
        atoms = []
        if sum(len(e.criteria) + len(e.expectation) for e in general) <= _LISTED:
            for action in sorted({e.action for e in general}):
                atoms += general_atoms(action, general, self.answers, self.examples, base,
                                       largest, None, names, still)
            for hypothesis in fallback:
                atoms.append(literal_atom(hypothesis,
                                          _literal_coverage(hypothesis, literals, still),
                                          self.answers, self.examples, base, largest, None))
        else:
            atoms = self.atoms()
        total = sum(a.mass for a in atoms)
        return {a.best: a.best_weight / total for a in atoms}

    def choice(self, world: World) -> Choice:
        """What to do in ``world``: the behaviour with the most posterior mass among those that
        act on something here, done by its likeliest member; NOWHERE (Leo cannot find what the
        task is about) when none of those carries real mass (``REAL_MASS``). A behaviour that
        does what the teacher refused in this very world is never chosen."""
        atoms = self.atoms(world)
        total = sum(a.mass for a in atoms)
        mass: dict[Behaviour, float] = {}
        leader: dict[Behaviour, Atom] = {}
        for atom in atoms:
            mass[atom.behaviour] = mass.get(atom.behaviour, 0.0) + atom.mass / total
            known = leader.get(atom.behaviour)
            if known is None or atom.best_weight > known.best_weight:
                leader[atom.behaviour] = atom
        undone = self._refused(world)
        allowed = [b for b in mass if not (isinstance(b, frozenset) and b & undone)]
        somewhere = [b for b in allowed if b != NOWHERE and mass[b] >= REAL_MASS]
        if not somewhere:
            somewhere = [NOWHERE] if NOWHERE in mass or not allowed else allowed
        behaviour = max(somewhere, key=mass.get)
        if behaviour not in leader:  # everything that acts here was refused: nothing to do
            return Choice(Hypothesis((), Goal.just_do_it()), 0.0, NOWHERE, mass, tuple(atoms))
        return Choice(leader[behaviour].best, mass[behaviour], behaviour, mass, tuple(atoms))

    def _refused(self, world: World) -> frozenset:
        """The (action, object id) pairs the teacher refused in exactly this world ("No" to
        "Should I press it?", or a press undone after "Not quite"): never done here again."""
        here = _frozen(world)
        return frozenset(
            (a.action, a.subject_id) for a in self.answers
            if isinstance(a, LabelEvidence) and not a.pending and frozenset(a.world) == here
        )

    @property
    def contradiction(self) -> bool:
        """Whether no hypothesis is consistent with every example."""
        if self.examples < 2:
            return False
        return max(a.coverage for a in self.atoms()) < self.examples

    def coverage(self, hypothesis: Hypothesis) -> int:
        """How many examples are consistent with ``hypothesis``'s atom (0 if not one)."""
        for atom in self.atoms():
            if atom.best == hypothesis:
                return atom.coverage
        return 0

    def summary(self) -> dict:
        """The task for reports, with the keys of :meth:`learning.tasks.task.Task.summary`."""
        best, share = self.best()
        atoms = self.atoms()
        return {
            "task": self.name,
            "best_hypothesis": {**best.describe(), "coverage": self.coverage(best)},
            "confidence": share,
            "tentative": share < TENTATIVE_BELOW,
            "examples": self.examples,
            "hypotheses": sum(a.members for a in atoms),
            "contradiction": self.contradiction,
        }


def _literal_coverage(hypothesis: Hypothesis, literals: Counter, still: tuple[Still, ...]) -> int:
    """The examples a literal hypothesis explains: its own, and each example in which nothing
    was done where its goal already held."""
    return literals[hypothesis] + sum(
        s.count for s in still
        if s.literal != hypothesis
        and literal_behaviour(hypothesis, {str(i): dict(f) for i, f in enumerate(s.end)}) == DONE
    )


def _survives(evidence: GeneralEvidence) -> bool:
    """Whether some generalized hypothesis of the example is consistent with its end state: the
    full criteria with one expectation feature is its best chance."""
    for feature in evidence.expectation:
        belief = GoalBelief(evidence.criteria, frozenset((feature,)))
        if all(not belief.matches(dict(o)) or belief.met_by(dict(o)) for o in evidence.end):
            return True
    return False
