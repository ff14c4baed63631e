#!/usr/bin/env bash
# Regenerates the user guide's pictures with the real program's batch mode (under Xvfb when there is no
# display). Run from anywhere after building: bash docs/make-screenshots.sh
set -euo pipefail
cd "$(dirname "$0")/.."
studio=./build/app/harley-studio/harley-studio
run() { if [ -n "${DISPLAY:-}" ]; then "$studio" "$@"; else xvfb-run -a -s "-screen 0 1600x1200x24" "$studio" "$@"; fi; }
mkdir -p docs/images
run --open examples/case1.input --triangulate maxmin --window-screenshot docs/images/studio-maxmin.png --quit
run --open examples/case1.input --triangulate maxmin --colour min-angle --screenshot docs/images/maxmin-min-angle.png --quit
run --open examples/case1.input --triangulate minmax --colour max-angle --screenshot docs/images/minmax-max-angle.png --quit
run --open examples/case1.input --triangulate maxmin --colour max-angle --screenshot docs/images/maxmin-max-angle.png --quit
run --open examples/case3.input --triangulate maxmin --refine --max-cells 5000 --colour aspect-ratio --window-screenshot docs/images/case3-refined.png --quit
echo "Pictures written to docs/images/"
