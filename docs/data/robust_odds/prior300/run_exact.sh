#!/bin/bash
# Under --source prior with the exact likelihood (the planner's law the world's, so the
# budget's and the odds rule's bounds hold by construction): cone and budget 0.005 + odds
# 0.005, a bound of 0.01 on the stranding probability, 300 episodes from (0, 50), seed 33.
# Usage: run_exact.sh (from the project's root)
B=${OLFSEARCH:-build/cli/olfsearch}
OUT=${OUT:-docs/data/robust_odds/prior300}
nice -n 5 $B compare --policies "cone,robust-infotaxis:strand_budget=0.005,strand_odds=0.005" --likelihood exact \
   --prior-depth 800 --source prior --start 0,50 --episodes 300 --seed 33 --max-steps 20000 --threads 2 \
   --checkpoint $OUT/exact_0_50.ckpt --json $OUT/exact_0_50.json > $OUT/exact_0_50.txt 2>&1
