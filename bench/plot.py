#!/usr/bin/env python3
"""Draws the PNG plots of `meko bench` from its JSON results (Debian's python3-matplotlib).

Usage: python3 bench/plot.py --results bench/results --plots docs/bench
Each result file present (peers.json, work-precision.json, ...) gives its plots; missing ones are skipped.
"""
import argparse
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

INTEGRATORS = ["paper-euler", "euler", "symplectic-euler", "verlet", "rk2", "rk4", "implicit-euler", "xpbd"]
MARKERS = dict(zip(INTEGRATORS, "os^vDx*P"))


def load(folder, suite):
    path = os.path.join(folder, suite + ".json")
    if not os.path.exists(path):
        return None
    with open(path, encoding="utf-8") as f:
        return json.load(f)


def caption(doc):
    m = doc["machine"]
    text = "%s, %s cores, %s build, %s, commit %s, %s run" % (
        m["cpu"], m["nproc"], m["build_type"], m["date"][:10], m["git_commit"][:8], doc["scale"])
    load = m.get("load_average_start")
    if load:
        text += ", load average %.2g at start" % load[0]
    return text


def save(fig, doc, folder, name):
    fig.text(0.01, 0.005, caption(doc), fontsize=6, color="gray")
    fig.tight_layout(rect=(0, 0.02, 1, 1))
    path = os.path.join(folder, name)
    tmp = path + ".tmp.png"
    fig.savefig(tmp, dpi=110)
    os.replace(tmp, path)
    plt.close(fig)
    print("plot: " + path)


def peer_label(engine, row, common_step):
    """The engine's name, with its step when it is not the common one (and its sub-steps)."""
    substeps = row.get("engine_substeps", 1)
    if abs(row["step_dt"] - common_step) < 1e-12 and substeps == 1:
        return engine
    detail = "%.3g ms" % (1e3 * row["step_dt"])
    if substeps > 1:
        detail += " / %d sub-steps" % substeps
    return "%s (%s)" % (engine, detail)


def plot_peers(doc, folder):
    records = doc["records"]
    fig, ax = plt.subplots(figsize=(7, 4.5))
    for engine in doc["parameters"]["peers"]:
        rows = sorted((r for r in records if r["engine"] == engine), key=lambda r: r["bodies"])
        if not rows:
            continue
        xs = [r["bodies"] for r in rows]
        ys = [r["wall_per_simulated_s"] for r in rows]
        label = peer_label(engine, rows[0], doc["parameters"]["step_dt"])
        line, = ax.loglog(xs, ys, marker="o", label=label)
        for r in rows:
            flag = ("T" if r["tunneled"] else "") + ("B" if r["blew_up"] else "")
            if flag:
                ax.annotate(flag, (r["bodies"], r["wall_per_simulated_s"]), color=line.get_color(),
                            textcoords="offset points", xytext=(4, 4), fontsize=8)
    ax.axhline(1.0, color="gray", linestyle=":", linewidth=1)
    ax.text(1, 1.05, "real time", color="gray", fontsize=7)
    p = doc["parameters"]
    contact = "colliding with each other" if p.get("body_contact") else "terrain contact only"
    ax.set_title("Soft bodies (%s, %d particles, %d springs each) dropped on a terrain, %s\n"
                 "common step %.3g ms; T = tunneled, B = blew up" % (
                     p["hull"], p["body_particles"], p["body_springs"], contact, 1e3 * p["step_dt"]),
                 fontsize=9)
    ax.set_xlabel("bodies")
    ax.set_ylabel("wall seconds per simulated second")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8)
    save(fig, doc, folder, "peers.png")


def plot_work_precision(doc, folder):
    records = doc["records"]
    for ref in doc["parameters"]["references"]:
        scene = ref["scene"]
        fig, ax = plt.subplots(figsize=(7, 4.8))
        for integrator in INTEGRATORS:
            rows = [r for r in records if r["scene"] == scene and r["integrator"] == integrator]
            # Blow-ups break the curve: they are drawn as missing points.
            xs = [r["wall_s"] if not r["blew_up"] else math.nan for r in rows]
            ys = [r["error_m"] if not r["blew_up"] else math.nan for r in rows]
            ys = [y if (y is not None and y > 0) else math.nan for y in ys]
            ax.loglog(xs, ys, marker=MARKERS[integrator], label=integrator)
        ax.axhline(ref["halving_change_m"], color="gray", linestyle=":", linewidth=1)
        ax.text(ax.get_xlim()[0], ref["halving_change_m"], " reference halving change", color="gray",
                fontsize=7, va="bottom")
        ax.set_title("Work-precision: %s (%s)\nRMS position error at T = %g s vs RK4 at dt = %.2g s" % (
            scene, ref["description"], doc["parameters"]["end_time_s"], ref["reference_dt"]), fontsize=9)
        ax.set_xlabel("wall time (s), min of %d runs after a warm-up" % doc["parameters"]["repeats"])
        ax.set_ylabel("RMS particle position error (m)")
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=8)
        save(fig, doc, folder, "work-precision-%s.png" % scene)


def plot_damped_stability(doc, damped, folder):
    """Measured blow-up step over meshgen's damped stable_dt, every hull and algorithm, per damping."""
    labels = []
    for r in damped:
        label = "%s %s" % (r["hull"], r["algorithm"])
        if label not in labels:
            labels.append(label)
    fig, ax = plt.subplots(figsize=(max(7, 0.22 * len(labels) + 2), 4.5))
    for k, scale in enumerate(sorted({r["damping_scale"] for r in damped})):
        rows = [r for r in damped if r["damping_scale"] == scale]
        ax.plot([labels.index("%s %s" % (r["hull"], r["algorithm"])) for r in rows],
                [r["ratio_to_predicted"] for r in rows], "os^"[k % 3], label="damping x%g" % scale, linestyle="none")
    ax.axhline(1.0, color="k", linestyle="--", linewidth=1)
    for bound in (0.85, 1.15):
        ax.axhline(bound, color="gray", linestyle=":", linewidth=1)
    ax.set_xticks(range(len(labels)))
    ax.set_xticklabels(labels, rotation=90, fontsize=6)
    ax.set_ylabel("measured / predicted stable step")
    ax.set_title("Damped bodies, symplectic Euler: measured blow-up step over meshgen's stable_dt "
                 "(dotted: +-15%%; %d steps)" % doc["parameters"]["steps"], fontsize=9)
    ax.grid(True, axis="y", alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    save(fig, doc, folder, "stability-damped.png")


def plot_stability(doc, folder):
    records = doc["records"]
    stiff = [r for r in records if r["axis"] == "stiffness"]
    if stiff:
        fig, ax = plt.subplots(figsize=(7, 4.5))
        scales = sorted({r["stiffness_scale"] for r in stiff})
        for integrator in INTEGRATORS:
            rows = sorted((r for r in stiff if r["integrator"] == integrator), key=lambda r: r["stiffness_scale"])
            ax.loglog([r["stiffness_scale"] for r in rows], [r["largest_stable_dt"] for r in rows],
                      marker=MARKERS[integrator], label=integrator)
        pred = sorted({(r["stiffness_scale"], r["predicted_stable_dt"]) for r in stiff})
        ax.loglog([s for s, _ in pred], [d for _, d in pred], "k--", label="predicted (symplectic Euler)")
        ax.set_xticks(scales)
        ax.set_title("Largest stable dt against spring stiffness (star, greedy; undamped, %d steps)" %
                     doc["parameters"]["steps"], fontsize=9)
        ax.set_xlabel("stiffness scale (x the hull's material)")
        ax.set_ylabel("largest stable dt (s)")
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=8)
        save(fig, doc, folder, "stability-stiffness.png")
    damped = [r for r in records if r["axis"] == "damped"]
    if damped:
        plot_damped_stability(doc, damped, folder)
    algo = [r for r in records if r["axis"] == "algorithm"]
    if algo:
        algorithms = []
        for r in algo:
            if r["algorithm"] not in algorithms:
                algorithms.append(r["algorithm"])
        hulls = sorted({r["hull"] for r in algo})
        fig, (left, right) = plt.subplots(1, 2, figsize=(11, 4.8))
        width = 0.8 / len(INTEGRATORS)
        ticks = [i + 0.4 - width / 2 for i in range(len(algorithms))]
        shown = "star" if "star" in hulls else hulls[0]
        for k, integrator in enumerate(INTEGRATORS):
            xs = [i + k * width for i in range(len(algorithms))]
            dts, ratios = [], []
            for a in algorithms:
                rows = [r for r in algo if r["algorithm"] == a and r["integrator"] == integrator]
                own = [r["largest_stable_dt"] for r in rows if r["hull"] == shown]
                dts.append(own[0] if own else math.nan)
                # Median over hulls of measured / predicted.
                vals = sorted(r["ratio_to_predicted"] for r in rows)
                ratios.append(vals[len(vals) // 2] if vals else math.nan)
            left.bar(xs, dts, width, label=integrator, color="C%d" % k)
            right.bar(xs, ratios, width, label=integrator, color="C%d" % k)
        for i, a in enumerate(algorithms):
            pred = [r["predicted_stable_dt"] for r in algo if r["algorithm"] == a and r["hull"] == shown]
            if pred:
                left.plot([i - width / 2, i + 0.8 - width / 2], [pred[0]] * 2, "k-", linewidth=2,
                          label="meshgen stable_dt" if i == 0 else None)
        right.axhline(1.0, color="k", linestyle="--", linewidth=1, label="meshgen stable_dt")
        for ax in (left, right):
            ax.set_yscale("log")
            ax.set_xticks(ticks)
            ax.set_xticklabels(algorithms, fontsize=8)
            ax.grid(True, axis="y", which="both", alpha=0.3)
        left.set_title("Largest stable dt per mesh algorithm (%s)" % shown, fontsize=9)
        left.set_ylabel("largest stable dt (s)")
        right.set_title("Measured / predicted, median over %d hull%s" % (len(hulls), "s" if len(hulls) > 1 else ""),
                        fontsize=9)
        right.set_ylabel("measured / meshgen stable_dt")
        left.legend(fontsize=7, ncol=2, loc="lower left")
        save(fig, doc, folder, "stability-algorithms.png")


def plot_meshes(doc, folder):
    records = doc["records"]
    metrics = [("area_error", "max area deviation (fraction)"),
               ("perimeter_error", "max perimeter deviation (fraction)"),
               ("max_strain", "max spring strain"),
               ("inverted_triangles", "inverted triangles (max at one time)")]
    algorithms = []
    for r in records:
        if r["algorithm"] not in algorithms:
            algorithms.append(r["algorithm"])
    fig, axes = plt.subplots(2, 2, figsize=(9, 7))
    for ax, (key, label) in zip(axes.flat, metrics):
        for a in algorithms:
            rows = [r for r in records if r["algorithm"] == a]
            ax.scatter([1e6 * r["step_s"] for r in rows], [r[key] for r in rows], label=a, s=18)
        ax.set_xscale("log")
        if key != "inverted_triangles":
            ax.set_yscale("log")
        ax.set_xlabel("time per step (us)")
        ax.set_ylabel(label)
        ax.grid(True, which="both", alpha=0.3)
    axes.flat[0].legend(fontsize=7)
    hulls = sorted({r["hull"] for r in records})
    fig.suptitle("Mesh algorithms: cost against shape error in a drop test (%s)" % ", ".join(hulls), fontsize=9)
    save(fig, doc, folder, "meshes.png")


def plot_scaling(doc, folder):
    records = doc["records"]
    fig, ax = plt.subplots(figsize=(7, 4.5))
    for integrator in INTEGRATORS:
        for workers in sorted({r.get("workers", 1) for r in records}):
            rows = sorted((r for r in records if r["integrator"] == integrator and r.get("workers", 1) == workers),
                          key=lambda r: r["particles"])
            if rows:
                label = integrator if workers == 1 else "%s, %d workers" % (integrator, workers)
                ax.loglog([r["particles"] for r in rows], [r["step_s"] for r in rows], marker=MARKERS[integrator],
                          linestyle="-" if workers == 1 else "--", label=label)
    if records:
        # A slope-1 guide through the largest one-worker symplectic-euler point: linear cost.
        ref = max((r for r in records if r["integrator"] == "symplectic-euler" and r.get("workers", 1) == 1),
                  key=lambda r: r["particles"])
        xs = sorted({r["particles"] for r in records})
        ax.loglog(xs, [ref["step_s"] * x / ref["particles"] for x in xs], "k:", label="linear")
    ax.set_title("Time per step against particle count (many star bodies over a floor)", fontsize=9)
    ax.set_xlabel("particles")
    ax.set_ylabel("wall seconds per step")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8)
    save(fig, doc, folder, "scaling.png")


def plot_realtime(doc, folder):
    records = sorted(doc["records"], key=lambda r: r["workers"])
    fig, ax = plt.subplots(figsize=(6, 4))
    records = sorted(records, key=lambda r: (r.get("sleeping", False), r["workers"]))
    labels = ["%d worker%s%s" % (r["workers"], "" if r["workers"] == 1 else "s",
                                 ", sleeping" if r.get("sleeping", False) else "") for r in records]
    ax.bar(labels, [r["ms_per_frame"] for r in records], color="tab:blue", label="mean frame")
    ax.plot(labels, [r["worst_frame_ms"] for r in records], "kv", label="worst frame")
    ax.axhline(1000.0 / 60.0, color="tab:red", linestyle=":", label="60 Hz budget (16.7 ms)")
    p = doc["parameters"]
    ax.set_title("%d particles on a %d-segment terrain, body contact, 60 Hz x %d substeps"
                 % (records[0]["particles"], p["terrain_segments"], p["substeps"]), fontsize=9)
    ax.set_ylabel("wall ms per frame")
    ax.grid(True, axis="y", alpha=0.3)
    ax.legend(fontsize=8)
    save(fig, doc, folder, "realtime.png")


def plot_pile(doc, folder):
    records = doc["records"]
    scenes = [s for s in ("pile", "momentum", "one-body") if any(r["scene"] == s for r in records)]
    fig, (left, right) = plt.subplots(1, 2, figsize=(9, 4.2))
    width = 0.38
    for k, contact in enumerate((True, False)):
        label = "body contact " + ("on" if contact else "off")
        xs, times, depths = [], [], []
        for i, scene in enumerate(scenes):
            for r in records:
                if r["scene"] == scene and r["body_contact"] == contact:
                    xs.append(i + (k - 0.5) * width)
                    times.append(r["ns_per_particle_step"])
                    depths.append(100.0 * r["max_penetration_fraction"])
        left.bar(xs, times, width, label=label)
        right.bar(xs, depths, width, label=label)
    labels = []
    for scene in scenes:
        bodies = next(r["bodies"] for r in records if r["scene"] == scene)
        labels.append("%s\n%d bodies" % (scene, bodies))
    for ax in (left, right):
        ax.set_xticks(range(len(scenes)))
        ax.set_xticklabels(labels, fontsize=8)
        ax.grid(True, axis="y", alpha=0.3)
        ax.legend(fontsize=8)
    left.set_ylabel("wall ns per particle-step")
    left.set_title("Cost per particle-step", fontsize=9)
    right.set_ylabel("deepest penetration, % of body size")
    right.set_title("Deepest hull particle inside another body", fontsize=9)
    save(fig, doc, folder, "pile.png")


def plot_terrain(doc, folder):
    records = sorted(doc["records"], key=lambda r: r["floor_segments"])
    p = doc["parameters"]
    fig, ax = plt.subplots(figsize=(7, 4.5))
    xs = [r["floor_segments"] for r in records]
    ax.semilogx(xs, [r["step_ms"] for r in records], marker="o", label="meko, %d bodies" % p["bodies"])
    reference = [r for r in records if r["floor_segments"] == p["reference_segments"]]
    if reference:
        limit = p["target_ratio"] * reference[0]["step_ms"]
        ax.axhline(limit, color="gray", linestyle=":", linewidth=1)
        ax.text(xs[0], limit * 1.02, "%.3gx the %d-segment floor" % (p["target_ratio"], p["reference_segments"]),
                color="gray", fontsize=7)
    for r in records:
        ax.annotate("%d corners" % r["obstacle_corners"], (r["floor_segments"], r["step_ms"]),
                    textcoords="offset points", xytext=(4, -10), fontsize=7)
    ax.set_ylim(bottom=0)
    ax.set_title("Bodies dropped on floors of the same shape, more and more segments\n"
                 "(meko simulate's path: scene file, load_world, World::step)", fontsize=9)
    ax.set_xlabel("floor segments")
    ax.set_ylabel("wall ms per frame step")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8)
    save(fig, doc, folder, "terrain.png")


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--results", required=True, help="folder of meko bench JSON results")
    parser.add_argument("--plots", required=True, help="folder the PNG plots are written to")
    args = parser.parse_args()
    os.makedirs(args.plots, exist_ok=True)
    drawn = 0
    for suite, draw in [("peers", plot_peers), ("work-precision", plot_work_precision),
                        ("stability", plot_stability), ("meshes", plot_meshes), ("scaling", plot_scaling),
                        ("realtime", plot_realtime), ("pile", plot_pile), ("terrain", plot_terrain)]:
        doc = load(args.results, suite)
        if doc is not None:
            draw(doc, args.plots)
            drawn += 1
    if drawn == 0:
        print("plot.py: no result files in " + args.results, file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
