#!/usr/bin/python3
# SPDX-License-Identifier: BSD-3-Clause
"""Where a search spends its steps, row by row (docs/infotaxis.md, "Why the far starts are not won").

Every lattice move is upwind or crosswind, so a search from (x0, y0) that finds the source
takes y0 upwind steps and T - y0 crosswind ones. Leaving a row upwind strands whatever
mass that row still holds. Under either likelihood a hit confines the source to the cone
of the site its patch came from, and "nothing" rules out no site, so the sites of a row
that can still hold the source are those inside every hit's cone (the first contact's
included) that the searcher has not stood on; a hit in the row itself puts the source
upwind of it. A row left with no such site is a certified exit, otherwise a risky one.

For each episode (`olfsearch trajectory`, the episodes of run.sh: seed 31) this prints,
per band of 20 rows counted from the source, the row exits, how many were risky, the
sites left behind, and the crosswind steps taken in those rows; and, per episode, the
steps onto a site the hits so far had ruled out (outside one of their cones).

usage: row_exits.py OLFSEARCH POLICY X,Y EPISODES [trajectory options...]
"""
import re
import subprocess
import sys

BAND = 20


def trajectory(binary, spec, start, episode, extra):
    """The sites (x, y) of one episode and the direction of the hit at each (None: nothing)."""
    out = subprocess.run([binary, "trajectory", "--policy", spec, "--start", start, "--seed", "31",
                          "--episode", str(episode)] + extra, capture_output=True, text=True, check=True).stdout
    steps = []
    for line in out.splitlines()[2:]:
        fields = line.split()
        hit = re.search(r"hit dx=(-?\d)", line)
        steps.append((int(fields[1]), int(fields[2]), int(hit.group(1)) if hit else None))
    return steps


def bands(steps, totals, wasted):
    # The cones of the hits' origins (x', y'), the source s within each: s.x - s.y >= x' - y'
    # and s.x + s.y <= x' + y', so their intersection is two numbers.
    low, high = -10**9, 10**9
    visited = set()
    crosswind = {}
    for k, (x, y, dx) in enumerate(steps):
        visited.add((x, y))
        if k > 0 and not (x - y >= low and x + y <= high):
            wasted[0] += 1
        if dx is not None:
            ox, oy = x - dx, y - 1
            low, high = max(low, ox - oy), min(high, ox + oy)
        if k + 1 == len(steps):
            break
        if steps[k + 1][1] == y:
            crosswind[y] = crosswind.get(y, 0) + 1
        elif steps[k + 1][1] == y - 1:
            left = [] if dx is not None else [c for c in range(low + y, high - y + 1) if (c, y) not in visited]
            band = totals.setdefault((y - 1) // BAND, [0, 0, 0, 0])
            band[0] += 1
            band[1] += bool(left)
            band[2] += len(left)
            band[3] += crosswind.get(y, 0)


def main(binary, spec, start, episodes, extra):
    totals = {}
    wasted = [0]
    for e in range(episodes):
        bands(trajectory(binary, spec, start, e, extra), totals, wasted)
    print(f"{spec} from ({start}), {episodes} episodes (per episode; "
          f"{wasted[0] / episodes:.1f} steps onto a site the hits had ruled out):")
    for band in sorted(totals):
        exits, risky, left, crosswind = (v / episodes for v in totals[band])
        rows = "past the source's row" if band < 0 else f"rows {band * BAND + 1:4d}-{band * BAND + BAND:4d} from the source"
        print(f"  {rows}: {exits:5.1f} exits, {risky:5.1f} risky, {left:6.1f} sites left behind, "
              f"{crosswind:6.1f} crosswind steps")


if __name__ == "__main__":
    if len(sys.argv) < 5:
        sys.exit(__doc__.strip().splitlines()[-1])
    main(sys.argv[1], sys.argv[2], sys.argv[3], int(sys.argv[4]), sys.argv[5:])
