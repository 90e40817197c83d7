"""learning: the socially guided task learner of Lockerd & Breazeal, and its Q-learning baseline.

Pure Python (+ numpy for Q-learning); it knows nothing of the robot, so any robot that can
describe its world as object beliefs and carry out named primitive actions can use it.

Rooms, lowest first (each imports only from the rooms below it)
    ``errors``          the error root, ``LearningError``
    ``representation``  worlds, actions, goals, executables (paper, IV-A and IV-B)
    ``hypotheses``      a hypothesis, expansion of an example (IV-C), choice; literal, space
    ``tasks``           a learned task: the paper's ``Task``, the default ``EvidenceTask``
    ``questions``       what to ask and what an answer says (the default learner)
    ``storage``         the tasks file, atomic writes, bounds on what is read
    ``learners``        the ``Learner`` protocol, the tutelage dialog, the paper's and the
                        default learner, execution on a focus stack (IV-D)
    ``qlearning``       the Q-learning baseline (V-B): Table II, and a learner in the loop
    ``bench``           scale benchmarks, beside the library

World states
    ``World``: ``{object_id: {feature: value}}``, e.g. ``{"button0": {"type": "button",
    "color": "red", "location": "left", "state": "OFF"}}``. Ids are stable within a trial only;
    everything learned is in features. ``label(world, object_id, name) -> world`` names an
    object ("This is button A"): it gains the feature ``label=name``, usable as a criterion.

Actions
    ``Action(name, target=None)``: a primitive action request or record ("press", "point",
    "look"), ``target`` an object id of the current world.

The learners (``Learner``: the protocol every front end calls, ``learning.learners.protocol``)
    ``DefaultLearner(tasks=(), max_attempts=3)``, ``PaperLearner(...)`` (section IV as written),
    ``learning.qlearning.qlearner.QLearner(seed)`` (Q-learning in the loop);
    ``TaskLearner(mode=...)`` makes one of the first two by name. Capability flags ``asks``,
    ``explains``, ``explores``.
    ``begin(name, world)``                 "Let's learn X" (for a known X: a new example of it;
                                           inside another lesson: a sub-task of it)
    ``record_action(action, before, after)`` an action the teacher led the robot through
    ``record_subtask(name)``               a known task done as a step ("Do buttons-on")
    ``end(world, name=None) -> dict``      "X is done": example -> hypotheses; X's summary
    ``knows(name) -> bool``, ``task(name) -> Task``, ``tasks`` (read-only mapping),
    ``examples(name) -> int``, ``top(name, count) -> [(hypothesis dict, posterior)]``
    ``best(name) -> (Hypothesis, confidence)``; confidence < .5 means act tentatively
    ``summary(name) -> dict``              {"task", "best_hypothesis": {"executable", "kind",
                                           "goal", "expectation", "coverage", "subtasks", ...},
                                           "confidence", "tentative", "examples", "hypotheses"}
    ``execute(name, world) -> Execution``  "Do X"
    ``good(world=None) -> dict | None``    "Good!": the attempt (or refinement) becomes an example
    ``not_quite(world=None)``              "Not quite": record_action the rest, then good()
    ``end_refinement(world=None) -> dict`` close a refinement explicitly
    ``teaching``, ``refining``, ``awaiting_feedback``: where the dialog stands
    ``save(path)``, ``restore(path)``, ``DefaultLearner.load(path)``: JSON, versioned, atomic;
                                           TaskFileError if bad

Execution (focus stack)
    ``Execution.next(world) -> Action | None``: the next primitive for the world as it is now;
    None when done. ``actions``, ``gave_up: list[GiveUp]`` (target, action, attempts, message),
    ``achieved``, ``confidence``, ``tentative``, ``hypothesis``, ``done``.

Q-learning baseline (``learning.qlearning.baseline``)
    ``run_table(runs=25, seed=0, alpha=ALPHA, gamma=GAMMA) -> dict``, ``sweep(...) ->
    list[dict]``, ``format_table(result) -> str``, ``format_sweep(results) -> str``.

Scale (``learning.bench``)
    ``expansion_benchmark(k, examples=10) -> seconds``.
"""

from learning.errors import (
    ExecutionError,
    LearningError,
    NotConvergedError,
    TaskFileError,
    TeachingError,
    UnknownTaskError,
)
from learning.hypotheses.hypothesis import Hypothesis
from learning.learners.default import DefaultLearner
from learning.learners.execution import MAX_ATTEMPTS, Execution, GiveUp
from learning.learners.modes import TaskLearner
from learning.learners.paper import PaperLearner
from learning.learners.protocol import Attempt, Explanation, Learner
from learning.learners.tutelage import TutelageLearner
from learning.representation.action import Action
from learning.representation.executable import AbstractAction, PrimitiveStep, SubtaskStep
from learning.representation.goal import Goal, GoalBelief, GoalKind
from learning.representation.world import World, label
from learning.tasks.task import Task

__all__ = [
    "MAX_ATTEMPTS",
    "AbstractAction",
    "Action",
    "Attempt",
    "DefaultLearner",
    "Execution",
    "ExecutionError",
    "Explanation",
    "GiveUp",
    "Goal",
    "GoalBelief",
    "GoalKind",
    "Hypothesis",
    "Learner",
    "LearningError",
    "NotConvergedError",
    "PaperLearner",
    "PrimitiveStep",
    "SubtaskStep",
    "Task",
    "TaskFileError",
    "TaskLearner",
    "TeachingError",
    "TutelageLearner",
    "UnknownTaskError",
    "World",
    "label",
]
