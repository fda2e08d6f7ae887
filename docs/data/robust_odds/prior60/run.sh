#!/bin/bash
# cone, robust-infotaxis and robust-infotaxis:strand_odds_blocks=8 under --source prior (the
# source drawn from the searcher's own 800-row prior given the first contact), 60 episodes a
# start, seed 32, step limit 20000 (a search that reaches it counts as a miss at the limit).
# Usage: run.sh (from the project's root; OLFSEARCH names the binary)
B=${OLFSEARCH:-build/cli/olfsearch}
OUT=${OUT:-docs/data/robust_odds/prior60}
for s in 0,25 5,25 0,50 10,50 0,100 20,100 0,200; do
  t=${s/,/_}
  [ -f $OUT/prior_$t.json ] && continue
  nice -n 5 $B compare --policies "cone,robust-infotaxis,robust-infotaxis:strand_odds_blocks=8" --prior-depth 800 \
     --source prior --start $s --episodes 60 --seed 32 --max-steps 20000 --threads 1 \
     --checkpoint $OUT/prior_$t.ckpt --json $OUT/prior_$t.json > $OUT/prior_$t.txt 2>&1
done
echo done > $OUT/DONE
