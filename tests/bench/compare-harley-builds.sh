#!/bin/bash
# Runs the same harley requests (the five cases, solution adaptation, every partitioning type, .vtu) with two
# builds of harley and compares everything each run writes, its screen output and exit status included.
# For a refactoring that must change no result: build the commit before it in a worktree, then
#   tests/bench/compare-harley-builds.sh OLD/build/app/harley/harley build/app/harley/harley examples
# usage: compare-harley-builds.sh HARLEY_A HARLEY_B EXAMPLES_DIR (exit 1 when any run differs)
[ $# -eq 3 ] || { echo "usage: $0 HARLEY_A HARLEY_B EXAMPLES_DIR" >&2; exit 2; }
A=$(realpath "$1"); B=$(realpath "$2"); E=$(realpath "$3")
runs=(
 "c1:-i $E/case1.input -o c1.grid"
 "c1m:-i $E/case1.input -o c1m.grid -minmax"
 "c1v:-i $E/case1.input -o c1v.vtu"
 "c2:-i $E/case2.input -o c2.grid -minmax --max-ar 1.6 --max-cells 3000"
 "c3a:-i $E/case3.input -o c3a.grid --max-ar 1.55 --max-cells 5000"
 "c3b:-i $E/case3.input -o c3b.grid --min-angle 25 --curve-boundary 4:straight"
 "c3c:-i $E/case3.input -o c3c.grid --min-angle 25 --max-cells 3000 --smooth 0.5 --smooth-iters 3"
 "c3m:-i $E/case3.input -o c3m.grid -minmax --min-angle 20 --max-cells 4000"
 "c4:-ig $E/case4/channel.grid -is $E/case4/channel.soln -a -r 6 --power 0.2 --max-cells 6000 --smooth 0 --smooth-iters 0 -og c4.grid -os c4.soln"
 "c4s:-ig $E/case4/channel.grid -is $E/case4/channel.soln -a -r 4 --power 0.2 --max-cells 8000 --smooth 0.3 --smooth-iters 2 -og c4s.grid -os c4s.soln"
 "p1:-ig $E/case4/channel.grid -p --partition-dim 3 --partition-type 1 -o p1.grid"
 "p2:-ig $E/case4/channel.grid -p --partition-dim 3 --partition-type 2 --refine-cut -o p2.grid"
 "p3:-ig $E/case4/channel.grid -p --partition-dim 4 --partition-type 3 --refine-cut -o p3.grid"
 "p4:-ig $E/case4/channel.grid -p --partition-dim 4 --partition-type 4 -o p4.grid"
 "p3v:-ig $E/case4/channel.grid -p --partition-dim 2 --partition-type 3 -o p3v.vtu"
)
root=$(mktemp -d)
diffs=0
for r in "${runs[@]}"; do
  name=${r%%:*}; args=${r#*:}
  for side in a b; do
    mkdir -p $root/$side/$name; cd $root/$side/$name
    h=$A; [ $side = b ] && h=$B
    $h $args < /dev/null > stdout.txt 2> stderr.txt; echo "exit $?" >> stdout.txt
  done
  if diff -r $root/a/$name $root/b/$name > $root/$name.diff; then
    echo "same  $name ($(ls $root/a/$name | wc -l) files: $(ls $root/a/$name | tr '\n' ' '))"
  else
    echo "DIFF  $name: $(head -5 $root/$name.diff | tr '\n' ' ')"; diffs=$((diffs+1))
  fi
done
echo "outputs in $root; $diffs of ${#runs[@]} runs differ"
[ $diffs -eq 0 ]
