"""The page's microphone in a real browser: Chromium's fake microphone plays a WAV of "Press the
red button"; the page streams it to the server, which decodes it, shows what it heard and
hands the words to the session (or gives the hand-to-ear cue). Through Chromium's fake capture
the words are not yet heard right ("press red at the right end"): docs/speech.md, Limits."""

import wave
from pathlib import Path

import numpy as np
import pytest
from scipy.signal import resample_poly

from leo.speech.voice import Voice
from leo.web.server import LeoServer

from .test_browser import ARGS, TURN, chromium, launch, open_page  # noqa: F401 (a fixture)

VOICE = Voice("festival", "cmu_us_slt_arctic_hts")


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


def test_words_spoken_into_the_microphone_reach_the_session_as_heard(
        chromium, server, spoken, tmp_path):  # noqa: F811 (chromium: the imported fixture)
    """A recording of "Press the red button" as the fake microphone: the audio reaches the
    server, the page shows what was heard, and the session gets those words as the teacher's
    (or the hand-to-ear cue). Chromium's fake capture alters the audio enough that the words
    heard are not always the words said, so the press itself is not asserted (docs/speech.md)."""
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
            expect(microphone.locator("#heard")).to_have_text("listening…", timeout=TURN)
            page.wait_for_timeout(3500)
            microphone.locator("#mic").click(timeout=TURN)
            heard = microphone.locator("#heard")
            expect(heard).not_to_have_text("hearing…", timeout=2 * TURN)
            shown = heard.inner_text()
            assert shown.startswith(("heard: ", "not understood: ")), shown
            tab.wait()
            said = [e.text for e in tab.session.events if e.who == "teacher"]
            cues = [e.text for e in tab.session.events if e.text == "hand to ear"]
            if shown.startswith("heard: "):  # the words heard are the teacher's, as typed
                assert said == [shown.removeprefix("heard: ")]
            else:
                assert said == [] and cues == ["hand to ear"]
        finally:
            browser.close()
