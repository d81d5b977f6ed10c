"""Make the README's screenshots from the running app: docs/img/lander.png and docs/img/rocket.png.

Usage: PYTHONPATH=src python3 docs/screenshots.py   (needs chromium and playwright; takes about a minute:
the lander is flown by its autopilot in real time and caught low over the pad, with the zoom showing)
"""

import shutil
import socket
import sys
import threading
import time
from pathlib import Path

OUT = Path(__file__).resolve().parent / "img"
ARGS = ["--no-sandbox", "--disable-gpu", "--disable-background-networking", "--disable-component-update",
        "--disable-sync", "--no-first-run", "--disable-quic"]


def main():
    import uvicorn
    from playwright.sync_api import sync_playwright

    import os
    import tempfile

    from motionsim.web import create_app

    # a fresh logbook with two autopilot flights of the model, so the page shows its table
    os.environ["MOTIONSIM_HOME"] = tempfile.mkdtemp(prefix="motionsim-shots-")
    from motionsim import logbook
    from motionsim.models.lander import LanderSession

    for seed in (3, 7):
        s = LanderSession("fair", seed, mode="autopilot")
        s.run()
        logbook.add_flight(s.result(), s.record, mode="autopilot", pilot="web")

    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        port = s.getsockname()[1]
    srv = uvicorn.Server(uvicorn.Config(create_app(), host="127.0.0.1", port=port, log_level="warning"))
    threading.Thread(target=srv.run, daemon=True).start()
    while not srv.started:
        time.sleep(0.05)
    base = f"http://127.0.0.1:{port}"
    OUT.mkdir(parents=True, exist_ok=True)
    with sync_playwright() as pw:
        b = pw.chromium.launch(executable_path=shutil.which("chromium"), headless=True, args=ARGS)
        pg = b.new_page(viewport={"width": 1360, "height": 860})
        pg.goto(base + "/lander", wait_until="networkidle")
        pg.wait_for_function("document.getElementById('conn').textContent === 'connected'")
        pg.select_option("#scenario", "fair")
        pg.fill("#seed", "11")
        pg.check("#autopilot")
        pg.click("#start")
        pg.wait_for_function("window.landerDebug.latest && window.landerDebug.latest.altitude_m < 24", timeout=180_000)
        pg.locator("main").screenshot(path=str(OUT / "lander.png"))
        print("wrote", OUT / "lander.png")
        pg = b.new_page(viewport={"width": 1360, "height": 1400})
        pg.goto(base + "/rocket", wait_until="networkidle")
        pg.wait_for_function("window.simRuns >= 1", timeout=120_000)
        pg.select_option("select[name=motor]", "Estes_C6")
        pg.fill("input[name=wind_mps]", "4")
        pg.fill("input[name=angle_deg]", "80")
        pg.click("#run")
        pg.wait_for_function("window.simRuns >= 2", timeout=120_000)
        pg.select_option("#speed", "1")
        pg.wait_for_timeout(8000)   # the rocket near apogee in the animation
        pg.screenshot(path=str(OUT / "rocket.png"), clip={"x": 0, "y": 0, "width": 1360, "height": 1400})
        print("wrote", OUT / "rocket.png")
        b.close()
    srv.should_exit = True
    return 0


if __name__ == "__main__":
    sys.exit(main())
