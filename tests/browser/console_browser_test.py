#!/usr/bin/python3
"""The operator console in real headless Chromium against a real short real-time run.

`ethoarena sst run --realtime --console 127.0.0.1:PORT --console-tokens FILE` starts the arena, the
dog brain, the cyberdevices, the observer and ethoarena-console as processes on DDS domain 192;
`ethoarena topic echo` processes are the independent DDS witnesses. Checks, in order (each raises
AssertionError with what it saw):

  1. pause/resume: three times, paused, the dog's element sits at the pixel the DDS pose topic and
     /api/state give (within 2 px = 3 cm), and /api/state equals the DDS pose exactly; Step while
     paused makes exactly one World step;
  2. speed: at × 2 the simulated clock on the pose topic runs faster than 1.3 × the wall clock;
  3. take over + drag: the owner's device switches to operator mode (device/state on DDS), dragging
     the owner's element with the mouse walks the owner to the dropped spot (pose on DDS); the key g
     makes him invite play (device/state);
  4. two browsers: while alice holds the owner, bob's page shows her as holder, his take is refused
     by the console (error message) and the claim stays hers;
  5. release: the device is back in script mode and the owner walks back to the chair the script
     put him on (pose on DDS);
  6. the Anxiety slider (keyboard): the dog brain's profile on ethoarena/sst/dog/info changes to 1.0
     within 0.5 s of the key press;
  7. a viewer token: controls disabled, a command sent anyway is refused by the console
     ("forbidden", counted), the clock does not pause;
  8. movement recording: started and stopped from the page, downloaded, and `ethoarena replay`
     accepts it;
  9. the run ends (× 10): /api/report serves the observer's report, `sst run` exits 0;
 and a screenshot of the page is kept (PNG) in the artefact directory.
"""
import argparse
import json
import os
import shutil
import signal
import socket
import subprocess
import sys
import tempfile
import threading
import time
import urllib.error
import urllib.request

from selenium import webdriver
from selenium.webdriver.common.action_chains import ActionChains
from selenium.webdriver.common.by import By
from selenium.webdriver.common.keys import Keys
from selenium.webdriver.chrome.service import Service

DOMAIN = 192
REPLAY_DOMAIN = 193
TOKENS = {
    "alice": ("alice-operator-token-0001", "operator"),
    "bob": ("bob-operator-token-000002", "operator"),
    "carol": ("carol-viewer-token-000003", "viewer"),
}
SCENARIO = """# console browser test: the owner sits on the chair, the dog explores
duration 60
episode 1 0 dog + owner
0 owner appear owner_chair
0 owner sit owner_chair
"""
PX_TOLERANCE = 2.0


class Echo:
    """`ethoarena topic echo TOPIC` in its own process: every JSON line with its arrival time."""

    def __init__(self, ethoarena, topic, domain, log):
        self.topic = topic
        self.proc = subprocess.Popen(
            [ethoarena, "topic", "echo", topic, "--domain", str(domain), "--timeout", "30"],
            stdout=subprocess.PIPE, stderr=log, text=True)
        self.lines = []
        self.cv = threading.Condition()
        threading.Thread(target=self._read, daemon=True).start()

    def _read(self):
        for line in self.proc.stdout:
            try:
                sample = json.loads(line)
            except ValueError:
                continue
            with self.cv:
                self.lines.append((time.monotonic(), sample))
                self.cv.notify_all()

    def wait_for(self, predicate, timeout, what, since=None):
        """The first sample (arrival time, sample) arriving after `since` that satisfies predicate."""
        deadline = time.monotonic() + timeout
        with self.cv:
            while True:
                for t, s in self.lines:
                    if (since is None or t >= since) and predicate(s):
                        return t, s
                left = deadline - time.monotonic()
                if left <= 0:
                    last = self.lines[-1][1] if self.lines else None
                    raise AssertionError(f"{self.topic}: no sample {what} within {timeout} s (last: {last})")
                self.cv.wait(left)

    def latest(self, predicate):
        with self.cv:
            for t, s in reversed(self.lines):
                if predicate(s):
                    return s
        return None

    def stop(self):
        self.proc.terminate()
        try:
            self.proc.wait(5)
        except subprocess.TimeoutExpired:
            self.proc.kill()


def shut_down(drivers, echoes, run):
    """Best-effort cleanup: the browsers, the echo processes, then the run (SIGINT, then SIGKILL)."""
    for d in drivers:
        try:
            d.quit()
        except Exception:  # noqa: BLE001 - best effort cleanup
            pass
    for e in echoes:
        e.stop()
    if run.poll() is None:
        run.send_signal(signal.SIGINT)
        try:
            run.wait(20)
        except subprocess.TimeoutExpired:
            run.kill()


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def wait_until(fn, timeout, what, interval=0.05):
    deadline = time.monotonic() + timeout
    last = None
    while time.monotonic() < deadline:
        try:
            last = fn()
            if last:
                return last
        except (urllib.error.URLError, ConnectionError, ValueError) as e:
            last = e
        time.sleep(interval)  # polling a condition, not a synchronisation by time
    raise AssertionError(f"timed out after {timeout} s waiting for {what} (last: {last})")


class Console:
    def __init__(self, port):
        self.base = f"http://127.0.0.1:{port}"

    def get(self, path, who="alice"):
        token = TOKENS[who][0]
        with urllib.request.urlopen(f"{self.base}{path}{'&' if '?' in path else '?'}token={token}", timeout=5) as r:
            return r.status, r.read()

    def state(self):
        return json.loads(self.get("/api/state")[1])


def browser(url, log_dir, name):
    options = webdriver.ChromeOptions()
    for arg in ("--headless=new", "--no-sandbox", "--disable-gpu", "--disable-dev-shm-usage",
                "--window-size=1500,1000", "--no-first-run", f"--user-data-dir={log_dir}/chrome-{name}"):
        options.add_argument(arg)
    service = Service(shutil.which("chromedriver") or "/usr/bin/chromedriver",
                      log_output=os.path.join(log_dir, f"chromedriver-{name}.log"))
    d = webdriver.Chrome(options=options, service=service)
    d.get(url)
    wait_until(lambda: d.execute_script("return document.body.dataset.connected") == "1", 20,
               f"{name}'s page to connect")
    return d


def geometry(d):
    return d.execute_script("""
      const room = document.getElementById('room');
      const r = room.getBoundingClientRect();
      const dog = document.getElementById('dog-body').getBoundingClientRect();
      const owner = document.querySelector('#owner .body').getBoundingClientRect();
      return {room: {l: r.left, t: r.top, w: r.width, h: r.height,
                     wm: Number(room.dataset.widthM), dm: Number(room.dataset.depthM)},
              dog: [dog.left + dog.width / 2, dog.top + dog.height / 2],
              owner: [owner.left + owner.width / 2, owner.top + owner.height / 2]};""")


def to_pixel(g, x, y):
    r = g["room"]
    return r["l"] + x / r["wm"] * r["w"], r["t"] + (1 - y / r["dm"]) * r["h"]


def run_text(d):
    return d.find_element(By.ID, "run").text


def check_dog_position(a, console, poses, round_no):
    a.find_element(By.ID, "pause").click()
    wait_until(lambda: console.state()["clock"]["paused"], 5, "the console to pause")
    # The arena stops stepping: the state stops changing (two readings 0.3 s apart agree).
    def settled():
        first = console.state()
        time.sleep(0.3)
        second = console.state()
        return second if first["step"] == second["step"] and second["step"] > 0 else None
    state = wait_until(settled, 5, "the run to stop stepping")
    pose = poses.wait_for(lambda s: s["id"] == "dog" and s["step"] == state["step"], 5,
                          f"of the dog at step {state['step']}")[1]
    assert abs(pose["x"] - state["dog"]["x"]) < 1e-9 and abs(pose["y"] - state["dog"]["y"]) < 1e-9, \
        f"/api/state dog {state['dog']} differs from the DDS pose {pose}"
    expected = None
    def on_pixel():
        nonlocal expected
        g = geometry(a)
        expected = to_pixel(g, pose["x"], pose["y"])
        dx, dy = g["dog"][0] - expected[0], g["dog"][1] - expected[1]
        return (dx, dy) if (dx * dx + dy * dy) ** 0.5 <= PX_TOLERANCE else None
    dx, dy = wait_until(on_pixel, 3, f"the dog element at the DDS pose's pixel {expected}")
    print(f"  round {round_no}: step {state['step']}, dog ({pose['x']:.3f}, {pose['y']:.3f}) m, "
          f"element off by ({dx:.2f}, {dy:.2f}) px")
    if round_no == 1:  # paused, Step makes exactly one World step
        a.find_element(By.ID, "step").click()
        poses.wait_for(lambda s: s["id"] == "dog" and s["step"] == state["step"] + 1, 5, "one step later")
        time.sleep(0.5)  # and no more: nothing may arrive in this half second
        assert poses.latest(lambda s: s["id"] == "dog")["step"] == state["step"] + 1, "Step made more than one step"
        print(f"  step: {state['step']} → {state['step'] + 1}, then still")
    a.find_element(By.ID, "resume").click()
    wait_until(lambda: console.state()["step"] >= state["step"] + 15, 10, "the run to go on")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--bin", required=True, help="directory of ethoarena and the component binaries")
    ap.add_argument("--artefacts", required=True, help="where the screenshot and logs are kept")
    args = ap.parse_args()
    ethoarena = os.path.join(args.bin, "ethoarena")
    os.makedirs(args.artefacts, exist_ok=True)
    work = tempfile.mkdtemp(prefix="console-browser-")
    log = open(os.path.join(args.artefacts, "processes.log"), "w")
    scenario = os.path.join(work, "short.scenario")
    with open(scenario, "w") as f:
        f.write(SCENARIO)
    tokens = os.path.join(work, "console.tokens")
    with open(tokens, "w") as f:
        for name, (token, role) in TOKENS.items():
            f.write(f"{token} {role} {name}\n")
    port = free_port()
    started = time.monotonic()
    run = subprocess.Popen(
        [ethoarena, "sst", "run", "--realtime", "--console", f"127.0.0.1:{port}", "--console-tokens", tokens,
         "--scenario", scenario, "--out", os.path.join(work, "out"), "--domain", str(DOMAIN),
         "--frame-rate", "2"], stdout=log, stderr=log)
    console = Console(port)
    echoes, drivers = [], []
    ok = False
    try:
        wait_until(lambda: console.state()["phase"] == "running", 40, "the run to start")
        poses = Echo(ethoarena, "ethoarena/sst/pose", DOMAIN, log)
        devices = Echo(ethoarena, "ethoarena/sst/device/state", DOMAIN, log)
        info = Echo(ethoarena, "ethoarena/sst/dog/info", DOMAIN, log)
        echoes += [poses, devices, info]
        poses.wait_for(lambda s: s["id"] == "dog", 30, "of the dog")
        a = browser(f"{console.base}/?token={TOKENS['alice'][0]}", work, "alice")
        drivers.append(a)

        print("1. the dog's element where the DDS pose says, paused three times")
        for i in range(3):
            check_dog_position(a, console, poses, i + 1)

        print("2. speed × 2")
        from selenium.webdriver.support.ui import Select
        Select(a.find_element(By.ID, "speed")).select_by_value("2")
        wait_until(lambda: console.state()["clock"]["speed"] == 2, 5, "speed 2")
        t0, p0 = poses.wait_for(lambda s: s["id"] == "dog", 5, "of the dog", since=time.monotonic())
        t1, p1 = poses.wait_for(lambda s: s["id"] == "dog" and s["time"] >= p0["time"] + 4.0, 10,
                                "4 simulated seconds later")
        ratio = (p1["time"] - p0["time"]) / (t1 - t0)
        print(f"  simulated/wall = {ratio:.2f}")
        assert ratio > 1.3, f"at speed 2 the simulated clock ran only {ratio:.2f} × the wall clock"
        Select(a.find_element(By.ID, "speed")).select_by_value("1")

        print("3. take over the owner and drag him")
        a.find_element(By.ID, "take-owner").click()
        devices.wait_for(lambda s: s["id"] == "owner" and s["mode"] == "operator", 5, "owner in operator mode")
        wait_until(lambda: a.find_element(By.ID, "take-owner").get_attribute("data-held") == "me", 5,
                   "alice's page to show she holds the owner")
        target = (4.5, 3.5)
        g = geometry(a)
        tx, ty = to_pixel(g, *target)
        owner_el = a.find_element(By.CSS_SELECTOR, "#owner .body")
        t_drag = time.monotonic()
        ox, oy = g["owner"]
        (ActionChains(a).move_to_element(owner_el).click_and_hold()
         .move_by_offset(int((tx - ox) / 2), int((ty - oy) / 2)).pause(0.3)
         .move_by_offset(int(tx - ox) - int((tx - ox) / 2), int(ty - oy) - int((ty - oy) / 2)).pause(0.3)
         .release().perform())
        _, p = poses.wait_for(lambda s: s["id"] == "owner" and
                              ((s["x"] - target[0]) ** 2 + (s["y"] - target[1]) ** 2) ** 0.5 < 0.3,
                              15, f"of the owner near the dropped spot {target}", since=t_drag)
        print(f"  owner at ({p['x']:.2f}, {p['y']:.2f}) on DDS")
        a.find_element(By.TAG_NAME, "body").send_keys("g")  # the key for "invite play"
        devices.wait_for(lambda s: s["id"] == "owner" and s["current_action"] == "invite_play", 5,
                         "the owner inviting play (key g)", since=t_drag)
        print("  key g: the owner invites play (device/state)")

        print("4. a second browser cannot take the owner alice holds")
        b = browser(f"{console.base}/?token={TOKENS['bob'][0]}", work, "bob")
        drivers.append(b)
        wait_until(lambda: "alice" in b.find_element(By.ID, "holder-owner").text, 5, "bob to see alice as holder")
        assert not b.find_element(By.ID, "take-owner").is_enabled(), "bob's take-over button is enabled"
        b.execute_script("window.ethoarenaConsole.send({cmd: 'take', person: 'owner'})")
        wait_until(lambda: "held by alice" in run_text(b), 5, "the console to refuse bob")
        assert console.state()["claims"]["owner"]["name"] == "alice"

        print("5. release: back to the script (the chair)")
        t_release = time.monotonic()
        a.find_element(By.ID, "take-owner").click()
        devices.wait_for(lambda s: s["id"] == "owner" and s["mode"] == "script", 5, "owner in script mode",
                         since=t_release)
        chair = (1.0, 0.9)
        _, p = poses.wait_for(lambda s: s["id"] == "owner" and
                              ((s["x"] - chair[0]) ** 2 + (s["y"] - chair[1]) ** 2) ** 0.5 < 0.3,
                              15, "of the owner back at his chair", since=t_release)
        print(f"  owner at ({p['x']:.2f}, {p['y']:.2f}) on DDS")

        print("6. the Anxiety slider reaches the dog brain within 0.5 s")
        slider = a.find_element(By.ID, "anxiety")
        slider.click()
        t_key = time.monotonic()
        slider.send_keys(Keys.END)
        t_got, s = info.wait_for(lambda s: s["anxiety"] == 1.0, 5, "with anxiety 1.0", since=t_key)
        print(f"  dog/info anxiety {s['anxiety']} after {1000 * (t_got - t_key):.0f} ms")
        assert t_got - t_key < 0.5, f"the profile reached the dog brain after {t_got - t_key:.3f} s"

        print("7. a viewer cannot command")
        b.get(f"{console.base}/?token={TOKENS['carol'][0]}")
        wait_until(lambda: b.execute_script("return document.body.dataset.role") == "viewer"
                   and b.execute_script("return document.body.dataset.connected") == "1", 10, "the viewer page")
        assert not b.find_element(By.ID, "pause").is_enabled(), "a viewer's pause button is enabled"
        forbidden = json.loads(console.get("/api/stats")[1])["forbidden"]
        b.execute_script("window.ethoarenaConsole.connection.send({cmd: 'pause'})")
        wait_until(lambda: "pause: viewers cannot send commands" in run_text(b), 5, "the console to refuse")
        assert json.loads(console.get("/api/stats")[1])["forbidden"] == forbidden + 1
        assert not console.state()["clock"]["paused"], "a viewer paused the run"

        print("8. movement recording → download → ethoarena replay")
        a.find_element(By.ID, "record-start").click()
        wait_until(lambda: console.state()["recording"]["records"] > 0, 10, "recorded samples on disk")
        a.find_element(By.ID, "record-stop").click()
        link = wait_until(lambda: a.find_elements(By.CSS_SELECTOR, "#recordings a"), 10, "a download link")[0]
        name = link.text
        status, body = console.get(f"/api/recordings/{name}")
        assert status == 200 and body[:4] == b"EARB", f"download: {status}, {body[:8]!r}"
        rec = os.path.join(work, name)
        with open(rec, "wb") as f:
            f.write(body)
        replay = subprocess.run([ethoarena, "replay", rec, "--rate", "0", "--domain", str(REPLAY_DOMAIN)],
                                capture_output=True, text=True, timeout=60)
        assert replay.returncode == 0, f"ethoarena replay: {replay.returncode} {replay.stderr}"
        print(f"  {name}: {len(body)} bytes, replayed")

        a.save_screenshot(os.path.join(args.artefacts, "console.png"))
        print(f"  screenshot {os.path.join(args.artefacts, 'console.png')}")

        print("9. the run ends: /api/report")
        try:
            console.get("/api/report")
            raise AssertionError("/api/report answered before the run ended")
        except urllib.error.HTTPError as e:
            assert e.code == 404, e.code
        Select(a.find_element(By.ID, "speed")).select_by_value("4")
        a.execute_script("window.ethoarenaConsole.send({cmd: 'speed', value: 10})")
        report = json.loads(wait_until(lambda: console.state()["report_ready"] and console.get("/api/report")[1],
                                       60, "the report"))
        assert report["format"] == "ethoarena.sst.report/1", report.get("format")
        assert run.wait(30) == 0, f"sst run exited {run.returncode}"
        ok = True
        print(f"PASS console browser test in {time.monotonic() - started:.1f} s")
    finally:
        shut_down(drivers, echoes, run)
        log.close()
        if ok:
            shutil.rmtree(work, ignore_errors=True)
        else:
            print(f"logs: {args.artefacts}/processes.log, work dir {work}", file=sys.stderr)
    return 0 if ok else 1


if __name__ == "__main__":
    try:
        sys.exit(main())
    except AssertionError as e:
        print(f"FAIL: {e}", file=sys.stderr)
        sys.exit(1)
