#!/usr/bin/env python3
"""Writes square.meko and square-textured.meko from the byte layout in docs/formats.md,
independently of the C++ encoder.

The golden test checks that meko's encoder produces these exact bytes, so this script is the
second implementation that keeps the documented layout and the code in agreement.
Run: python3 tests/data/assets/make_square_golden.py (writes next to this script).
square-1.2.meko is the square as version 1.2 wrote it, kept to show that older files still load.
"""
import pathlib
import struct
import zlib

MAGIC = b"\x89MEKO\r\n\x1a"
h = 0.5
positions = [(-h, -h), (h, -h), (h, h), (-h, h)]
masses = [0.25] * 4
# (i, j, kind, rest_length, stiffness, damping, stretch_stiffness, stretch_damping); kinds: 0 hull, 1 internal
springs = [(k, (k + 1) % 4, 0, 1.0, 120.0, 1.5, 480.0, 3.0) for k in range(4)]
springs.append((0, 2, 1, 2.0 ** 0.5, 60.0, 0.75, 240.0, 1.5))
hull = [0, 1, 2, 3]
triangles = [(0, 1, 2), (0, 2, 3)]
name, generator, parameters = b"square", b"greedy", b'{"max_edge":1.0,"resample":false}'
# FNV-1a 64 of the hull source the square was baked from.
HULL_SOURCE = b'{"format": "meko-hull", "version": 1, "name": "square", "hull": [[-0.5, -0.5], [0.5, -0.5], [0.5, 0.5], [-0.5, 0.5]]}'


def fnv1a64(data):
    h = 0xCBF29CE484222325
    for c in data:
        h = ((h ^ c) * 0x100000001B3) & 0xFFFFFFFFFFFFFFFF
    return h


source_hash = fnv1a64(HULL_SOURCE)
features = 1  # stretch_limit


def text_section():
    return b"".join(struct.pack("<I", len(s)) + s for s in (name, generator, parameters))


info = struct.pack("<QII", source_hash, features, 0)
metrics = struct.pack("<6Ii4x10d", 4, 0, 4, 1, 0, 2, 0, 45.0, 90.0, 45.0, 90.0, 45.0, 0.5 ** 0.5, 0.05, 0.125, 960.0, 12.0)
particles = b"".join(struct.pack("<3d", x, y, m) for (x, y), m in zip(positions, masses))
spring_records = b"".join(struct.pack("<IIB7x5d", i, j, kind, *reals) for i, j, kind, *reals in springs)
hull_records = b"".join(struct.pack("<I", k) for k in hull)
triangle_records = b"".join(struct.pack("<3I", *t) for t in triangles)
model = struct.pack("<4d", 150.0, 0.5, 0.25, 0.0)  # pressure, shape_stiffness, shape_linear, reserved

# The textured square: its picture, 64 x 32 pixels, each corner at the matching corner of it.
texture_image = b"square.png"
texture = struct.pack("<IIddI", 64, 32, 1 / 64, 0.015625, len(texture_image)) + texture_image
texture_coords = b"".join(struct.pack("<2d", u, v) for u, v in [(0, 1), (1, 1), (1, 0), (0, 0)])

# (tag, record size, count, payload), in file order
sections = [
    (b"TEXT", 1, len(text_section()), text_section()),
    (b"INFO", 16, 1, info),
    (b"QUAL", 112, 1, metrics),
    (b"PART", 24, len(positions), particles),
    (b"SPRG", 56, len(springs), spring_records),
    (b"HULL", 4, len(hull), hull_records),
    (b"TRIS", 12, len(triangles), triangle_records),
    (b"BODY", 32, 1, model),
]
texture_sections = [(b"TXTR", 1, len(texture), texture), (b"TXUV", 16, 4, texture_coords)]


def pad8(n):
    return (n + 7) // 8 * 8


def image_of(sections):
    table_end = 32 + 24 * len(sections)
    offset = table_end
    table, data = b"", b""
    for tag, record_bytes, count, payload in sections:
        offset = pad8(offset)
        data += b"\0" * (offset - table_end - len(data))
        table += tag + struct.pack("<IQQ", record_bytes, count, offset)
        data += payload
        offset += len(payload)
    data += b"\0" * (pad8(offset) - offset)
    file_size = table_end + len(data)
    after_crc = struct.pack("<QII", file_size, len(sections), 0) + table + data
    header = MAGIC + struct.pack("<HHI", 1, 3, zlib.crc32(after_crc))
    image = header + after_crc
    assert len(image) == file_size
    return image


for name, parts in (("square.meko", sections), ("square-textured.meko", sections + texture_sections)):
    image = image_of(parts)
    pathlib.Path(__file__).with_name(name).write_bytes(image)
    print(f"{name}: {len(image)} bytes, crc32 {zlib.crc32(image[16:]):08x}")
