"""The web lander as a game, in a real browser (Debian's chromium driven by Playwright, headless).

The descent is seen (the craft's screen position differs at 2,700 m, 1,500 m and 300 m: stepped zoom
levels), a crash shows its debris and shake and plays its sound, the verdict screen offers a retry that
flies the same start, the sound can be muted, the key map is the server's, the ready screen counts down
before the clock runs, and the touch controls fly.  Screenshots go to artifacts/ (gitignored), or to
$MOTIONSIM_SHOTS when set.
"""

import os
import shutil
import socket
import threading
import time
from pathlib import Path

import pytest

pytestmark = pytest.mark.browser

ROOT = Path(__file__).resolve().parents[1]
SHOTS = Path(os.environ.get("MOTIONSIM_SHOTS", ROOT / "artifacts"))
CHROMIUM = shutil.which("chromium") or shutil.which("chromium-browser")
ARGS = ["--no-sandbox", "--disable-gpu", "--disable-background-networking", "--disable-component-update",
        "--disable-sync", "--no-first-run", "--disable-quic", "--autoplay-policy=no-user-gesture-required"]
TIME_SCALE = 2.0   # 2 simulated seconds per wall second: the custom start falls from 10 km in about 35 s


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


@pytest.fixture(scope="module")
def server():
    uvicorn = pytest.importorskip("uvicorn")
    from motionsim.web import create_app

    port = free_port()
    srv = uvicorn.Server(uvicorn.Config(create_app(logbook=None, lander_time_scale=TIME_SCALE), host="127.0.0.1",
                                        port=port, log_level="warning"))
    th = threading.Thread(target=srv.run, daemon=True)
    th.start()
    for _ in range(400):
        if srv.started:
            break
        time.sleep(0.05)
    assert srv.started, "uvicorn did not start"
    yield f"http://127.0.0.1:{port}"
    srv.should_exit = True
    th.join(10)


@pytest.fixture(scope="module")
def browser():
    if CHROMIUM is None:
        pytest.skip("chromium is not installed (apt-get install chromium); browser tests need it")
    sync_api = pytest.importorskip("playwright.sync_api")
    with sync_api.sync_playwright() as pw:
        b = pw.chromium.launch(executable_path=CHROMIUM, headless=True, args=ARGS)
        yield b
        b.close()


@pytest.fixture
def page(browser, server):
    ctx = browser.new_context(viewport={"width": 1360, "height": 900})
    pg = ctx.new_page()
    pg.errors = []
    pg.on("console", lambda m: pg.errors.append(f"console.{m.type}: {m.text}") if m.type == "error" else None)
    pg.on("pageerror", lambda e: pg.errors.append(f"pageerror: {e}"))
    pg.goto(server + "/lander", wait_until="networkidle")
    pg.wait_for_function("(document.getElementById('conn') || {}).textContent === 'connected'", timeout=60_000)
    pg.wait_for_function("document.querySelectorAll('#keymap tr').length > 5")
    yield pg
    ctx.close()


def shot(pg, name):
    SHOTS.mkdir(parents=True, exist_ok=True)
    pg.screenshot(path=str(SHOTS / f"lander_game_{name}.png"))


def test_the_descent_is_seen_a_crash_shows_and_retry_flies_the_same_start(page):
    page.select_option("#scenario", "custom")     # 10 km up, falling at 100 m/s, no fuel burned: it crashes
    page.click("#start")
    page.wait_for_selector("#ready-title")        # the ready screen, counting down; the clock waits
    assert page.text_content("#countdown").strip() in ("3", "2")
    first = page.evaluate("window.__lander.info")
    assert page.evaluate("window.landerDebug.frames") == 0
    shot(page, "ready")
    page.wait_for_function("window.__lander.phase === 'flying'")
    seen = {}
    for alt in (2700, 1500, 300):
        page.wait_for_function(f"window.__lander.alt !== null && window.__lander.alt <= {alt}", timeout=90_000)
        seen[alt] = page.evaluate("({alt: window.__lander.alt, ...window.__lander.view})")
        shot(page, f"descent_{alt}m")
    ys = [seen[a]["craftY"] for a in (2700, 1500, 300)]
    assert all(abs(seen[a]["alt"] - a) < 200 for a in seen), seen
    assert min(abs(ys[0] - ys[1]), abs(ys[1] - ys[2]), abs(ys[0] - ys[2])) > 20, seen   # not the same picture
    assert seen[2700]["level"] > seen[1500]["level"] > seen[300]["level"], seen       # stepped zoom levels
    assert seen[300]["level"] <= 800                                                   # the close view
    page.wait_for_function("window.__lander.view.effect === 'crash'", timeout=90_000)
    fx = page.evaluate("window.__lander.view")
    assert fx["debris"] > 20 and fx["shake"] > 0
    assert page.get_attribute("#view", "data-effect") == "crash"
    assert "crash" in page.evaluate("window.__lander.sound.played")
    shot(page, "crash")
    page.wait_for_selector("#verdict-title")
    assert page.get_attribute("#verdict-title", "data-outcome") == "crash"
    assert page.text_content("#verdict-title").strip() == "Crashed"
    assert page.text_content("#score").startswith("score")
    labels = page.locator("#score-parts span[data-key]").all_text_contents()
    assert "Touchdown speed" in labels and "_" not in "".join(labels)     # words, not raw field names
    assert page.is_visible("#retry") and page.is_visible("#newstart")
    shot(page, "verdict_crash")
    # the sound can be muted (and stays muted)
    assert page.evaluate("window.__lander.sound.gain") > 0
    page.click("#mute")
    snd = page.evaluate("window.__lander.sound")
    assert snd["muted"] and snd["gain"] == 0
    assert page.get_attribute("#mute", "aria-pressed") == "true"
    assert page.evaluate("localStorage.getItem('motionsim.lander.muted')") == "1"
    # retry: the same start again
    page.click("#retry")
    page.wait_for_selector("#ready-title")
    again = page.evaluate("window.__lander.info")
    for k in ("scenario", "seed", "altitude_m", "vspeed_mps", "range_m", "mass_kg", "fuel_kg", "max_thrust_n"):
        assert again[k] == first[k], k
    assert page.errors == []


def test_a_random_start_is_flown_again_by_its_seed_and_the_keys_are_the_servers(page):
    from motionsim.models.lander.keys import keymap

    rows = page.locator("#keymap tr")
    assert rows.count() == len(keymap())
    assert page.locator('#keymap tr[data-action="cut_side"] .kbd').all_text_contents() == ["X"]
    page.select_option("#scenario", "fair")
    page.evaluate("document.activeElement.blur()")
    page.keyboard.press("Enter")
    page.wait_for_selector("#ready-title")
    first = page.evaluate("window.__lander.start")
    info = page.evaluate("window.__lander.info")
    assert first["seed"] is not None                          # a random start has a seed, so it can be flown again
    assert len(info["terrain"]["x"]) == len(info["terrain"]["h"]) > 1000   # the ground, sampled by the server
    page.keyboard.press("KeyB")                               # abort (here before the clock runs)
    page.wait_for_selector("#verdict-title")
    assert page.get_attribute("#verdict-title", "data-outcome") == "aborted"
    page.keyboard.press("KeyR")                               # fly this start again
    page.wait_for_selector("#ready-title")
    assert page.evaluate("window.__lander.start")["seed"] == first["seed"]
    assert page.evaluate("window.__lander.info")["altitude_m"] == info["altitude_m"]
    page.keyboard.press("KeyB")
    page.wait_for_selector("#verdict-title")
    page.keyboard.press("KeyN")                               # a new start
    page.wait_for_selector("#ready-title")
    assert page.evaluate("window.__lander.start")["seed"] != first["seed"]
    page.keyboard.press("KeyB")
    page.wait_for_selector("#verdict-title")
    page.select_option("#scenario", "custom")                 # a long fall: time to try the controls
    page.click("#start")
    page.wait_for_function("window.__lander.phase === 'flying'")
    page.click('#touch [data-tap="full_throttle"]')           # touch controls fly too
    page.wait_for_function("window.landerDebug.latest && window.landerDebug.latest.input_v === 1")
    page.keyboard.press("Space")                              # cut_throttle
    page.wait_for_function("window.landerDebug.latest && window.landerDebug.latest.input_v === 0")
    assert page.evaluate("window.__lander.repeatShare") < 0.45  # frames interpolated between server states (CI, 2 loaded cores: 0.33)
    page.keyboard.press("KeyM")                               # the descent-rate hold, as in the terminal
    page.wait_for_function("window.landerDebug.latest && window.landerDebug.latest.mode === 'assist'")
    cmd = page.evaluate("window.landerDebug.latest.vs_cmd_mps")
    page.keyboard.down("ArrowDown")                           # down: descend faster
    page.wait_for_function(f"window.landerDebug.latest.vs_cmd_mps < {cmd} - 0.5")
    page.keyboard.up("ArrowDown")
    assert "descent-rate hold" in page.text_content("#hud-assist")
    page.keyboard.press("KeyM")
    page.wait_for_function("window.landerDebug.latest.mode === 'manual'")
    assert page.errors == []


GAMEPAD_STUB = """
(() => {
  const buttons = Array.from({length: 17}, () => ({pressed: false, touched: false, value: 0}));
  window.__pad = {id: 'Stub pad (STANDARD GAMEPAD)', index: 0, connected: true, mapping: 'standard', timestamp: 0,
                  axes: [0, 0, 0, 0], buttons};
  navigator.getGamepads = () => [window.__pad, null, null, null];
})();
"""


def frames_settle(page):
    page.evaluate("new Promise(r => requestAnimationFrame(() => requestAnimationFrame(() => setTimeout(r, 100))))")


def press(page, i, down):
    page.evaluate(f"window.__pad.buttons[{i}].pressed = {str(down).lower()}; window.__pad.buttons[{i}].value = {int(down)}")
    frames_settle(page)


def test_the_gamepad_start_button_pauses(browser, server):
    ctx = browser.new_context(viewport={"width": 1200, "height": 800})
    page = ctx.new_page()
    page.add_init_script(GAMEPAD_STUB)
    page.goto(server + "/lander", wait_until="networkidle")
    page.wait_for_function("(document.getElementById('conn') || {}).textContent === 'connected'", timeout=60_000)
    page.select_option("#scenario", "custom")
    press(page, 0, True)     # connects the pad
    press(page, 0, False)
    press(page, 0, True)     # starts a flight
    press(page, 0, False)
    page.wait_for_function("window.__lander.phase === 'flying' && window.landerDebug.frames > 3")
    press(page, 9, True)     # Start: pause
    press(page, 9, False)
    page.wait_for_selector("#overlay-box h2:text('Paused')")
    frames = page.evaluate("window.landerDebug.frames")
    page.wait_for_timeout(300)
    assert page.evaluate("window.landerDebug.frames") == frames
    press(page, 9, True)     # and resume
    press(page, 9, False)
    page.wait_for_function(f"window.landerDebug.frames > {frames}")
    ctx.close()


def test_a_landing_raises_dust_and_sets_a_personal_best(page):
    page.check("#autopilot")
    page.select_option("#scenario", "fair")
    page.fill("#seed", "199")                                 # a short autopilot flight
    page.click("#start")
    page.wait_for_function("window.__lander.phase === 'flying'")
    page.wait_for_function("window.__lander.alt !== null && window.__lander.alt < 40", timeout=90_000)
    shot(page, "close_view")
    page.wait_for_function("window.__lander.view.effect === 'landing'", timeout=90_000)
    assert page.evaluate("window.__lander.view.dust") > 10
    assert "touchdown" in page.evaluate("window.__lander.sound.played")
    shot(page, "landing_dust")
    page.wait_for_selector("#verdict-title")
    assert page.get_attribute("#verdict-title", "data-outcome") in ("perfect", "good")
    score = page.text_content("#score").split()[-1]
    assert int(score) > 0 and page.text_content("#personal-best") == f"Personal best: {score}"   # the first flight's
    shot(page, "verdict_landing")
    assert page.errors == []
