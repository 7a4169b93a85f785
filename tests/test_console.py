"""The console in a real browser against a running stack, and the live 3D view's WebSocket.

The browser is Debian's Chromium (``apt-get install chromium``; ``.ci/run`` installs it),
driven by Playwright; where no Chromium or no Playwright is found the browser test skips and
says which. A screenshot of the page is written to ``.artefacts/console.png`` (the README
shows it)."""

from __future__ import annotations

import asyncio
import os
import shutil
import threading
import time
from collections.abc import Iterator
from pathlib import Path

import pytest

from services.client import Client
from tests.harness.stack import running_stack
from tests.test_recorder import _free_port, _watch_live

pytestmark = [pytest.mark.service, pytest.mark.slow]

ARTEFACTS = Path(os.environ.get("SMMP_TEST_ARTEFACTS", Path(__file__).parent.parent / ".artefacts"))
GOAL_TIMEOUT = 900.0  # s of wall time for one opening of the cabinet in lockstep


def _chromium() -> str | None:
    for name in (os.environ.get("SMMP_CHROMIUM"), "chromium", "chromium-browser", "google-chrome"):
        if name and (path := shutil.which(name)):
            return path
    return None


@pytest.fixture(scope="module")
def stack(tmp_path_factory) -> Iterator[tuple[str, int]]:
    live = _free_port()
    tmp = tmp_path_factory.mktemp("console")
    with running_stack(tmp, recorder_args=("--live-port", str(live))) as (_, url):
        yield url, live


def test_the_live_view_advertises_and_streams_transforms_and_geometry(stack):
    _, live = stack
    wanted = {"foxglove.FrameTransforms", "foxglove.SceneUpdate"}
    received = asyncio.run(_watch_live(live, wanted, 5.0))
    assert received.get("foxglove.FrameTransforms", 0) >= 10, received
    # the geometry is sent once, and again to a viewer that subscribes late
    assert received.get("foxglove.SceneUpdate", 0) >= 1, received


def test_the_console_in_a_browser(stack):
    chromium = _chromium()
    if chromium is None:
        pytest.skip("no Chromium found (apt-get install chromium, or set SMMP_CHROMIUM)")
    try:
        from playwright.sync_api import sync_playwright
    except ImportError:
        pytest.skip("Playwright is not installed (pip install playwright)")
    url, _ = stack
    rest = Client(url)
    ARTEFACTS.mkdir(parents=True, exist_ok=True)
    errors: list[str] = []
    with sync_playwright() as p:
        browser = p.chromium.launch(executable_path=chromium, args=["--no-sandbox"])
        page = browser.new_page(viewport={"width": 1400, "height": 900})
        page.on("console", lambda m: errors.append(m.text) if m.type == "error" else None)
        page.on("pageerror", lambda e: errors.append(str(e)))
        page.goto(url)
        # the map shows the robot (its spheres) and the can, where /v1/state has them
        page.wait_for_selector("#robot circle", timeout=30_000)
        can = page.wait_for_selector("[data-object=tea_can]", timeout=30_000)
        tracked = {o.name: o for o in rest.state().objects}
        assert float(can.get_attribute("cx")) == pytest.approx(
            tracked["tea_can"].pose.position[0], abs=0.05
        )
        assert page.locator("#robot circle").count() >= 10

        # a goal from the form: choices from the scene
        page.select_option("#facts .fact .predicate", "open")
        options = page.locator("#facts .fact .argument option").all_inner_texts()
        assert options == ["cabinet"]  # only the articulated object fits (open ?)
        page.click("#submit-goal")
        page.wait_for_selector("#goal-summary[data-status=succeeded]", timeout=GOAL_TIMEOUT * 1000)
        actions = page.locator("#plan-actions li").all_inner_texts()
        assert any(a.startswith("pick") for a in actions), actions
        assert page.locator("#plan-history li").count() >= 1
        assert page.locator("#events li").count() >= 3

        # a pedestrian by pressing on the map and dragging its velocity
        page.check("input[name=mode][value=pedestrian]")
        start, end = _screen(page, (-1.0, -2.3)), _screen(page, (-0.4, -2.3))
        page.mouse.move(*start)
        page.mouse.down()
        page.mouse.move(*end, steps=5)
        page.mouse.up()
        _until(lambda: rest.state().pedestrians, "the pedestrian tracked")
        # a track's first frame has no velocity yet: read one 50 ms (10 frames) of sim time on
        first_seen = rest.state().stamp
        _until(lambda: rest.state().stamp >= first_seen + 0.05, "50 ms more of tracking")
        (person,) = rest.state().pedestrians
        assert person.id == "person1"
        assert person.position[1] == pytest.approx(-2.3, abs=0.2)
        assert person.velocity[0] > 0.1  # the drag went +x
        page.wait_for_selector("[data-pedestrian=person1]", timeout=10_000)
        page.screenshot(path=str(ARTEFACTS / "console.png"))

        # the can dragged out of the cabinet onto the desk, then the cabinet closed by its button
        page.check("input[name=mode][value=move]")
        target = _desk_spot(page)
        page.locator("[data-object=tea_can]").hover()
        page.mouse.down()
        page.mouse.move(*_screen(page, target), steps=8)
        page.mouse.up()
        _until(lambda: _position(rest, "tea_can")[2] > 0.7, "the can on the desk")
        x, y, _ = _position(rest, "tea_can")
        assert (x, y) == pytest.approx(target, abs=0.1)
        page.click("button[data-object=cabinet][data-action=close]")
        _until(lambda: "(closed cabinet)" in rest.state().facts, "the cabinet closed")
        assert "(on tea_can desk)" in rest.state().facts
        browser.close()
    assert not errors, errors


def _until(predicate, what: str, timeout: float = 30.0) -> None:
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        if predicate():
            return
        time.sleep(0.2)
    raise AssertionError(f"timed out waiting for {what}")


def _position(rest: Client, name: str) -> list[float]:
    return next(o.pose.position for o in rest.state().objects if o.name == name)


def _desk_spot(page) -> tuple[float, float]:
    """The middle of the desk's top, as the page's map has it."""
    return tuple(
        page.evaluate(
            """() => {
                const s = window.smmpConsole.map.surfaces.find((s) => s.owner === "desk");
                const n = s.polygon.length;
                return [s.polygon.reduce((a, p) => a + p[0], 0) / n,
                        s.polygon.reduce((a, p) => a + p[1], 0) / n];
            }"""
        )
    )


def test_the_console_behind_the_token_off_loopback(router, client):
    """Off loopback the page loads, finds its data refused, asks for the token, and with it
    shows the room."""
    import uvicorn

    from services.core.scene import load_scene
    from services.gateway.app import create_app
    from services.gateway.bridge import GatewayBridge
    from services.gateway.settings import GatewaySettings

    chromium = _chromium()
    if chromium is None:
        pytest.skip("no Chromium found (apt-get install chromium, or set SMMP_CHROMIUM)")
    from playwright.sync_api import sync_playwright

    port = _free_port()
    settings = GatewaySettings(host="0.0.0.0", token="s3cret")  # as bound off loopback
    app = create_app(GatewayBridge(client, load_scene("household")), settings)
    server = uvicorn.Server(uvicorn.Config(app, host="127.0.0.1", port=port, log_level="warning"))
    thread = threading.Thread(target=server.run, daemon=True)
    thread.start()
    _until(lambda: server.started, "the gateway")
    try:
        with sync_playwright() as p:
            browser = p.chromium.launch(executable_path=chromium, args=["--no-sandbox"])
            page = browser.new_page()
            page.goto(f"http://127.0.0.1:{port}/")
            page.wait_for_selector("#token-box:not([hidden])", timeout=10_000)
            assert page.locator("[data-object=tea_can]").count() == 0
            page.fill("#token", "s3cret")
            page.dispatch_event("#token", "change")
            page.wait_for_selector("[data-object=tea_can]", timeout=10_000)
            assert page.locator("#scene-name").inner_text() == "household"
            browser.close()
    finally:
        server.should_exit = True
        thread.join(10)


def _screen(page, xy: tuple[float, float]) -> tuple[float, float]:
    """Where the world point ``xy`` (m) is on the page (px)."""
    return page.evaluate(
        """([x, y]) => {
            const svg = document.getElementById("map");
            const p = svg.createSVGPoint(); p.x = x; p.y = -y;
            const q = p.matrixTransform(svg.getScreenCTM());
            return [q.x, q.y];
        }""",
        list(xy),
    )
