#!/usr/bin/env python3
"""Draws docs/images/slime-sprite.png, the sprite of docs/authoring.md: a green slime with a drip on
its head and two see-through eyes (holes), anti-aliased (4 x 4 samples per pixel) on a transparent
background. Standard library only: the PNG is written with zlib."""
import math
import struct
import sys
import zlib

W, H, SS = 320, 256, 4


def inside(x, y):
    """Whether point (x, y) in pixels (y down) is slime, and its colour."""
    # Body: a superellipse, flattened at the bottom where it sits.
    cx, cy, rx, ry = 160.0, 160.0, 130.0, 86.0
    u, v = (x - cx) / rx, (y - cy) / ry
    body = abs(u) ** 2.6 + abs(v) ** (2.0 if v < 0 else 6.0) <= 1.0
    # The drip on its head: a tear drop leaning right.
    tx, ty = x - 190.0, y - 62.0
    drip = (tx / 26.0) ** 2 + (ty / 38.0) ** 2 <= 1.0 or (ty < 0 and abs(tx + 0.35 * ty) < 12.0 + 0.25 * ty and ty > -58)
    if not (body or drip):
        return None
    # Eyes: holes.
    for ex in (120.0, 196.0):
        if (x - ex) ** 2 / 15.0 ** 2 + (y - 140.0) ** 2 / 21.0 ** 2 <= 1.0:
            return None
    shade = max(0.0, min(1.0, 0.5 + 0.5 * ((x - 110.0) ** 2 + (y - 100.0) ** 2) ** 0.5 / 170.0))
    highlight = (x - 95.0) ** 2 / 28.0 ** 2 + (y - 112.0) ** 2 / 12.0 ** 2 <= 1.0
    if highlight:
        return (215, 250, 200)
    return (int(90 - 50 * shade), int(210 - 70 * shade), int(80 - 40 * shade))


def main(path):
    rows = []
    for py in range(H):
        row = bytearray([0])  # filter: none
        for px in range(W):
            r = g = b = a = 0
            for sy in range(SS):
                for sx in range(SS):
                    c = inside(px + (sx + 0.5) / SS, py + (sy + 0.5) / SS)
                    if c:
                        r, g, b, a = r + c[0], g + c[1], b + c[2], a + 1
            if a:
                row += bytes((r // a, g // a, b // a, round(255 * a / SS ** 2)))
            else:
                row += bytes(4)
        rows.append(bytes(row))

    def chunk(kind, data):
        return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF)

    png = b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", W, H, 8, 6, 0, 0, 0))
    png += chunk(b"IDAT", zlib.compress(b"".join(rows), 9)) + chunk(b"IEND", b"")
    with open(path, "wb") as f:
        f.write(png)


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "slime-sprite.png")
