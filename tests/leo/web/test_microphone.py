"""The page's microphone in a real browser: Chromium's fake microphone plays a WAV of "Press the
red button"; the page streams it to the server, which decodes it, shows what it heard and
hands the words to the session, and Leo presses button 0 (red) in physics."""

import re
import wave
from pathlib import Path

import numpy as np
import pytest
from scipy.signal import resample_poly

from leo.speech.voice import Voice
from leo.web.server import LeoServer

from .test_browser import ARGS, TURN, chromium, launch, open_page  # noqa: F401 (a fixture)

VOICE = Voice("festival", "cmu_us_slt_arctic_hts")
CAPTURED = re.compile(r"listening… ([5-9]|\d\d+)\.\d s")
"""The page's count once 5 s or more of the microphone's audio went to the server."""


@pytest.fixture
def spoken(tmp_path: Path) -> Path:
    """The fake microphone's recording, at 48 kHz as a sound card gives it: silence (it plays
    from the moment the page asks for the microphone, a little before the recording starts),
    the words, then a long silence (Chromium loops the file)."""
    path = tmp_path / "press.wav"
    clip = VOICE.speak("Press the red button").padded(2.0, 30.0)
    pcm = (np.clip(resample_poly(clip.samples, 3, 1), -1, 1) * 32767).astype("<i2")
    with wave.open(str(path), "wb") as writer:
        writer.setnchannels(1)
        writer.setsampwidth(2)
        writer.setframerate(48000)
        writer.writeframes(pcm.tobytes())
    return path


@pytest.fixture
def server():
    server = LeoServer(port=0)
    yield server
    server.stop()


def test_press_the_red_button_spoken_into_the_microphone_presses_button_0(
        chromium, server, spoken, tmp_path):  # noqa: F811 (chromium: the imported fixture)
    """A recording of "Press the red button" as the fake microphone: the page shows the words
    heard, the session gets them as the teacher's, and Leo presses the red button, button 0."""
    from playwright.sync_api import expect, sync_playwright

    args = [*ARGS, "--use-fake-ui-for-media-stream", "--use-fake-device-for-media-stream",
            f"--use-file-for-fake-audio-capture={spoken}"]
    with sync_playwright() as playwright:
        browser = launch(playwright, chromium, tmp_path / "profile", args)
        try:
            page, _ = open_page(browser, server)
            (tab,) = server.tabs.values()
            microphone = page.frame_locator("iframe[title=microphone]")
            microphone.locator("#mic").click(timeout=TURN)
            # the words end 3 s into the file; the page counts the seconds it has sent
            expect(microphone.locator("#heard")).to_have_text(CAPTURED, timeout=TURN)
            microphone.locator("#mic").click(timeout=TURN)
            heard = microphone.locator("#heard")
            expect(heard).not_to_have_text("hearing…", timeout=2 * TURN)
            assert heard.inner_text() == "heard: press the red button"
            tab.wait()
            said = [e for e in tab.session.events if e.who == "teacher"]
            presses = [e.button for e in tab.session.events if e.action == "press"]
            assert [e.text for e in said] == ["press the red button"]
            assert said[0].act is not None and presses == [0]
            assert tab.session.world.is_on(0)
        finally:
            browser.close()
