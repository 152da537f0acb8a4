#!/usr/bin/python3
"""A remote lab opens the operator console of another lab, across the WAN test bed (docs/labs.md,
"The operator console from another lab"; docs/console.md, "How a remote lab opens it").

Two lab namespaces joined by ethoarena-wan-router (20 ms each way: 40 ms round trip). In the arena
lab: `ethoarena-console` with a token file and a certificate (--tls-cert/--tls-key) on the lab's
WAN address, fed by a live DDS source on the lab's loopback (`ethoarena-lab-agent --write-world`:
one world update per 50 ms, step k with the dog at x = 1 + 0.01 k). In the remote lab this script,
verifying the certificate like a browser (the certificate is the trust anchor, host = its IP):
  1. the TCP handshake takes a round trip of the router (≥ 2 × 20 ms): the client is remote;
  2. HTTPS without a token, with a wrong token: 401 for the page, the API and the wss upgrade;
  3. plain HTTP to the console's port gets no HTTP answer (the TLS handshake fails, the connection
     is closed: no page, no redirect);
  4. HTTPS with the operator token: 200, the page and the console's Secure cookie;
  5. wss with the token: hello as that operator, then live state messages whose steps increase and
     whose dog is where the DDS source put it at that step; a ping is answered over wss;
  6. the router's counters show the client's packets went through it.
Exit 0 pass, 1 fail, 77 skipped (not root: no network namespaces). Holds no lock itself: run it
like every `system` test, under flock /tmp/ethoarena-netns.lock.
"""
import argparse
import ctypes
import json
import os
import socket
import ssl
import subprocess
import sys
import tempfile
import time
import urllib.error

PREFIX = "ea-con"
ARENA, REMOTE = "10.78.0.1", "10.78.0.2"
PORT = 8443
CONTROL_PORT = 7075
DOMAIN = 210
OPERATOR = "remote-lab-operator-token-0001"
DELAY_MS = 20
CLONE_NEWNET = 0x40000000


def ns(name):
    return f"{PREFIX}-{name}"


def sh(*argv, check=True):
    return subprocess.run(list(argv), check=check, capture_output=True, text=True)


def teardown():
    for name in ("router", "arena", "remote"):
        sh("ip", "netns", "del", ns(name), check=False)


def enter_netns(name):
    """Moves this (single-threaded) process into the named network namespace."""
    libc = ctypes.CDLL(None, use_errno=True)
    fd = os.open(f"/var/run/netns/{name}", os.O_RDONLY)
    try:
        if libc.setns(fd, CLONE_NEWNET) != 0:
            raise OSError(ctypes.get_errno(), f"setns {name}")
    finally:
        os.close(fd)


def wait_for(what, check, proc, timeout=20):
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        if proc.poll() is not None:
            raise AssertionError(f"{what}: the process exited with {proc.returncode}: "
                                 f"{proc.stderr.read() if proc.stderr else ''}")
        if check():
            return
        time.sleep(0.05)  # polling a port / a control socket that has no event to await
    raise AssertionError(f"{what}: not ready in {timeout} s")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--bin", required=True)
    ap.add_argument("--source", required=True, help="the repository (deploy/, tests/browser/)")
    args = ap.parse_args()
    sys.path.insert(0, os.path.join(args.source, "tests", "browser"))
    from console_ws import WebSocket, http_status  # the console tests' client

    if os.geteuid() != 0:
        print("SKIP: needs root (CAP_NET_ADMIN) to create network namespaces")
        return 77
    work = tempfile.mkdtemp(prefix="console-remote-lab-")
    procs = []
    teardown()
    try:
        for name in ("router", "arena", "remote"):
            sh("ip", "netns", "add", ns(name))
            sh("ip", "-n", ns(name), "link", "set", "lo", "up")
        router = subprocess.Popen(
            ["ip", "netns", "exec", ns("router"), os.path.join(args.bin, "ethoarena-wan-router"),
             "--control-port", str(CONTROL_PORT), "--seed", "1", "--impair", f"delay={DELAY_MS}ms",
             "--link", f"arena:{ns('arena')}:{ARENA}/24", "--link", f"remote:{ns('remote')}:{REMOTE}/24"],
            stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
        procs.append(router)

        def ctl(command):
            r = sh("ip", "netns", "exec", ns("router"), os.path.join(args.bin, "ethoarena-wan-router"),
                   "ctl", str(CONTROL_PORT), command, check=False)
            return r.stdout if r.returncode == 0 else None

        wait_for("the router", lambda: ctl("ping") is not None, router)

        tokens = os.path.join(work, "lab.tokens")
        with open(tokens, "w") as f:
            f.write(f"# the arena lab's console\n{OPERATOR} operator remote-lab\n")
        cert, key = os.path.join(work, "cert.pem"), os.path.join(work, "key.pem")
        sh("openssl", "req", "-x509", "-newkey", "rsa:2048", "-nodes", "-keyout", key, "-out", cert,
           "-days", "1", "-subj", f"/CN={ARENA}", "-addext", f"subjectAltName=IP:{ARENA}")
        env = dict(os.environ,
                   CYCLONEDDS_URI="file://" + os.path.join(args.source, "deploy", "cyclonedds",
                                                           "loopback.xml"))
        agent = subprocess.Popen(
            ["ip", "netns", "exec", ns("arena"), os.path.join(args.bin, "ethoarena-lab-agent"),
             "--domain", str(DOMAIN), "--write-world", "--seconds", "60"],
            env=env, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
        procs.append(agent)
        console = subprocess.Popen(
            ["ip", "netns", "exec", ns("arena"), os.path.join(args.bin, "ethoarena-console"),
             "--domain", str(DOMAIN), "--listen", f"{ARENA}:{PORT}", "--tokens", tokens,
             "--tls-cert", cert, "--tls-key", key],
            env=env, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
        procs.append(console)

        enter_netns(ns("remote"))  # from here on this process is the remote lab's client

        def reachable():
            try:
                socket.create_connection((ARENA, PORT), timeout=1).close()
                return True
            except OSError:
                return False

        wait_for("the console", reachable, console)
        base = f"https://{ARENA}:{PORT}"
        tls = ssl.create_default_context(cafile=cert)  # verifies the chain and the IP, as a browser

        print("1. the client is in another lab")
        t0 = time.monotonic()
        socket.create_connection((ARENA, PORT), timeout=5).close()
        connect_ms = 1000 * (time.monotonic() - t0)
        assert connect_ms >= 2 * DELAY_MS - 1, f"TCP handshake in {connect_ms:.1f} ms: not through the router"
        print(f"  TCP handshake {connect_ms:.1f} ms (the router's round trip: {2 * DELAY_MS} ms)")

        print("2. without the token: refused")
        for path in ("/", "/api/state", "/?token=wrong-token-wrong-token-wrong"):
            status, _, _ = http_status(base + path, tls)
            assert status == 401, f"HTTPS {path}: {status}"
        for path in ("/ws", "/ws?token=wrong-token-wrong-token-wrong"):
            ws = WebSocket(ARENA, PORT, path, origin=base, tls=tls)
            assert ws.status == 401, f"wss {path}: {ws.status}"
        print("  HTTPS and wss: 401 without and with a wrong token")

        print("3. plain HTTP: no answer")
        try:
            status, _, body = http_status(f"http://{ARENA}:{PORT}/?token={OPERATOR}")
            raise AssertionError(f"plain HTTP was answered: {status} {body[:80]!r}")
        except (urllib.error.URLError, OSError) as e:  # http_status returns HTTP errors
            print(f"  plain HTTP: {type(e).__name__} (the TLS handshake failed, connection closed)")

        print("4. HTTPS with the token")
        status, headers, body = http_status(f"{base}/?token={OPERATOR}", tls)
        assert status == 200 and b"ethoarena console" in body, status
        cookie = headers.get("Set-Cookie", "")
        assert "ethoarena_console=" in cookie and "Secure" in cookie, cookie
        print("  200, the page, a Secure cookie")

        print("5. wss with the token: live state")
        ws = WebSocket(ARENA, PORT, f"/ws?token={OPERATOR}", origin=base, tls=tls)
        assert ws.status == 101, f"wss upgrade: {ws.status}"
        hello = ws.recv_json("hello")
        assert hello["role"] == "operator" and hello["name"] == "remote-lab", hello
        steps = []
        deadline = time.monotonic() + 15
        while len(steps) < 5 and time.monotonic() < deadline:
            m = ws.recv_json("state")
            if m.get("step", 0) == 0 or "dog" not in m:
                continue  # the console's state before the first world update
            step = m["step"]
            assert abs(m["dog"]["x"] - (1 + 0.01 * step)) < 1e-9 and m["dog"]["y"] == 2.0, m["dog"]
            assert m["phase"] == "running", m["phase"]
            assert not steps or step > steps[-1], f"steps {steps} then {step}"
            steps.append(step)
        assert len(steps) == 5, f"only {len(steps)} live states in 15 s: {steps}"
        t0 = time.monotonic()
        ws.send(json.dumps({"cmd": "ping", "t": 7}))
        assert ws.recv_json("pong")["t"] == 7
        ping_ms = 1000 * (time.monotonic() - t0)
        print(f"  operator 'remote-lab'; live steps {steps}, dog where the source put it; "
              f"ping over wss {ping_ms:.1f} ms")

        print("6. through the router")
        stats = json.loads(ctl("stats") or "{}")
        sent = sum(p["sent"] for p in stats.get("pairs", []) if p["from"] == "remote" and p["to"] == "arena")
        assert sent > 0, f"the router carried nothing from the remote lab: {stats}"
        print(f"  router: {sent} packets remote → arena")
    finally:
        for p in reversed(procs):
            p.terminate()
        for p in reversed(procs):
            try:
                p.wait(10)
            except subprocess.TimeoutExpired:
                p.kill()
        teardown()
    print("PASS a remote lab opens the console over TLS with its token")
    return 0


if __name__ == "__main__":
    try:
        sys.exit(main())
    except AssertionError as e:
        print(f"FAIL: {e}", file=sys.stderr)
        sys.exit(1)
