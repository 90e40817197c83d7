"""Hearing as a study condition: ``speech = "asr"`` at two SNRs beside the coin-flip model."""

import pytest

from leo.studies.cell import run
from leo.studies.study import StudyError, parse_study

STUDY = """\
name = "ears"
seeds = 1
[lessons]
builtin = ["just-do-it"]
[[conditions]]
learner = ["default"]
teacher = ["scripted"]
speech = ["text", "asr"]
speech_snr_db = [20, 10]
"""


def test_speech_asr_at_two_snrs_beside_the_text_condition() -> None:
    study = parse_study(STUDY, "ears.toml")
    names = [condition.name for condition in study.conditions]
    assert names == ["default/scripted/f0/s0", "default/scripted/f0/s0/asr20dB",
                     "default/scripted/f0/s0/asr10dB"]
    text, asr20, asr10 = study.conditions
    assert (text.speech, text.speech_snr_db) == ("text", None)
    assert (asr20.speech, asr20.speech_snr_db, asr10.speech_snr_db) == ("asr", 20.0, 10.0)


@pytest.mark.parametrize(("old", "new", "reason"), [
    ('["text", "asr"]', '["ears"]', r"conditions\[0\].speech\[0\]: unknown speech 'ears'"),
    ("[20, 10]", "[20, 90]", r"conditions\[0\].speech_snr_db\[1\]: expected a number of dB"),
])
def test_a_bad_hearing_condition_is_refused(old: str, new: str, reason: str) -> None:
    with pytest.raises(StudyError, match=reason):
        parse_study(STUDY.replace(old, new), "ears.toml")


def test_a_cell_heard_through_sound_is_taught_by_what_was_heard() -> None:
    study = parse_study(STUDY.replace("[20, 10]", "[20]"), "ears.toml")
    cell = next(c for c in study.cells if c.condition.speech == "asr")
    row = run(cell.to_json())["session"]
    assert row["failure"] is None
    assert row["condition"] == "default/scripted/f0/s0/asr20dB"
    assert row["examples"] == 1 and row["trials"] == 2
