#!/bin/bash
# cone and robust-infotaxis under --source prior (the source drawn from the searcher's own
# 800-row prior given the first contact), 300 episodes a start on episodes not used before
# (seed 33), step limit 20000 (a search that reaches it counts as a miss at the limit). One
# start on the axis (under this protocol the axis starts differ only through the first
# contact's law: prior60/ drew the same 60 searches from all four) and the three off it.
# Usage: run.sh (from the project's root; OLFSEARCH names the binary)
B=${OLFSEARCH:-build/cli/olfsearch}
OUT=${OUT:-docs/data/robust_odds/prior300}
for s in 0,50 10,50 5,25 20,100; do
  t=${s/,/_}
  [ -f $OUT/prior_$t.json ] && continue
  nice -n 5 $B compare --policies "cone,robust-infotaxis" --prior-depth 800 \
     --source prior --start $s --episodes 300 --seed 33 --max-steps 20000 --threads 1 \
     --checkpoint $OUT/prior_$t.ckpt --json $OUT/prior_$t.json > $OUT/prior_$t.txt 2>&1
done
echo done > $OUT/DONE
