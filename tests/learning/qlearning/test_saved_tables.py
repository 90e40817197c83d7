"""A Q-learner's tables file written before learning/ had its rooms (by the flat package of main
at c6494fe) still loads and saves back byte for byte."""

from pathlib import Path

import pytest

from learning.qlearning.qlearner import QLearner

DATA = Path(__file__).parent / "data"


def test_a_tables_file_of_the_flat_package_loads_and_saves_back_unchanged(tmp_path) -> None:
    saved = DATA / "qlearning-tables.json"
    learner = QLearner()
    learner.restore(saved)
    assert learner.examples("buttons-on") == 3
    assert learner.table("buttons-on", 3)[3, 2] == pytest.approx(0.55)
    assert learner.summary("buttons-on")["best_hypothesis"]["goal"] == {
        "configuration": "ON,ON,ON"}
    copy = tmp_path / "tables.json"
    learner.save(copy)
    assert copy.read_bytes() == saved.read_bytes()
