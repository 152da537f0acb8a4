"""A minimal RFC 6455 WebSocket client (and an HTTP GET) for the console's tests and benchmark (the Python of
Debian 12 has no WebSocket package; this is what a browser does, without the browser)."""
import base64
import json
import os
import socket
import struct
import time
import urllib.error
import urllib.request


def http_status(url, context=None, timeout=5):
    """(status, headers, body) of a GET; HTTP errors are answers too. context: an SSLContext."""
    try:
        with urllib.request.urlopen(url, timeout=timeout, context=context) as r:
            return r.status, dict(r.headers), r.read()
    except urllib.error.HTTPError as e:
        return e.code, dict(e.headers), e.read()


class WebSocket:
    """A minimal RFC 6455 client: enough to speak to the console like a browser does."""

    def __init__(self, host, port, path, origin=None, tls=None):
        """tls: an ssl.SSLContext to speak wss:// (TLS first, then the same upgrade)."""
        self.sock = socket.create_connection((host, port), timeout=10)
        if tls is not None:
            self.sock = tls.wrap_socket(self.sock, server_hostname=host)
        key = base64.b64encode(os.urandom(16)).decode()
        self.sock.sendall((f"GET {path} HTTP/1.1\r\nHost: {host}:{port}\r\nUpgrade: websocket\r\n"
                           f"Connection: Upgrade\r\nSec-WebSocket-Key: {key}\r\n"
                           "Sec-WebSocket-Version: 13\r\n"
                           + (f"Origin: {origin}\r\n" if origin else "") + "\r\n").encode())
        head = b""
        while b"\r\n\r\n" not in head:
            chunk = self.sock.recv(4096)
            if not chunk:
                break
            head += chunk
        self.status = int(head.split(b" ", 2)[1]) if head else 0
        self.buf = head.split(b"\r\n\r\n", 1)[1] if b"\r\n\r\n" in head else b""

    def send(self, payload, opcode=1):
        data = payload.encode() if isinstance(payload, str) else payload
        mask = os.urandom(4)
        n = len(data)
        header = bytes([0x80 | opcode])
        if n < 126:
            header += bytes([0x80 | n])
        elif n < 65536:
            header += bytes([0x80 | 126]) + struct.pack(">H", n)
        else:
            header += bytes([0x80 | 127]) + struct.pack(">Q", n)
        self.sock.sendall(header + mask + bytes(b ^ mask[i % 4] for i, b in enumerate(data)))

    def _read(self, n):
        while len(self.buf) < n:
            chunk = self.sock.recv(65536)
            if not chunk:
                raise ConnectionError("closed")
            self.buf += chunk
        out, self.buf = self.buf[:n], self.buf[n:]
        return out

    def recv(self):
        """The next complete message as (opcode, bytes)."""
        message, opcode = b"", None
        while True:
            b0, b1 = self._read(2)
            n = b1 & 0x7F
            if n == 126:
                n = struct.unpack(">H", self._read(2))[0]
            elif n == 127:
                n = struct.unpack(">Q", self._read(8))[0]
            data = self._read(n)
            if opcode is None:
                opcode = b0 & 0x0F
            message += data
            if b0 & 0x80:
                return opcode, message

    def recv_json(self, want_type, timeout=10):
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline:
            opcode, data = self.recv()
            if opcode == 1:
                m = json.loads(data)
                if m.get("type") == want_type:
                    return m
        raise AssertionError(f"no {want_type} message")
