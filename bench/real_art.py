#!/usr/bin/env python3
"""Real art through `meko import`: outcomes and silhouette match on files nobody here drew.

    scripts/install-deps --with art                       # openclipart-svg, rsvg-convert
    python3 bench/real_art.py --meko build/release/bin/meko \\
        --list bench/real-art/openclipart.txt --root /usr/share/openclipart/svg \\
        --out bench/results/real-art-openclipart.json

    python3 bench/real_art.py --make-list 500 --seed 1 --root /usr/share/openclipart/svg \\
        --list bench/real-art/openclipart.txt             # draws the committed sample once

For each file of the list: `meko import FILE --scale 1` (the hull stays in the file's own units)
with a time limit, and its outcome: imported, refused (the one line meko printed), crash (a
signal) or timeout. For an imported SVG file, the hull is compared with a reference rendering by
rsvg-convert at `--pixels` across: intersection over union with the silhouette of its largest
region of alpha >= 0.5 (holes filled, as a hull has none).
Standard library only, so that any python3 runs it.
"""

import argparse
import collections
import json
import os
import random
import struct
import subprocess
import sys
import tempfile
import zlib


def make_list(root, count, seed, path):
    files = sorted(
        os.path.relpath(os.path.join(d, f), root)
        for d, _, names in os.walk(root)
        for f in names
        if f.lower().endswith(".svg")
    )
    chosen = sorted(random.Random(seed).sample(files, min(count, len(files))))
    os.makedirs(os.path.dirname(path) or ".", exist_ok=True)
    with open(path, "w") as out:
        out.write("# %d of the %d SVG files under %s, random.Random(%d).sample\n" % (len(chosen), len(files), root, seed))
        out.writelines(name + "\n" for name in chosen)


def read_list(path):
    with open(path) as f:
        return [line.strip() for line in f if line.strip() and not line.startswith("#")]


def read_png_alpha(path):
    """The alpha channel of an 8-bit RGBA, non-interlaced PNG (what rsvg-convert writes)."""
    with open(path, "rb") as f:
        data = f.read()
    pos, idat, width, height = 8, b"", 0, 0
    while pos < len(data):
        length, kind = struct.unpack(">I4s", data[pos : pos + 8])
        body = data[pos + 8 : pos + 8 + length]
        if kind == b"IHDR":
            width, height, depth, colour = struct.unpack(">IIBB", body[:10])
            if depth != 8 or colour != 6:
                raise ValueError("not 8-bit RGBA")
        elif kind == b"IDAT":
            idat += body
        pos += 12 + length
    raw, stride, rows, previous = zlib.decompress(idat), width * 4, [], bytearray(width * 4)
    for y in range(height):
        start = y * (stride + 1)
        kind, line = raw[start], bytearray(raw[start + 1 : start + 1 + stride])
        for i in range(stride):
            a = line[i - 4] if i >= 4 else 0
            b = previous[i]
            c = previous[i - 4] if i >= 4 else 0
            if kind == 1:
                line[i] = (line[i] + a) & 255
            elif kind == 2:
                line[i] = (line[i] + b) & 255
            elif kind == 3:
                line[i] = (line[i] + (a + b) // 2) & 255
            elif kind == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[i] = (line[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        rows.append(bytes(line[3::4]))
        previous = line
    return width, height, rows


def regions(mask):
    """The 4-connected regions of a set of pixels, largest first."""
    seen, found = set(), []
    for start in mask:
        if start in seen:
            continue
        region, stack = set(), [start]
        seen.add(start)
        while stack:
            x, y = stack.pop()
            region.add((x, y))
            for n in ((x + 1, y), (x - 1, y), (x, y + 1), (x, y - 1)):
                if n in mask and n not in seen:
                    seen.add(n)
                    stack.append(n)
        found.append(region)
    return sorted(found, key=len, reverse=True)


def filled(region, width, height):
    """A region with its holes filled: every pixel not reachable from outside through others."""
    outside, stack = set(), [(-1, -1)]
    while stack:
        x, y = stack.pop()
        for n in ((x + 1, y), (x - 1, y), (x, y + 1), (x, y - 1)):
            nx, ny = n
            if -1 <= nx <= width and -1 <= ny <= height and n not in region and n not in outside:
                outside.add(n)
                stack.append(n)
    return {(x, y) for y in range(height) for x in range(width) if (x, y) not in outside}


def silhouette(mask, width, height, candidates=5):
    """The filled region of the largest filled area among the largest regions: what a hull is
    (the outer outline of one region, its holes dropped)."""
    best = set()
    for region in regions(mask)[:candidates]:
        whole = filled(region, width, height)
        if len(whole) > len(best):
            best = whole
    return best


def polygon_pixels(points, zoom, width, height):
    """Pixel centres inside a polygon given in SVG units with y up (even-odd scanlines)."""
    inside = set()
    poly = [(x * zoom, -y * zoom) for x, y in points]
    for row in range(height):
        cy = row + 0.5
        xs = []
        for (x0, y0), (x1, y1) in zip(poly, poly[1:] + poly[:1]):
            if (y0 > cy) != (y1 > cy):
                xs.append(x0 + (cy - y0) * (x1 - x0) / (y1 - y0))
        xs.sort()
        for a, b in zip(xs[0::2], xs[1::2]):
            for col in range(max(0, int(a + 0.5)), min(width, int(b + 0.5))):
                inside.add((col, row))
    return inside


def silhouette_iou(svg, hull_points, pixels, work):
    """IoU of the hull with the largest region of rsvg-convert's rendering, `pixels` across."""
    probe = os.path.join(work, "probe.png")
    subprocess.run(["rsvg-convert", "-o", probe, svg], check=True, capture_output=True, timeout=30)
    w, h, _ = read_png_alpha(probe)
    zoom = pixels / max(w, h)
    reference = os.path.join(work, "reference.png")
    subprocess.run(["rsvg-convert", "-z", str(zoom), "-o", reference, svg], check=True, capture_output=True, timeout=30)
    width, height, rows = read_png_alpha(reference)
    mask = {(x, y) for y, row in enumerate(rows) for x, a in enumerate(row) if a >= 128}
    region = silhouette(mask, width, height)
    hull = polygon_pixels(hull_points, zoom, width, height)
    union = len(region | hull)
    return len(region & hull) / union if union else 0.0


def import_one(meko, path, timeout, work):
    out = os.path.join(work, "out.hull.json")
    if os.path.exists(out):
        os.remove(out)
    try:
        run = subprocess.run([meko, "import", path, "--scale", "1", "-o", out], capture_output=True, text=True,
                             timeout=timeout)
    except subprocess.TimeoutExpired:
        return {"outcome": "timeout"}
    if run.returncode < 0:
        return {"outcome": "crash", "signal": -run.returncode}
    if run.returncode != 0:
        lines = run.stderr.strip().splitlines()
        return {"outcome": "refused", "reason": lines[-1] if lines else "", "lines": len(lines)}
    with open(out) as f:
        hull = json.load(f)["hull"]
    return {"outcome": "imported", "vertices": len(hull), "hull": hull}


def reason_kind(reason, path):
    """A refusal's reason without the file name and numbers, to count alike reasons together."""
    text = reason.replace(path, "FILE")
    return "".join("N" if c.isdigit() else c for c in text)[:120]


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--meko", default="build/release/bin/meko")
    parser.add_argument("--list", required=True, help="files to run, relative to --root, one a line")
    parser.add_argument("--root", required=True)
    parser.add_argument("--out", help="JSON results (default: print only)")
    parser.add_argument("--timeout", type=float, default=10.0, help="seconds per import")
    parser.add_argument("--pixels", type=int, default=256, help="reference rendering's longer side")
    parser.add_argument("--make-list", type=int, metavar="N", help="draw N files into --list and stop")
    parser.add_argument("--seed", type=int, default=1)
    args = parser.parse_args()
    if args.make_list:
        make_list(args.root, args.make_list, args.seed, args.list)
        return 0
    names = read_list(args.list)
    records = []
    with tempfile.TemporaryDirectory() as work:
        for name in names:
            path = os.path.join(args.root, name)
            record = import_one(args.meko, path, args.timeout, work)
            record["file"] = name
            if record["outcome"] == "imported" and path.lower().endswith(".svg"):
                try:
                    record["iou"] = round(silhouette_iou(path, record["hull"], args.pixels, work), 4)
                except (subprocess.SubprocessError, ValueError, OSError) as e:
                    record["iou_error"] = str(e)[:200]
            record.pop("hull", None)
            if record["outcome"] == "refused":
                record["kind"] = reason_kind(record["reason"], path)
            records.append(record)
            print("%-9s %s %s" % (record["outcome"], name, record.get("iou", record.get("reason", ""))), flush=True)
    summarise(records, args)
    if args.out:
        with open(args.out, "w") as out:
            json.dump({"list": args.list, "root": args.root, "meko": args.meko, "files": records}, out, indent=1)
            out.write("\n")
    return 0


def summarise(records, args):
    outcomes = collections.Counter(r["outcome"] for r in records)
    total = len(records)
    print("\n| outcome | files | share |\n|---|---|---|")
    for outcome in ("imported", "refused", "crash", "timeout"):
        print("| %s | %d | %.1f%% |" % (outcome, outcomes[outcome], 100.0 * outcomes[outcome] / max(total, 1)))
    ious = sorted(r["iou"] for r in records if "iou" in r)
    if ious:
        for bound in (0.97, 0.95, 0.9):
            share = 100.0 * sum(i >= bound for i in ious) / len(ious)
            print("IoU >= %.2f: %.1f%% of %d compared" % (bound, share, len(ious)))
    kinds = collections.Counter(r["kind"] for r in records if "kind" in r)
    for kind, count in kinds.most_common(8):
        print("  %3d  %s" % (count, kind))


if __name__ == "__main__":
    sys.exit(main())
