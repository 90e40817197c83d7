"""The learners a session or a study can name: the built-ins, or a user's ``module:factory``.

``--learner NAME|module:factory`` (``leo teach``, ``leo chat``, ``leo serve``, ``leo study
benchmark``) and a study file's ``learner = [...]`` go through :func:`resolve`: a built-in
name, or ``package.module:callable`` importable from the current folder or the Python path,
whose call returns a :class:`~learning.learners.protocol.Learner` (it is given ``seed=`` if it takes
one). Everything is checked before anything runs: a bad name, a module or attribute that cannot
be found, a factory that raises or returns something that is not a learner is a
:class:`LearnerError` (exit 2) with the reason.
"""

from __future__ import annotations

import importlib
import inspect
import sys
from collections.abc import Callable, Collection
from dataclasses import dataclass
from pathlib import Path

from learning.learners.protocol import Learner, missing
from leo.arguments import LEARNER_SPEC
from leo.errors import UsageError


class LearnerError(UsageError):
    """A learner that cannot be made: the name given and the reason."""

    def __init__(self, spec: str, reason: str) -> None:
        super().__init__(f"--learner {spec}: {reason}")
        self.spec = spec
        self.reason = reason


@dataclass(frozen=True)
class LearnerKind:
    """A learner by name: a line of description and how to make one (``make(seed)``)."""

    description: str
    make: Callable[[int], Learner]


def _default(seed: int) -> Learner:
    from learning import DefaultLearner

    return DefaultLearner()


def _paper(seed: int) -> Learner:
    from learning import PaperLearner

    return PaperLearner()


def _qlearning(seed: int) -> Learner:
    from learning.qlearning.qlearner import QLearner

    return QLearner(seed)


def _qlearning_seeded(seed: int) -> Learner:
    from learning.qlearning.qlearner import QLearner

    return QLearner(seed, seeded=True)


BUILTIN: dict[str, LearnerKind] = {
    "default": LearnerKind("ours: the whole end state as evidence, the confidence of what it "
                           "would do here, questions", _default),
    "paper": LearnerKind("the 2004 algorithm as written (section IV), no questions", _paper),
    "qlearning": LearnerKind("the paper's Q-learning baseline (V-B) in the loop: presses by "
                             "its Q-table, rewarded by 'Good!'", _qlearning),
    "qlearning-seeded": LearnerKind("Q-learning whose three-button table starts from a "
                                    "two-button one (Table II's third column)",
                                    _qlearning_seeded),
}
"""The built-in learners by name."""


def check_spec(text: str) -> str:
    """A built-in name or the shape ``module:factory`` (a study file's entry, say)."""
    if text in BUILTIN or LEARNER_SPEC.fullmatch(text):
        return text
    raise LearnerError(text, f"not a learner: one of {', '.join(BUILTIN)}, or "
                       "module:factory (a callable returning a Learner)")


def resolve(spec: str) -> LearnerKind:
    """The learner ``spec`` names, its factory imported and tried once (with seed 0)."""
    check_spec(spec)
    if spec in BUILTIN:
        return BUILTIN[spec]
    kind = LearnerKind(f"a user's learner ({spec})", _factory(spec))
    make(kind, spec, 0)
    return kind


def make(kind: LearnerKind, spec: str, seed: int) -> Learner:
    """A fresh learner of ``kind``, checked against the protocol."""
    try:
        learner = kind.make(seed)
    except Exception as error:  # a user's factory: any failure is the reason to show
        raise LearnerError(spec, f"the factory raised {type(error).__name__}: {error}") from None
    absent = missing(learner)
    if absent:
        raise LearnerError(spec, f"the factory returned a {type(learner).__name__}, not a "
                           f"Learner: it lacks {', '.join(absent)}")
    return learner


def build(spec: str, seed: int = 0) -> Learner:
    """A fresh learner named by ``spec``."""
    return make(resolve(spec), spec, seed)


def _factory(spec: str) -> Callable[[int], Learner]:
    module_name, _, attribute = spec.partition(":")
    if "" not in sys.path and str(Path.cwd()) not in sys.path:
        sys.path.insert(0, "")  # the current folder, as `python -m` would have it
    try:
        module = importlib.import_module(module_name)
    except ModuleNotFoundError as error:
        raise LearnerError(spec, f"no module named {error.name!r} (is it on the Python "
                           "path, or in the current folder?)") from None
    except Exception as error:
        raise LearnerError(spec, f"importing {module_name} raised "
                           f"{type(error).__name__}: {error}") from None
    found: object = module
    for part in attribute.split("."):
        if not hasattr(found, part):
            raise LearnerError(spec, f"module {module_name} has no attribute {attribute!r}")
        found = getattr(found, part)
    if not callable(found):
        raise LearnerError(spec, f"{attribute} is a {type(found).__name__}, not a callable")
    takes_seed = _takes_seed(found)
    return lambda seed: found(seed=seed) if takes_seed else found()


def _takes_seed(factory: Callable) -> bool:
    try:
        parameters = inspect.signature(factory).parameters
    except (TypeError, ValueError):
        return False
    return "seed" in parameters or any(p.kind is p.VAR_KEYWORD for p in parameters.values())


def start_from(learner: Learner, path: Path, primitives: Collection[str]) -> None:
    """Start ``learner`` from the tasks file ``path`` before a run that saves into it
    (``primitives``: the robot's action names, the only ones the file may use).

    A tutelage learner claims the file (``TutelageLearner.claim``: a new file is created empty
    as its own), so a file of the other learner's, or one another learner's run has just
    claimed, is refused here, before anything runs, and not when the run saves; any other
    learner restores the file if it exists.

    Raises:
        TaskFileError: naming the file and the reason (exit 2).
    """
    from learning.learners.tutelage import TutelageLearner

    if isinstance(learner, TutelageLearner):
        learner.claim(path, primitives)
    elif path.exists():
        learner.restore(path, primitives)
