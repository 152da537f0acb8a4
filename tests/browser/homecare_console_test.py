#!/usr/bin/python3
"""The console's home-care scene in real headless Chromium against a real real-time home-care run.

`ethoarena homecare run --distributed --realtime --speed 20 --console 127.0.0.1:PORT` starts the
monitor, resident, caregiver, brain, ultrasonic simulator and adapter, Pioneer bridge and simulator
and ethoarena-console (scene: homecare) on DDS domain 86; `ethoarena topic echo` processes are the
independent DDS witnesses. The run starts at midnight with the resident in bed. Checks (each raises
AssertionError with what it saw):

  1. the page shows the home-care scene: the apartment's rooms, furniture and forbidden zones (as
     many as the scene file's in /api/state), the resident and the robot;
  2. a click on "Wander" becomes an IncidentCommand on DDS (kind wander, signed by alice); the
     resident walks (its element moves on the page, drawn where its data says) into the forbidden
     zone and the forbidden-zone alert appears on the page;
  3. once the caregiver has ended the wander and its alert has closed on the page, a click on
     "Fall" becomes an IncidentCommand (kind fall) and the lying-on-the-floor alert is on the alert
     topic and on the page;
  4. a viewer's incident is refused by the console (forbidden, counted), nothing is published;
 and a screenshot of the page is kept (PNG) in the artefact directory.
"""
import argparse
import json
import os
import shutil
import subprocess
import sys
import tempfile
import time

from selenium.webdriver.common.by import By

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from console_browser_test import TOKENS, Console, Echo, browser, free_port, shut_down, wait_until  # noqa: E402

DOMAIN = 86
SCALE, MARGIN = 50, 0.3  # home_view.js: px per metre, margin [m]


def resident_on_page(d):
    return d.execute_script("""
      const r = document.getElementById('resident');
      if (!r || r.getAttribute('visibility') !== 'visible') return null;
      return {cx: Number(r.getAttribute('cx')), cy: Number(r.getAttribute('cy')),
              x: Number(r.dataset.x), y: Number(r.dataset.y), posture: r.dataset.posture,
              walking: r.dataset.walking === '1',
              depth: Number(document.getElementById('home-plan').dataset.depthM)};""")


def click(d, element_id):
    d.find_element(By.ID, element_id).click()


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--bin", required=True, help="directory of ethoarena and the component binaries")
    ap.add_argument("--artefacts", required=True, help="where the screenshot and logs are kept")
    args = ap.parse_args()
    ethoarena = os.path.join(args.bin, "ethoarena")
    os.makedirs(args.artefacts, exist_ok=True)
    work = tempfile.mkdtemp(prefix="homecare-console-")
    log = open(os.path.join(args.artefacts, "homecare-processes.log"), "w")
    tokens = os.path.join(work, "console.tokens")
    with open(tokens, "w") as f:
        for name, (token, role) in TOKENS.items():
            f.write(f"{token} {role} {name}\n")
    port = free_port()
    started = time.monotonic()
    run = subprocess.Popen(
        [ethoarena, "homecare", "run", "--distributed", "--realtime", "--speed", "20",
         "--duration", "1800", "--no-scripted-incidents", "--console", f"127.0.0.1:{port}",
         "--console-tokens", tokens, "--out", os.path.join(work, "out"), "--domain", str(DOMAIN)],
        stdout=log, stderr=log)
    console = Console(port)
    echoes, drivers = [], []
    ok = False
    try:
        state = wait_until(lambda: (lambda s: s if s["resident"] and s["robot"] else None)(console.state()),
                           40, "the run to start (resident and robot in /api/state)")
        assert state["scene"] == "homecare", state.get("scene")
        commands = Echo(ethoarena, "ethoarena/homecare/incident_command", DOMAIN, log)
        alerts = Echo(ethoarena, "ethoarena/homecare/alert", DOMAIN, log)
        echoes += [commands, alerts]
        a = browser(f"{console.base}/?token={TOKENS['alice'][0]}", work, "alice")
        drivers.append(a)

        print("1. the apartment, the resident and the robot")
        apt = state["apartment"]
        shown = a.execute_script("""return {rooms: document.querySelectorAll('#home-plan .room').length,
            items: document.querySelectorAll('#home-plan .item').length,
            zones: document.querySelectorAll('#home-plan .zone').length,
            title: document.getElementById('title').textContent,
            sst: getComputedStyle(document.querySelector('.plan-panel')).display};""")
        assert shown["rooms"] == sum(len(r["parts"]) for r in apt["rooms"]), shown
        assert shown["items"] == len(apt["furniture"]) and shown["items"] > 0, shown
        assert shown["zones"] == len(apt["zones"]) and shown["zones"] > 0, shown
        assert "Home care" in shown["title"] and shown["sst"] == "none", shown
        wait_until(lambda: a.find_element(By.ID, "robot").get_attribute("visibility") == "visible", 5, "the robot")
        print(f"  {len(apt['rooms'])} rooms, {shown['items']} pieces of furniture, {shown['zones']} zones")

        print("2. Wander: the resident walks into the forbidden zone, the alert shows")
        click(a, "incident-wander")
        commands.wait_for(lambda s: s["kind"] == "wander" and s["by"] == "alice", 10, "of alice's wander")
        seen, walking = [], []
        def moved():
            r = resident_on_page(a)
            if r is None:
                return None
            # drawn where its data says (home_view.js's mapping)
            assert abs(r["cx"] - (r["x"] + MARGIN) * SCALE) < 1e-6, r
            assert abs(r["cy"] - (r["depth"] + MARGIN - r["y"]) * SCALE) < 1e-6, r
            if not seen or (r["cx"], r["cy"]) != seen[-1]:
                seen.append((r["cx"], r["cy"]))
                walking.append(r["walking"])
            return sum(walking) >= 5
        wait_until(moved, 20, "the resident's element to walk (5 positions while walking)")
        print(f"  the resident's element took {len(seen)} positions, {sum(walking)} of them walking")
        wait_until(lambda: a.find_element(By.ID, "alert").get_attribute("data-level") != "none"
                   and "forbidden" in a.find_element(By.ID, "alert").text, 30, "the forbidden-zone alert on the page")
        print(f"  page: {a.find_element(By.ID, 'alert').text}")

        # The caregiver comes, the wander is over and the alert closes; a fall queued before would
        # begin in the zone, under the same open alert.
        wait_until(lambda: a.find_element(By.ID, "alert").get_attribute("data-level") == "none", 40,
                   "the wander's alert to close on the page")

        print("3. Fall: the lying-on-the-floor alert on the page and on DDS")
        click(a, "incident-fall")
        commands.wait_for(lambda s: s["kind"] == "fall" and s["by"] == "alice", 10, "of alice's fall")
        _, lying = alerts.wait_for(lambda s: s["reason"] == "lying_on_floor" and s["level"] != "closed", 60,
                                   "of a lying-on-the-floor alert")
        wait_until(lambda: f"Alert {lying['id']}" in a.find_element(By.ID, "alert").text
                   or any(f"alert {lying['id']} " in e.text for e in a.find_elements(By.CSS_SELECTOR, "#events li")),
                   10, f"alert {lying['id']} on the page")
        assert resident_on_page(a) is not None
        print(f"  alert {lying['id']} ({lying['room']}) on DDS and on the page")

        print("4. a viewer cannot trigger an incident")
        c = browser(f"{console.base}/?token={TOKENS['carol'][0]}", work, "carol")
        drivers.append(c)
        assert not c.find_element(By.ID, "incident-fall").is_enabled()
        forbidden = console.state()["console"]["forbidden"]
        sent = len(commands.lines)
        c.execute_script("window.ethoarenaConsole.connection.send({cmd: 'incident', kind: 'fall'})")
        wait_until(lambda: console.state()["console"]["forbidden"] == forbidden + 1, 5, "the refusal to be counted")
        time.sleep(0.5)  # and nothing is published: no sample may arrive in this half second
        assert len(commands.lines) == sent, commands.lines[sent:]

        a.save_screenshot(os.path.join(args.artefacts, "homecare-console.png"))
        ok = True
        print(f"PASS home-care console browser test in {time.monotonic() - started:.1f} s")
    finally:
        shut_down(drivers, echoes, run)
        log.close()
        if ok:
            shutil.rmtree(work, ignore_errors=True)
        else:
            print(f"logs: {args.artefacts}/homecare-processes.log, work dir {work}", file=sys.stderr)
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
