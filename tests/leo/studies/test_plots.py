"""The mastery-vs-faults lines hold what the rows say: each rate with the other at its lowest,
only the learners and teachers the study varies along it, rates and turns with intervals."""

import matplotlib.pyplot as plt

from leo.studies.plots import (
    condition_labels,
    confidence_figure,
    fault_series,
    mastery_figure,
    mastery_plot,
    turns_figure,
)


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


def named(row: dict, condition: str, cell: str) -> dict:
    return {**row, "study": "s", "cell": cell, "condition": condition}


def test_one_fault_level_is_one_readable_tick() -> None:
    """A study at a single fault rate: its axis has that one tick, 0.1 wide, not a jitter."""
    rows = [session(learner, "demonstrating", 0.0, 0.0, 1, 4) for learner in ("default", "paper")]
    figure = mastery_figure(rows)
    bottom = figure.axes[2]  # the turns against the fault rate
    assert [t.get_text() for t in bottom.get_xticklabels()] == ["0"]
    low, high = bottom.get_xlim()
    assert high - low >= 0.1 - 1e-9 and low < 0 < high
    plt.close(figure)


def test_the_turns_plot_says_n_cells_and_readable_conditions() -> None:
    """A condition of two cells, one of them without a ground truth: n=2, 1 judged; labels name
    the learner and teacher, the rates only where they vary."""
    rows = [named(session("default", "scripted", 0.0, 0.0, 1, 3), "default+q/scripted/f0/s0", "a"),
            named({**session("default", "scripted", 0.0, 0.0, 1, 3), "mastered": None},
                  "default+q/scripted/f0/s0", "b"),
            named(session("paper", "scripted", 0.0, 0.0, 0, None), "paper/scripted/f0/s0", "c"),
            named(session("paper", "scripted", 0.0, 0.0, 1, 5), "paper/scripted/f0/s0", "d")]
    figure = turns_figure(rows)
    notes = [text.get_text() for text in figure.axes[0].texts]
    assert notes == ["100 % mastered\nn=2 (1 judged)", "50 % mastered\nn=2"]
    assert [t.get_text() for t in figure.axes[0].get_xticklabels()] == [
        "default learner, asks / scripted teacher", "paper learner / scripted teacher"]
    plt.close(figure)
    varied = [named(session("paper", "scripted", rate, 0.0, 1, 4), f"paper/scripted/f{rate:g}/s0",
                    str(rate)) for rate in (0.0, 0.1)]
    assert condition_labels(varied)["paper/scripted/f0.1/s0"] == (
        "paper learner / scripted teacher\npress fault rate 10 %")


def test_the_confidence_curves_are_what_leo_acted_on_at_whole_trials() -> None:
    """Solid: the confidence acted on (only request trials have one); dashed: the posterior
    share, labelled so; trial ticks are whole numbers."""
    rows = [named(session("default", "scripted", 0.0, 0.0, 1, 3), "default+q/scripted/f0/s0", c)
            for c in ("a", "b")]
    trials = [{"study": "s", "cell": c, "trial": t, "confidence": conf, "posterior_share": share}
              for c in ("a", "b")
              for t, conf, share in ((1, None, 0.3), (2, 1.0, 0.4), (3, 0.8, 0.5))]
    figure = confidence_figure(rows, trials)
    axes = figure.axes[0]
    solid, dashed = (line for line in axes.lines if line.get_label()[0] != "_")
    assert "confidence acted on" in solid.get_label() and list(solid.get_xdata()) == [2, 3]
    assert list(solid.get_ydata()) == [1.0, 0.8] and solid.get_linestyle() == "-"
    assert "posterior share" in dashed.get_label() and dashed.get_linestyle() == "--"
    assert list(dashed.get_xdata()) == [1, 2, 3]
    figure.canvas.draw()
    ticks = [t for t in axes.get_xticks() if axes.get_xlim()[0] <= t <= axes.get_xlim()[1]]
    assert ticks and all(float(t).is_integer() for t in ticks)
    assert "posterior share" in axes.get_title() and "acted on" in axes.get_title()
    plt.close(figure)
