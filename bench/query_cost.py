#!/usr/bin/env python3
"""Instructions per World query on the peers scene, counted by callgrind: exact, whatever the load.

    python3 bench/query_cost.py --binary build/release/bin/meko_query_cost \\
        [--queries 2000] [--wall-queries 20000] [--out bench/results/queries.json]

For 100 and 1,000 star bodies settled on the peers terrain (bench/query_cost.cpp) and every kind of
query (point, box, ray, closest; build: the first query after a step, the index rebuilt) it runs
`valgrind --tool=callgrind --instr-atstart=no`, which counts only the query loop, and divides by the
number of queries. The issue's bound is on the ratio: a query on 1,000 bodies costs at most 3x what
it costs on 100. Wall times come from runs outside valgrind and carry the load average they ran at.
"""
import argparse
import json
import os
import re
import subprocess
import sys

KINDS = ("point", "box", "ray", "closest", "build")
BODIES = (100, 1000)


def instructions(binary, bodies, kind, queries):
    run = subprocess.run(["valgrind", "--tool=callgrind", "--instr-atstart=no", "--callgrind-out-file=/dev/null",
                          binary, str(bodies), kind, str(queries)], capture_output=True, text=True)
    found = re.search(r"Collected : (\d+)", run.stderr)
    if run.returncode != 0 or not found:
        sys.exit("query_cost.py: no callgrind total for %s %d %s:\n%s" % (binary, bodies, kind, run.stderr))
    return int(found.group(1)) / queries


def wall_ns(binary, bodies, kind, queries):
    run = subprocess.run([binary, str(bodies), kind, str(queries)], capture_output=True, text=True, check=True)
    return float(re.search(r"wall_ns_per_query ([0-9.]+)", run.stdout).group(1)), run.stdout.strip()


def load_average():
    return [float(x) for x in open("/proc/loadavg").read().split()[:3]]


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--binary", required=True, help="path of meko_query_cost (a release build)")
    parser.add_argument("--queries", type=int, default=2000, help="queries counted under callgrind")
    parser.add_argument("--wall-queries", type=int, default=20000, help="queries timed outside valgrind")
    parser.add_argument("--out", help="result file (JSON); printed when omitted")
    args = parser.parse_args()
    records = []
    for bodies in BODIES:
        for kind in KINDS:
            count = args.queries // 10 if kind == "build" else args.queries
            per_query = instructions(args.binary, bodies, kind, count)
            load_before = load_average()
            wall, line = wall_ns(args.binary, bodies, kind, args.wall_queries // 10 if kind == "build" else args.wall_queries)
            timed = int(re.search(r"(\d+) \w+ queries", line).group(1))
            hits = int(re.search(r"(\d+) found", line).group(1)) / timed
            records.append({"bodies": bodies, "kind": kind, "instructions_per_query": per_query,
                            "hits_per_query": hits, "wall_ns_per_query": wall,
                            "load_average_at_wall": load_before, "run": line})
    point = {r["bodies"]: r["instructions_per_query"] for r in records if r["kind"] == "point"}
    for r in records:
        if r["kind"] == "build":  # the rebuild alone: the first query after a step less a point query
            r["index_build_instructions"] = r["instructions_per_query"] - point[r["bodies"]]
    small = {r["kind"]: r for r in records if r["bodies"] == BODIES[0]}
    ratios = {}
    for r in records:
        if r["bodies"] == BODIES[1]:
            key = "index_build_instructions" if r["kind"] == "build" else "instructions_per_query"
            ratios[r["kind"]] = r[key] / small[r["kind"]][key]
    doc = {"format": "meko-bench", "version": 1, "suite": "queries",
           "machine": {"load_average_start": load_average(),
                       "counter": "valgrind --tool=callgrind --instr-atstart=no, the query loop alone "
                                  "(instructions executed; load does not change them)",
                       "git_commit": subprocess.run(["git", "rev-parse", "HEAD"], capture_output=True,
                                                    text=True).stdout.strip()},
           "parameters": {"scene": "the peers scene (bench/suites/bench_drop_problem.cpp): copies of "
                          "samples/assets/star.greedy.meko scaled to 1 m, dropped on the bumpy terrain between "
                          "two walls, settled 3 s at 60 Hz with auto substeps, body contact on",
                          "queries": "near random bodies: each centre moved by up to one body each way; "
                          "point: query_point; box: query_box of a 0.5 m square; ray: ray_cast 2 m long in a "
                          "random direction; closest: closest_particle within 0.5 m; build: one step (not "
                          "counted), then one point query (the index rebuilt, plus the query)",
                          "bodies": list(BODIES), "counted_queries": args.queries,
                          "timed_queries": args.wall_queries, "binary": args.binary},
           "ratio_1000_over_100": ratios,
           "bound": "a query on 1,000 bodies costs at most 3x what it costs on 100 (issue #34)",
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
