"""The rewarding teacher and the Q-learner in physics: "Do X", silence, "Good!" at the goal."""

import random

import pytest

from learning import TaskLearner
from learning.qlearning.qlearner import QLearner
from leo.interaction.live import LiveSession
from leo.studies.rewarding import Rewarding, RewardingError
from leo.studies.study import load_study


def lesson(buttons: int):
    study = load_study("tutelage-vs-qlearning")
    ref = next(ref for ref in study.lessons if ref.label == f"all-on-{buttons}")
    return ref.load()


def strategy(buttons: int, seed: int = 0) -> Rewarding:
    scenario, truth = lesson(buttons)
    return Rewarding(scenario, truth, budget=200, fault_rate=0.0, speech_failure_rate=0.0,
                     rng=random.Random(f"all-on-{buttons}:{seed}"))


def test_q_learning_presses_in_physics_until_its_policy_is_optimal() -> None:
    learner = QLearner(0)
    live = LiveSession(learner=learner, seed=0)
    teacher = strategy(2)
    teacher.teach(live)
    records = teacher.records
    assert learner.optimal("buttons-on", 2, 0b11)
    assert [r.kind for r in records] == ["episode"] * (len(records) - 1) + ["test"]
    test = records[-1]
    fewest = test.buttons.count("OFF")
    assert test.unaided is True and test.presses == fewest  # the test: the fewest presses
    assert all(r.turns == 2 for r in records)  # "Do buttons-on" and "Good!", nothing else
    speech = [e.text for e in live.events if e.who == "teacher"]
    assert set(speech) == {"Do buttons-on", "Good!"}
    assert speech.count("Good!") == len(records)
    presses = [e for e in live.events if e.who == "leo" and e.kind == "action"]
    assert len(presses) == sum(r.presses for r in records) == learner.presses
    assert all(r.leading_presses == 0 for r in records)


def test_only_a_q_learner_and_a_goal_of_every_button_are_taught() -> None:
    with pytest.raises(RewardingError, match="teaches a Q-learner, not DefaultLearner"):
        strategy(2).teach(LiveSession(learner=TaskLearner(), seed=0))
