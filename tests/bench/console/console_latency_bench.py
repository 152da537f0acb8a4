#!/usr/bin/python3
"""Benchmark (not a test): DDS sample → browser latency of the operator console.

Starts `ethoarena sst run --realtime --console …` (standard scenario) on DDS domain 199, sets the
speed to × 2 (20 World steps, i.e. 20 pose/world updates, per second), opens N headless Chromium
pages (default 5, one browser, one window each) and measures for --seconds:
  * browser: wall clock at the page's WebSocket message − the DDS source time stamp of the newest
    sample in that state (the page records it, connection.js), per page and over all;
  * raw DDS: the console's own reception − source time stamp of the dog's pose (GET /api/stats,
    the same run);
  * a plain WebSocket client (Python, no browser) on the same console: what the console and the
    network add without a browser's event loop;
  * the console process's CPU (utime + stime from /proc over the window) as % of one core;
  * states per second each page received, and the machine's load average.
Prints a table and one JSON line. docs/perf.md ("Operator console") records the results.
   /usr/bin/python3 tests/bench/console/console_latency_bench.py --bin build/bin [--clients 5] [--seconds 30]
"""
import argparse
import json
import os
import shutil
import signal
import socket
import statistics
import subprocess
import sys
import tempfile
import time
import threading
import urllib.request

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "browser"))
from console_ws import WebSocket  # noqa: E402
from selenium import webdriver
from selenium.webdriver.chrome.service import Service


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def descendants(pid):
    out = []
    try:
        for tid in os.listdir(f"/proc/{pid}/task"):
            with open(f"/proc/{pid}/task/{tid}/children") as f:
                for c in f.read().split():
                    out.append(int(c))
                    out += descendants(int(c))
    except OSError:
        pass
    return out


def cpu_seconds(pid):
    with open(f"/proc/{pid}/stat") as f:
        fields = f.read().rsplit(")", 1)[1].split()
    return (int(fields[11]) + int(fields[12])) / os.sysconf("SC_CLK_TCK")


def pct(values, q):
    v = sorted(values)
    return v[min(len(v) - 1, int(q * len(v)))] if v else float("nan")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--bin", required=True)
    ap.add_argument("--clients", type=int, default=5)
    ap.add_argument("--seconds", type=float, default=30)
    ap.add_argument("--speed", type=float, default=2.0, help="× real time (2: 20 updates/s)")
    args = ap.parse_args()
    work = tempfile.mkdtemp(prefix="console-bench-")
    port = free_port()
    base = f"http://127.0.0.1:{port}"
    log = open(os.path.join(work, "run.log"), "w")
    run = subprocess.Popen([os.path.join(args.bin, "ethoarena"), "sst", "run", "--realtime", "--console",
                            f"127.0.0.1:{port}", "--out", os.path.join(work, "out"), "--domain", "199",
                            "--frame-rate", "2"], stdout=log, stderr=log)
    driver = None
    try:
        def get(path):
            with urllib.request.urlopen(base + path, timeout=5) as r:
                return json.loads(r.read())
        deadline = time.monotonic() + 60
        while True:
            try:
                if get("/api/state")["phase"] == "running":
                    break
            except OSError:
                pass
            if time.monotonic() > deadline:
                raise SystemExit("the run did not start")
            time.sleep(0.2)
        console_pid = next(p for p in descendants(run.pid)
                           if "ethoarena-console" in open(f"/proc/{p}/cmdline").read())
        options = webdriver.ChromeOptions()
        for a in ("--headless=new", "--no-sandbox", "--disable-gpu", "--disable-dev-shm-usage",
                  "--window-size=1400,950", f"--user-data-dir={work}/chrome",
                  "--disable-background-timer-throttling", "--disable-renderer-backgrounding",
                  "--disable-backgrounding-occluded-windows"):
            options.add_argument(a)
        driver = webdriver.Chrome(options=options, service=Service(shutil.which("chromedriver")))
        handles = []
        for i in range(args.clients):
            if i:
                driver.switch_to.new_window("window")
            driver.get(base + "/")
            handles.append(driver.current_window_handle)
        for h in handles:
            driver.switch_to.window(h)
            while driver.execute_script("return document.body.dataset.connected") != "1":
                time.sleep(0.1)
        driver.switch_to.window(handles[0])
        driver.execute_script(f"window.ethoarenaConsole.send({{cmd: 'speed', value: {args.speed}}})")
        raw_ms, raw_on = [], threading.Event()
        raw = WebSocket("127.0.0.1", port, "/ws")
        raw.recv_json("hello")

        def raw_reader():
            while True:
                try:
                    opcode, data = raw.recv()
                except (OSError, ConnectionError):
                    return
                if opcode == 1 and raw_on.is_set():
                    m = json.loads(data)
                    if m.get("type") == "state" and m.get("source_ns"):
                        raw_ms.append((time.time_ns() - m["source_ns"]) / 1e6)
        threading.Thread(target=raw_reader, daemon=True).start()
        time.sleep(2)  # let the new rate settle before measuring
        raw_on.set()
        for h in handles:
            driver.switch_to.window(h)
            driver.execute_script("const s = window.ethoarenaConsole.stats; s.latenciesMs.length = 0; s.states = 0;")
        load0 = os.getloadavg()
        cpu0, t0 = cpu_seconds(console_pid), time.monotonic()
        time.sleep(args.seconds)  # the measurement window
        cpu1, t1 = cpu_seconds(console_pid), time.monotonic()
        raw_on.clear()
        per_page = []
        for h in handles:
            driver.switch_to.window(h)
            per_page.append(driver.execute_script("return window.ethoarenaConsole.stats.latenciesMs.slice()"))
        stats = get("/api/stats")
        load1 = os.getloadavg()
    finally:
        if driver:
            driver.quit()
        if run.poll() is None:
            run.send_signal(signal.SIGINT)
            try:
                run.wait(30)
            except subprocess.TimeoutExpired:
                run.kill()
        log.close()
    window = t1 - t0
    all_ms = [v for page in per_page for v in page]
    print(f"{args.clients} browsers, × {args.speed} ({10 * args.speed:.0f} updates/s), {window:.1f} s, "
          f"load {load0[0]:.1f} → {load1[0]:.1f}")
    for i, page in enumerate(per_page):
        print(f"  page {i + 1}: {len(page) / window:5.1f} states/s, median {statistics.median(page):6.2f} ms, "
              f"p99 {pct(page, 0.99):6.2f} ms")
    print(f"  all pages: median {statistics.median(all_ms):.2f} ms, p99 {pct(all_ms, 0.99):.2f} ms")
    print(f"  plain WebSocket client: {len(raw_ms) / window:5.1f} states/s, median {statistics.median(raw_ms):.2f} ms, "
          f"p99 {pct(raw_ms, 0.99):.2f} ms")
    dds = stats["dds_latency_ms"]
    print(f"  raw DDS (console's reception of the dog's pose, whole run): median {dds['median']:.2f} ms, "
          f"p99 {dds['p99']:.2f} ms over {dds['samples']} samples")
    print(f"  console CPU: {100 * (cpu1 - cpu0) / window:.1f} % of one core; states replaced before "
          f"sending (slow pages): {stats['states_replaced']}")
    print(json.dumps({"clients": args.clients, "speed": args.speed, "window_s": window,
                      "browser_median_ms": statistics.median(all_ms), "browser_p99_ms": pct(all_ms, 0.99),
                      "plain_ws_median_ms": statistics.median(raw_ms), "plain_ws_p99_ms": pct(raw_ms, 0.99),
                      "dds_median_ms": dds["median"], "dds_p99_ms": dds["p99"],
                      "console_cpu_pct": 100 * (cpu1 - cpu0) / window,
                      "states_per_s": [len(p) / window for p in per_page], "load": [load0[0], load1[0]]}))
    shutil.rmtree(work, ignore_errors=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
