#!/bin/bash
# Under --source prior, the odds rule at the miss rate: strand_odds = 0.01 (with the
# default budget 0.01, a bound of 0.01 + 0.01 on the stranding probability), and budget and
# odds at 0.005 each (a bound of 0.01), beside cone and the blocked rule, on the episodes of
# run.sh (seed 33). Usage: run_small_odds.sh START... (from the project's root)
B=${OLFSEARCH:-build/cli/olfsearch}
OUT=${OUT:-docs/data/robust_odds/prior300}
for s in "$@"; do
  t=${s/,/_}
  [ -f $OUT/small_odds_$t.json ] && continue
  nice -n 5 $B compare --policies "cone,robust-infotaxis:strand_odds=0.01,robust-infotaxis:strand_budget=0.005,strand_odds=0.005,robust-infotaxis:strand_odds_blocks=8" \
     --prior-depth 800 --source prior --start $s --episodes 300 --seed 33 --max-steps 20000 --threads 2 \
     --checkpoint $OUT/small_odds_$t.ckpt --json $OUT/small_odds_$t.json > $OUT/small_odds_$t.txt 2>&1
done
