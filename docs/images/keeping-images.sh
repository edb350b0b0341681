#!/bin/sh
# Makes docs/images/keeping-{none,perimeter,area}.png (docs/shape-keeping.md): the same soft blob
# dropped on the ground with each ShapeKeeping, drawn by `meko simulate --frames` (the software
# rasteriser) at the step just after impact.
# usage: docs/images/keeping-images.sh [MEKO] [STEP]   (defaults: build/debug/bin/meko, 84)
set -e
here=$(cd "$(dirname "$0")" && pwd)
meko=${1:-build/debug/bin/meko}
step=${2:-84}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
for keeping in none perimeter area; do
    "$meko" simulate "$here/keeping-$keeping.scene.json" --steps "$step" --out "$tmp/$keeping.json" \
        --frames "$tmp/$keeping" --frame-every "$step" --size 480x300
    cp "$tmp/$keeping/frame_$(printf %06d "$step").png" "$here/keeping-$keeping.png"
done
echo "wrote $here/keeping-none.png, keeping-perimeter.png, keeping-area.png"
