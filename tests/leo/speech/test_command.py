"""`leo hear FILE.wav`: the act Leo hears in a recording; a bad file exits 2 naming it."""

from pathlib import Path

import pytest

from leo.cli import main
from leo.speech.audio import write_wav

from .conftest import VOICE


def test_a_recording_of_a_command_prints_its_act(tmp_path: Path,
                                                 capsys: pytest.CaptureFixture) -> None:
    wav = tmp_path / "press.wav"
    write_wav(VOICE.speak("Press the red button").padded(0.3, 0.3), wav)
    assert main(["hear", str(wav)]) == 0
    out = capsys.readouterr().out
    assert "heard: 'press the red button'" in out
    assert "act: Press the red button" in out


def test_a_recording_of_nonsense_is_not_understood(tmp_path: Path,
                                                   capsys: pytest.CaptureFixture) -> None:
    wav = tmp_path / "day.wav"
    write_wav(VOICE.speak("What a lovely day").padded(0.3, 0.3), wav)
    assert main(["hear", str(wav)]) == 1
    assert "not understood: speech recognition" in capsys.readouterr().out


@pytest.mark.parametrize(("content", "reason"), [
    (b"RIFF not really a wave file", "not a PCM WAV file"),
    (None, "no such file"),
])
def test_a_bad_file_exits_2_naming_it(tmp_path: Path, capsys: pytest.CaptureFixture,
                                      content: bytes | None, reason: str) -> None:
    wav = tmp_path / "bad.wav"
    if content is not None:
        wav.write_bytes(content)
    assert main(["hear", str(wav)]) == 2
    err = capsys.readouterr().err
    assert str(wav) in err and reason in err


@pytest.mark.parametrize("learner", ["default", "paper"])
def test_the_task_names_of_either_learners_file_are_heard(tmp_path: Path, capsys,
                                                          learner: str) -> None:
    tasks = tmp_path / "tasks.json"
    assert main(["teach", "fig2-buttons-on", "--quiet", "--learner", learner,
                 "--tasks", str(tasks)]) == 0
    wav = tmp_path / "do.wav"
    write_wav(VOICE.speak("Do buttons-on").padded(0.3, 0.3), wav)
    capsys.readouterr()
    assert main(["hear", str(wav), "--tasks", str(tasks)]) == 0
    assert "act: Do buttons-on" in capsys.readouterr().out
