#!/bin/bash
# robust-infotaxis (shipped defaults) against cone, 300 fresh episodes a start, 800-row prior.
# Usage: run.sh TAG POLICY_SPEC
B=${OLFSEARCH:-build/cli/olfsearch}
OUT=${OUT:-docs/data/robust_odds/fresh300}
tag=$1; spec=$2
for s in 0,25 5,25 0,50 10,50 0,100 20,100 0,200; do
  t=${s/,/_}
  [ -f $OUT/${tag}_$t.json ] && continue
  nice -n 5 $B compare --policies "cone,$spec" --prior-depth 800 --start $s --episodes 300 --seed 31 --threads 1 \
     --checkpoint $OUT/${tag}_$t.ckpt --json $OUT/${tag}_$t.json > $OUT/${tag}_$t.txt 2>&1
done
echo done > $OUT/${tag}_DONE
