#!/bin/sh
# Makes the pictures of docs/runtime.md, "Holding, joining and tearing": frames of the joint samples
# (samples/scenes/car, hanging, bridge and tear .scene.json) drawn by `meko simulate --frames` (the
# software rasteriser, docs/rendering.md): the car at 0, 3, 6 and 10 s, the others once each.
# usage: docs/images/joints-images.sh [BIN]   (default: build/release/bin)
set -e
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
bin=${1:-build/release/bin}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
scenes="$root/samples/scenes"
"$bin/meko" simulate "$scenes/car.scene.json" --seconds 10 --out "$tmp/car.json" \
    --frames "$tmp/car" --frame-every 360 --size 480x240
for step in 0 360 720 1200; do
    cp "$tmp/car/frame_$(printf %06d "$step").png" "$here/joints-car-$step.png"
done
for scene in hanging:240 bridge:360 tear:240; do
    name=${scene%%:*}
    step=${scene#*:}
    "$bin/meko" simulate "$scenes/$name.scene.json" --steps "$step" --out "$tmp/$name.json" \
        --frames "$tmp/$name" --frame-every "$step" --size 360x240
    cp "$tmp/$name/frame_$(printf %06d "$step").png" "$here/joints-$name.png"
done
echo "wrote $here/joints-car-{0,360,720,1200}.png, joints-hanging.png, joints-bridge.png, joints-tear.png"
