#!/bin/sh
# Peak memory of `meko bake` (default greedy) on regular n-gons, the hulls where every particle
# pair is visible: shows how greedy's memory grows with the hull's size.
#   bench/greedy_memory.sh build/release/bin/meko > bench/results/greedy-memory.json
set -eu
meko=${1:?usage: bench/greedy_memory.sh path/to/meko}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
printf '{\n  "command": "bench/greedy_memory.sh",\n  "commit": "%s",\n  "load_average_start": "%s",\n  "records": [\n' \
    "$(git rev-parse --short HEAD 2>/dev/null || echo unknown)" "$(cut -d' ' -f1-3 /proc/loadavg)"
first=1
for n in 250 500 1000 2000 4000; do
    python3 -c "import json, math; n = $n; print(json.dumps({'format': 'meko-hull', 'version': 1, 'name': 'circle%d' % n, 'hull': [[math.cos(2 * math.pi * k / n), math.sin(2 * math.pi * k / n)] for k in range(n)]}))" >"$work/circle$n.hull.json"
    /usr/bin/time -f '%M %e' -o "$work/time" "$meko" bake "$work/circle$n.hull.json" -o "$work/circle$n.meko" >/dev/null
    read -r kb seconds <"$work/time"
    [ $first -eq 1 ] || printf ',\n'
    first=0
    printf '    {"particles": %d, "peak_rss_kb": %d, "wall_s": %s}' "$n" "$kb" "$seconds"
done
printf '\n  ]\n}\n'
