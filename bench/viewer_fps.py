#!/usr/bin/python3
"""Frame rate of a pedroute player page in headless Chromium (docs/performance.md, "Viewer").

Loads the page, then plays it for --seconds of wall time from each --start time, --repeats times,
and reports requestAnimationFrame rates (frames drawn per second), the median and 95th-percentile
frame interval and the median time the page spends drawing a frame (its own performance.now()
timing around the draw). Medians over the repeats are printed last.

usage: /usr/bin/python3 bench/viewer_fps.py PAGE.html [--seconds 10] [--repeats 3] [--start 0 450]
       [--speed 1] [--trails] [--density] [--size 1280x900]
"""
import argparse
import os
import statistics
import time

from selenium import webdriver
from selenium.webdriver.chrome.service import Service


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("page")
    ap.add_argument("--seconds", type=float, default=10.0)
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--start", type=float, nargs="+", default=[0.0])
    ap.add_argument("--speed", default="1")
    ap.add_argument("--trails", action="store_true")
    ap.add_argument("--density", action="store_true")
    ap.add_argument("--size", default="1280x900")
    a = ap.parse_args()
    options = webdriver.ChromeOptions()
    options.binary_location = "/usr/bin/chromium"
    for arg in ("--headless=new", "--no-sandbox", "--disable-dev-shm-usage", f"--window-size={a.size.replace('x', ',')}",
                "--force-device-scale-factor=1"):
        options.add_argument(arg)
    driver = webdriver.Chrome(service=Service("/usr/bin/chromedriver"), options=options)
    try:
        driver.set_script_timeout(600)
        driver.set_page_load_timeout(600)
        t0 = time.perf_counter()
        driver.get("file://" + os.path.abspath(a.page))
        while not driver.execute_script("return document.body && document.body.dataset.ready === '1'"):
            time.sleep(0.05)
        load_s = time.perf_counter() - t0
        print(f"page {a.page}: {os.path.getsize(a.page) / 1e6:.1f} MB, ready after {load_s:.1f} s")
        driver.execute_script(f"document.getElementById('speed').value = '{a.speed}';"
                              "document.getElementById('speed').dispatchEvent(new Event('change'));")
        for toggle, on in (("trails", a.trails), ("density", a.density)):
            if on:
                driver.execute_script(f"document.getElementById('{toggle}').click()")
        results = {s: [] for s in a.start}
        for r in range(a.repeats):
            for start in a.start:
                driver.execute_script(f"pedrouteView.pause(); pedrouteView.seek({start})")
                m = driver.execute_async_script(
                    f"const done = arguments[arguments.length - 1]; pedrouteView.measure({a.seconds}).then(done)")
                results[start].append(m)
                print(f"repeat {r + 1}, from t = {start:g} s: {m['fps']:.1f} fps, frame {m['median_frame_ms']:.1f} ms "
                      f"(p95 {m['p95_frame_ms']:.1f}), draw {m['median_draw_ms']:.1f} ms, drawn {m['drawn']}", flush=True)
        for start, ms in results.items():
            print(f"median from t = {start:g} s: {statistics.median(m['fps'] for m in ms):.1f} fps, "
                  f"draw {statistics.median(m['median_draw_ms'] for m in ms):.1f} ms, drawn {ms[0]['drawn']}")
    finally:
        driver.quit()


if __name__ == "__main__":
    main()
