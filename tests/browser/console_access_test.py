#!/usr/bin/python3
"""Who may reach the console, and what bad client input does to it — real ethoarena-console
processes on a non-loopback address, real sockets. Runs inside a private network namespace
(`unshare -n`, see CMakeLists.txt) with a veth interface holding ADDRESS, so nothing is exposed.

  1. without --tokens a non-loopback address is refused at start (exit 2, says why);
  2. with tokens: no token / a wrong token → HTTP 401 for the page, the API and the WebSocket
     upgrade; a WebSocket from another origin → 403; a viewer token → 200 and the console's
     cookie; a viewer's command → "forbidden";
  3. bad client input: one operator floods malformed JSON, unknown commands, bad arguments,
     oversized and binary messages; each kind is dropped and counted (/api/stats), the flood limit
     drops the excess, and a second operator is answered all the while;
  4. TLS (--tls-cert/--tls-key, a self-signed certificate made here): HTTPS with a token → 200.
"""
import argparse
import json
import os
import socket
import ssl
import subprocess
import sys
import tempfile
import time

from console_ws import WebSocket, http_status

ADDRESS = "10.199.0.1"
DOMAIN = 194
OPERATOR = "access-operator-token-01"
OPERATOR2 = "access-operator-token-02"
VIEWER = "access-viewer-token-0003"


def wait_port(port, proc, timeout=20):
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        if proc.poll() is not None:
            raise AssertionError(f"the console exited with {proc.returncode}")
        try:
            socket.create_connection((ADDRESS, port), timeout=0.5).close()
            return
        except OSError:
            time.sleep(0.05)  # polling for the listening socket
    raise AssertionError("the console does not listen")


def start_console(console, port, tokens, extra=()):
    return subprocess.Popen([console, "--domain", str(DOMAIN), "--listen", f"{ADDRESS}:{port}",
                             *(["--tokens", tokens] if tokens else []), *extra],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)


def stats(port):
    return json.loads(http_status(f"http://{ADDRESS}:{port}/api/stats?token={OPERATOR}")[2])


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--bin", required=True)
    args = ap.parse_args()
    console = os.path.join(args.bin, "ethoarena-console")
    work = tempfile.mkdtemp(prefix="console-access-")
    tokens = os.path.join(work, "tokens")
    with open(tokens, "w") as f:
        f.write(f"{OPERATOR} operator ops\n{OPERATOR2} operator ops2\n{VIEWER} viewer projector\n")

    print("1. a non-loopback address without tokens is refused")
    p = start_console(console, 18080, None)
    _, err = p.communicate(timeout=20)
    assert p.returncode == 2, f"exit {p.returncode}: {err}"
    assert "needs --tokens FILE" in err, err
    print(f"  exit 2: {err.strip().splitlines()[-1]}")

    port = 18081
    p = start_console(console, port, tokens)
    try:
        wait_port(port, p)
        base = f"http://{ADDRESS}:{port}"
        print("2. tokens")
        for path in ("/", "/index.html", "/js/main.js", "/api/state", "/api/report",
                     "/?token=wrong-token-wrong-token-x"):
            status, headers, _ = http_status(base + path)
            assert status == 401, f"{path}: {status}"
        ws = WebSocket(ADDRESS, port, "/ws")
        assert ws.status == 401, f"WebSocket upgrade without a token: {ws.status}"
        ws = WebSocket(ADDRESS, port, "/ws?token=wrong-token-wrong-token-x")
        assert ws.status == 401, f"WebSocket upgrade with a wrong token: {ws.status}"
        status, headers, body = http_status(f"{base}/?token={VIEWER}")
        assert status == 200 and b"ethoarena console" in body, status
        assert "ethoarena_console=" in headers.get("Set-Cookie", ""), headers
        status, _, body = http_status(f"{base}/api/state?token={VIEWER}")
        assert status == 200 and json.loads(body)["type"] == "state", status
        ws = WebSocket(ADDRESS, port, f"/ws?token={VIEWER}", origin="http://evil.example")
        assert ws.status == 403, f"WebSocket from another site's page: {ws.status}"
        viewer = WebSocket(ADDRESS, port, f"/ws?token={VIEWER}", origin=f"http://{ADDRESS}:{port}")
        assert viewer.status == 101, viewer.status
        hello = viewer.recv_json("hello")
        assert hello["role"] == "viewer" and hello["name"] == "projector", hello
        viewer.send(json.dumps({"cmd": "pause"}))
        e = viewer.recv_json("error")
        assert e["error"] == "forbidden", e
        print(f"  401 without/with a wrong token, 403 from another origin; viewer: {e['message']}")

        print("3. bad client input is dropped and counted; others are served")
        flood = WebSocket(ADDRESS, port, f"/ws?token={OPERATOR}")
        other = WebSocket(ADDRESS, port, f"/ws?token={OPERATOR2}")
        assert flood.status == 101 and other.status == 101
        flood.recv_json("hello")
        other.recv_json("hello")
        before = stats(port)
        bad = ["not json", "{\"cmd\": 5}", json.dumps({"cmd": "self_destruct"}),
               json.dumps({"cmd": "speed", "value": 99}), json.dumps({"cmd": "ping", "pad": "x" * 5000})]
        for b in bad:
            flood.send(b)
        flood.send(b"\x00\x01binary", opcode=2)
        for _ in range(400):  # far over the flood limit (2 × 40 at once)
            flood.send("[[[[")
        for i in range(5):
            other.send(json.dumps({"cmd": "ping", "t": i}))
            pong = other.recv_json("pong")
            assert pong["t"] == i, pong
        after = stats(port)
        for key in ("malformed", "unknown", "bad_argument", "too_large", "flooded"):
            assert after[key] > before[key], f"{key}: {before[key]} → {after[key]}"
        print("  counted: " + ", ".join(f"{k} +{after[k] - before[k]}" for k in
                                       ("malformed", "unknown", "bad_argument", "too_large", "flooded")))
        # The flooder is told once, and is still connected once it slows down.
        time.sleep(2.5)  # the flood limit refills at its rate: this is what the test is about
        flood.send(json.dumps({"cmd": "ping", "t": 42}))
        assert flood.recv_json("pong")["t"] == 42
    finally:
        p.terminate()
        p.wait(10)

    print("4. TLS")
    cert, key = os.path.join(work, "cert.pem"), os.path.join(work, "key.pem")
    subprocess.run(["openssl", "req", "-x509", "-newkey", "rsa:2048", "-nodes", "-keyout", key, "-out", cert,
                    "-days", "1", "-subj", f"/CN={ADDRESS}"], check=True, capture_output=True)
    port = 18443
    p = start_console(console, port, tokens, ["--tls-cert", cert, "--tls-key", key])
    try:
        wait_port(port, p)
        ctx = ssl.create_default_context(cafile=cert)
        ctx.check_hostname = False
        status, _, body = http_status(f"https://{ADDRESS}:{port}/api/state?token={OPERATOR}", ctx)
        assert status == 200 and json.loads(body)["type"] == "state", status
        status, _, _ = http_status(f"https://{ADDRESS}:{port}/api/state", ctx)
        assert status == 401, status
        print("  HTTPS with the token: 200, without: 401")
    finally:
        p.terminate()
        p.wait(10)
    print("PASS console access test")
    return 0


if __name__ == "__main__":
    try:
        sys.exit(main())
    except AssertionError as e:
        print(f"FAIL: {e}", file=sys.stderr)
        sys.exit(1)
