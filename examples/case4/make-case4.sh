#!/bin/sh
# Regenerates examples/case4 (see README.md): the channel's boundary point file, its grid of 2000 cells and
# the exact oblique-shock solution on it. With --cycles it also runs the two adaptation cycles of README.md
# (their files are not committed; .gitignore lists them).
#
#   examples/case4/make-case4.sh [--cycles]
#
# The programs are taken from ./build (the README's build directory) unless HARLEY and HARLEY_FIELD name
# them, or HARLEY_BUILD names another build directory.
set -eu
here=$(cd "$(dirname "$0")" && pwd)
build=${HARLEY_BUILD:-$here/../../build}
HARLEY=${HARLEY:-$build/app/harley/harley}
FIELD=${HARLEY_FIELD:-$build/app/harley-field/harley-field}
case "${1:-}" in
  "" | --cycles) ;;
  *) echo "usage: $0 [--cycles]" >&2; exit 2 ;;
esac
cd "$here"

# The channel [0,4] x [0,1] as a point file: 148 boundary segments and interior points on a triangular
# lattice, both of spacing 0.068, so that the grid is near-uniform (cells of area about 0.002).
"$FIELD" oblique-shock --domain-points channel.input --fill 0.068
# Triangulated (1986 cells) and refined to 2000, no smoothing (the flags answer harley's questions).
"$HARLEY" -i channel.input -o channel.grid --max-cells 2000 --smooth 0 --smooth-iters 0 </dev/null
# The exact field on it: what a flow solver would give on this grid.
"$FIELD" oblique-shock -ig channel.grid -os channel.soln

if [ "${1:-}" = "--cycles" ]; then
  # Cycle 1: refine by the density divided difference (-r 6) to 6000 cells, the solution interpolated.
  "$HARLEY" -ig channel.grid -is channel.soln -og channel.grid.2 -os channel.soln.2 \
    -a -r 6 --power 0.2 --max-cells 6000 --smooth 0 --smooth-iters 0 </dev/null
  # The next "solver run": the exact field sampled on the new grid.
  "$FIELD" oblique-shock -ig channel.grid.2 -os channel.soln.2x
  # Cycle 2, from the adapted grid and its new solution, to 12000 cells.
  "$HARLEY" -ig channel.grid.2 -is channel.soln.2x -og channel.grid.3 -os channel.soln.3 \
    -a -r 6 --power 0.2 --max-cells 12000 --smooth 0 --smooth-iters 0 </dev/null
  "$FIELD" oblique-shock -ig channel.grid.3 -os channel.soln.3x
fi
