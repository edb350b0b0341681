#!/bin/sh
# Makes the sprite pictures of docs/rendering.md, docs/authoring.md and docs/editor.md from the
# jelly sample (samples/sprites): a strip of frames of samples/scenes/sprites.scene.json drawn by
# `meko simulate --frames` (the software rasteriser), the same scene in meko-viewer (under xvfb-run
# with Mesa's software renderer) and the editor's preview of the imported sprite.
# usage: docs/images/sprites-images.sh [BIN]   (default: build/debug/bin; needs meko, meko-viewer,
#        meko-editor and xvfb-run)
set -e
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
bin=${1:-build/debug/bin}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
"$bin/meko" simulate "$root/samples/scenes/sprites.scene.json" --seconds 3 --out "$tmp/state.json" \
    --frames "$tmp/frames" --frame-every 45 --size 400x160
for step in 0 45 90 360; do
    cp "$tmp/frames/frame_$(printf %06d "$step").png" "$here/sprites-frame-$step.png"
done
"$bin/meko" simulate "$root/samples/scenes/sprites.scene.json" --seconds 1.5 --out "$tmp/state.json" \
    --frames "$tmp/mesh" --frame-every 90 --size 400x160 --no-sprites
cp "$tmp/mesh/frame_000090.png" "$here/sprites-mesh-90.png"
LIBGL_ALWAYS_SOFTWARE=1 ASAN_OPTIONS=detect_leaks=0 xvfb-run -a -s "-screen 0 1024x768x24" \
    "$bin/meko-viewer" "$root/samples/scenes/sprites.scene.json" --size 640x300 --frames 90 \
    --screenshot "$here/viewer-sprites.png"
QT_QPA_PLATFORM=offscreen ASAN_OPTIONS=detect_leaks=0 "$bin/meko-editor" --screenshot "$here/editor-sprite.png" \
    --size 1280x720 --algorithms cdt --simulate 0.6 "$root/samples/sprites/jelly.png"
echo "wrote $here/sprites-frame-{0,45,90,360}.png, sprites-mesh-90.png, viewer-sprites.png, editor-sprite.png"
