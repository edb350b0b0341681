#!/bin/sh
# Makes docs/images/models-{springs,pressure,shape}.png (docs/runtime.md, "Body models"): the greedy
# blob, at half size and its own material, dropped on the ground with plain springs, with gas
# pressure (150 N/m) and with shape matching (0.5), drawn by `meko simulate --frames` 2.5 s in.
# usage: docs/images/models-images.sh [MEKO] [STEP]   (defaults: build/release/bin/meko, 150)
set -e
here=$(cd "$(dirname "$0")" && pwd)
meko=${1:-build/release/bin/meko}
step=${2:-150}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
for model in springs pressure shape; do
    "$meko" simulate "$here/models-$model.scene.json" --steps "$step" --out "$tmp/$model.json" \
        --frames "$tmp/$model" --frame-every "$step" --size 480x300
    cp "$tmp/$model/frame_$(printf %06d "$step").png" "$here/models-$model.png"
done
echo "wrote $here/models-springs.png, models-pressure.png, models-shape.png"
