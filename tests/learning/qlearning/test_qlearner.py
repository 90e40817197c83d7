"""Q-learning behind the learner protocol, on a toggle world (the robot's part done here)."""

import numpy as np
import pytest

from learning.errors import TaskFileError, TeachingError
from learning.qlearning.baseline import (
    ALPHA,
    CONFIGURATIONS,
    GAMMA,
    INITIAL_Q,
    is_optimal,
    run_table,
)
from learning.qlearning.qlearner import QLearner, buttons_of, configuration, optimal_for, state_of


def world(state: int, buttons: int) -> dict:
    return {f"b{i}": {"type": "button", "state": "ON" if state >> i & 1 else "OFF"}
            for i in range(buttons)}


def episode(learner: QLearner, start: int, buttons: int, task: str = "all-on") -> int:
    """Execute until all ON, pressing what the learner asks, then "Good!"; its presses."""
    here, presses = world(start, buttons), 0
    goal = 2**buttons - 1
    while state_of(here, buttons_of(here)) != goal:
        attempt = learner.execute(task, here)
        while (action := attempt.next(here)) is not None:
            here = {**here, action.target: {**here[action.target], "state":
                    "OFF" if here[action.target]["state"] == "ON" else "ON"}}
            presses += 1
    learner.good(here)
    return presses


def learn(buttons: int, seeded: bool, seed: int) -> tuple[int, int]:
    rng = np.random.default_rng(1000 + seed)
    learner, trials, presses = QLearner(seed, seeded), 0, 0
    goal = 2**buttons - 1
    while not learner.optimal("all-on", buttons, goal):
        presses += episode(learner, int(rng.integers(goal)), buttons)
        trials += 1
    return trials, presses


def test_the_state_is_the_configuration_in_id_order() -> None:
    here = {"b10": {"state": "ON"}, "b2": {"state": "OFF"}, "b1": {"state": "ON"}, "x": {}}
    assert buttons_of(here) == ["b1", "b2", "b10"]
    assert state_of(here, buttons_of(here)) == 0b101
    assert configuration(0b101, 3) == "ON,OFF,ON"


def test_the_reward_lands_on_the_press_that_reached_the_goal() -> None:
    learner = QLearner(0)
    here = world(0b10, 2)  # button 1 ON: one press from the goal
    attempt = learner.execute("all-on", here)
    action = attempt.next(here)
    assert attempt.next(here) is None  # one press, then it pauses for the teacher
    assert learner.awaiting_feedback
    after = {**here, action.target: {**here[action.target], "state": "ON"}}
    if action.target == "b1":  # it pressed the ON button: no reward, then another press
        after = {**here, "b1": {**here["b1"], "state": "OFF"}}
        learner.execute("all-on", after)
        assert learner.table("all-on", 2)[0b10, 1] == pytest.approx(
            INITIAL_Q + ALPHA * (GAMMA * INITIAL_Q - INITIAL_Q))
        return
    learner.good(after)
    assert learner.table("all-on", 2)[0b10, 0] == pytest.approx(INITIAL_Q + ALPHA * 0.5)
    assert learner.examples("all-on") == 1
    assert learner.best("all-on")[0].describe()["goal"] == {"configuration": "ON,ON"}


def test_in_the_loop_it_learns_as_table_ii_does() -> None:
    """25 runs per configuration through the protocol: the presses until the policy is optimal
    are those of the abstract Table II run to within a fifth."""
    table = {(c["buttons"], c["seeded"]): c["actions"]["mean"]
             for c in run_table(25, 0)["configurations"]}
    for buttons, seeded in CONFIGURATIONS:
        runs = [learn(buttons, seeded, seed) for seed in range(25)]
        mean = sum(presses for _, presses in runs) / len(runs)
        assert mean == pytest.approx(table[(buttons, seeded)], rel=0.2), (buttons, seeded)


def test_optimal_for_all_on_is_table_ii_s_test() -> None:
    rng = np.random.default_rng(3)
    for _ in range(200):
        q = rng.integers(0, 3, size=(8, 3)).astype(float)
        assert optimal_for(q, 7) == is_optimal(q)


def test_a_demonstration_is_an_episode_rewarded_at_its_end() -> None:
    learner = QLearner(0)
    start = world(0, 2)
    middle = {**start, "b0": {**start["b0"], "state": "ON"}}
    end = {**middle, "b1": {**middle["b1"], "state": "ON"}}
    learner.begin("all-on", start)
    from learning import Action
    learner.record_action(Action("press", "b0"), start, middle)
    learner.record_action(Action("press", "b1"), middle, end)
    summary = learner.end(end, "all-on")
    q = learner.table("all-on", 2)
    assert q[0b01, 1] == pytest.approx(0.55)  # the last press: the reward
    assert q[0b00, 0] == pytest.approx(0.5 + 0.1 * (0.5 * 0.5 - 0.5))
    assert summary["examples"] == 1 and summary["best_hypothesis"]["kind"] == "policy"
    assert learner.top("all-on", 5) == [] and learner.question("all-on", end) is None
    with pytest.raises(TeachingError):
        learner.record_subtask("all-on")


def test_tables_are_saved_and_restored(tmp_path) -> None:
    learner = QLearner(0)
    episode(learner, 0, 3)
    learner.save(tmp_path / "q.json")
    again = QLearner(1)
    again.restore(tmp_path / "q.json")
    assert np.array_equal(again.table("all-on", 3), learner.table("all-on", 3))
    assert again.examples("all-on") == 1
    (tmp_path / "tasks.json").write_text('{"format": "leo-learning-tasks", "version": 2}')
    with pytest.raises(TaskFileError, match="not a Q-learner's file"):
        again.restore(tmp_path / "tasks.json")
