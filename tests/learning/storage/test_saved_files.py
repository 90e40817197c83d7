"""Files written before learning/ had its rooms (by the flat package of main at c6494fe) still
load, act as they did, and save back byte for byte: a tasks file holds no module path or
class name, only the learner's name."""

from pathlib import Path

import pytest

from learning import Action, TaskLearner

DATA = Path(__file__).parent / "data"


@pytest.mark.parametrize(("mode", "confidences"), [
    ("paper", {"buttons-on": 0.193199, "buttons-off": 0.585786, "on-then-off": 1.0,
               "point-red": 1.0}),
    ("default", {"buttons-on": 0.49551, "buttons-off": 0.585786, "on-then-off": 1.0,
                 "point-red": 1.0, "on": 0.285758}),
])
def test_a_tasks_file_of_the_flat_package_loads_and_saves_back_unchanged(
        mode, confidences, tmp_path) -> None:
    saved = DATA / f"{mode}-tasks.json"
    learner = TaskLearner.load(saved, mode=mode)
    assert learner.name == mode
    assert {name: round(learner.best(name)[1], 6) for name in learner.tasks} == confidences
    assert learner.summary("buttons-on")["examples"] == 2
    assert learner.summary("buttons-on")["hypotheses"] == 8
    copy = tmp_path / "tasks.json"
    learner.save(copy)
    assert copy.read_bytes() == saved.read_bytes()


def test_the_default_tasks_file_keeps_its_answers_and_questions(buttons, run) -> None:
    learner = TaskLearner.load(DATA / "default-tasks.json")
    task = learner.task("on")
    assert [type(a).__name__ for a in task.answers] == ["FeatureEvidence", "LabelEvidence"]
    assert task.asked == [("label", "on", ("press", (("color", "green"),)), None)]
    world = buttons("red:OFF", "green:OFF", "blue:OFF", prefix="q")
    assert learner.question("on", world) is None  # answered in the file: never asked again
    _, actions = run(learner.execute("on", world), world)
    assert actions == [Action("press", "q0")]  # "only the red ones"

