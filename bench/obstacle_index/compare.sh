#!/bin/sh
# Instruction counts (valgrind --tool=callgrind, repeatable on a loaded machine) of contact
# resolution with the runtime's uniform grid, the AABB tree in tree/, and the linear scan of
# commit afa0eac (before the broad phase), on terrains of 1, 10, 2,000 and 4,096 segments.
# Usage: bench/obstacle_index/compare.sh [output folder]   (needs g++, valgrind, git)
set -eu
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
out=${1:-$(mktemp -d)}
mkdir -p "$out/old/meko"
flags="-std=c++20 -O3 -DNDEBUG -ffp-contract=off"
rt="$root/runtime"
common="$rt/src/collision.cpp $rt/src/collision_predicates.cpp $rt/src/error.cpp"
g++ $flags -I"$rt/include" -o "$out/grid" "$here/callgrind_driver.cpp" "$rt/src/obstacle.cpp" $common
g++ $flags -I"$here/tree" -I"$rt/include" -o "$out/tree" "$here/callgrind_driver.cpp" "$here/tree/obstacle.cpp" $common
# The linear scan: the runtime's collision files before the broad phase, and the driver without
# the reference argument that commit did not have yet.
for f in collision.hpp obstacle.hpp; do git -C "$root" show "afa0eac:runtime/include/meko/$f" >"$out/old/meko/$f"; done
for f in collision.cpp collision_predicates.cpp obstacle.cpp; do git -C "$root" show "afa0eac:runtime/src/$f" >"$out/old/$f"; done
sed -e ':a' -e 'N' -e '$!ba' -e 's/vel\[k\],\n *from\[k\] + meko::Vec2{0, 0.5})/vel[k])/' "$here/callgrind_driver.cpp" >"$out/old/driver.cpp"
g++ $flags -I"$out/old" -I"$rt/include" -o "$out/scan" "$out/old/driver.cpp" "$out/old/obstacle.cpp" \
    "$out/old/collision.cpp" "$out/old/collision_predicates.cpp" "$rt/src/error.cpp"
printf '%-5s %9s %14s %14s\n' index segments per_resolve build
for index in grid tree scan; do
    for n in 1 10 2000 4096; do
        for fn in run build; do
            valgrind --tool=callgrind --callgrind-out-file="$out/cg.$index.$n.$fn" --toggle-collect="$fn(*" \
                "$out/$index" "$n" >/dev/null 2>"$out/log.$index.$n.$fn"
        done
        run=$(sed -n 's/.*Collected : \([0-9]*\).*/\1/p' "$out/log.$index.$n.run")
        build=$(sed -n 's/.*Collected : \([0-9]*\).*/\1/p' "$out/log.$index.$n.build")
        printf '%-5s %9s %14s %14s\n' "$index" "$n" "$((run / 10240))" "$build"
    done
done
