"""The learners' scale benchmarks: expansion plus choice over a large Common Goal Belief (paper),
and best hypothesis, confidence and question choice of the default learner."""

from __future__ import annotations

import statistics
import time

from learning.hypotheses.expansion import Example, expand
from learning.questions.asking import propose
from learning.representation.action import Action
from learning.representation.executable import primitive_step
from learning.representation.world import World
from learning.tasks.evidence import EvidenceTask
from learning.tasks.task import Task


def benchmark_example(k: int) -> Example:
    """An example whose two changed objects share ``k`` features (their CGB): ``k - k // 2``
    constant ones and ``k // 2`` (at least one) changed ones, which expands into
    ``2**(k - e) * (2**e - 1)`` hypotheses, about ``2**k``."""
    if k < 1:
        raise ValueError(f"a common goal belief needs at least one feature, got k={k}")
    changed = max(1, k // 2)
    constant = {f"c{i}": "same" for i in range(k - changed)}
    before: World = {
        f"obj{i}": {**constant, "location": f"slot{i}", **{f"e{j}": "OFF" for j in range(changed)}}
        for i in range(3)
    }
    if constant:  # the third object, left alone, differs in one feature: a criterion
        before["obj2"]["c0"] = "other"
    after = {**before}
    steps = []
    for object_id in ("obj0", "obj1"):
        done = {**after, object_id: {**after[object_id], **{f"e{j}": "ON" for j in range(changed)}}}
        steps.append(primitive_step(Action("press", object_id), after, done))
        after = done
    return Example(before, after, tuple(steps))


def expansion_benchmark(k: int, examples: int = 10, repeats: int = 3) -> float:
    """Seconds to expand ``examples`` examples with a CGB of ``k`` features into a task and
    choose its best hypothesis (the fastest of ``repeats`` runs)."""
    example = benchmark_example(k)
    timings = []
    for _ in range(repeats):
        started = time.perf_counter()
        task = Task("bench")
        for _ in range(examples):
            task.add_example(expand(example))
        task.best()
        timings.append(time.perf_counter() - started)
    return min(timings)


def learner_benchmark(k: int, examples: int = 10, repeats: int = 5) -> float:
    """Median seconds for the default learner, given ``examples`` examples with a CGB of ``k``
    features, to find its best hypothesis, the confidence of what it would do in the example's
    start world, and whether to ask there."""
    example = benchmark_example(k)
    timings = []
    for _ in range(repeats):
        started = time.perf_counter()
        task = EvidenceTask("bench", [example] * examples)
        task.best()
        task.choice(example.start)
        propose(task, example.start)
        timings.append(time.perf_counter() - started)
    return statistics.median(timings)
