"""The control benchmarks: per-sample wall times of the right shape, taken beside the modules."""

from control import bench


def test_bench_functions_return_per_sample_seconds():
    for run in (bench.bench_trajectory_planning, bench.bench_tracker_tick, bench.bench_mj_step):
        samples = run(20)
        assert len(samples) == 20
        assert all(0.0 < s < 0.5 for s in samples)


def test_the_ik_benchmark_times_every_mode_alike():
    ticks = bench.bench_ik(samples=5)
    assert set(ticks) == set(bench.BENCH_MODES)
    assert all(len(spent) == 5 and all(0.0 < s < 0.5 for s in spent) for spent in ticks.values())
