"""Questions the default learner asks when its hypotheses disagree (Cakmak & Thomaz 2012).

Before it acts, the learner looks at what the hypotheses that carry real posterior mass
(``REAL_MASS``) would do in the current world. If they agree, it does not ask. If they disagree,
it proposes the one question whose answer is expected to leave it most confident about what to
do here:

* a label query, "Should I press the green button (too)?": is this object one to act on?
* a feature query, "Does the colour matter?": is this feature one of the goal's criteria?
* a demonstration query, "Can you show me?": when no hypothesis selects anything here;
* after two examples that no hypothesis explains together, "Should I forget the earlier
  example?": which one holds.

A question is known by what it asks (:func:`question_key`: its kind, task, object and feature,
not how many examples there were): once answered it is never asked again (the task keeps it, in the
tasks file too); unanswered, it may come again in a later trial but not in the same one. At most
``MAX_QUESTIONS`` are asked per trial (the caller passes the trial's questions).

An answer becomes evidence in one place, :func:`evidence`, whoever gave it (the teacher in
``leo chat``, a scenario's scripted ``answers``, the automatic teacher): "only the red ones" says
that the colour matters and is red, whatever the question was; to a label query it is a yes
for a red object and a no for any other, to "Does the place matter?" also a no.
"""

from __future__ import annotations

from collections.abc import Collection
from dataclasses import dataclass

from learning.evidence import REAL_MASS, Choice, EvidenceTask
from learning.literal import distinguishing
from learning.space import DONE, EPSILON, NOWHERE, Atom, FeatureEvidence, LabelEvidence
from learning.world import LABEL, FeatureValue, World, features

MAX_QUESTIONS = 2
"""Questions per trial, at most."""
GAIN = 0.05
"""How much a question must be expected to raise the confidence to be worth asking."""

VARYING = frozenset({"state"})
"""Features that change as the robot acts, so they do not name an object in a question."""

LABEL_QUERY = "label"
FEATURE_QUERY = "feature"
DEMONSTRATION_QUERY = "demonstration"
CONTRADICTION_QUERY = "contradiction"


@dataclass(frozen=True)
class Question:
    """One question about a task: its kind, its words, and what it is about.

    ``action`` and ``target`` (an object id of the world it was asked in) for a label query,
    ``feature`` (a feature name) for a feature query; ``world`` is the world it was asked in
    (for a contradiction: the end of the latest example); ``key`` is its :func:`question_key`.
    """

    task: str
    kind: str
    text: str
    key: tuple
    action: str | None = None
    target: str | None = None
    feature: str | None = None
    world: tuple = ()
    too: bool = False
    """A label query about an object beyond what the robot plans to act on ("... too?")."""

    def worded(self, acted: bool) -> str:
        """The words to ask with: "too" only once the robot has acted in this world (before
        anything was done, "Should I press the green button?")."""
        return self.text if acted or not self.too else self.text.removesuffix(" too?") + "?"

    @property
    def subject(self) -> dict[str, FeatureValue] | None:
        """The features of the object a label query is about."""
        return dict(dict(self.world)[self.target]) if self.target is not None else None


@dataclass(frozen=True)
class Reply:
    """The teacher's answer, as the dialog read it: yes or no (``agree``), and/or that a feature
    matters or not (``feature``, ``matters``), and/or "only the <value> ones" (``only``)."""

    agree: bool | None = None
    feature: str | None = None
    matters: bool | None = None
    only: tuple[str, FeatureValue] | None = None


def question_key(
    kind: str, task: str, subject: object = None, feature: str | None = None
) -> tuple:
    """What makes two questions the same question: its kind, task, object (for a label query:
    the action and the features that set the object apart) and feature."""
    return (kind, task, subject, feature)


def propose(
    task: EvidenceTask, world: World, asked: Collection[tuple] = ()
) -> Question | None:
    """The question to ask before acting in ``world``, or None; ``asked``: the keys of the
    questions asked in this trial already (answered or not)."""
    if len(asked) >= MAX_QUESTIONS:
        return None

    def fresh(question: Question) -> bool:
        return question.key not in task.asked and question.key not in asked

    if task.contradiction:
        question = Question(
            task.name, CONTRADICTION_QUERY,
            "That does not fit what you showed me before. Should I forget the earlier example?",
            question_key(CONTRADICTION_QUERY, task.name),
            world=_frozen(task.history[-1].end),
        )
        return question if fresh(question) else None
    choice = task.choice(world)
    real = [b for b, m in choice.behaviours.items() if m >= REAL_MASS]
    if choice.behaviour == NOWHERE:
        question = Question(task.name, DEMONSTRATION_QUERY,
                            f"I can't find what {task.name} is about here. Can you show me?",
                            question_key(DEMONSTRATION_QUERY, task.name))
        return question if fresh(question) else None
    if len(real) < 2:
        return None
    candidates = _label_queries(task, choice, world) + _feature_queries(task, choice, world)
    candidates = [(gain, q) for gain, q in candidates if fresh(q)]
    if not candidates:
        return None
    gain, question = max(candidates, key=lambda c: c[0])
    return question if gain >= choice.confidence + GAIN else None


def evidence(question: Question, reply: Reply) -> list[LabelEvidence | FeatureEvidence]:
    """What an answer to a question says about the task's hypotheses: the one mapping from a
    teacher's answer to evidence. "Only the <value> ones" (``only``) is "the feature matters and
    its value is <value>" to any question, and decides a label query by the object's own value
    (a "no" before it is the teacher's "not like that", not "the feature does not matter");
    asked whether another feature matters, it also says that one does not."""
    if reply.only is not None:
        name, value = reply.only
        found: list[LabelEvidence | FeatureEvidence] = [FeatureEvidence(name, True, value)]
        if question.kind == LABEL_QUERY:
            found.append(_label(question, (question.subject or {}).get(name) == value))
        if question.kind == FEATURE_QUERY and question.feature != name:
            found.append(FeatureEvidence(question.feature, False))  # "just the red ones"
        return found
    found = []
    if question.kind == LABEL_QUERY and reply.agree is not None:
        found.append(_label(question, reply.agree))
    if question.kind == FEATURE_QUERY and reply.agree is not None and reply.feature is None:
        found.append(FeatureEvidence(question.feature, reply.agree))
    if reply.feature is not None and reply.matters is not None:
        found.append(FeatureEvidence(reply.feature, reply.matters))
    return found


def _label(question: Question, pending: bool) -> LabelEvidence:
    """A label query's answer: whether its object is one to act on, in the world asked in."""
    subject = dict(question.world)[question.target]
    return LabelEvidence(question.action, subject, question.world, question.target, pending)


def _expected_confidence(atoms: tuple[Atom, ...], agrees) -> float:
    """The confidence expected after the answer: each answer's probability (its share of the
    mass) times the confidence it would leave."""
    total = sum(a.mass for a in atoms)
    expected = 0.0
    for answer in (True, False):
        weights: dict = {}
        for atom in atoms:
            weight = atom.mass if agrees(atom) == answer else atom.mass * EPSILON
            weights[atom.behaviour] = weights.get(atom.behaviour, 0.0) + weight
        acting = {b: w for b, w in weights.items() if b != NOWHERE} or weights
        mass = sum(a.mass for a in atoms if agrees(a) == answer)
        expected += (mass / total) * max(acting.values()) / sum(weights.values())
    return expected


def _label_queries(task: EvidenceTask, choice: Choice, world: World) -> list:
    targets = sorted(
        {pair for b in choice.behaviours if isinstance(b, frozenset) for pair in b}, key=str
    )
    found = []
    frozen = _frozen(world)
    for action, target in targets:
        if target is None or target not in world:
            continue

        def acts(atom: Atom, pair=(action, target)) -> bool:
            return isinstance(atom.behaviour, frozenset) and pair in atom.behaviour

        planned = isinstance(choice.behaviour, frozenset)
        too = planned and (action, target) not in choice.behaviour and choice.behaviour != DONE
        words = describe(world, target)
        text = f"Should I {action} {words}{' too' if too else ''}?"
        key = question_key(LABEL_QUERY, task.name,
                           (action, tuple(sorted(_identity(world, target).items()))))
        question = Question(task.name, LABEL_QUERY, text, key, action, target, world=frozen,
                            too=too)
        found.append((_expected_confidence(choice.atoms, acts), question))
    return found


def _feature_queries(task: EvidenceTask, choice: Choice, world: World) -> list:
    names = sorted({name for a in choice.atoms for name, _ in a.criteria if name != LABEL})
    found = []
    for name in names:

        def uses(atom: Atom, name=name) -> bool:
            return any(n == name for n, _ in atom.criteria)

        if all(uses(a) for a in choice.atoms) or not any(uses(a) for a in choice.atoms):
            continue
        text = f"Does the {_FEATURE_WORDS.get(name, name)} matter?"
        key = question_key(FEATURE_QUERY, task.name, feature=name)
        question = Question(task.name, FEATURE_QUERY, text, key, feature=name)
        found.append((_expected_confidence(choice.atoms, uses), question))
    return found


_FEATURE_WORDS = {"color": "colour", "location": "place"}


def _frozen(world: World) -> tuple:
    return tuple((i, features(b)) for i, b in world.items())


def _identity(world: World, target: str) -> dict:
    """The features that set an object apart here (not its state, which a press changes)."""
    return dict(distinguishing(features(world[target]), world, VARYING))


def describe(world: World, target: str) -> str:
    """An object in words, by what sets it apart here: "the green button", "button A", "the
    red button on the right"."""
    belief = world[target]
    identity = _identity(world, target)
    noun = str(belief.get("type", "one"))
    if LABEL in identity:
        return f"{noun} {identity[LABEL]}"
    words = ["the"]
    if "color" in identity:
        words.append(str(identity["color"]))
    words.append(noun)
    if "location" in identity:
        place = identity["location"]
        words.append("in the middle" if place == "middle" else f"on the {place}")
    others = [f"{v}" for k, v in sorted(identity.items()) if k not in ("color", "location")]
    return " ".join(words + (["with " + ", ".join(others)] if others else []))


def resolve_contradiction(task: EvidenceTask, latest_holds: bool) -> list[int]:
    """The examples to keep after "Should I forget the earlier example?": yes (the latest
    holds) keeps it and the earlier ones it can be explained together with; no drops it."""
    last = task.examples - 1
    if not latest_holds:
        return list(range(last))
    keep = []
    for index, example in enumerate(task.history[:last]):
        pair = EvidenceTask(task.name, [example, task.history[last]])
        if not pair.contradiction:
            keep.append(index)
    return [*keep, last]
