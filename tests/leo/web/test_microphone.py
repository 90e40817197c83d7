"""The page's microphone in a real browser: Chromium's fake microphone plays a WAV of "Press the
red button"; the page streams it to the server, which hears it and Leo presses button 0."""

import wave
from pathlib import Path

import pytest

from leo.speech.audio import write_wav
from leo.speech.voice import Voice
from leo.web.server import LeoServer

from .test_browser import ARGS, HEIGHT, TURN, WIDTH, chromium  # noqa: F401 (a fixture)

VOICE = Voice("festival", "cmu_us_slt_arctic_hts")


@pytest.fixture
def spoken(tmp_path: Path) -> Path:
    """The fake microphone's recording: silence (it plays from the moment the page asks for
    the microphone, a little before the recording starts), the words, then a long silence
    (Chromium loops the file)."""
    path = tmp_path / "press.wav"
    write_wav(VOICE.speak("Press the red button").padded(2.0, 30.0), path)
    with wave.open(str(path)) as reader:
        assert reader.getframerate() == 16000
    return path


@pytest.fixture
def server():
    server = LeoServer(port=0)
    yield server
    server.stop()


def test_the_spoken_press_the_red_button_presses_button_0(
        chromium, server, spoken, tmp_path):  # noqa: F811 (chromium: the imported fixture)
    from playwright.sync_api import expect, sync_playwright

    args = [*ARGS, "--use-fake-ui-for-media-stream", "--use-fake-device-for-media-stream",
            f"--use-file-for-fake-audio-capture={spoken}"]
    with sync_playwright() as playwright:
        browser = playwright.chromium.launch_persistent_context(
            tmp_path / "profile", executable_path=str(chromium), args=args, headless=True,
            viewport={"width": WIDTH, "height": HEIGHT})
        try:
            page = browser.new_page()
            page.goto(f"http://127.0.0.1:{server.port}/")
            transcript = page.locator(".leo-transcript")
            expect(transcript).to_contain_text("trial 1: red:OFF, green:ON", timeout=TURN)
            (tab,) = server.tabs.values()
            microphone = page.frame_locator("iframe[title=microphone]")
            microphone.locator("#mic").click(timeout=TURN)
            expect(microphone.locator("#heard")).to_have_text("listening…", timeout=TURN)
            page.wait_for_timeout(3500)
            microphone.locator("#mic").click(timeout=TURN)
            expect(microphone.locator("#heard")).to_have_text("heard: press the red button",
                                                              timeout=2 * TURN)
            expect(transcript).to_contain_text("press the red button", timeout=TURN)
            expect(transcript).to_contain_text("button 0 is ON", timeout=TURN)
            tab.wait()
            assert tab.session.buttons() == [{"color": "red", "state": "ON"},
                                             {"color": "green", "state": "ON"}]
            actions = tab.session.agent.actions
            assert [(a.action, a.button) for a in actions] == [("press", 0)]
        finally:
            browser.close()
