#!/usr/bin/env bash
# The manual's Case 4 loop with a real flow solver (issue 18): the oblique shock reflection in the channel
# [0,4] x [0,1], solved by OpenFOAM's rhoCentralFoam on harley's one-cell-thick polyMesh, read back from
# foamToVTK with `harley -is`, adapted twice with `harley -a` and solved again after each cycle. Each solve
# is measured against the exact solution (harley-field oblique-shock --l1-error), and so is a uniform mesh
# of the same number of cells, meshed, solved and measured the same way. Standard output is one line per
# solve:
#
#   cycle K: cells N, L1 density error E, uniform mesh of M cells: U
#
# (cycle 0 is the uniform starting mesh itself). Everything else goes to the logs in the work folder.
#
#   examples/shock-reflection/run.sh [--coarse] [--work DIR]
#
# --coarse: a starting mesh of about 600 cells and cycles to 1500 and 3000 (the CTest test); otherwise
# 2000, 6000 and 12000 as examples/case4. --work DIR keeps the files there (default: a new temporary
# folder, removed at the end). Installs nothing: the programs are taken from ./build (or HARLEY_BUILD, or
# HARLEY and HARLEY_FIELD) and OpenFOAM from Debian's `openfoam` package; what is missing is named.
set -euo pipefail

here=$(cd "$(dirname "$0")" && pwd)
coarse=0
work=""
while [ $# -gt 0 ]; do
  case "$1" in
    --coarse) coarse=1 ;;
    --work)
      [ $# -ge 2 ] || { echo "run.sh: --work needs a folder" >&2; exit 2; }
      work=$2
      shift
      ;;
    *) echo "usage: $0 [--coarse] [--work DIR]" >&2; exit 2 ;;
  esac
  shift
done

build=${HARLEY_BUILD:-$here/../../build}
HARLEY=${HARLEY:-$build/app/harley/harley}
FIELD=${HARLEY_FIELD:-$build/app/harley-field/harley-field}
FOAM_BASHRC=${FOAM_BASHRC:-/usr/share/openfoam/etc/bashrc}

# What the loop needs, all named at once when something is missing.
missing=()
[ -x "$HARLEY" ] || missing+=("harley ($HARLEY; build it: cmake --build build --target harley)")
[ -x "$FIELD" ] || missing+=("harley-field ($FIELD; build it: cmake --build build --target harley-field)")
if [ -r "$FOAM_BASHRC" ]; then
  # OpenFOAM's environment; its bashrc reads unset variables.
  set +u
  # shellcheck disable=SC1090
  . "$FOAM_BASHRC" >/dev/null 2>&1 || true
  set -u
else
  missing+=("OpenFOAM's environment ($FOAM_BASHRC; Debian: apt-get install openfoam)")
fi
for program in rhoCentralFoam foamToVTK topoSet createPatch; do
  command -v "$program" >/dev/null 2>&1 || missing+=("$program (OpenFOAM; Debian: apt-get install openfoam)")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "run.sh: cannot run the loop; missing:" >&2
  for m in "${missing[@]}"; do echo "  $m" >&2; done
  exit 1
fi

if [ $coarse -eq 1 ]; then
  spacing=0.14 start=450 cycles=(1000 2000) end_time=3
else
  spacing=0.068 start=2000 cycles=(6000 12000) end_time=4
fi

if [ -z "$work" ]; then
  work=$(mktemp -d)
  trap 'rm -rf "$work"' EXIT
else
  mkdir -p "$work"
fi
work=$(cd "$work" && pwd)
cd "$work"

# run LOG COMMAND...: the command's output to LOG; on failure, say which step and where its log is.
run() {
  local log=$1
  shift
  local status=0
  "$@" >"$log" 2>&1 </dev/null || status=$?
  if [ $status -ne 0 ]; then
    echo "run.sh: $1 failed (exit status $status); its output: $work/$log" >&2
    tail -n 5 "$log" >&2
    exit 1
  fi
}

# new_case NAME: the OpenFOAM case folder NAME with the example's 0/, constant/ and system/ (the mesh is
# written into NAME/constant/polyMesh by harley).
new_case() {
  rm -rf "$1"
  mkdir -p "$1"
  cp -r "$here/0" "$here/constant" "$here/system" "$1/"
  sed -i "s/^endTime .*/endTime         $end_time;/; s/^writeInterval .*/writeInterval   $end_time;/" \
    "$1/system/controlDict"
}

# solve NAME: the channel's one patch split into its four sides, rhoCentralFoam to the end time, the last
# time step as a .vtu; prints the .vtu's path.
solve() {
  run "$1.topoSet.log" topoSet -case "$1"
  run "$1.createPatch.log" createPatch -overwrite -case "$1"
  run "$1.solve.log" rhoCentralFoam -case "$1"
  run "$1.vtk.log" foamToVTK -latestTime -noFaceZones -excludePatches '(".*")' -case "$1"
  local vtu
  vtu=$(ls -d "$1"/VTK/*/internal.vtu | tail -n 1)
  [ -f "$vtu" ] || { echo "run.sh: foamToVTK wrote no internal.vtu for $1" >&2; exit 1; }
  echo "$vtu"
}

# error GRID SOLUTION: the L1 density error against the exact solution.
error() {
  run error.log "$FIELD" oblique-shock -ig "$1" --l1-error "$2"
  sed -n 's/^L1 density error //p' error.log
}

# cells LOG: the cell count harley printed last.
cells() { sed -n 's/^Number of cells \([0-9]*\)$/\1/p' "$1" | tail -n 1; }

# mesh_uniform NAME CELLS SPACING: a near-uniform mesh (a triangular lattice of the spacing, refined up to
# CELLS) as NAME.grid and the case NAME.
mesh_uniform() {
  run "$1.points.log" "$FIELD" oblique-shock --domain-points "$1.input" --fill "$3"
  new_case "$1"
  run "$1.mesh.log" "$HARLEY" -i "$1.input" -o "$1.grid" -o "$1/constant/polyMesh" --marker 1:channel \
    --max-cells "$2" --smooth 0 --smooth-iters 0
}

# A uniform mesh of about `cells` cells: the lattice's cells have area sqrt(3)/4 h^2 in a channel of area
# 4, so h = sqrt(4 / (sqrt(3)/4) / cells); 4% wider so that the lattice gives fewer and harley's
# refinement adds the last ones.
spacing_for() { awk -v n="$1" 'BEGIN { printf "%.6f", 1.04 * sqrt(16 / sqrt(3) / n) }'; }

mesh_uniform mesh0 "$start" "$spacing"
grid=mesh0.grid
n=$(cells mesh0.mesh.log)
vtu=$(solve mesh0)
e=$(error "$grid" "$vtu")
echo "cycle 0: cells $n, L1 density error $e, uniform mesh of $n cells: $e"

k=0
for target in "${cycles[@]}"; do
  k=$((k + 1))
  # Adapt to the solver's solution: refine by the density divided difference (-r 6, length power 0.2).
  new_case "adapt$k"
  run "adapt$k.log" "$HARLEY" -ig "$grid" -is "$vtu" --gamma 1.4 -a -r 6 --power 0.2 --max-cells "$target" \
    --smooth 0 --smooth-iters 0 -og "adapt$k.grid" -os "adapt$k.soln" -o "adapt$k/constant/polyMesh"
  grid=adapt$k.grid
  n=$(cells "adapt$k.log")
  vtu=$(solve "adapt$k")
  e=$(error "$grid" "$vtu")
  # The uniform mesh of as many cells, solved and measured the same way.
  mesh_uniform "uniform$k" "$n" "$(spacing_for "$n")"
  m=$(cells "uniform$k.mesh.log")
  uniform_vtu=$(solve "uniform$k")
  u=$(error "uniform$k.grid" "$uniform_vtu")
  echo "cycle $k: cells $n, L1 density error $e, uniform mesh of $m cells: $u"
done
