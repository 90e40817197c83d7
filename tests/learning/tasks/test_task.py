from learning import Action
from learning.hypotheses.expansion import Example, expand
from learning.representation.executable import primitive_step
from learning.tasks.task import Task


def example(buttons, press, specs, targets, prefix="button"):
    start = world = buttons(*specs, prefix=prefix)
    steps = []
    for target in targets:
        after = press(world, prefix + target)
        steps.append(primitive_step(Action("press", prefix + target), world, after))
        world = after
    return Example(start, world, tuple(steps))


def test_coverage_merges_across_examples_with_new_ids(buttons, press):
    task = Task("buttons-on")
    task.add_example(expand(example(buttons, press, ["red:OFF", "green:ON"], ["0"], "t1_")))
    assert task.examples == 1 and len(task.coverage) == 8
    assert set(task.coverage.values()) == {1}
    task.add_example(expand(example(buttons, press, ["red:OFF", "green:OFF"], ["0", "1"], "t2_")))
    assert task.examples == 2 and len(task.coverage) == 8
    twice = sorted(sorted(h.goal.describe()["goal"]) for h, c in task.coverage.items() if c == 2)
    assert twice == [["state"], ["state", "type"]]


def test_best_after_fig2_trial2_is_any_button_on(buttons, press):
    task = Task("buttons-on")
    task.add_example(expand(example(buttons, press, ["red:OFF", "green:ON"], ["0"])))
    first, _ = task.best()
    assert first.goal.describe()["goal"] == {
        "type": "button", "color": "red", "location": "left", "state": "ON"}
    task.add_example(expand(example(buttons, press, ["red:OFF", "green:OFF"], ["0", "1"])))
    best, confidence = task.best()
    assert best.goal.describe()["goal"] == {"type": "button", "state": "ON"}
    assert confidence == max(task.posterior().values())
    summary = task.summary()
    assert summary["best_hypothesis"]["coverage"] == 2
    assert summary["examples"] == 2 and summary["hypotheses"] == 8
    assert summary["tentative"] is (confidence < 0.5)


def test_a_task_rebuilt_from_its_coverage_merges_with_it(buttons, press):
    task = Task("buttons-on")
    task.add_example(expand(example(buttons, press, ["red:OFF", "green:ON"], ["0"])))
    rebuilt = Task("buttons-on", task.examples, dict(task.coverage))
    assert rebuilt == task
    rebuilt.add_example(expand(example(buttons, press, ["red:OFF", "green:ON"], ["0"])))
    assert len(rebuilt.coverage) == 8 and set(rebuilt.coverage.values()) == {2}


def test_literal_examples_count_too(buttons):
    world = buttons("red:OFF")
    point = primitive_step(Action("point", "button0"), world, world)
    task = Task("point-red")
    for _ in range(2):
        task.add_example(expand(Example(world, world, (point,))))
    ((h, coverage),) = task.coverage.items()
    assert coverage == 2 and task.best() == (h, 1.0)
