"""The bench table: rows, goals and formats (the timings themselves are `leo bench`'s job)."""

from leo.bench import Row, format_table, learner_rows, to_json


def test_table_marks_goals_met_and_missed() -> None:
    rows = [Row("a", 1.0, 2.0, "ms", "under 5 ms", True), Row("b", 9.0, 9.5, "x", "at least 10x",
                                                             False), Row("c", 3.0, 4.0, "µs")]
    lines = format_table(rows).splitlines()
    assert lines[1].endswith("under 5 ms ok")
    assert lines[2].endswith("at least 10x MISSED")
    assert lines[3].rstrip().endswith("µs")
    assert to_json(rows)["rows"][1] == {"name": "b", "median": 9.0, "p95": 9.5, "unit": "x",
                                        "goal": "at least 10x", "met": False}


def test_learner_rows_cover_k_4_8_12() -> None:
    rows = learner_rows()
    assert [r.name.split(",")[1].split()[0] for r in rows] == ["k=4", "k=8", "k=12"]
    assert all(0 < r.median <= r.p95 for r in rows)
    assert rows[2].goal == "median under 50 ms" and rows[2].met is not None
