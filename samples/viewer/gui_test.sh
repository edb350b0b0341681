#!/bin/sh
# Runs the viewer headless under Xvfb with Mesa's software renderer, then checks its screenshot.
# Exits 77 (ctest SKIP_RETURN_CODE) when xvfb-run is not installed.
# usage: gui_test.sh VIEWER CHECKER SCENE OUT.png [CHECKER OPTION]
set -e
command -v xvfb-run >/dev/null 2>&1 || { echo "xvfb-run not found: skipping"; exit 77; }
rm -f "$4"
LIBGL_ALWAYS_SOFTWARE=1 xvfb-run -a -s "-screen 0 1024x768x24" "$1" "$3" --size 480x320 --frames 90 --screenshot "$4"
"$2" "$4" $5
