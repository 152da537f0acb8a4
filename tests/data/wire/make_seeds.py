#!/usr/bin/env python3
"""Writes the seed corpora of the wire fuzz targets (tests/fuzz/wire). Re-run after a wire format change:
   python3 tests/data/wire/make_seeds.py"""
import os
import struct

HERE = os.path.dirname(os.path.abspath(__file__))


def varint(v):
    out = b""
    while True:
        b = v & 0x7F
        v >>= 7
        if v:
            out += bytes([b | 0x80])
        else:
            return out + bytes([b])


def key(field, wire):
    return varint(field << 3 | wire)


def dbl(field, v):
    return key(field, 1) + struct.pack("<d", v)


def flt(field, v):
    return key(field, 5) + struct.pack("<f", v)


def uint(field, v):
    return key(field, 0) + varint(v)


def sub(field, payload):
    return key(field, 2) + varint(len(payload)) + payload


def packet(magic, kind, payload, version=1):
    return magic + bytes([version, kind, 0, 0]) + struct.pack("<I", len(payload)) + payload


def crc16(data, crc=0xFFFF):
    for b in data:
        crc ^= b << 8
        for _ in range(8):
            crc = ((crc << 1) ^ 0x1021) & 0xFFFF if crc & 0x8000 else (crc << 1) & 0xFFFF
    return crc


def frame(payload):
    body = struct.pack("<H", len(payload)) + payload
    return b"\xA5\x5A" + body + struct.pack("<H", crc16(body))


def obj(i, x, y, h, c):
    return sub(3, uint(1, i) + dbl(2, x) + dbl(3, y) + dbl(4, h) + flt(5, c))


def write(target, name, data):
    path = os.path.join(HERE, "fuzz", target, name)
    with open(path, "wb") as f:
        f.write(data)


vision = uint(1, 42) + uint(2, 1_700_000_000_000_000) + obj(1, 1.0, 2.0, 0.5, 0.9) + obj(10, -1.5, 0.25, 3.0, 1.0)
write("vision_decode", "two_objects", packet(b"EAVI", 1, vision))
write("vision_decode", "empty_frame", packet(b"EAVI", 1, b""))
write("vision_decode", "wrong_version", packet(b"EAVI", 1, vision, version=2))
write("vision_decode", "truncated", packet(b"EAVI", 1, vision)[:20])

command = (uint(1, 7) + uint(2, 123) + sub(3, dbl(1, 0.2) + dbl(2, -0.1) + dbl(3, 0.5))
           + sub(5, dbl(1, 0.1)) + uint(6, 2) + sub(7, dbl(1, 2.0) + dbl(2, 0.5)))
target = uint(1, 8) + sub(4, dbl(1, 1.0) + dbl(2, 2.0) + dbl(3, 0.3)) + uint(8, 1)
status = (uint(1, 3) + uint(2, 99) + uint(3, 1) + flt(4, 0.8) + sub(5, dbl(1, 0.5) + dbl(3, 1.0))
          + uint(7, 4) + uint(8, 2) + sub(9, b"wheel slip") + uint(10, 7))
write("robot_link", "command", frame(packet(b"EARB", 2, command)))
write("robot_link", "target_stop", frame(packet(b"EARB", 2, target)))
write("robot_link", "status", frame(packet(b"EARB", 3, status)))
write("robot_link", "garbage_between", b"noise\xA5" + frame(packet(b"EARB", 3, status)) + b"\xA5\x5A\xff"
      + frame(packet(b"EARB", 2, command)))
bad = bytearray(frame(packet(b"EARB", 2, command)))
bad[8] ^= 1
write("robot_link", "crc_error", bytes(bad) + frame(packet(b"EARB", 3, status)))
