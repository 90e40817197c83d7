"""A lesson heard through sound: the teacher's synthesised words, the ears perking at the
detected onset, the act at the end of the utterance, the report's heard-beside-said, and the
video's soundtrack."""

import json
import subprocess
from pathlib import Path

import imageio_ffmpeg
import jsonschema
import numpy as np
import pytest

from leo.interaction.session import Session
from leo.scenarios.format import parse_scenario
from leo.sim.video import TITLE_SECONDS, VideoRecorder
from leo.speech.ear import LEAD, Ear, lesson_tasks
from leo.speech.vad import clean_onset
from leo.vocabulary.transcript import Kind, Who

from .conftest import VOICE

SCENARIO = """\
name = "heard"
description = "one press, said aloud"
seed = 0
speech_snr_db = 20

[[trials]]
buttons = ["red:OFF", "green:OFF"]
say = ["Press the red button"]
"""
FPS = 10


@pytest.fixture(scope="module")
def heard(tmp_path_factory: pytest.TempPathFactory) -> tuple[Session, dict, Path]:
    path = tmp_path_factory.mktemp("ear") / "heard.mp4"
    scenario = parse_scenario(SCENARIO, "heard.toml")
    video = VideoRecorder(path, "front", (160, 120), FPS, progress=False)
    ear = Ear(0, scenario.speech_snr_db, lesson_tasks(scenario), voice=VOICE)
    session = Session(scenario, video=video, ear=ear)
    try:
        report = session.run()
    finally:
        video.close()
    return session, report, path


def test_the_ears_perk_within_0_3_s_of_the_speech_s_true_onset(heard) -> None:
    session, _, _ = heard
    said = next(e for e in session.events if e.who is Who.TEACHER and e.kind is Kind.SPEECH)
    perk = next(e for e in session.events if e.text == "perks ears" and e.time >= said.time)
    truth = said.time + LEAD + clean_onset(VOICE.speak("Press the red button"))
    assert abs(perk.time - truth) < 0.3


def test_the_act_comes_at_the_end_of_the_utterance_and_the_report_says_what_was_heard(
        heard) -> None:
    session, report, _ = heard
    said = next(e for e in session.events if e.who is Who.TEACHER and e.kind is Kind.SPEECH)
    record = report["trials"][0]["speech"][0]
    assert record["said"] == "Press the red button"
    assert record["heard"] == "press the red button"
    assert record["understood"] is True
    press = next(e for e in session.events if e.kind is Kind.ACTION)
    assert press.time >= said.time + record["duration_s"]
    assert report["trials"][0]["leo_actions"][0]["button"] == 0
    assert report["trials"][0]["buttons_after"][0]["state"] == "ON"
    schema = Path(__file__).parents[3] / "docs" / "report.schema.json"
    jsonschema.validate(report, json.loads(schema.read_text()))  # the speech entries told too


def test_the_video_has_the_teacher_s_voice_at_its_sim_time(heard) -> None:
    _, report, path = heard
    pcm = subprocess.run([imageio_ffmpeg.get_ffmpeg_exe(), "-loglevel", "error", "-i", str(path),
                          "-vn", "-f", "s16le", "-ac", "1", "-ar", "16000", "-"],
                         capture_output=True, check=True).stdout
    sound = np.frombuffer(pcm, dtype="<i2").astype(np.float64) / 32768
    length = TITLE_SECONDS + report["sim_time_s"]
    assert len(sound) / 16000 == pytest.approx(length, abs=0.2)
    record = report["trials"][0]["speech"][0]
    start = TITLE_SECONDS + record["time"] + record["onset_s"]

    def rms(t0: float, t1: float) -> float:
        return float(np.sqrt(np.mean(sound[round(t0 * 16000):round(t1 * 16000)] ** 2)))

    speech = rms(start, start + 0.8)
    assert speech > 0.02
    assert rms(0.0, TITLE_SECONDS) < speech / 100  # the title card is silent
    assert rms(length - 1.5, length - 0.5) < speech / 100  # and so is Leo's press
