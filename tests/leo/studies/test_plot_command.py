"""`leo plot`: one session's confidence and top hypotheses per trial, from its report."""

import copy
import json
from pathlib import Path

import matplotlib.pyplot as plt
import numpy as np
import pytest
from PIL import Image

from leo.cli import main
from leo.studies.plot_command import report_figure


def test_a_report_is_plotted(tmp_path, capsys) -> None:
    report = tmp_path / "r.json"
    assert main(["teach", "just-do-it", "--quiet", "--report", str(report)]) == 0
    trials = json.loads(report.read_text())["trials"]
    top = trials[0]["top_hypotheses"]
    assert top and top[0]["hypothesis"]["kind"] == "just-do-it"
    posteriors = [entry["posterior"] for entry in top]
    assert posteriors == sorted(posteriors, reverse=True) and sum(posteriors) <= 1.0 + 1e-6
    assert posteriors[0] == trials[0]["posterior_share"]
    out = tmp_path / "plots" / "beliefs.png"
    assert main(["plot", str(report), "--out", str(out)]) == 0
    image = np.asarray(Image.open(out).convert("L"), dtype=float)
    assert image.shape == (550, 1430) and image.std() > 10


def test_bad_input_exits_2_and_writes_nothing(tmp_path, capsys) -> None:
    report = tmp_path / "r.json"
    report.write_text('{"trials": [{"task": "x"}]}')
    out = tmp_path / "o.png"
    assert main(["plot", str(report), "--out", str(out)]) == 2
    assert "trials[0].confidence: missing" in capsys.readouterr().err
    report.write_text("{not json")
    assert main(["plot", str(report), "--out", str(out)]) == 2
    assert f"{report}:1: not JSON" in capsys.readouterr().err
    assert main(["plot", str(tmp_path / "none.json"), "--out", str(out)]) == 2
    assert main(["plot", str(report), "--out", str(tmp_path / "o.jpg")]) == 2
    assert not out.exists()


@pytest.fixture(scope="module")
def report(tmp_path_factory) -> dict:
    path = tmp_path_factory.mktemp("plot") / "r.json"
    assert main(["teach", "just-do-it", "--quiet", "--report", str(path)]) == 0
    return json.loads(path.read_text())


@pytest.mark.parametrize(("path", "value", "error"), [
    ("trials", "none", "trials: a report has a list of one or more trials"),
    ("trials.0.index", "one", "trials[0].index: 'one' is not of type 'integer'"),
    ("trials.0.task", 5, "trials[0].task: 5 is not of type 'string', 'null'"),
    ("trials.0.confidence", "high", "trials[0].confidence: 'high' is not of type"),
    ("trials.0.posterior_share", 7, "trials[0].posterior_share: 7 is greater than"),
    ("trials.0.top_hypotheses", "x", "trials[0].top_hypotheses: 'x' is not of type 'array'"),
    ("trials.0.top_hypotheses.0", 3, "trials[0].top_hypotheses[0]: 3 is not of type 'object'"),
    ("trials.0.top_hypotheses.0.posterior", "0.5", "top_hypotheses[0].posterior: '0.5' is not"),
    ("trials.0.top_hypotheses.0.hypothesis", {}, "'executable' is a required property"),
    ("trials.0.top_hypotheses.0.hypothesis.goal", [1, 2], "trials[0].top_hypotheses[0]"
     ".hypothesis.goal"),
    ("trials.1", None, "trials[1].task: missing"),
])
def test_a_report_with_wrong_types_in_its_trials_exits_2_naming_the_value(
        tmp_path, capsys, report, path, value, error) -> None:
    changed = copy.deepcopy(report)
    *keys, last = [int(key) if key.isdigit() else key for key in path.split(".")]
    into = changed
    for key in keys:
        into = into[key]
    into[last] = value
    source = tmp_path / "r.json"
    source.write_text(json.dumps(changed))
    out = tmp_path / "o.png"
    assert main(["plot", str(source), "--out", str(out)]) == 2
    err = capsys.readouterr().err
    assert error in err and "Traceback" not in err and err.count("\n") == 1
    assert not out.exists()


@pytest.mark.parametrize(("text", "error"), [
    ('{"trials": ' + "[" * 100_000 + "]" * 100_000 + "}", "nested more than 256 deep"),
    ('{"trials": [{"index": 1, "task": "x", "confidence": NaN, "top_hypotheses": []}]}',
     "not JSON: NaN is not a number JSON can hold"),
    ("", ":1: not JSON: Expecting value"),
])
def test_a_report_nested_too_deep_or_not_json_exits_2_in_one_line(tmp_path, capsys, text,
                                                                     error) -> None:
    source = tmp_path / "r.json"
    source.write_text(text)
    assert main(["plot", str(source), "--out", str(tmp_path / "o.png")]) == 2
    err = capsys.readouterr().err
    assert error in err and err.count("\n") == 1


def test_a_task_without_hypotheses_is_plotted_and_a_report_without_tasks_refused(
        tmp_path, capsys) -> None:
    source, out = tmp_path / "r.json", tmp_path / "o.png"
    trial = {"index": 1, "task": "x", "confidence": None, "top_hypotheses": []}
    source.write_text(json.dumps({"trials": [trial]}))
    assert main(["plot", str(source), "--out", str(out)]) == 0
    assert Image.open(out).size == (1430, 550)
    source.write_text(json.dumps({"trials": [{**trial, "task": None}]}))
    assert main(["plot", str(source), "--out", str(tmp_path / "p.png")]) == 2
    assert capsys.readouterr().err.endswith(f"{source}: no trial names a task; nothing to plot\n")


def test_the_left_panel_is_the_confidence_acted_on_and_the_share_labelled_so() -> None:
    top = json.loads(Path(__file__).parents[2].joinpath("leo", "data", "fig2-paper-report.json")
                     .read_text())["tasks"]["buttons-on"]["best_hypothesis"]
    trials = [{"index": i, "task": "t", "confidence": c, "posterior_share": s,
               "top_hypotheses": [{"hypothesis": top, "posterior": s}]}
              for i, c, s in ((1, None, 0.2), (2, 0.9, 0.5), (3, 1.0, 0.52))]
    figure = report_figure({"scenario": "x", "seed": 0, "trials": trials}, "t")
    left = figure.axes[0]
    lines = {line.get_label(): line for line in left.lines if line.get_label()[0] != "_"}
    acted, share = lines["t: confidence acted on"], lines["t: posterior share"]
    assert list(acted.get_xdata()) == [2, 3] and list(acted.get_ydata()) == [0.9, 1.0]
    assert list(share.get_ydata()) == [0.2, 0.5, 0.52] and share.get_linestyle() == "--"
    assert list(left.get_xticks()) == [1, 2, 3]
    assert "acted on" in left.get_title() and "posterior share" in left.get_title()
    plt.close(figure)
