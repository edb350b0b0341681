#!/bin/sh
# Makes the pictures of docs/runtime.md, "A game loop": frames of samples/scenes/platformer.scene.json
# (a moving platform, a spinning paddle, a goal sensor drawn in orange) by `meko simulate --frames`
# (the software rasteriser, docs/rendering.md) at 0, 2, 4 and 6 s.
# usage: docs/images/platformer-images.sh [BIN]   (default: build/release/bin)
set -e
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
bin=${1:-build/release/bin}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
"$bin/meko" simulate "$root/samples/scenes/platformer.scene.json" --seconds 6 --out "$tmp/state.json" \
    --frames "$tmp/frames" --frame-every 240 --size 480x240
for step in 0 240 480 720; do
    cp "$tmp/frames/frame_$(printf %06d "$step").png" "$here/platformer-$step.png"
done
echo "wrote $here/platformer-{0,240,480,720}.png"
