#!/bin/sh
# The sweep bound at the world's own source alone (`solve --sweep-bound --sweep-at-source`:
# the states reachable from the source's first contacts, so farther starts fit), under the
# exact law, the prior's depth set to y0 (the bound at the source does not depend on it).
# Usage: run.sh [START...] (from the project's root; OLFSEARCH names the binary).
B=${OLFSEARCH:-build/cli/olfsearch}
[ $# -gt 0 ] || set -- 0,30 0,35 0,40 10,35
for s in "$@"; do
  y=${s#*,}
  echo "== exact $s depth $y"
  /usr/bin/time -f "%e s %M KB" $B solve --start $s --likelihood exact --prior-depth $y --sweep-bound --sweep-at-source 2>&1
done
