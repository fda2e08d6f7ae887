#!/usr/bin/python3
# SPDX-License-Identifier: BSD-3-Clause
"""The trade-off of docs/infotaxis.md on 300 fresh episodes a start (prior 800 rows deep):
for each start, each setting's speed-up over cone on the same episodes (cone's mean search
time over the setting's mean over its found searches) against its miss rate with the
exact 95% interval, from the compare reports TAG_X_Y.json of docs/data/robust_odds/fresh300/
(its run.sh made them). The shaded corner is the target: at least 1.5x at most 1% misses,
the interval's upper end under 1.5% (the dashed line).

usage: robust_tradeoff_fresh.py DIR OUT.png
"""
import json
import os
import sys

from robust_tradeoff import draw  # the panels, shared with the screen's figure

# (tag of the files, label, marker), from the safest to the fastest rule
SETTINGS = [
    ("blocks8", "odds 0.05 per block of 8 (strand_odds_blocks=8)", "s"),
    ("blocks8odds01", "odds 0.1 per block of 8", "D"),
    ("default", "odds 0.05 per row (the shipped defaults)", "o"),
    ("stall01", "odds 0.05 per row, sweeping when blocked (stall_gain=0.1)", "v"),
    ("odds01", "odds 0.1 per row (strand_odds=0.1)", "^"),
]


def point(directory, tag, start):
    path = f"{directory}/{tag}_{start[0]}_{start[1]}.json"
    if not os.path.exists(path):
        return None
    cone, rule = json.load(open(path))["results"]
    assert cone["policy"] == "cone", cone["policy"]
    assert rule["episodes"] == cone["episodes"]
    return {
        "speedup": cone["search_time"]["mean"] / rule["search_time"]["mean"],
        "miss": rule["miss_rate"],
        "ci": rule["miss_rate_ci95"],
        "episodes": rule["episodes"],
    }


def main(directory, target):
    draw(lambda setting, start: point(directory, setting[0], start), SETTINGS, target,
         "robust-infotaxis, prior 800 rows deep",
         "300 fresh episodes a start (seed 31) against cone on the same episodes "
         "(target: shaded, >= 1.5x at <= 1% misses with the upper end under 1.5%)", 0.8, 0.35, 0.015)


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit(__doc__.strip().splitlines()[-1])
    main(sys.argv[1], sys.argv[2])
