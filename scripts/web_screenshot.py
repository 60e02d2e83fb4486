"""Remake the README's pictures of the web page: docs/images/web.png (a 1280x900 window) and
docs/images/web-narrow.png (400x800, a phone; scrolled to the map).

    python scripts/web_screenshot.py [--out-dir docs/images] [--example 5] [--step 3]

Starts `navplan serve` (the bundled model and example floor) on a free loopback port, opens the
page in headless Chromium (Debian's chromium + chromium-driver, driven by selenium), picks a
bundled example, translates it, steps into the plan and saves what the window shows.
"""
from __future__ import annotations

import argparse
import shutil
import socket
import subprocess
import sys
import tempfile
import time
import urllib.request
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
WIDE, NARROW = (1280, 900), (400, 800)      # the window's inner size (the viewport), in CSS px


def set_viewport(driver, width: int, height: int) -> None:
    """Size the window so that its viewport is width x height (the window adds its frame)."""
    driver.set_window_size(width, height)
    w, h = driver.execute_script("return [innerWidth, innerHeight]")
    driver.set_window_size(2 * width - w, 2 * height - h)


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out-dir", default=str(ROOT / "docs" / "images"))
    ap.add_argument("--example", type=int, default=5, help="which bundled example (1-based)")
    ap.add_argument("--step", type=int, default=3, help="the plan step to show")
    args = ap.parse_args()
    from selenium import webdriver
    from selenium.webdriver.chrome.service import Service
    from selenium.webdriver.common.by import By
    from selenium.webdriver.support.ui import Select, WebDriverWait

    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        port = s.getsockname()[1]
    url = f"http://127.0.0.1:{port}"
    server = subprocess.Popen([sys.executable, "-m", "navplan.apps.cli", "serve", "--port",
                               str(port)], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    profile = tempfile.mkdtemp(prefix="navplan-chromium-")
    driver = None
    try:
        for _ in range(300):
            try:
                urllib.request.urlopen(url + "/healthz", timeout=1)
                break
            except OSError:
                time.sleep(0.2)
        opts = webdriver.ChromeOptions()
        opts.binary_location = shutil.which("chromium")
        for flag in ("--headless", "--no-sandbox", "--disable-gpu", "--disable-quic",
                     "--no-first-run", "--disable-background-networking",
                     "--disable-component-update", "--disable-sync",
                     "--hide-scrollbars", f"--user-data-dir={profile}"):
            opts.add_argument(flag)
        driver = webdriver.Chrome(service=Service(shutil.which("chromedriver")), options=opts)
        for name, (width, height), scroll_to in (("web.png", WIDE, None),
                                                 ("web-narrow.png", NARROW, "map-panel")):
            set_viewport(driver, width, height)
            driver.get(url + "/")
            wait = WebDriverWait(driver, 30)
            wait.until(lambda d: d.find_elements(By.CSS_SELECTOR, "#nodes .node"))
            Select(driver.find_element(By.ID, "example-select")).select_by_index(args.example)
            time.sleep(0.3)
            driver.find_element(By.ID, "translate").click()
            wait.until(lambda d: d.find_element(By.ID, "status").get_attribute("data-status")
                       in ("done", "error"))
            for _ in range(args.step):
                driver.find_element(By.ID, "step-next").click()
            driver.execute_script("window.scrollTo(0, arguments[0] ? "
                                  "document.getElementById(arguments[0]).offsetTop - 4 : 0)",
                                  scroll_to)
            out = Path(args.out_dir) / name
            driver.save_screenshot(str(out))
            print(f"wrote {out}")
    finally:
        if driver:
            driver.quit()
        server.terminate()
        server.wait(10)
        shutil.rmtree(profile, ignore_errors=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
