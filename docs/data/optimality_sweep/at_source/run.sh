#!/bin/sh
# The sweep bound at the world's own source (the second line of `solve --sweep-bound`), the
# prior's depth set to y0, which holds the source (the bound at the source does not
# depend on it). Usage: run.sh (from the project's root; OLFSEARCH names the binary)
B=${OLFSEARCH:-build/cli/olfsearch}
for law in exact gauss; do
for s in 0,5 0,10 0,15 0,20 5,20 0,25 5,25 0,30; do
  [ $law = gauss ] && [ $s = 0,30 ] && continue  # not run: 15 GB, the exact law's row stands
  y=${s#*,}
  echo "== $law $s depth $y"
  /usr/bin/time -f "%e s %M KB" $B solve --start $s --likelihood $law --prior-depth $y --sweep-bound 2>&1
done
done
