#!/usr/bin/env bash
# Regenerates the user guide's pictures with the real program's batch mode (under Xvfb when there is no
# display). Run from anywhere after building: bash docs/make-screenshots.sh
set -euo pipefail
cd "$(dirname "$0")/.."
build="${HARLEY_BUILD:-./build}"
studio="$build/app/harley-studio/harley-studio"
harley="$build/app/harley/harley"
field="$build/app/harley-field/harley-field"
run() { if [ -n "${DISPLAY:-}" ]; then "$studio" "$@"; else xvfb-run -a -s "-screen 0 1600x1200x24" "$studio" "$@"; fi; }
mkdir -p docs/images
run --open examples/case1.input --triangulate maxmin --window-screenshot docs/images/studio-maxmin.png --quit
run --open examples/case1.input --triangulate maxmin --colour min-angle --screenshot docs/images/maxmin-min-angle.png --quit
run --open examples/case1.input --triangulate minmax --colour max-angle --screenshot docs/images/minmax-max-angle.png --quit
run --open examples/case1.input --triangulate maxmin --colour max-angle --screenshot docs/images/maxmin-max-angle.png --quit
run --open examples/case3.input --triangulate maxmin --refine --max-cells 5000 --colour aspect-ratio --window-screenshot docs/images/case3-refined.png --quit
# Case 5: the Case 1 mesh in 8 spectral parts, and the Fiedler vector of its first bisection.
run --open examples/case1.input --triangulate maxmin --partition 3 --partition-type spectral --refine-cut --colour-by part --screenshot docs/images/case5-parts.png --quit
run --open examples/case1.input --triangulate maxmin --partition 3 --partition-type spectral --colour-by fiedler --contours 16 --screenshot docs/images/case5-fiedler.png --quit
# Case 4: the shock-reflection channel before adaptation, after one cycle (the interpolated solution), and
# after a second cycle on the exact field sampled at the first cycle's grid (what the next solver run gives).
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
c4=examples/case4
run --open-grid $c4/channel.grid --open-solution $c4/channel.soln --colour-by density --contours 12 --screenshot docs/images/case4-input.png --quit
"$harley" -ig $c4/channel.grid -is $c4/channel.soln -og "$tmp/g2" -os "$tmp/q2" -a -r 6 --power 0.2 --max-cells 6000 --smooth 0 --smooth-iters 0 >/dev/null
"$field" oblique-shock -ig "$tmp/g2" -os "$tmp/q2x"
"$harley" -ig "$tmp/g2" -is "$tmp/q2x" -og "$tmp/g3" -os "$tmp/q3" -a -r 6 --power 0.2 --max-cells 12000 --smooth 0 --smooth-iters 0 >/dev/null
"$field" oblique-shock -ig "$tmp/g3" -os "$tmp/q3x"
run --open-grid "$tmp/g2" --open-solution "$tmp/q2" --colour-by density --contours 12 --screenshot docs/images/case4-cycle1.png --quit
run --open-grid "$tmp/g3" --open-solution "$tmp/q3x" --colour-by density --contours 12 --screenshot docs/images/case4-cycle2.png --quit
# The Case 4 loop with OpenFOAM (examples/shock-reflection): the starting mesh and the two adapted ones,
# coloured by rhoCentralFoam's density on each. HARLEY_SHOCK_LOOP names the work folder of a run.sh run
# already made (run.sh --work DIR; the full loop takes long); without it the coarse loop is run here. The
# solver's .vtu becomes a HARLEY solution through harley -a at the grid's own cell count (no refinement).
loop=${HARLEY_SHOCK_LOOP:-}
if [ -z "$loop" ]; then
  loop="$tmp/loop"
  HARLEY="$harley" HARLEY_FIELD="$field" examples/shock-reflection/run.sh --coarse --work "$loop" >/dev/null
fi
for k in mesh0 adapt1 adapt2; do
  cells=$(awk '{ print $1; exit }' "$loop/$k.grid")
  vtu=$(ls -d "$loop/$k"/VTK/*/internal.vtu | tail -n 1)
  "$harley" -ig "$loop/$k.grid" -is "$vtu" --gamma 1.4 -a --max-cells "$cells" --smooth 0 --smooth-iters 0 \
    -og "$tmp/$k.grid" -os "$tmp/$k.soln" </dev/null >/dev/null
  # edges on: the view leaves them out of a dense mesh at this size, and the pictures are of the meshes
  printf 'open %s\nopen-solution %s\ncolour-by density\ncontours 12\nshow edges on\nfit\nscreenshot %s\n' \
    "$tmp/$k.grid" "$tmp/$k.soln" "docs/images/shock-reflection-$k.png" >"$tmp/$k.cmd"
  run --commands "$tmp/$k.cmd" --quit
done
# From an airfoil file to an SU2 mesh: the NLR 7301 main element and flap, named, refined, coloured by marker.
nlr=tests/data/nlr7301
run --far-field circle:2:64 --import-airfoil $nlr/NLR7301-main.dat --import-airfoil $nlr/NLR7301-flap.dat --marker 1:main:wall --marker 2:flap:wall --triangulate maxmin --refine --min-angle 25 --max-cells 6000 --export-su2 "$tmp/nlr7301.su2" --show-markers --screenshot docs/images/airfoil-markers.png --screenshot-size 900x560 --quit
run --far-field circle:2:64 --import-airfoil $nlr/NLR7301-main.dat --import-airfoil $nlr/NLR7301-flap.dat --marker 1:main:wall --marker 2:flap:wall --window-screenshot docs/images/airfoil-import.png --quit
echo "Pictures written to docs/images/"
