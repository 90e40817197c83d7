import re

import numpy as np
import pytest

from learning.qlearning import baseline
from learning.qlearning.baseline import (
    ALPHA,
    GAMMA,
    PAPER,
    format_sweep,
    format_table,
    initial_table,
    is_optimal,
    learn,
    run_table,
    seeded_table,
    sweep,
)


@pytest.fixture(scope="module")
def table():
    return run_table(runs=25, seed=0)


def test_table_has_the_stable_keys(table):
    assert table["alpha"] == ALPHA and table["gamma"] == GAMMA and table["runs"] == 25
    assert [(c["buttons"], c["seeded"]) for c in table["configurations"]] == [
        (3, False), (2, False), (3, True)]
    for config in table["configurations"]:
        assert set(config) == {"buttons", "seeded", "trials", "actions", "paper"}
        for key in ("trials", "actions"):
            assert set(config[key]) == {"mean", "min", "max"}
            assert config[key]["min"] <= config[key]["mean"] <= config[key]["max"]
        assert config["paper"] == PAPER[(config["buttons"], config["seeded"])]


def test_means_within_a_factor_of_two_of_the_paper(table):
    for config in table["configurations"]:
        for key in ("trials", "actions"):
            ours, paper = config[key]["mean"], config["paper"][key]["mean"]
            assert paper / 2 <= ours <= paper * 2, (config["buttons"], config["seeded"], key)


def test_seeded_runs_are_reproducible(table):
    assert run_table(runs=25, seed=0) == table
    assert run_table(runs=25, seed=1) != table


def test_optimal_means_every_greedy_action_presses_an_off_button():
    q = np.zeros((4, 2))
    q[0] = [1, 1]          # 00: either press is fine
    q[0b01] = [0, 1]       # button 0 ON: press button 1
    q[0b10] = [1, 0]       # button 1 ON: press button 0
    assert is_optimal(q)
    q[0b01] = [1, 1]       # a tie that includes pressing the ON button
    assert not is_optimal(q)
    assert not is_optimal(initial_table(2))


def test_seeding_copies_two_button_values_as_the_paper_says():
    two = np.array([[0.1, 0.2], [0.3, 0.25], [0.4, 0.5], [0.5, 0.5]])
    q = seeded_table(two)
    # {01, 0} in the paper's notation (button 0 ON) seeds {001, 0} and {101, 0}.
    assert q[0b001, 0] == q[0b101, 0] == two[0b01, 0] == 0.3
    assert q[0b110, 1] == two[0b10, 1]
    assert np.all(q[:, 2] == 0.5)


def test_learned_policy_is_optimal_and_counts_actions():
    result = learn(initial_table(3), np.random.default_rng(3), ALPHA, GAMMA)
    assert is_optimal(result.q)
    assert result.actions >= result.trials >= 1


def test_sweep_reports_pairs_that_do_not_converge(monkeypatch):
    monkeypatch.setattr(baseline, "MAX_TRIALS", 200)
    results = sweep(alphas=(0.5,), gammas=(0.5, 0.95), runs=5)
    assert results[0]["configurations"] is not None
    assert results[1]["configurations"] is None
    assert "did not converge in 200 trials" in results[1]["error"]
    text = format_sweep(results)
    assert "0.95" in text and "did not converge" in text


def test_format_table_puts_ours_beside_the_paper(table):
    text = format_table(table)
    assert f"alpha={ALPHA}, gamma={GAMMA}" in text
    assert "12.0 (5, 35)" in text and "45.0 (34, 80)" in text
    trials = table["configurations"][0]["trials"]
    assert f"{trials['mean']:5.1f} ({trials['min']}, {trials['max']})" in text


def test_the_sweep_table_keeps_its_columns_when_a_pair_does_not_converge(monkeypatch):
    monkeypatch.setattr(baseline, "MAX_TRIALS", 200)
    results = sweep(alphas=(0.5,), gammas=(0.5, 0.95), runs=5)
    lines = format_sweep(results).splitlines()
    table, notes = lines[:3], lines[3:]
    assert len({len(re.sub(r"  \(\d+\)$", "", line)) for line in table}) == 1  # as wide
    assert table[2].split()[2:8] == ["-"] * 6 and table[2].endswith("(1)")
    assert notes[0].startswith("(1) ") and "did not converge in 200 trials" in notes[0]
