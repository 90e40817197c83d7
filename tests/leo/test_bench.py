"""The bench table: rows, references, ratios, goals and formats (the timings themselves are
`leo bench`'s job: nothing here checks that a goal is met)."""

import math

import pytest

from leo import bench
from leo.bench import Row, format_table, learner_rows, to_json


def test_table_marks_goals_met_and_missed_and_shows_ratios() -> None:
    rows = [Row("a", 1.0, 2.0, "ms", "under 5 ms", True),
            Row("b", 9.0, 9.5, "x", "at least 0.7x bare", False, "bare (x)", 20.0, 0.45),
            Row("c", 3.0, 4.0, "µs")]
    lines = format_table(rows).splitlines()
    assert lines[1].endswith("under 5 ms ok")
    assert lines[2].endswith("at least 0.7x bare MISSED")
    assert "bare (x)" in lines[2] and "20.00" in lines[2] and "0.45" in lines[2]
    assert lines[3].rstrip().endswith("µs")
    assert to_json(rows)["rows"][1] == {
        "name": "b", "median": 9.0, "p95": 9.5, "unit": "x", "goal": "at least 0.7x bare",
        "met": False, "reference": "bare (x)", "reference_value": 20.0, "ratio": 0.45,
    }


def test_learner_rows_cover_k_4_8_12_and_the_default_learner_at_12_and_16() -> None:
    rows = learner_rows()
    assert [r.name.split(",")[1].split()[0] for r in rows] == ["k=4", "k=8", "k=12", "k=12",
                                                               "k=16"]
    assert [r.goal for r in rows[3:]] == ["median under 5 ms", "median under 50 ms"]
    assert all(0 < r.median <= r.p95 for r in rows)
    assert rows[2].goal == "median under 50 ms" and rows[2].met is not None


@pytest.fixture(scope="module")
def quick() -> list[Row]:
    """`leo bench --quick`: few samples, a short session, a small video."""
    return bench.run(quick=True)


def test_quick_bench_holds_every_goal_figure_to_a_reference(quick: list[Row]) -> None:
    held = [r for r in quick if r.reference]
    names = {r.name for r in held}
    assert {"IK tick, press tasks, daqp (default)", "tracking tick, planned run",
            "leo --help", "leo scenarios", "leo teach with a bad argument",
            "leo teach, first transcript line"} <= names
    assert {f"{bench.QUICK_SCENARIO} headless, sim / wall",
            f"{bench.QUICK_SCENARIO} IK set-up, share of the first session"} <= names
    assert any(n.startswith(f"{bench.QUICK_SCENARIO} with video") for n in names)
    references = [r.reference for r in held if r.name.startswith("IK tick, press tasks, daqp")]
    assert references == ["mink DofFreezingTask (µs)", "stock mink, 65 joints (µs)"]
    for row in held:
        assert row.reference_value is not None and row.reference_value > 0.0, row.name
        assert row.ratio is not None and math.isfinite(row.ratio) and row.ratio > 0.0, row.name
        assert row.goal == "" or row.met is not None, row.name


def test_quick_bench_ratios_are_the_figures_over_their_references(quick: list[Row]) -> None:
    rows = {r.name: r for r in quick}
    loop = rows[f"{bench.QUICK_SCENARIO} headless, sim / wall"]
    assert loop.ratio == pytest.approx(loop.median / loop.reference_value)
    tick = rows["tracking tick, planned run"]
    assert tick.ratio == pytest.approx(tick.median / tick.reference_value)
    film = next(r for r in quick if r.name.endswith("sim / wall") and "with video" in r.name)
    assert film.ratio == pytest.approx(film.median / film.reference_value)  # one film, paired
    render = next(r for r in quick if r.name.endswith("with video: a frame's render"))
    assert render.ratio == pytest.approx(render.reference_value / render.median)
    busy = next(r for r in quick if r.name.endswith("with video: render thread busy"))
    assert 0.0 < busy.median <= 100.0
    ik_row = next(r for r in quick if r.reference == "mink DofFreezingTask (µs)")
    assert ik_row.ratio == pytest.approx(ik_row.reference_value / ik_row.median)
