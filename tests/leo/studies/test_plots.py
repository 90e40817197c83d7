"""The mastery-vs-faults lines hold what the rows say: each rate with the other at its lowest,
only the learners and teachers the study varies along it, rates and turns with intervals."""

from leo.studies.plots import fault_series, mastery_plot


def session(learner: str, teacher: str, fault: float, speech: float, mastered: int,
            turns: int | None) -> dict:
    return {"failure": None, "learner": learner, "questions": int(learner == "default"),
            "teacher": teacher, "fault_rate": fault, "speech_failure_rate": speech,
            "mastered": mastered, "turns_to_mastery": turns}


ROWS = [
    *(session(learner, "demonstrating", fault, 0.0, 1, turns)
      for learner, base in (("default", 4), ("paper", 6)) for fault in (0.0, 0.4)
      for turns in (base, base + 2 * fault * 10)),
    session("default", "demonstrating", 0.0, 0.4, 1, 5),
    session("default", "demonstrating", 0.0, 0.4, 0, None),
    session("default", "demonstrating", 0.4, 0.4, 0, None),  # neither axis: both rates raised
    session("default", "disambiguating", 0.0, 0.0, 1, 3),  # one point: no line
]


def test_each_rate_is_plotted_with_the_other_held_at_its_lowest() -> None:
    lines = {(line.axis, line.label): line for line in fault_series(ROWS)}
    assert set(lines) == {("fault_rate", "default+q/demonstrating"),
                          ("fault_rate", "paper/demonstrating"),
                          ("speech_failure_rate", "default+q/demonstrating")}
    faults = lines["fault_rate", "paper/demonstrating"]
    assert faults.held == 0.0 and [x for x, _, _ in faults.points] == [0.0, 0.4]
    (_, rate0, turns0), (_, rate4, turns4) = faults.points
    assert rate0[0] == rate4[0] == 1.0 and turns0[0] == 6 and turns4[0] == 10
    speech = lines["speech_failure_rate", "default+q/demonstrating"]
    (x0, rate0, turns0), (x4, rate4, turns4) = speech.points
    assert (x0, x4) == (0.0, 0.4) and speech.held == 0.0
    assert turns0[0] == 4 and rate0[0] == 1.0  # the two fault-free sessions at speech 0
    assert rate4[0] == 0.5 and 0.09 < rate4[1] < 0.1 and turns4 == (5, 5, 5)


def test_a_study_without_faults_still_has_its_points() -> None:
    plain = [row for row in ROWS if row["fault_rate"] == row["speech_failure_rate"] == 0]
    lines = fault_series(plain)
    assert {line.label for line in lines} == {"default+q/demonstrating", "paper/demonstrating",
                                              "default+q/disambiguating"}
    assert all(len(line.points) == 1 for line in lines)


def test_rates_mastered_every_time_plot_with_their_intervals(tmp_path) -> None:
    """300 of 300 mastered: the Wilson interval's top rounds a hair below 100 %."""
    rows = [session(learner, "demonstrating", fault, 0.0, 1, 4)
            for learner in ("default", "paper") for fault in (0.0, 0.4) for _ in range(300)]
    out = mastery_plot(rows, [], tmp_path / "mastery.png")
    assert out.stat().st_size > 10_000
