#!/bin/sh
# Makes docs/images/keeping-{none,perimeter,area}.png (docs/shape-keeping.md): the same soft blob
# dropped on the ground with each ShapeKeeping, drawn by the OpenGL sample viewer (under Xvfb with
# Mesa's software renderer) at the frame just after impact.
# usage: docs/images/keeping-images.sh [MEKO_VIEWER] [FRAME]  (defaults: build/debug/bin/meko-viewer, 20)
set -e
here=$(cd "$(dirname "$0")" && pwd)
viewer=${1:-build/debug/bin/meko-viewer}
frame=${2:-20}
for keeping in none perimeter area; do
    LIBGL_ALWAYS_SOFTWARE=1 xvfb-run -a -s "-screen 0 1024x768x24" "$viewer" "$here/keeping-$keeping.scene.json" \
        --size 480x300 --frames "$frame" --screenshot "$here/keeping-$keeping.png"
done
echo "wrote $here/keeping-none.png, keeping-perimeter.png, keeping-area.png"
