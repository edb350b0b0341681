#!/usr/bin/env python3
"""Draws samples/sprites/jelly.png, meko's sample sprite: a red jelly bear's head (two ears, eyes, a
smile, a glossy highlight and a darker rim), anti-aliased with 4 x 4 samples per pixel on a
transparent background. Standard library only: the PNG is written with zlib.
Run: python3 samples/sprites/make_jelly_sprite.py (writes next to this script)."""
import math
import pathlib
import struct
import zlib

W, H, SS = 240, 200, 4


def ellipse(x, y, cx, cy, rx, ry):
    return ((x - cx) / rx) ** 2 + ((y - cy) / ry) ** 2


def colour(x, y):
    """The straight RGBA colour of point (x, y) in pixels (y down), or None outside the jelly."""
    head = ellipse(x, y, 120, 118, 96, 74)
    ears = min(ellipse(x, y, 52, 52, 30, 30), ellipse(x, y, 188, 52, 30, 30))
    if head > 1.0 and ears > 1.0:
        return None
    rim = min(head, ears)
    # Body colour: red, lighter towards the upper left, darker at the rim.
    light = 0.75 + 0.25 * max(0.0, 1.0 - math.hypot(x - 90, y - 80) / 150.0)
    r, g, b = 215 * light, 40 * light, 55 * light
    if rim > 0.82:
        r, g, b = 150, 20, 35
    if ellipse(x, y, 82, 82, 26, 11) <= 1.0:  # gloss
        r, g, b = 255, 200, 205
    for ex in (88, 152):  # eyes with a light spot
        if ellipse(x, y, ex, 112, 11, 14) <= 1.0:
            r, g, b = (250, 250, 250) if ellipse(x, y, ex - 4, 107, 4, 4) <= 1.0 else (35, 20, 25)
    # The smile: a thick arc below the eyes.
    d = math.hypot(x - 120, y - 128)
    if abs(d - 32) < 3.5 and y > 140:
        r, g, b = 90, 10, 20
    if ellipse(x, y, 120, 134, 9, 6) <= 1.0:  # nose
        r, g, b = 90, 10, 20
    return (r, g, b, 255)


def pixel(px, py):
    """The pixel's colour averaged over SS x SS samples (premultiplied while averaging)."""
    acc = [0.0, 0.0, 0.0, 0.0]
    for sy in range(SS):
        for sx in range(SS):
            c = colour(px + (sx + 0.5) / SS, py + (sy + 0.5) / SS)
            if c:
                a = c[3] / 255.0
                acc = [acc[0] + c[0] * a, acc[1] + c[1] * a, acc[2] + c[2] * a, acc[3] + a]
    n = SS * SS
    a = acc[3] / n
    if a == 0.0:
        return (0, 0, 0, 0)
    return tuple(round(v / n / a) for v in acc[:3]) + (round(a * 255),)


def png(width, height, rows):
    def chunk(kind, data):
        return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data))

    raw = b"".join(b"\0" + bytes(v for p in row for v in p) for row in rows)
    header = struct.pack(">IIBBBBB", width, height, 8, 6, 0, 0, 0)
    return b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", header) + chunk(b"IDAT", zlib.compress(raw, 9)) + chunk(b"IEND", b"")


rows = [[pixel(x, y) for x in range(W)] for y in range(H)]
out = pathlib.Path(__file__).with_name("jelly.png")
out.write_bytes(png(W, H, rows))
print(f"{out.name}: {W} x {H}")
