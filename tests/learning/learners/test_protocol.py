"""The learner protocol: our three learners are Learners, and say what they can do."""

import pytest

from learning import TaskLearner
from learning.learners.protocol import Learner, missing
from learning.qlearning.qlearner import QLearner


@pytest.mark.parametrize(("make", "name", "asks", "explains", "explores"), [
    (lambda: TaskLearner(), "default", True, True, False),
    (lambda: TaskLearner(mode="paper"), "paper", False, True, False),
    (lambda: QLearner(0), "qlearning", False, False, True),
    (lambda: QLearner(0, seeded=True), "qlearning-seeded", False, False, True),
])
def test_our_learners_are_learners_with_their_capabilities(make, name, asks, explains,
                                                           explores) -> None:
    learner = make()
    assert missing(learner) == []
    assert isinstance(learner, Learner)
    assert (learner.name, learner.asks, learner.explains, learner.explores) == (
        name, asks, explains, explores)


def test_missing_names_what_an_object_lacks() -> None:
    class Half:
        name = "half"
        asks = "yes"

        def begin(self, name, world) -> None: ...

    absent = missing(Half())
    assert "asks (not a bool)" in absent
    assert "execute" in absent and "save" in absent and "begin" not in absent
    assert not isinstance(Half(), Learner)
