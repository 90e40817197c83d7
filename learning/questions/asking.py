"""Which question the default learner asks when its hypotheses disagree (Cakmak & Thomaz 2012).

Before it acts, the learner looks at what the hypotheses that carry real posterior mass
(``REAL_MASS``) would do in the current world. If they agree, it does not ask. If they disagree,
it proposes the one question whose answer is expected to leave it most confident about what to
do here:

* a label query, "Should I press the green button (too)?": is this object one to act on?
* a feature query, "Does the colour matter?": is this feature one of the goal's criteria?
* a demonstration query, "Can you show me?": when no hypothesis selects anything here;
* after two examples that no hypothesis explains together, "Should I forget the earlier
  example?": which one holds.

Once answered a question is never asked again; unanswered, it may come again in a later trial
but not in the same one. At most ``MAX_QUESTIONS`` are asked per trial (the caller passes the
trial's questions).
"""

from __future__ import annotations

from collections.abc import Collection

from learning.hypotheses.literal import distinguishing
from learning.hypotheses.space import DONE, EPSILON, NOWHERE, Atom
from learning.questions.question import (
    CONTRADICTION_QUERY,
    DEMONSTRATION_QUERY,
    FEATURE_QUERY,
    LABEL_QUERY,
    Question,
    question_key,
)
from learning.representation.world import LABEL, World, features
from learning.tasks.evidence import REAL_MASS, Choice, EvidenceTask

MAX_QUESTIONS = 2
"""Questions per trial, at most."""
GAIN = 0.05
"""How much a question must be expected to raise the confidence to be worth asking."""

VARYING = frozenset({"state"})
"""Features that change as the robot acts, so they do not name an object in a question."""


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
    for action, target in targets:
        if target is None or target not in world:
            continue

        def acts(atom: Atom, pair=(action, target)) -> bool:
            return isinstance(atom.behaviour, frozenset) and pair in atom.behaviour

        planned = isinstance(choice.behaviour, frozenset)
        too = planned and (action, target) not in choice.behaviour and choice.behaviour != DONE
        question = label_query(task.name, action, target, world, too)
        found.append((_expected_confidence(choice.atoms, acts), question))
    return found


def label_query(name: str, action: str, target: str, world: World,
                too: bool = False) -> Question:
    """The label query "Should I <action> <target> (too)?" about task ``name`` in ``world``.

    Also the question a teacher answers unasked when they correct what the robot did: "No,
    this one" (pointing at another object) after it pressed the green button is "no" to
    "Should I press the green button?" in the world it pressed it in, taken as evidence by
    :func:`~learning.questions.answers.evidence` like any answer."""
    words = describe(world, target)
    text = f"Should I {action} {words}{' too' if too else ''}?"
    key = question_key(LABEL_QUERY, name, (action, tuple(sorted(_identity(world, target).items()))))
    return Question(name, LABEL_QUERY, text, key, action, target, world=_frozen(world), too=too)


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
