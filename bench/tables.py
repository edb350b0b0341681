#!/usr/bin/env python3
"""Prints the Markdown tables docs/benchmarks.md quotes, from committed result files.

    python3 bench/tables.py --results bench/results work-precision stability models meshgen meshes runtime realtime scaling peers

Each table is computed from the JSON records only, so the document's numbers can be re-derived.
"""
import argparse
import json
import math
import pathlib

TARGETS = (1e-3, 1e-2)  # m: the work-precision headline's error levels (1 mm, 1 cm)


def fmt(v, digits=3):
    if v is None or (isinstance(v, float) and not math.isfinite(v)):
        return "-"
    return "%.*g" % (digits, v)


def load(folder, suite):
    return json.loads((pathlib.Path(folder) / (suite + ".json")).read_text())


def machine_line(doc):
    m = doc["machine"]
    load_start = m.get("load_average_start") or [None]
    return "(%s run at %s, %s, load average %s at the start)" % (
        doc["scale"], m.get("git_commit", "?")[:8], m.get("date", "?"), fmt(load_start[0], 2))


def cheapest_table(doc, integrators, target):
    records = doc["records"]
    print("Wall time of the cheapest run reaching %g mm RMS at T = 1 s %s:\n" % (target * 1e3, machine_line(doc)))
    print("| scene | " + " | ".join(integrators) + " |")
    print("|---|" + "---:|" * len(integrators))
    for ref in doc["parameters"]["references"]:
        cells = []
        for integrator in integrators:
            ok = [r["wall_s"] for r in records if r["scene"] == ref["scene"] and r["integrator"] == integrator
                  and not r["blew_up"] and r["error_m"] <= target]
            cells.append(fmt(min(ok) * 1e3) + " ms" if ok else "never")
        print("| %s | %s |" % (ref["scene"], " | ".join(cells)))
    print()


def work_precision(doc):
    records = doc["records"]
    integrators = []
    for r in records:
        if r["integrator"] not in integrators:
            integrators.append(r["integrator"])
    for target in TARGETS:
        cheapest_table(doc, integrators, target)
    print("\nAt one step per 1/30 s frame: RMS error (m) / energy the integrator removes beyond the "
          "reference's own damping (J per simulated second; negative: it adds energy):\n")
    print("| scene | reference loss (J/s) | " + " | ".join(integrators) + " |")
    print("|---|---:|" + "---:|" * len(integrators))
    for ref in doc["parameters"]["references"]:
        cells = []
        for integrator in integrators:
            rows = [r for r in records if r["scene"] == ref["scene"] and r["integrator"] == integrator
                    and abs(r["dt"] - doc["parameters"]["frame_dt"]) < 1e-12]
            if not rows or rows[0]["blew_up"]:
                cells.append("blows up")
            else:
                cells.append("%s / %s" % (fmt(rows[0]["error_m"], 2), fmt(rows[0]["artificial_loss_w"], 2)))
        print("| %s | %s | %s |" % (ref["scene"], fmt(ref.get("energy_loss_w"), 4), " | ".join(cells)))


def stability(doc):
    records = doc["records"]
    print("star greedy, undamped, at its own stiffness %s:\n" % machine_line(doc))
    print("| integrator | largest stable dt (s) | runtime's prediction (s) | measured / predicted |")
    print("|---|---:|---:|---:|")
    for r in records:
        if r["axis"] == "stiffness" and r["stiffness_scale"] == 1.0:
            pred = r.get("runtime_predicted_stable_dt")
            print("| %s | %s%s | %s | %s |" % (
                r["integrator"], fmt(r["largest_stable_dt"], 4),
                " (top of the range)" if r["bound"] == "above_range" else "",
                fmt(pred, 4) if pred is not None else "any step",
                fmt(r.get("ratio_to_runtime_prediction"), 3)))
    damped = [r for r in records if r["axis"] == "damped"]
    if not damped:
        return
    print("\nDamped bodies, symplectic Euler, measured blow-up step / meshgen's stable_dt:\n")
    print("| damping | bodies (hull x algorithm) | lowest | median | highest | within 15% |")
    print("|---:|---:|---:|---:|---:|---:|")
    for scale in sorted({r["damping_scale"] for r in damped}):
        ratios = sorted(r["ratio_to_predicted"] for r in damped if r["damping_scale"] == scale)
        inside = sum(1 for x in ratios if abs(x - 1.0) <= 0.15)
        print("| x%g | %d | %s | %s | %s | %d of %d |" % (scale, len(ratios), fmt(ratios[0]),
              fmt(ratios[len(ratios) // 2]), fmt(ratios[-1]), inside, len(ratios)))


def models(doc):
    records = doc["records"]
    labels = ["springs", "pressure", "shape", "both"]
    print("Drop of each sample hull (1 m, its own material), at rest after 3 s: area error / shape error "
          "(%% of size) / most folded triangles %s:\n" % machine_line(doc))
    print("| hull | mesh | " + " | ".join(labels) + " |")
    print("|---|---|" + "---:|" * len(labels))
    seen = []
    for r in records:
        if (r["hull"], r["algorithm"]) not in seen:
            seen.append((r["hull"], r["algorithm"]))
    for hull, algorithm in seen:
        cells = []
        for label in labels:
            r = next(x for x in records if x["hull"] == hull and x["algorithm"] == algorithm and x["model"] == label)
            cells.append("%s%% / %s%% / %d" % (fmt(100 * r["rest_area_error"]), fmt(100 * r["rest_shape_error"]),
                                              r["max_inverted_triangles"]))
        print("| %s | %s | %s |" % (hull, algorithm, " | ".join(cells)))


def meshgen(doc):
    """Google Benchmark's JSON (meshgen.json): CPU ms per hull size, and the 1,000-vertex circle."""
    times = {b["name"]: b["cpu_time"] * {"ns": 1e-6, "us": 1e-3, "ms": 1.0, "s": 1e3}[b["time_unit"]]
             for b in doc["benchmarks"] if b.get("run_type", "iteration") == "iteration"}
    context = doc["context"]
    print("(%s, load average %s at the start)\n" % (context.get("date", "?"), fmt(context["load_avg"][0], 2)))
    sizes = [10, 30, 100, 300, 1000]
    print("| benchmark (CPU ms) | " + " | ".join("%d vertices" % n for n in sizes) + " |")
    print("| --- |" + " ---: |" * len(sizes))
    for kind in ("build", "measure"):
        for algorithm in ("greedy", "cdt", "cdt_hull", "refined", "all_pairs"):
            cells = [times.get("%s/%s/%d" % (kind, algorithm, n)) for n in sizes]
            if any(c is not None for c in cells):
                print("| %s %s | %s |" % (kind, algorithm, " | ".join(fmt(c) if c is not None else "" for c in cells)))
    print("\n| benchmark (1,000-vertex circle) | CPU ms |\n| --- | ---: |")
    for name in sorted(n for n in times if "_circle/" in n and n.endswith("/1000")):
        print("| %s | %s |" % (name[:-len("/1000")].replace("/", " "), fmt(times[name])))


def meshes(doc):
    """Time per step and worst area deviation per hull and mesh (meshes.json)."""
    labels = ["greedy-paper", "greedy", "cdt", "cdt-hull", "refined-30", "all-pairs"]
    print("Time per step and worst area deviation, per hull and mesh %s:\n" % machine_line(doc))
    print("| hull | " + " | ".join(labels) + " |")
    print("|---|" + "---:|" * len(labels))
    hulls = []
    for r in doc["records"]:
        if r["hull"] not in hulls:
            hulls.append(r["hull"])
    for hull in hulls:
        cells = []
        for label in labels:
            r = next(x for x in doc["records"] if x["hull"] == hull and x["algorithm"] == label)
            cells.append("%s us, %s%%" % (fmt(r["step_s"] * 1e6), fmt(100 * r["area_error"])))
        print("| %s | %s |" % (hull, " | ".join(cells)))


def runtime(doc):
    """Google Benchmark's JSON of meko_bench_runtime (runtime.json): the list docs/benchmarks.md quotes."""
    context = doc["context"]
    print("(%s, load average %s at the start)\n" % (context.get("date", "?"), fmt(context["load_avg"][0], 2)))
    rows = {}
    for b in doc["benchmarks"]:
        if b.get("aggregate_name", "median") == "median":
            rows[b["name"].replace("/repeats:5_median", "").replace("/real_time", "")] = b
    baseline = rows.get("BM_UnusedFeature/0", {}).get("cpu_time")
    for name, b in rows.items():
        family = name.split("/")[0]
        label = (" " + b["label"]) if b.get("label") else ""
        if family == "BM_SpringPass":
            text = "%s ns per spring (%s ms per step of %s particles, %s springs; wall time)" % (
                fmt(b["ns_per_spring"]), fmt(b["step_ms"]), format(int(b["particles"]), ","),
                format(int(b["springs"]), ","))
        elif family in ("BM_UnusedFeature", "BM_FeatureOnOneBody"):
            base = baseline if family == "BM_UnusedFeature" else rows.get(family + "/0", {}).get("cpu_time")
            text = "%.3g ns CPU per step" % b["cpu_time"]
            if name != family + "/0":
                text += " (%+.1f%% against the baseline)" % (100 * (b["cpu_time"] / base - 1))
        elif family == "BM_CollisionPerParticle":
            text = "%s ns CPU per particle" % fmt(b["cpu_time"])
        elif family == "BM_CollisionFloorStep":
            text = ("%.3g ns CPU per `World::step()` (16 resting bodies, 576 particles)" % b["cpu_time"])
        elif "bytes_per_second" in b:
            text = "%s MB/s (CPU time)" % fmt(b["bytes_per_second"] / 1e6)
        elif "items_per_second" in b and family != "BM_BodyModel":
            text = "%s M items/s (CPU time)" % fmt(b["items_per_second"] / 1e6)
        else:
            continue
        print("- `%s`%s: %s" % (name, label, text))


def realtime(doc):
    """Milliseconds per 60 Hz frame of the real-time scene (realtime.json), 1 and 2 workers."""
    print("%s:\n" % machine_line(doc))
    one = next(r["ms_per_frame"] for r in doc["records"] if r["workers"] == 1 and not r["sleeping"])
    print("| workers | sleeping | ms per frame | worst frame (ms) | over one worker |\n|---:|---|---:|---:|---:|")
    for r in doc["records"]:
        print("| %d | %s | %s | %s | %sx |" % (r["workers"], "on" if r["sleeping"] else "off", fmt(r["ms_per_frame"]),
                                              fmt(r["worst_frame_ms"]), fmt(one / r["ms_per_frame"])))


def scaling(doc):
    """Symplectic Euler's step time per size with 1 and 2 workers (scaling.json), as one sentence."""
    recs = [r for r in doc["records"] if r["integrator"] == "symplectic-euler"]
    parts = []
    for n in sorted({r["particles"] for r in recs}):
        one = next(r for r in recs if r["particles"] == n and r["workers"] == 1)
        two = next((r for r in recs if r["particles"] == n and r["workers"] == 2), None)
        text = "%s particles %s ms/step (%s ns per particle" % (format(n, ","), fmt(one["step_s"] * 1e3),
                                                               fmt(one["ns_per_particle_step"]))
        if two:
            text += "; 2 workers %s ms, %.2fx" % (fmt(two["step_s"] * 1e3), one["step_s"] / two["step_s"])
        parts.append(text + ")")
    print("From the committed `scaling.json` (load average %s at the start, sleeping off), symplectic Euler: %s." % (
        fmt(doc["machine"]["load_average_start"][0], 2), "; ".join(parts)))


def peers(doc):
    """Wall seconds per simulated second per engine and body count (peers.json), and each peer's
    time over meko's at every size."""
    print("%s:\n" % machine_line(doc))
    engines = doc["parameters"]["peers"]
    rows = {}
    for r in doc["records"]:
        rows.setdefault((r["bodies"], r["particles"]), {})[r["engine"]] = r
    print("| bodies | particles | " + " | ".join(engines) + " |\n|---:|---:|" + "---:|" * len(engines))
    for (bodies, particles), by_engine in sorted(rows.items()):
        cells = []
        for e in engines:
            r = by_engine.get(e)
            if r is None:
                cells.append("-")
                continue
            flags = [] if not r["tunneled"] else ["tunneled: %d" % r["tunneled_particles"]]
            flags += ["blew up"] if r["blew_up"] else []
            cells.append(fmt(r["wall_per_simulated_s"]) + (" (%s)" % ", ".join(flags) if flags else ""))
        print("| {:,} | {:,} | ".format(bodies, particles) + " | ".join(cells) + " |")
    peers = [e for e in engines if not e.startswith("meko")]
    ratios(rows, "meko", peers, "Each peer's time over meko's (meko at the common step)")
    # The engines stepped at the 60 Hz frame, against meko stepped so too (its own sub-steps).
    frame_dt = doc["parameters"]["frame_dt"]
    at_frame = [e for e in peers if any(r["engine"] == e and abs(r["step_dt"] - frame_dt) < 1e-12
                                        for r in doc["records"])]
    if "meko-60hz" in engines and at_frame:
        ratios(rows, "meko-60hz", at_frame, "Each 60 Hz peer's time over meko-60hz's (every engine at the 60 Hz "
               "frame with its own sub-steps)")
    contacts(rows, engines)


def contacts(rows, engines):
    """Touching contacts after the last step, between bodies / with the terrain, per engine."""
    if not any("body_contacts" in r for by_engine in rows.values() for r in by_engine.values()):
        return  # results from before the records counted them
    per_engine_table(rows, engines, "Touching contacts after the last step, between bodies / with the terrain "
                     "(as each engine counts them)",
                     lambda r, _: "{:,} / {:,}".format(r["body_contacts"], r["obstacle_contacts"]))


def ratios(rows, base, engines, title):
    """One table: each engine's time over the `base` engine's, per body count."""
    per_engine_table(rows, engines, title, lambda r, by_engine: fmt(
        r["wall_per_simulated_s"] / by_engine[base]["wall_per_simulated_s"]) + "x")


def per_engine_table(rows, engines, title, cell):
    """A row per body count, a column per engine: cell(record, records of that body count)."""
    print("\n%s:\n" % title)
    print("| bodies | " + " | ".join(engines) + " |\n|---:|" + "---:|" * len(engines))
    for (bodies, _), by_engine in sorted(rows.items()):
        print("| {:,} | ".format(bodies) + " | ".join(
            cell(by_engine[e], by_engine) if e in by_engine else "-" for e in engines) + " |")


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--results", default="bench/results", help="folder of result files")
    parser.add_argument("suites", nargs="+", choices=["work-precision", "stability", "models", "meshgen", "meshes", "runtime",
                                                       "realtime", "scaling", "peers"])
    args = parser.parse_args()
    for suite in args.suites:
        print("### %s\n" % suite)
        {"work-precision": work_precision, "stability": stability, "models": models, "meshgen": meshgen, "meshes": meshes,
         "runtime": runtime, "realtime": realtime, "scaling": scaling, "peers": peers}[suite](
            load(args.results, suite))
        print()


if __name__ == "__main__":
    main()
