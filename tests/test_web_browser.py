"""The web app in a real browser: Debian's chromium driven by Playwright (headless, no browser download).

Each page loads without console errors; a rocket run shows a plot and the apogee; the lander is
flown by a scripted keyboard and by a stubbed navigator.getGamepads until a verdict appears.
Screenshots go to artifacts/ (gitignored).
"""

import shutil
import socket
import sys
import threading
import time
from pathlib import Path

import pytest

pytestmark = pytest.mark.browser

ROOT = Path(__file__).resolve().parents[1]
ART = ROOT / "artifacts"
CHROMIUM = shutil.which("chromium") or shutil.which("chromium-browser")
ARGS = ["--no-sandbox", "--disable-gpu", "--disable-background-networking", "--disable-component-update",
        "--disable-sync", "--no-first-run", "--disable-quic"]
TIME_SCALE = 5.0   # the test server's lander runs 5 simulated seconds per wall second (pacing unchanged otherwise)


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


@pytest.fixture(scope="module")
def server():
    uvicorn = pytest.importorskip("uvicorn")
    from motionsim.web import create_app

    port = free_port()
    app = create_app(logbook=None, lander_time_scale=TIME_SCALE)
    srv = uvicorn.Server(uvicorn.Config(app, host="127.0.0.1", port=port, log_level="warning"))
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
def page(browser):
    ctx = browser.new_context(viewport={"width": 1360, "height": 900})
    pg = ctx.new_page()
    pg.errors = []
    pg.on("console", lambda m: pg.errors.append(f"console.{m.type}: {m.text}") if m.type == "error" else None)
    pg.on("pageerror", lambda e: pg.errors.append(f"pageerror: {e}"))
    yield pg
    ctx.close()


def shot(pg, name):
    ART.mkdir(exist_ok=True)
    pg.screenshot(path=str(ART / f"{name}.png"))


PAGES = ["/", "/lander", "/evel", "/suspension", "/quarter_car", "/half_car", "/rocket", "/boat",
         "/study/suspension", "/study/rocket", "/study/boat", "/reference"]


@pytest.mark.parametrize("path", PAGES)
def test_page_loads_without_console_errors(server, page, path):
    page.goto(server + path, wait_until="load")
    page.wait_for_load_state("networkidle")
    page.wait_for_timeout(300)   # let the first animation frames run
    assert page.title().startswith("motionsim")
    shot(page, "page" + path.replace("/", "_"))
    assert page.errors == []


#: each program page and the program whose terms it lists
TERM_PAGES = {"/lander": "lander", "/evel": "jump", "/suspension": "suspension", "/quarter_car": "quarter_car",
              "/half_car": "half_car", "/rocket": "rocket", "/boat": "boat", "/reference": "reference",
              "/study/suspension": "suspension", "/study/rocket": "rocket", "/study/boat": "boat"}


@pytest.mark.parametrize("path", sorted(TERM_PAGES))
def test_every_program_page_lists_its_terms(server, page, path):
    from motionsim import programs

    page.goto(server + path, wait_until="networkidle")
    page.wait_for_selector("#terms dt", state="attached")
    words = [t["term"] for t in programs.get(TERM_PAGES[path]).glossary()]
    assert page.locator("#terms dt").all_text_contents() == words
    assert page.locator("[data-term]").count() >= 3   # fields (and figures) that carry a term's tooltip
    assert page.errors == []


def test_rocket_page_explains_weathercocking_beside_its_inputs_and_outputs(server, page):
    page.goto(server + "/rocket", wait_until="networkidle")
    page.wait_for_function("window.simRuns >= 1", timeout=60_000)
    block = page.locator("#terms")
    assert "weathercocking" in block.text_content()
    block.locator("summary").click()
    assert page.locator("#terms dt", has_text="weathercocking").is_visible()
    assert "upwind" in page.locator("#terms dd").first.text_content()
    cm = 'form label[data-field="cm"]'
    title = page.get_attribute(cm, "title")
    assert "weathercocking: " in title and "C_m (restoring moment coefficient): " in title
    assert title.startswith(page.get_attribute("input[name=cm]", "title"))   # the field's help first
    assert page.get_attribute('.figure[data-key="apogee_m"]', "title").startswith("apogee: The highest point")
    page.select_option("#preset", index=1)   # a preset rebuilds the form: its labels get their terms again
    page.wait_for_function(f"(document.querySelector('{cm}') || {{dataset: {{}}}}).dataset.term !== undefined")
    assert "weathercocking" in page.get_attribute(cm, "data-term")
    shot(page, "rocket_terms")
    assert page.errors == []


def test_rocket_run_shows_a_plot_and_the_apogee(server, page):
    page.goto(server + "/rocket", wait_until="networkidle")
    page.wait_for_function("window.simRuns >= 1")   # the page's first run (defaults) is done
    page.select_option("select[name=motor]", "Estes_C6")
    page.fill("input[name=wind_mps]", "4")
    page.click("#run")
    page.wait_for_function("window.simRuns >= 2", timeout=60_000)
    apogee = page.locator('.figure[data-key="apogee_m"] .v')
    value = float(apogee.text_content())
    from motionsim.models.rocket import RocketParams, run

    assert value == pytest.approx(run(RocketParams(motor="Estes_C6", wind_mps=4)).summary["apogee_m"], abs=0.1)
    page.locator("#plot .main-svg").first.wait_for(timeout=20_000)
    assert page.locator("#plot .scatterlayer .trace").count() >= 1
    page.wait_for_timeout(1500)
    shot(page, "rocket_run")
    assert page.errors == []


def test_evel_jump_shows_the_models_verdict(server, page):
    page.goto(server + "/evel", wait_until="networkidle")
    page.wait_for_function("window.evelJumps >= 1", timeout=60_000)   # the jump the page makes on load
    page.select_option("select[name=obstacle]", "cars")
    page.fill("input[name=count]", "10")
    page.fill("input[name=speed_mps]", "30")
    page.fill("input[name=angle_deg]", "25")
    page.click("#jump")
    page.wait_for_function("window.evelJumps >= 2", timeout=60_000)
    from motionsim.models.jump import JumpParams, run

    want = run(JumpParams(obstacle="cars", count=10, speed_mps=30, angle_deg=25)).summary["verdict"]
    assert page.text_content("#verdict").strip() == want
    shot(page, "evel_jump")
    assert page.errors == []


def wait_study(page, runs):
    # this study's end: its own count done, or an error (a status left by the study before is not it)
    page.wait_for_function(f"/^{runs} \\/ {runs} runs · done$| · (error|cancelled)/.test(document.getElementById('status').textContent)",
                           timeout=180_000)
    assert page.text_content("#status") == f"{runs} / {runs} runs · done", page.text_content("#error")


def best_cells(page):
    return [r.locator("td").all_text_contents() for r in page.locator("#best-table tr").all()[1:]]


def test_rocket_best_angle_study_shows_progress_and_the_best(server, page):
    page.goto(server + "/study/rocket", wait_until="networkidle")
    page.wait_for_selector("body[data-ready='1']")      # the page has set its starting study: the CLI's best-angle
    assert page.input_value("#p1") == "wind_mps" and page.input_value("#metric") == "best_angle_deg"
    page.fill("#v1", "0,8")
    page.click("#go")
    wait_study(page, 2)
    assert page.get_attribute("#bar", "style").replace(" ", "") == "width:100%;"
    # each wind's best elevation, searched as `motionsim rocket best-angle` searches it
    from motionsim.models.rocket import RocketParams
    from motionsim.models.rocket.studies import best_angle

    want = [r.best_angle_deg for r in best_angle(RocketParams(), [0.0, 8.0])[0]]
    cells = best_cells(page)
    assert [c[0] for c in cells] == ["0", "8"]
    assert [float(c[1]) for c in cells] == pytest.approx(want, abs=0.051) and want[1] > 100
    ran = page.text_content("#ran")
    assert "motor seed-c6" in ran and "wind 0, 8 m/s" in ran and "dt 0.01 s" in ran
    shot(page, "study_rocket")
    # any other parameter varied: the plain grid of runs, the best of each group
    page.select_option("#p1", "angle_deg")
    page.fill("#v1", "80,90,100")
    page.select_option("#p2", "wind_mps")
    page.fill("#v2", "0,8")
    page.click("#go")
    wait_study(page, 6)
    cells = best_cells(page)
    assert cells[0][0] == "0" and cells[1][0] == "8"
    assert float(cells[0][1]) == 90 and float(cells[1][1]) == 100   # in wind the best elevation tilts away from vertical
    assert page.text_content("#ran").startswith("6 runs of the model rocket")
    assert_words(page, "/study/rocket")
    assert page.errors == []


def test_boat_rao_study_runs_the_clis_small_wave(server, page):
    page.goto(server + "/study/boat", wait_until="networkidle")
    page.wait_for_selector("body[data-ready='1']")
    assert page.input_value("#v1") == "0.6:4:0.1"
    assert float(page.input_value("input[name=height_m]")) == 0.02     # the study's base wave, set on the form
    page.fill("#v1", "1.2:1.4:0.1")
    page.fill("#v2", "seed")
    page.click("#go")
    wait_study(page, 3)
    assert "wave height 0.02 m, 3 wave periods 1.2-1.4 s every 0.1 s" in page.text_content("#ran")
    cells = best_cells(page)
    assert cells[0][0] == "seed" and float(cells[0][1]) == pytest.approx(1.4)   # the CLI's peak period (boat rao --periods 1.2:1.4:3)
    assert_words(page, "/study/boat")
    assert page.errors == []


def boxes_overlap(a, b):
    return not (a["x"] + a["width"] <= b["x"] or b["x"] + b["width"] <= a["x"]
                or a["y"] + a["height"] <= b["y"] or b["y"] + b["height"] <= a["y"])


def test_suspension_compare_page_fits_and_says_its_mass(server, page):
    page.goto(server + "/study/suspension", wait_until="networkidle")
    page.wait_for_selector("body[data-ready='1']")
    page.click("#go")
    wait_study(page, 10)
    page.wait_for_timeout(500)
    shot(page, "study_suspension")
    # table 1 gives each class a spring and a damper: their natural frequencies differ, the mass is the base car's
    heads = [h.get_attribute("data-key") or h.get_attribute("data-field") for h in page.locator("#table tr").first.locator("th").all()]
    rows = [r.locator("td").all_text_contents() for r in page.locator("#table tr").all()[1:]]
    fn = heads.index("natural_frequency_hz")
    classes = {r[2]: float(r[fn]) for r in rows if r[0] != "base"}
    assert len(classes) == 8 and len(set(classes.values())) == 8, classes
    assert "500 kg body (table 1 gives springs and dampers, no masses)" in page.text_content("#ran")
    # the ranked table and the best table stay within their column; the legend clears the axis titles
    for box in ("#table", "#best"):
        inner = page.locator(f"{box} table").bounding_box()
        outer = page.locator(box).bounding_box()
        assert inner["x"] + inner["width"] <= outer["x"] + outer["width"] + 1, box
        assert outer["x"] + outer["width"] <= 1360, box
    legend = page.locator("#plot .legend").bounding_box()
    for title in ("#plot .xtitle", "#plot .ytitle"):
        assert not boxes_overlap(legend, page.locator(title).bounding_box()), title
    assert_words(page, "/study/suspension")
    assert page.errors == []


def test_preset_select_stays_in_its_panel(server, page):
    page.goto(server + "/half_car", wait_until="networkidle")
    sel, panel = page.locator("#preset").bounding_box(), page.locator(".panel").first.bounding_box()
    assert sel["x"] + sel["width"] <= panel["x"] + panel["width"], (sel, panel)


@pytest.mark.parametrize("path, wheels, column", [("/half_car", "2", None), ("/quarter_car", "1", "zw"),
                                                 ("/suspension", "1", "road")])
def test_car_picture_draws_its_wheels(server, page, path, wheels, column):
    page.goto(server + path, wait_until="networkidle")
    page.wait_for_function("window.simRuns >= 1", timeout=60_000)
    page.wait_for_function("document.getElementById('anim').dataset.wheels !== undefined")
    assert page.get_attribute("#anim", "data-wheels") == wheels
    if column:   # the wheel's height: the quarter car's wheel, the single car's road (never its wheel_speed)
        assert page.get_attribute("#anim", "data-wheel-column") == column
    if wheels == "2":   # the body pitches with the model's theta
        page.wait_for_timeout(1500)
        assert abs(float(page.get_attribute("#anim", "data-pitch-deg"))) > 0.05
        shot(page, "half_car_picture")
    assert page.errors == []


def test_bad_value_is_named_on_the_form(server, page):
    page.goto(server + "/reference", wait_until="networkidle")
    page.fill("input[name=k_ps2]", "-3")
    page.click("#run")
    page.wait_for_function("document.getElementById('error').textContent.includes('k_ps2')")
    assert "bad" in page.get_attribute("input[name=k_ps2]", "class")


def hud_throttle(page):
    return int(page.text_content("#hud-throttle").strip().rstrip("%").strip())


def wait_for_hud(page, field, text):
    """Wait until the HUD's `field` reads `text`. The HUD is redrawn by the page's animation-frame loop, after
    a state message has set `landerDebug.latest`: a read made as soon as `latest` changes (DevTools can run it
    while that frame is still drawing) can see the HUD of the frame before."""
    try:
        page.wait_for_function("([id, text]) => { const e = document.getElementById(id); return e && e.textContent.trim() === text; }",
                               arg=[f"hud-{field}", text], timeout=10_000)
    except Exception as exc:   # say what the page showed instead, and any script error that stopped its drawing
        seen = page.evaluate("""id => ({hud: (document.getElementById(id) || {}).textContent, frames: window.landerDebug.frames,
                                         latest: window.landerDebug.latest})""", f"hud-{field}")
        raise AssertionError(f"the HUD's {field} never read {text!r}: {seen}; page errors {page.errors}") from exc


def test_lander_flown_by_keyboard_until_a_verdict(server, page):
    page.goto(server + "/lander", wait_until="networkidle")
    page.wait_for_function("(document.getElementById('conn') || {}).textContent === 'connected'", timeout=60_000)
    page.select_option("#scenario", "custom")   # the listing's worked-example start: 10 km up, 65 s of fall
    page.fill("#seed", "5")
    page.evaluate("document.activeElement.blur()")   # keys go to the page, not the seed box
    page.keyboard.press("Enter")     # start
    page.wait_for_function("window.landerDebug.frames > 5")
    page.keyboard.down("KeyW")       # hold to ramp the throttle up (by event.code)
    page.wait_for_timeout(600)
    page.keyboard.up("KeyW")
    page.wait_for_timeout(150)
    thr = hud_throttle(page)
    assert 20 <= thr <= 100
    page.keyboard.down("ArrowLeft")  # side thrust while held
    page.wait_for_timeout(300)
    side = int(page.text_content("#hud-side").strip().rstrip("%").strip())
    page.keyboard.up("ArrowLeft")
    assert side > 0                  # left pushes left: positive
    # the tab is hidden: the flight pauses (no physics, no frames) until it is visible again
    page.evaluate("""Object.defineProperty(document, 'hidden', {configurable: true, get: () => true});
                     document.dispatchEvent(new Event('visibilitychange'))""")
    page.wait_for_selector("#overlay-box h2:text('Paused')")
    frames = page.evaluate("window.landerDebug.frames")
    page.wait_for_timeout(300)
    assert page.evaluate("window.landerDebug.frames") == frames
    page.evaluate("""Object.defineProperty(document, 'hidden', {configurable: true, get: () => false});
                     document.dispatchEvent(new Event('visibilitychange'))""")
    page.wait_for_function(f"window.landerDebug.frames > {frames}")
    page.keyboard.press("Space")     # cut the engine (the key map's cut_throttle): the LEM falls to a verdict
    wait_for_hud(page, "throttle", "0 %")
    assert hud_throttle(page) == 0
    shot(page, "lander_flight_keyboard")
    page.wait_for_selector("#verdict-title", timeout=120_000)
    title = page.text_content("#verdict-title")
    assert title.strip()
    assert page.text_content("#score").startswith("score")
    page.locator("#graphs .main-svg").first.wait_for(timeout=10_000)
    shot(page, "lander_verdict_keyboard")
    assert page.errors == []


GAMEPAD_STUB = """
(() => {
  const buttons = Array.from({length: 17}, () => ({pressed: false, touched: false, value: 0}));
  window.__pad = {id: 'Stub pad (STANDARD GAMEPAD)', index: 0, connected: true, mapping: 'standard', timestamp: 0,
                  axes: [0, 0, 0, 0], buttons};
  navigator.getGamepads = () => [window.__pad, null, null, null];
})();
"""


def test_lander_flown_by_a_stubbed_gamepad_until_a_verdict(server, page):
    page.add_init_script(GAMEPAD_STUB)
    page.goto(server + "/lander", wait_until="networkidle")
    page.wait_for_function("(document.getElementById('conn') || {}).textContent === 'connected'", timeout=60_000)
    assert page.is_visible("#pad-prompt")              # "press a button to connect"
    page.select_option("#scenario", "fair")
    page.fill("#seed", "9")
    page.evaluate("window.__pad.buttons[0].pressed = true; window.__pad.buttons[0].value = 1")
    page.wait_for_function("document.getElementById('pad-prompt').classList.contains('hidden')")
    page.evaluate("window.__pad.buttons[0].pressed = false; window.__pad.buttons[0].value = 0")
    assert "Stub pad" in page.text_content("#pad-status")
    # let the page's animation-frame polling see the release, or the next press reads as still held
    page.evaluate("new Promise(r => requestAnimationFrame(() => requestAnimationFrame(() => setTimeout(r, 100))))")
    page.evaluate("window.__pad.buttons[0].pressed = true; window.__pad.buttons[0].value = 1")   # a button starts the flight
    page.wait_for_function("window.landerDebug.frames > 5")
    page.evaluate("window.__pad.buttons[0].pressed = false; window.__pad.buttons[0].value = 0")
    page.evaluate("window.__pad.buttons[7].value = 0.6; window.__pad.axes[0] = 0.08")   # trigger 60 %, stick inside the dead zone
    page.wait_for_function("window.landerDebug.latest && Math.abs(window.landerDebug.latest.throttle_v - 0.6) < 1e-9")
    wait_for_hud(page, "throttle", "60 %")
    assert hud_throttle(page) == 60
    assert page.text_content("#hud-side").strip() == "0 %"
    page.evaluate("window.__pad.axes[0] = 1.0")     # stick fully right: thrust toward the right (negative)
    page.wait_for_function("window.landerDebug.latest && window.landerDebug.latest.throttle_h === -1")
    page.evaluate("window.__pad.axes[0] = 0; window.__pad.buttons[7].value = 0")
    page.wait_for_function("window.landerDebug.latest && window.landerDebug.latest.throttle_v === 0")
    page.wait_for_selector("#verdict-title", timeout=120_000)
    assert page.text_content("#score").startswith("score")
    shot(page, "lander_verdict_gamepad")
    assert page.errors == []


NONSTANDARD_STUB = """
(() => {
  const buttons = Array.from({length: 8}, () => ({pressed: false, touched: false, value: 0}));
  // a pad with no standard mapping: throttle on axis 3 resting at -1, side on axis 0
  window.__pad = {id: 'Odd stick 1234', index: 0, connected: true, mapping: '', timestamp: 0, axes: [0, 0, 0, -1], buttons};
  navigator.getGamepads = () => [window.__pad];
})();
"""


def test_lander_calibrates_a_non_standard_pad(server, page):
    page.add_init_script(NONSTANDARD_STUB)
    page.goto(server + "/lander", wait_until="networkidle")
    page.wait_for_function("(document.getElementById('conn') || {}).textContent === 'connected'", timeout=60_000)
    page.evaluate("window.__pad.buttons[2].pressed = true; window.__pad.buttons[2].value = 1")
    page.wait_for_function("document.getElementById('pad-status').textContent.includes('calibrate it')")
    page.evaluate("window.__pad.buttons[2].pressed = false; window.__pad.buttons[2].value = 0")
    page.wait_for_function("!window.landerDebug.latest")     # the connecting press started no flight... yet
    page.click("#calibrate")                                  # 1: leave the controls at rest
    page.click("#calibrate")                                  # rest recorded
    page.evaluate("window.__pad.axes[3] = 1")                 # 2: throttle fully
    page.click("#calibrate")
    page.evaluate("window.__pad.axes[3] = -1; window.__pad.axes[0] = -1")   # 3: side fully left
    page.click("#calibrate")
    assert page.text_content("#calib") == "calibrated: throttle axis 3, side axis 0"
    page.evaluate("window.__pad.axes[0] = 0")
    assert page.evaluate("JSON.parse(localStorage.getItem('motionsim.pad.Odd stick 1234')).throttle.index") == 3
    page.select_option("#scenario", "custom")
    page.click("#start")
    page.wait_for_function("window.landerDebug.frames > 3")
    page.evaluate("window.__pad.axes[3] = 0")                 # half way: 50 % throttle
    page.wait_for_function("window.landerDebug.latest && Math.abs(window.landerDebug.latest.throttle_v - 0.5) < 1e-9")
    page.evaluate("window.__pad.axes[0] = -1")                # fully left: +100 % (pushes left)
    page.wait_for_function("window.landerDebug.latest && window.landerDebug.latest.throttle_h === 1")
    page.evaluate("window.__pad.axes[3] = -1; window.__pad.axes[0] = 0")
    page.wait_for_selector("#verdict-title", timeout=120_000)
    assert page.errors == []


def test_lander_autopilot_and_replay(server, page):
    page.goto(server + "/lander", wait_until="networkidle")
    page.wait_for_function("(document.getElementById('conn') || {}).textContent === 'connected'", timeout=60_000)
    page.check("#autopilot")
    page.fill("#seed", "11")
    page.click("#start")
    page.wait_for_selector("#verdict-title", timeout=120_000)
    assert page.get_attribute("#verdict-title", "data-outcome") in ("perfect", "good")
    page.click("#replay")         # replay: the recorded flight drawn again
    page.wait_for_function("document.getElementById('overlay').classList.contains('hidden')")
    page.wait_for_timeout(500)
    shot(page, "lander_replay")
    assert page.errors == []


if __name__ == "__main__":  # pragma: no cover
    sys.exit(pytest.main([__file__, "-v"]))


def test_suspension_pages_link_their_models_and_the_half_car_runs(server, page):
    """The single mass (listing 2) links to the quarter and half car; the half car's preset runs on the server."""
    page.goto(server + "/suspension", wait_until="networkidle")
    nav = page.locator("#variants")
    assert nav.locator("b").text_content() == "Car suspension"
    assert [a.text_content() for a in nav.locator("a").all()] == ["Quarter car", "Half car"]
    nav.locator("a", has_text="Half car").click()
    page.wait_for_url("**/half_car")
    page.wait_for_function("window.simRuns >= 1", timeout=60_000)
    page.select_option("#preset", "a 50 kg power supply in the back seat")
    page.click("#run")
    page.wait_for_function("window.simRuns >= 2", timeout=60_000)
    from motionsim.models.suspension.half import HalfCarParams, run

    want = run(HalfCarParams(load_kg=50.0, load_position_m=-0.8)).summary["weighted_rms_accel_mps2"]
    got = float(page.locator('.figure[data-key="weighted_rms_accel_mps2"] .v').text_content())
    assert got == pytest.approx(want, rel=1e-3)
    shot(page, "half_car_run")
    assert page.errors == []


def test_pages_say_while_a_model_compiles_in_the_background(server, page, monkeypatch, tmp_path):
    """While the boat model compiles in the background (its build's lock file says so: GET
    /api/status), its home-page card and its page say so, and that runs meanwhile are interpreted;
    once it is compiled the page's line says so, then goes."""
    import os

    from motionsim.core import firstrun

    lock = tmp_path / "boat.building"
    monkeypatch.setattr(firstrun, "lock_of", lambda model: tmp_path / f"{model.name}.building")
    monkeypatch.setattr(firstrun, "compiled_ready", lambda model: True)
    lock.write_text(f"{os.getpid()} compiling\n")
    page.goto(server + "/", wait_until="load")
    card = page.locator("#card-boat .build-status")
    card.wait_for(state="visible", timeout=10_000)
    assert "compiling in the background" in card.text_content()
    assert page.locator("#card-rocket .build-status").is_hidden()
    page.goto(server + "/boat", wait_until="load")
    line = page.locator("#build-status")
    line.wait_for(state="visible", timeout=10_000)
    assert "compiling the boat model in the background" in line.text_content()
    assert "interpreted" in line.text_content()
    page.wait_for_function("window.simRuns >= 1", timeout=60_000)
    assert page.evaluate("ms.build.building('boat')")
    shot(page, "boat-compiling")
    lock.unlink()
    page.wait_for_function("document.getElementById('build-status').classList.contains('ready')", timeout=10_000)
    assert "is compiled" in line.text_content()
    line.wait_for(state="hidden", timeout=10_000)
    assert page.errors == []


HOME_CARDS_JS = """() => [...document.querySelectorAll('#cards canvas')].map(cv => {
  if (!cv.width || !cv.height) return 0;
  const d = cv.getContext('2d').getImageData(0, 0, cv.width, cv.height).data, seen = new Set();
  for (let i = 0; i < d.length && seen.size < 8; i += 4 * 97) seen.add(d[i] * 65536 + d[i + 1] * 256 + d[i + 2]);
  return seen.size;
})"""


def test_home_page_shows_every_preview_within_5_s_on_a_cold_cache(browser, tmp_path):
    """A fresh install's first page: a server on an empty cache, every card drawn within 5 s of load."""
    import os
    import subprocess

    port = free_port()
    env = {k: v for k, v in os.environ.items() if k not in ("MOTIONSIM_FIRST_RUN", "NUMBA_CACHE_DIR")}
    env["MOTIONSIM_CACHE"] = str(tmp_path / "cache")
    srv = subprocess.Popen([sys.executable, "-m", "motionsim.cli.main", "serve", "--port", str(port)], env=env,
                           stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    try:
        base = f"http://127.0.0.1:{port}"
        for _ in range(300):
            try:
                with socket.create_connection(("127.0.0.1", port), timeout=0.2):
                    break
            except OSError:
                time.sleep(0.1)
        ctx = browser.new_context(viewport={"width": 1360, "height": 900})
        pg = ctx.new_page()
        t0 = time.perf_counter()
        pg.goto(base + "/")
        colours = []
        while time.perf_counter() - t0 < 5.0:
            colours = pg.evaluate(HOME_CARDS_JS)
            if len(colours) == 5 and min(colours) > 2:
                break
            time.sleep(0.1)
        waited = time.perf_counter() - t0
        shot(pg, "home-cold")
        ctx.close()
        assert len(colours) == 5, f"{len(colours)} cards"
        assert min(colours) > 2, f"a blank card after {waited:.1f} s (colours a card: {colours})"
        assert waited < 5.0
    finally:
        srv.terminate()
        try:
            srv.wait(10)
        except subprocess.TimeoutExpired:
            srv.kill()
            srv.wait(10)


# A raw name with a unit suffix (dry_mass_kg, max_speed_mps, inertia_kgm2) where a label belongs,
# and a number in scientific notation below 1e-9 (rounding noise shown as a result).
RAW_NAME = (r"\b[a-z][a-z0-9]*(?:_[a-z0-9]+)*_(?:kg|m|s|n|hz|deg|rad|mps|mps2|kgm2|kgm3|kgpm|npm|nspm|m2|m3|pct)\b"
            r"|\b[a-z_]*(?:mps|kgm2|kgm3)\b|\b(?:kg|m|s|n|hz|deg|rad)\s+\((?:kg|m|s|N|Hz|deg|rad)\)")
TINY_SCI = r"(?<![\w.])[-+−]?\d+(?:\.\d+)?\s*(?:e|E|×\s*10\^?)\s*[-−⁻](?:\d{2,}|[1-9]\d|[⁰¹²³⁴⁵⁶⁷⁸⁹]{2,})|\b\d+(?:\.\d+)?[fpa]\b"
LABEL_PAGES = ["/evel", "/suspension", "/quarter_car", "/half_car", "/rocket", "/boat", "/reference",
               "/study/suspension", "/study/rocket", "/study/boat", "/lander"]


def visible_words(pg) -> str:
    """Every text the page shows: its HTML and the plots' SVG (axis titles, ticks, legends)."""
    return pg.evaluate("""() => {
      const out = [];
      const walk = document.createTreeWalker(document.body, NodeFilter.SHOW_TEXT);
      for (let n = walk.nextNode(); n; n = walk.nextNode()) {
        const p = n.parentElement;
        if (!p || p.closest("script,style")) continue;
        const t = n.textContent.trim(); if (t) out.push(t);
      }
      return out.join("\\n");
    }""")


#: when a page has shown what it shows first: the first run's figures, the study form, the lander's start
READY = {"/evel": "window.evelJumps >= 1", "/lander": "document.querySelectorAll('#scenario option').length > 1"}


@pytest.mark.parametrize("path", LABEL_PAGES)
def test_page_labels_are_words_and_figures_are_rounded(server, page, path):
    page.goto(server + path, wait_until="networkidle")
    ready = READY.get(path, "document.querySelectorAll('select option').length > 5" if path.startswith("/study/")
                      else "window.simRuns >= 1 && document.querySelector('#plot .main-svg')")
    page.wait_for_function(ready, timeout=120_000)
    page.wait_for_timeout(1000)   # the plots' ticks and the animation's first frames
    shot(page, "labels" + path.replace("/", "_"))
    assert_words(page, path)


def assert_words(pg, path):
    """What the page shows has no raw name where a label belongs and no rounding noise (the study pages
    call it after their studies ran, so their tables and plots are checked too)."""
    import re

    text = visible_words(pg)
    raw = sorted(set(m.group(0) for m in re.finditer(RAW_NAME, text)))
    tiny = sorted(set(m.group(0) for m in re.finditer(TINY_SCI, text)))
    assert len(text) > 300, f"{path} shows almost nothing: {text!r}"
    assert not raw, f"{path} shows raw names where labels belong: {raw}"
    assert not tiny, f"{path} shows rounding noise in scientific notation: {tiny}"


def test_evel_is_a_game_with_a_crash_and_a_landing(server, page):
    """Issue 27: angle and speed up front, the physics folded under Advanced; a winning jump at the default
    angle ends in a landing, a short one in the crash effect with the hint; attempts and the streak counted."""
    import numpy as np

    from motionsim.models.jump import JumpParams, run

    d = JumpParams()
    win = next(float(v) for v in np.arange(30.0, 90.0, 0.5) if run(d.replace(speed_mps=float(v))).summary["outcome"] == "landed")
    page.goto(server + "/evel", wait_until="networkidle")
    page.wait_for_function("window.evelEndings >= 1", timeout=60_000)     # the demo jump on load
    assert page.locator("details.advanced input[name=mass_kg]").count() == 1
    assert page.locator("details.advanced input[name=cd_kgpm]").count() == 1
    for name in ("angle_deg", "speed_mps"):
        assert page.locator(f"details.advanced input[name={name}]").count() == 0
        assert page.locator(f"input[name={name}]").is_visible()
    page.fill("input[name=speed_mps]", f"{win:g}")
    page.click("#jump")
    page.wait_for_function("window.evelEndings >= 2", timeout=60_000)
    assert page.get_attribute("#anim", "data-ending") == "landing"
    assert "crowd goes wild" in page.text_content("#verdict")
    assert page.text_content("#tally") == "Attempts 1 · streak 1 · best 1"
    page.fill("input[name=speed_mps]", "45")
    page.click("#jump")
    page.wait_for_function("document.getElementById('anim').dataset.ending === ''", timeout=60_000)
    page.wait_for_timeout(400)
    shot(page, "evel_crash")                                               # mid-crash: flash, parts, shake
    page.wait_for_function("window.evelEndings >= 3", timeout=60_000)
    assert page.get_attribute("#anim", "data-ending") == "crash"
    assert page.evaluate("window.evelEndingFrames") >= 10
    assert page.text_content("#hint") == run(d).summary["hint"] and "SHORT by" in page.text_content("#hint")
    assert "The bus is totalled" in page.text_content("#verdict")
    assert page.text_content("#tally") == "Attempts 2 · streak 0 · best 1"
    assert page.errors == []
