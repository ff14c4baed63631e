#!/usr/bin/env bash
# The engine's floors (docs/dev/architecture.md, "Layers"): each directory of core/ may include only the
# directories below it, and core/ includes neither Qt nor VTK; ui/vtk (harley_vtk) includes no Qt. Prints
# every include that breaks a rule as FILE:LINE: include, and fails when there is one.
set -euo pipefail
root="${1:?usage: check-layers.sh SOURCE_DIR}"
cd "$root"

# What each core directory may include besides itself.
declare -A allowed=(
  [util]=""
  [geometry]="util"
  [io]="util geometry"
  [mesh]="util geometry io"
  [triangulate]="util geometry io mesh"
  [quality]="util geometry io mesh"
  [partition]="util geometry io mesh"
  [domain]="util geometry io mesh triangulate"
  [size]="util geometry io mesh triangulate domain"
  [refine]="util geometry io mesh triangulate quality domain size"
  [layers]="util geometry io mesh triangulate quality domain size refine"
  [solution]="util geometry io mesh triangulate quality domain size refine"
  [edit]="util geometry io mesh triangulate quality domain size refine solution"
  [pipeline]="util geometry io mesh triangulate quality domain size refine layers solution edit partition"
)

broken=0
checked=0
for dir in core/*/; do
  layer=$(basename "$dir")
  if [ -z "${allowed[$layer]+set}" ]; then
    echo "core/$layer: a directory the layer table does not know (add it to tests/layers/check-layers.sh)"
    broken=$((broken + 1))
    continue
  fi
  while IFS=: read -r file line text; do
    checked=$((checked + 1))
    target=$(sed -E 's/^#include ["<]([^"/>]*)\/.*$/\1/' <<<"$text")
    [ "$target" = "$layer" ] && continue
    case " ${allowed[$layer]} " in *" $target "*) continue ;; esac
    echo "$file:$line: $text (core/$layer may include: ${allowed[$layer]:-nothing of core})"
    broken=$((broken + 1))
  done < <(grep -Hn -E '^#include "[a-z]+/' "$dir"*.h "$dir"*.cpp 2>/dev/null || true)
done

while IFS=: read -r file line text; do
  echo "$file:$line: $text (the engine uses neither Qt nor VTK)"
  broken=$((broken + 1))
done < <(grep -rHn -E '^#include [<"](Q[A-Za-z]|vtk)' core || true)
while IFS=: read -r file line text; do
  echo "$file:$line: $text (harley_vtk uses no Qt)"
  broken=$((broken + 1))
done < <(grep -rHn -E '^#include [<"]Q[A-Za-z]' ui/vtk || true)

if [ "$broken" -gt 0 ]; then
  echo "layers: $broken includes break the rules"
  exit 1
fi
echo "layers: $checked includes between core's directories, all downward"
