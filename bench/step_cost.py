#!/usr/bin/env python3
"""Instructions per step of meko_step_cost's world, counted by callgrind: exact, whatever the load.

    python3 bench/step_cost.py --binary new=build/release/bin/meko_step_cost \\
        [--binary old=/path/to/an/older/build/meko_step_cost] [--steps 1000] [--out bench/results/step-cost.json]

For every binary and body model (plain; pressure, shape and both where the runtime has them) it
runs the world for 0 and for STEPS steps under `valgrind --tool=callgrind` and takes the difference
over STEPS: the instructions one step executes, set-up excluded. Plain against plain of two builds
is what a change costs a scene that does not use it; a model against plain is what the model costs.
"""
import argparse
import json
import os
import re
import subprocess
import sys

MODELS = ("plain", "pressure", "shape", "both", "pile", "render", "render-kept", "implicit", "xpbd")
PARTICLES = {"pile": 60 * 64}  # 60 grids of 8 x 8 in the pile, 64 in the other worlds


def instructions(binary, steps, model):
    run = subprocess.run(["valgrind", "--tool=callgrind", "--callgrind-out-file=/dev/null", binary, str(steps), model],
                         capture_output=True, text=True)
    if run.returncode != 0:
        return None  # e.g. a runtime without body models
    found = re.search(r"Collected : (\d+)", run.stderr)
    if not found:
        sys.exit("step_cost.py: no callgrind total for %s %s" % (binary, model))
    return int(found.group(1))


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--binary", action="append", required=True, help="LABEL=PATH of a meko_step_cost")
    parser.add_argument("--steps", type=int, default=1000)
    parser.add_argument("--models", default=",".join(MODELS), help="comma-separated worlds to count (default: all)")
    parser.add_argument("--out", help="result file (JSON); printed when omitted")
    args = parser.parse_args()
    records = []
    for item in args.binary:
        label, _, path = item.partition("=")
        for model in args.models.split(","):
            base = instructions(path, 0, model)
            if base is None:
                continue
            total = instructions(path, args.steps, model)
            per_step = (total - base) / args.steps
            records.append({"build": label, "model": model, "instructions_per_step": per_step,
                            "instructions_per_particle_step": per_step / PARTICLES.get(model, 64 * 64)})
    plain = {r["build"]: r["instructions_per_step"] for r in records if r["model"] == "plain"}
    for r in records:
        if r["model"] not in ("pile", "render", "render-kept", "implicit", "xpbd"):  # other worlds than plain
            r["over_plain"] = r["instructions_per_step"] / plain[r["build"]] - 1.0
    # Every build against the first one named, world by world: what a change costs.
    first = records[0]["build"] if records else None
    reference = {r["model"]: r["instructions_per_step"] for r in records if r["build"] == first}
    for r in records:
        if r["model"] in reference:
            r["over_" + first] = r["instructions_per_step"] / reference[r["model"]] - 1.0
    doc = {"format": "meko-bench", "version": 1, "suite": "step-cost",
           "machine": {"load_average_start": [float(x) for x in open("/proc/loadavg").read().split()[:3]],
                       "counter": "valgrind --tool=callgrind (instructions executed; load does not change them)",
                       "git_commit": subprocess.run(["git", "rev-parse", "HEAD"], capture_output=True,
                                                    text=True).stdout.strip()},
           "parameters": {"steps": args.steps, "world": "64 grids of 8 x 8, springs, weightless, "
                          "symplectic Euler 1/240 s, body contact off, sleeping off",
                          "pile": "60 grids of 8 x 8 dropped into a box 8.4 m wide, gravity, body contact "
                          "and sleeping on, symplectic Euler 1/240 s, auto substeps",
                          "binaries": args.binary, "pressure": 500.0, "shape_stiffness": 0.5},
           "records": records}
    text = json.dumps(doc, indent=2) + "\n"
    if args.out:
        tmp = args.out + ".partial"
        with open(tmp, "w") as f:
            f.write(text)
        os.replace(tmp, args.out)
    else:
        sys.stdout.write(text)


if __name__ == "__main__":
    main()
