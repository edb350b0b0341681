#!/usr/bin/env python3
"""Real art through `meko import`: outcomes, silhouette match and a drop test on files nobody here drew.

    scripts/install-deps --with art       # openclipart-svg, frozen-bubble-data, rsvg-convert, gdk-pixbuf
    python3 bench/real_art.py --meko build/release/bin/meko \\
        --list bench/real-art/openclipart.txt --root /usr/share/openclipart/svg \\
        --out bench/results/real-art-openclipart.json
    python3 bench/real_art.py --meko build/release/bin/meko \\
        --list bench/real-art/frozen-bubble.txt --root /usr/share/games/frozen-bubble/gfx \\
        --out bench/results/real-art-frozen-bubble.json

    python3 bench/real_art.py --make-list 500 --seed 1 --root /usr/share/openclipart/svg \\
        --list bench/real-art/openclipart.txt             # draws the committed SVG sample once
    python3 bench/real_art.py --make-sprite-list --root /usr/share/games/frozen-bubble/gfx \\
        --list bench/real-art/frozen-bubble.txt           # chooses the committed sprite list once

For each file of the list: `meko import FILE --verbose` (default options: the tolerance, the scale
and the material are meko's own) with a time limit, and its outcome: imported, refused (the one line
meko printed), crash (a signal) or timeout. An imported hull is compared with an oracle, as
intersection over union (IoU) of pixels:

- SVG: rsvg-convert's rendering of the file on the pixel grid meko traced (the grid `--verbose`
  prints: pixel size and top-left corner; meko chooses it from its tolerance, finer for hairlines),
  alpha >= 0.5;
- raster: the image's own alpha channel, alpha >= 0.5 (decoded by gdk-pixbuf, not meko's stb).

The oracle's silhouette is its largest 4-connected region with holes filled (a hull has none);
regions whose filled areas are within 1% of the largest count as equal, and of those the topmost
(top row within one pixel of the highest), then the leftmost is taken: the rule meko documents.
The hull is drawn on the same pixels (a pixel is inside when its centre is).

Then, per imported hull and per mesh algorithm (`--drop-algorithms`): `meko bake` to the text form,
a scene with a floor 5 cm under the body's lowest particle, `meko simulate` for `--drop-seconds`
(2 s), and the hull area at the end (from the state's particles and the asset's hull loop)
relative to the rest area, with the substeps per frame the run took (state `substeps`).
Standard library only, so that any python3 runs it.
"""

import argparse
import collections
import json
import os
import random
import re
import shutil
import statistics
import struct
import subprocess
import sys
import tempfile
import zlib

ALGORITHMS = ("greedy", "cdt", "cdt-hull", "refined", "all-pairs")
EQUAL_AREA_SHARE = 0.01  # meko::import::equal_area_share


# ---------------------------------------------------------------- lists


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


# Folders and names of frozen-bubble's gfx that are not character or object sprites: backgrounds,
# fonts (sprite sheets), menus, flags, panels, the game's text and network indicators, and effects
# (stick_effect: the faint glow rings drawn when a bubble sticks, thin rings of 1-pixel pieces).
SPRITE_SKIP = re.compile(r"(^|/)(back_|backgrnd|.*background|font|intro/|menu/|flags/|hiscore|file_list|key_shortcuts|"
                         r"level_editor|loading|.*_panel|void_|list_arrow|pause|netspot|hurry|attack|net_lose|"
                         r"left-rp|dot_|.*stick_effect)", re.I)


def make_sprite_list(root, path, every):
    """Character and object sprites of a game: PNG files with transparency, not backgrounds, fonts,
    panels or menus; of an animation (name-NNNN.png) every `every`-th frame."""
    chosen, considered = [], 0
    for d, _, names in sorted(os.walk(root)):
        for f in sorted(names):
            rel = os.path.relpath(os.path.join(d, f), root)
            if not f.lower().endswith(".png") or SPRITE_SKIP.search(rel):
                continue
            considered += 1
            frame = re.search(r"(\d+)\.png$", f)
            if frame and "/" in rel and int(frame.group(1)) % every != 0:
                continue
            try:
                width, height, alpha = read_alpha(os.path.join(d, f))
            except (ValueError, OSError):
                continue
            values = set(alpha)
            if 0 not in values and min(values) == 255:
                continue  # opaque: a picture, not a sprite
            if max(values) < 128:
                continue  # a faint effect (a glow): nothing at alpha >= 0.5
            if width * height < 64 or max(width, height) > 512:
                continue
            chosen.append(rel)
    with open(path, "w") as out:
        out.write("# %d PNG sprites (characters, balls, objects) of the %d PNG files under %s that are not backgrounds, fonts, panels, "
                  "menus, flags or effects: with transparency and some pixel at alpha >= 0.5, 64 px^2 to 512 px across, every %d-th animation frame; "
                  "bench/real_art.py --make-sprite-list\n" % (len(chosen), considered, root, every))
        out.writelines(name + "\n" for name in chosen)


def read_list(path):
    with open(path) as f:
        return [line.strip() for line in f if line.strip() and not line.startswith("#")]


# ---------------------------------------------------------------- PNG


def read_alpha(path):
    """(width, height, alpha bytes row-major) of a PNG file: palette, grey, grey+alpha, RGB, RGBA,
    1 to 16 bits, interlaced or not, tRNS; decoded by gdk-pixbuf (gdk-pixbuf-pixdata)."""
    with tempfile.TemporaryDirectory() as folder:
        raw = os.path.join(folder, "image.pixdata")
        done = subprocess.run(["gdk-pixbuf-pixdata", path, raw], capture_output=True, timeout=60)
        if done.returncode != 0 or not os.path.exists(raw):
            raise ValueError("gdk-pixbuf-pixdata: " + done.stderr.decode(errors="replace").strip()[:200])
        with open(raw, "rb") as f:
            data = f.read()
    magic, _, kind, stride, width, height = struct.unpack(">4sIIIII", data[:24])
    if magic != b"GdkP" or kind & 0xFF000000 != 0x01000000 or kind & 0xFF0000 != 0x010000:
        raise ValueError("unexpected pixdata (type 0x%x)" % kind)
    channels = kind & 0xFF
    pixels = data[24:]
    if channels == 1:  # RGB, no alpha
        return width, height, bytes([255]) * (width * height)
    alpha = bytearray()
    for y in range(height):
        alpha += pixels[y * stride : y * stride + 4 * width][3::4]
    return width, height, bytes(alpha)


# ---------------------------------------------------------------- regions on runs


THRESHOLD = bytes(1 if a >= 128 else 0 for a in range(256))  # alpha >= 0.5 of 255


def row_runs(alpha, width, height):
    """Per row, the [start, end) runs of pixels with alpha >= 0.5."""
    mask = alpha.translate(THRESHOLD)
    runs = []
    for y in range(height):
        line = mask[y * width : (y + 1) * width]
        runs.append([(m.start(), m.end()) for m in re.finditer(b"\x01+", line)])
    return runs


def components(runs):
    """4-connected components of row runs: lists of (y, start, end)."""
    parent = {}

    def find(a):
        while parent[a] != a:
            parent[a] = parent[parent[a]]
            a = parent[a]
        return a

    for y, row in enumerate(runs):
        for i in range(len(row)):
            parent[(y, i)] = (y, i)
        if y == 0:
            continue
        above, j = runs[y - 1], 0
        for i, (s, e) in enumerate(row):
            while j < len(above) and above[j][1] <= s:
                j += 1
            k = j
            while k < len(above) and above[k][0] < e:
                ra, rb = find((y, i)), find((y - 1, k))
                if ra != rb:
                    parent[ra] = rb
                k += 1
    groups = collections.defaultdict(list)
    for y, row in enumerate(runs):
        for i, (s, e) in enumerate(row):
            groups[find((y, i))].append((y, s, e))
    return list(groups.values())


def filled(component):
    """The component with its holes filled: per row, sorted [start, end) intervals."""
    rows = collections.defaultdict(list)
    for y, s, e in component:
        rows[y].append((s, e))
    y0, y1 = min(rows), max(rows)
    x0 = min(s for y, s, e in component) - 1
    x1 = max(e for y, s, e in component) + 1
    # The gaps of each row (padded by one on every side) and which of them the outside reaches.
    gaps = {}
    for y in range(y0 - 1, y1 + 2):
        row, at, mine = sorted(rows.get(y, [])), x0, []
        for s, e in row:
            if s > at:
                mine.append((at, s))
            at = e
        if at < x1:
            mine.append((at, x1))
        gaps[y] = mine
    outside = {(y0 - 1, 0)}
    stack = [(y0 - 1, 0)]
    # Gaps touching the left or right padding column reach the outside.
    for y in range(y0 - 1, y1 + 2):
        for i, (s, e) in enumerate(gaps[y]):
            if (s == x0 or e == x1) and (y, i) not in outside:
                outside.add((y, i))
                stack.append((y, i))
    while stack:
        y, i = stack.pop()
        s, e = gaps[y][i]
        for ny in (y - 1, y + 1):
            for k, (ns, ne) in enumerate(gaps.get(ny, [])):
                if ns < e and s < ne and (ny, k) not in outside:
                    outside.add((ny, k))
                    stack.append((ny, k))
    result = {}
    for y in range(y0, y1 + 1):
        out = [gaps[y][i] for i in range(len(gaps[y])) if (y, i) in outside]
        inside, at = [], x0
        for s, e in out:
            if s > at:
                inside.append((at, s))
            at = e
        result[y] = inside
    return result


def area(intervals):
    return sum(e - s for row in intervals.values() for s, e in row)


def silhouette(alpha, width, height):
    """The chosen region's filled pixels ({row: intervals}), and how many regions there were."""
    found = components(row_runs(alpha, width, height))
    if not found:
        return {}, 0
    boxes = []
    for c in found:
        ys = [y for y, _, _ in c]
        xs0 = min(s for _, s, _ in c)
        xs1 = max(e for _, _, e in c)
        boxes.append(((max(ys) - min(ys) + 1) * (xs1 - xs0), min(ys), xs0, c))
    boxes.sort(key=lambda b: -b[0])
    best, candidates = 0, []
    for box_area, top, left, c in boxes:
        if box_area < (1.0 - EQUAL_AREA_SHARE) * best:
            break  # a filled region is no larger than its box
        f = filled(c)
        a = area(f)
        best = max(best, a)
        candidates.append((a, top, left, f))
    equal = [c for c in candidates if c[0] >= (1.0 - EQUAL_AREA_SHARE) * best]
    highest = min(c[1] for c in equal)
    top_row = [c for c in equal if c[1] <= highest + 1]
    return min(top_row, key=lambda c: c[2])[3], len(found)


def polygon_rows(points, height, width):
    """Pixels whose centres are inside a polygon given in pixel coordinates (x right, y down),
    even-odd: {row: intervals}."""
    crossings = collections.defaultdict(list)
    n = len(points)
    for i in range(n):
        (x0, y0), (x1, y1) = points[i], points[(i + 1) % n]
        if y0 == y1:
            continue
        lo, hi = min(y0, y1), max(y0, y1)
        first = max(0, int(lo - 0.5) - 1)
        last = min(height - 1, int(hi + 0.5) + 1)
        for row in range(first, last + 1):
            cy = row + 0.5
            if (y0 > cy) != (y1 > cy):
                crossings[row].append(x0 + (cy - y0) * (x1 - x0) / (y1 - y0))
    rows = {}
    for row, xs in crossings.items():
        xs.sort()
        spans = []
        for a, b in zip(xs[0::2], xs[1::2]):
            s, e = max(0, int(a + 0.5)), min(width, int(b + 0.5))
            if e > s:
                spans.append((s, e))
        rows[row] = spans
    return rows


def overlap(a, b):
    total, i, j = 0, 0, 0
    while i < len(a) and j < len(b):
        total += max(0, min(a[i][1], b[j][1]) - max(a[i][0], b[j][0]))
        if a[i][1] < b[j][1]:
            i += 1
        else:
            j += 1
    return total


def iou(region, hull_rows):
    inter = sum(overlap(spans, hull_rows.get(row, [])) for row, spans in region.items())
    union = area(region) + area(hull_rows) - inter
    return inter / union if union else 0.0


GRID = re.compile(r"traced (\d+) x (\d+) pixels of (\S+) (?:SVG unit|pixel) from \((\S+), (\S+)\), "
                  r"tolerance (\S+) [a-zA-Z ]+, scale (\S+) m per")


def svg_iou(svg, hull_units, grid, work):
    """IoU of a hull (SVG units, y up) with rsvg-convert's rendering on meko's pixel grid."""
    columns, rows, pixel, gx, gy = grid
    reference = os.path.join(work, "reference.png")
    subprocess.run(["rsvg-convert", "-z", repr(1.0 / pixel), "--page-width", str(columns), "--page-height", str(rows),
                    "--left=%r" % (-gx / pixel), "--top=%r" % (-gy / pixel), "-o", reference, svg],
                   check=True, capture_output=True, timeout=60)
    width, height, alpha = read_alpha(reference)
    region, count = silhouette(alpha, width, height)
    hull = polygon_rows([((x - gx) / pixel, (-y - gy) / pixel) for x, y in hull_units], height, width)
    return iou(region, hull), count


def raster_iou(png, hull_pixels):
    """IoU of a hull (pixels, y up from the bottom) with the image's own alpha >= 0.5."""
    width, height, alpha = read_alpha(png)
    region, count = silhouette(alpha, width, height)
    hull = polygon_rows([(x, height - y) for x, y in hull_pixels], height, width)
    return iou(region, hull), count


# ---------------------------------------------------------------- meko runs


def run(cmd, timeout):
    """(outcome, completed process or None): ok, failed, crash or timeout."""
    try:
        done = subprocess.run(cmd, capture_output=True, text=True, timeout=timeout)
    except subprocess.TimeoutExpired:
        return "timeout", None
    if done.returncode < 0:
        return "crash", done
    return ("ok" if done.returncode == 0 else "failed"), done


def last_line(done):
    lines = done.stderr.strip().splitlines() if done else []
    return (lines[-1] if lines else "")[:300], len(lines)


def import_one(meko, path, timeout, work):
    out = os.path.join(work, "asset.hull.json")
    if os.path.exists(out):
        os.remove(out)
    outcome, done = run([meko, "import", path, "--verbose", "-o", out], timeout)
    if outcome == "timeout":
        return {"outcome": "timeout"}, None, None
    if outcome == "crash":
        return {"outcome": "crash", "signal": -done.returncode}, None, None
    if outcome == "failed":
        reason, lines = last_line(done)
        return {"outcome": "refused", "reason": reason, "lines": lines}, None, None
    with open(out) as f:
        hull = json.load(f)["hull"]
    record = {"outcome": "imported", "vertices": len(hull)}
    warnings = [l for l in done.stderr.splitlines() if ": warning: " in l]
    if warnings:
        record["warnings"] = [w.split(": warning: ", 1)[1].replace(path + ": ", "") for w in warnings]
    grid = GRID.search(done.stderr)
    if not grid:
        record["iou_error"] = "no --verbose grid line"
        return record, None, out
    c, r, p, gx, gy, tol, scale = grid.groups()
    record["grid"] = [int(c), int(r), float(p), float(gx), float(gy)]
    record["tolerance"] = float(tol)
    # The hull is in metres at meko's default scale (1 m across): back to input units.
    return record, [(x / float(scale), y / float(scale)) for x, y in hull], out


def shoelace(points):
    return 0.5 * sum(points[i][0] * points[(i + 1) % len(points)][1] - points[(i + 1) % len(points)][0] * points[i][1]
                     for i in range(len(points)))


def drop_one(meko, hull_file, algorithm, seconds, timeout, work):
    """Bake with one algorithm, drop onto a floor, the hull area kept."""
    folder = os.path.join(work, "bake-" + algorithm)
    shutil.rmtree(folder, ignore_errors=True)
    outcome, done = run([meko, "bake", hull_file, "-a", algorithm, "--format", "json", "-o", folder], timeout)
    if outcome != "ok" or not os.path.isdir(folder) or not any(f.endswith(".meko.json") for f in os.listdir(folder)):
        reason, _ = last_line(done)
        return {"outcome": "bake-" + (outcome if outcome != "ok" else "failed"), "reason": reason}
    asset_path = os.path.join(folder, next(f for f in os.listdir(folder) if f.endswith(".meko.json")))
    with open(asset_path) as f:
        asset = json.load(f)
    rest = [p["position"] if isinstance(p, dict) else p for p in asset["particles"]]
    loop = asset["hull"]
    rest_area = shoelace([rest[i] for i in loop])
    lowest = min(p[1] for p in rest)
    scene = {
        "format": "meko-scene", "version": 1, "gravity": [0.0, -9.81], "integrator": "symplectic-euler",
        "stepping": "fixed", "dt": 1.0 / 120.0, "substeps": "auto",
        "contact": {"restitution": 0.0, "friction": 0.5},
        "obstacles": [[[-20.0, 0.0], [20.0, 0.0]]],
        "bodies": [{"asset": os.path.basename(asset_path), "position": [0.0, 0.05 - lowest], "velocity": [0.0, 0.0]}],
    }
    scene_path = os.path.join(folder, "drop.scene.json")
    with open(scene_path, "w") as f:
        json.dump(scene, f)
    state_path = os.path.join(folder, "state.json")
    outcome, done = run([meko, "simulate", scene_path, "--seconds", repr(seconds), "--out", state_path], timeout)
    if outcome != "ok":
        reason, _ = last_line(done)
        return {"outcome": "simulate-" + outcome, "reason": reason}
    with open(state_path) as f:
        state = json.load(f)
    body = state["bodies"][0]
    particles = body["particles"]
    end_area = shoelace([particles[i] for i in loop])
    record = {"outcome": "dropped", "substeps": state["substeps"], "particles": len(rest),
              "area_kept": round(end_area / rest_area, 5) if rest_area else None}
    if not all(abs(c) < 1e30 for p in particles for c in p):
        record["outcome"] = "blew-up"
    warnings = [l for l in done.stderr.splitlines() if "warning" in l]
    if warnings:
        record["warning"] = warnings[0][:300]
    return record


# ---------------------------------------------------------------- main


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--meko", default="build/release/bin/meko")
    parser.add_argument("--list", required=True, help="files to run, relative to --root, one a line")
    parser.add_argument("--root", required=True)
    parser.add_argument("--out", help="JSON results (default: print only)")
    parser.add_argument("--timeout", type=float, default=10.0, help="seconds per import")
    parser.add_argument("--step-timeout", type=float, default=60.0, help="seconds per bake and per simulate")
    parser.add_argument("--limit", type=int, help="only the first N files of the list")
    parser.add_argument("--drop-algorithms", default=",".join(ALGORITHMS),
                        help="comma-separated mesh algorithms for the drop test, or none")
    parser.add_argument("--drop-limit", type=int, help="drop only the first N imported hulls")
    parser.add_argument("--drop-seconds", type=float, default=2.0)
    parser.add_argument("--make-list", type=int, metavar="N", help="draw N SVG files into --list and stop")
    parser.add_argument("--make-sprite-list", action="store_true", help="choose the sprites into --list and stop")
    parser.add_argument("--every", type=int, default=10, help="--make-sprite-list: every N-th animation frame")
    parser.add_argument("--seed", type=int, default=1)
    args = parser.parse_args()
    if args.make_list:
        make_list(args.root, args.make_list, args.seed, args.list)
        return 0
    if args.make_sprite_list:
        make_sprite_list(args.root, args.list, args.every)
        return 0
    algorithms = [] if args.drop_algorithms == "none" else args.drop_algorithms.split(",")
    for a in algorithms:
        if a not in ALGORITHMS:
            parser.error("--drop-algorithms: unknown algorithm %r (known: %s)" % (a, ", ".join(ALGORITHMS)))
    names = read_list(args.list)[: args.limit]
    records, dropped = [], 0
    with tempfile.TemporaryDirectory() as work:
        for name in names:
            path = os.path.join(args.root, name)
            record, hull, hull_file = import_one(args.meko, path, args.timeout, work)
            record = {"file": name, **record}
            if hull_file is not None and hull is not None:
                try:
                    if path.lower().endswith(".svg"):
                        record["iou"], record["regions"] = svg_iou(path, hull, record["grid"], work)
                    else:
                        record["iou"], record["regions"] = raster_iou(path, hull)
                    record["iou"] = round(record["iou"], 4)
                except (subprocess.SubprocessError, ValueError, OSError) as e:
                    record["iou_error"] = str(e)[:200]
                if algorithms and (args.drop_limit is None or dropped < args.drop_limit):
                    dropped += 1
                    record["drop"] = {a: drop_one(args.meko, hull_file, a, args.drop_seconds, args.step_timeout, work)
                                      for a in algorithms}
            if record["outcome"] == "refused":
                record["kind"] = reason_kind(record["reason"], path)
            records.append(record)
            print("%-9s %s %s" % (record["outcome"], name, record.get("iou", record.get("reason", ""))), flush=True)
    summarise(records, algorithms)
    if args.out:
        with open(args.out, "w") as out:
            json.dump({"list": args.list, "root": args.root, "meko": args.meko, "drop_algorithms": algorithms,
                       "drop_seconds": args.drop_seconds, "files": records}, out, indent=1)
            out.write("\n")
    return 0


def reason_kind(reason, path):
    """A refusal's reason without the file name and numbers, to count alike reasons together."""
    text = reason.replace(path, "FILE")
    return "".join("N" if c.isdigit() else c for c in text)[:120]


def summarise(records, algorithms):
    outcomes = collections.Counter(r["outcome"] for r in records)
    total = len(records)
    print("\n| outcome | files | share |\n|---|---|---|")
    for outcome in ("imported", "refused", "crash", "timeout"):
        print("| %s | %d | %.1f%% |" % (outcome, outcomes[outcome], 100.0 * outcomes[outcome] / max(total, 1)))
    ious = [r["iou"] for r in records if "iou" in r]
    imported = outcomes["imported"]
    if ious:
        print("\n| silhouette IoU | files | share of %d imported |\n|---|---|---|" % imported)
        bins = [(0.99, 1.01, ">= 0.99"), (0.97, 0.99, "0.97 - 0.99"), (0.95, 0.97, "0.95 - 0.97"),
                (0.9, 0.95, "0.90 - 0.95"), (0.5, 0.9, "0.50 - 0.90"), (-1, 0.5, "< 0.50")]
        for lo, hi, label in bins:
            n = sum(lo <= i < hi for i in ious)
            print("| %s | %d | %.1f%% |" % (label, n, 100.0 * n / max(imported, 1)))
        n = imported - len(ious)
        print("| not compared | %d | %.1f%% |" % (n, 100.0 * n / max(imported, 1)))
        for bound in (0.97, 0.95):
            print("IoU >= %.2f: %.1f%% of %d imported" % (bound, 100.0 * sum(i >= bound for i in ious) / max(imported, 1),
                                                         imported))
    kinds = collections.Counter(r["kind"] for r in records if "kind" in r)
    for kind, count in kinds.most_common(8):
        print("  %3d  %s" % (count, kind))
    drops = [r["drop"] for r in records if "drop" in r]
    if drops and algorithms:
        print("\n| algorithm | hulls | dropped | area within 5% of rest | median substeps | other outcomes |\n"
              "|---|---|---|---|---|---|")
        for a in algorithms:
            runs = [d[a] for d in drops if a in d]
            ok = [r for r in runs if r["outcome"] == "dropped"]
            kept = [r for r in ok if r.get("area_kept") is not None and abs(r["area_kept"] - 1.0) <= 0.05]
            other = collections.Counter(r["outcome"] for r in runs if r["outcome"] != "dropped")
            print("| %s | %d | %d | %.1f%% | %s | %s |" % (
                a, len(runs), len(ok), 100.0 * len(kept) / max(len(runs), 1),
                statistics.median(r["substeps"] for r in ok) if ok else "-",
                ", ".join("%s %d" % kv for kv in sorted(other.items())) or "-"))


if __name__ == "__main__":
    sys.exit(main())
