"""``leo serve`` in a real browser: Debian's Chromium, headless with software WebGL, driven by
Playwright. A person's lesson: "Let's learn buttons-on", a click on the red button in the 3D
view, "Press this", "buttons-on is done"; then the transcript, the red LED in the simulation and
the hypothesis bars are checked, and the page's screenshot is saved."""

import os
import shutil
import time
from pathlib import Path

import numpy as np
import pytest
import viser.transforms as vtf

from description.scene import lamp_materials
from leo.web.server import LeoServer

CHROMIUM = Path("/usr/bin/chromium")
ARGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
        "--disable-background-networking", "--disable-component-update", "--disable-sync",
        "--use-angle=swiftshader", "--enable-unsafe-swiftshader"]
WIDTH, HEIGHT = 1280, 800
SCREENSHOT = Path(__file__).parents[3] / "docs" / "serve.png"
TURN = 90_000
"""How long one turn may take on a busy 2-core machine (ms); a press is about 5 s of sim."""


@pytest.fixture
def chromium() -> Path:
    if CHROMIUM.exists():
        return CHROMIUM
    if os.environ.get("CI") == "true":
        pytest.fail(f"{CHROMIUM} is missing under CI: .ci/run installs Debian's chromium")
    pytest.skip(f"{CHROMIUM} is not installed (Debian: apt-get install chromium)")


@pytest.fixture
def server():
    server = LeoServer(port=0)
    yield server
    server.stop()


def test_a_person_teaches_buttons_on_in_the_browser(chromium, server, tmp_path):
    from playwright.sync_api import expect, sync_playwright

    with sync_playwright() as playwright:
        browser = launch(playwright, chromium, tmp_path / "profile")
        try:
            page, transcript = open_page(browser, server)
            (tab,) = server.tabs.values()

            say(page, tab, "Let's learn buttons-on")
            expect(transcript).to_contain_text("[subtle nod]", timeout=TURN)
            page.mouse.click(*on_screen(tab, "button0_cap"))
            expect(page.get_by_text("Pointing at button 0 (red)")).to_be_visible(timeout=TURN)
            say(page, tab, "Press this")
            expect(transcript).to_contain_text("button 0 is ON", timeout=TURN)
            say(page, tab, "buttons-on is done")
            expect(page.locator(".leo-bar")).to_have_count(5, timeout=TURN)

            assert "press button 0 (red)" in transcript.inner_text()
            world = tab.session.world
            assert world.is_on(0)
            lit = world.model.material(lamp_materials(0, "cap")[1]).rgba[:3]
            shown = tab.view._geoms[world.model.geom("button0_cap").id].color
            assert np.allclose(shown, 255 * lit, atol=0.5)  # the red cap glows in the page too
            assert tab.session.buttons() == [{"color": "red", "state": "ON"},
                                             {"color": "green", "state": "ON"}]
            posteriors = [float(bar.get_attribute("data-posterior"))
                          for bar in page.locator(".leo-bar").all()]
            assert posteriors == sorted(posteriors, reverse=True) and 0 < sum(posteriors) <= 1
            expect(page.locator(".leo-confidence")).to_have_text(
                f"{tab.session.beliefs().confidence:.2f}")
            for notice in page.locator(".mantine-Notification-closeButton").all():
                notice.click()  # viser's note that WebGL runs in software here
            page.screenshot(path=tmp_path / "serve.png")
        finally:
            browser.close()
    if os.environ.get("LEO_SCREENSHOT") == "docs":
        shutil.copy(tmp_path / "serve.png", SCREENSHOT)


def launch(playwright, chromium: Path, profile: Path, args: list[str] = ARGS):
    """Chromium with a fresh profile, headless, at the page's test size."""
    return playwright.chromium.launch_persistent_context(
        profile, executable_path=str(chromium), args=args, headless=True,
        viewport={"width": WIDTH, "height": HEIGHT})


def open_page(browser, server: LeoServer):
    """A tab on the server once its first trial is shown: the page and its transcript."""
    from playwright.sync_api import expect

    page = browser.new_page()
    page.goto(f"http://127.0.0.1:{server.port}/")
    transcript = page.locator(".leo-transcript")
    expect(transcript).to_contain_text("trial 1: red:OFF, green:ON", timeout=TURN)
    return page, transcript


def say(page, tab, text: str) -> None:
    """Type the words into the page's text box, wait until the server has them, click Say."""
    field = page.locator("div.mantine-Flex-root",
                         has=page.locator("label:text-is('Teacher says')")).locator("input")
    field.fill(text)
    deadline = time.monotonic() + 30
    while tab.panel.words.value != text:
        assert time.monotonic() < deadline, f"the server never saw {text!r} typed"
        time.sleep(0.05)
    page.get_by_role("button", name="Say", exact=True).click()


def on_screen(tab, geom: str) -> tuple[float, float]:
    """Where the top of a geom is in the page, through the tab's camera (OpenCV convention)."""
    world, camera = tab.session.world, tab.client.camera
    point = np.add(world.data.geom_xpos[world.model.geom(geom).id], (0.0, 0.0, 0.005))
    local = vtf.SO3(np.asarray(camera.wxyz)).as_matrix().T @ (point - camera.position)
    focal = (HEIGHT / 2) / np.tan(camera.fov / 2)
    return WIDTH / 2 + focal * local[0] / local[2], HEIGHT / 2 + focal * local[1] / local[2]


def test_leos_question_is_in_view_and_the_transcript_grows_as_leo_acts(chromium, server,
                                                                       tmp_path):
    """After one lesson, "Do buttons-on" on three OFF buttons: Leo's question is drawn large
    inside the viewport (no scrolling) without "too", with answer buttons; after "Yes" the
    three presses reach the page one by one (three or more transcript updates before the
    trial's attempt ends), and the newest line is in view."""
    from playwright.sync_api import expect, sync_playwright

    with sync_playwright() as playwright:
        browser = launch(playwright, chromium, tmp_path / "profile")
        try:
            page, transcript = open_page(browser, server)
            (tab,) = server.tabs.values()
            for text, after in (("Let's learn buttons-on", "[subtle nod]"),
                                ("Press the red button", "button 0 is ON"),
                                ("buttons-on is done", "buttons-on is done")):
                say(page, tab, text)
                expect(transcript).to_contain_text(after, timeout=TURN)
            tab.wait()
            type_buttons(page, tab, "red:OFF,green:OFF,blue:OFF")
            page.get_by_role("button", name="New trial", exact=True).click()
            expect(transcript).to_contain_text("trial 2: red:OFF, green:OFF, blue:OFF",
                                               timeout=TURN)
            tab.wait()
            say(page, tab, "Do buttons-on")
            question = page.locator(".leo-question")
            expect(question).to_contain_text("Should I press the green button?", timeout=TURN)
            tab.wait()
            for notice in page.locator(".mantine-Notification-closeButton").all():
                notice.click()
            box = question.bounding_box()
            assert box is not None and box["y"] >= 0 and box["y"] + box["height"] <= HEIGHT
            assert box["x"] >= 0 and box["x"] + box["width"] <= WIDTH
            assert page.evaluate("window.scrollY") == 0
            assert "too" not in question.inner_text()
            page.screenshot(path=tmp_path / "question.png")
            answers = page.locator("div.mantine-Flex-root",
                                   has=page.locator("label:text-is('Answer')"))
            for answer in ("Yes", "No", "No, only the red ones", "No, only the blue ones"):
                expect(answers.get_by_role("button", name=answer, exact=True)).to_be_visible()

            answers.get_by_role("button", name="Yes", exact=True).click()
            seen, deadline = [transcript.inner_text()], time.monotonic() + TURN / 1000
            while "perks ears, leans forward" not in seen[-1]:
                assert time.monotonic() < deadline, "Leo never finished the attempt"
                text = transcript.inner_text()
                if text != seen[-1]:
                    seen.append(text)
                time.sleep(0.05)
            presses = [s for s in seen if "press button" in s.rsplit("Yes", 1)[-1]]
            assert len(seen) - 1 >= 3 and len(presses) >= 3, seen[-1]
            last = transcript.inner_text().splitlines()[-1]
            line = page.get_by_text(last.strip(), exact=False).last
            expect(line).to_be_in_viewport()  # the newest line is scrolled into view
            tab.wait()
            assert tab.session.buttons() == [{"color": c, "state": "ON"}
                                             for c in ("red", "green", "blue")]
        finally:
            browser.close()
    if os.environ.get("LEO_SCREENSHOT") == "docs":
        shutil.copy(tmp_path / "question.png", SCREENSHOT.with_name("serve-question.png"))


def type_buttons(page, tab, text: str) -> None:
    """Fill the trial's Buttons box and wait until the server has the value."""
    field = page.locator("div.mantine-Flex-root",
                         has=page.locator("label:text-is('Buttons')")).locator("input")
    field.fill(text)
    deadline = time.monotonic() + 30
    while tab.panel.buttons.value != text:
        assert time.monotonic() < deadline, f"the server never saw {text!r} typed"
        time.sleep(0.05)
