from learning.bench import benchmark_example
from learning.hypotheses.expansion import expand
from learning.tasks.task import Task


def test_benchmark_example_has_a_cgb_of_k_features():
    for k, count in ((4, 12), (8, 240), (12, 4032)):
        expansion = expand(benchmark_example(k))
        assert expansion.cgb.specificity == k
        task = Task("bench")
        task.add_example(expansion)
        assert len(task.coverage) == count  # 2^(k-e) * (2^e - 1), e = k // 2
