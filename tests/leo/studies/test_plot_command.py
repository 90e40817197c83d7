"""`leo plot`: one session's confidence and top hypotheses per trial, from its report."""

import json

import numpy as np
from PIL import Image

from leo.cli import main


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
