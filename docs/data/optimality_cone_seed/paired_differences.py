# SPDX-License-Identifier: BSD-3-Clause
# Paired differences of search times from the cone's on the same episodes, from the
# per-episode CSV of `olfsearch compare ... --csv FILE` (docs/optimality.md):
#   python3 paired_differences.py FILE.csv
import csv, sys, math, collections
rows = collections.defaultdict(dict)
for r in csv.DictReader(open(sys.argv[1])):
    rows[r['policy'].split(':')[0]][int(r['index'])] = (int(r['steps']), r['status'])
cone = rows['cone']
for p, eps in rows.items():
    d = [eps[i][0] - cone[i][0] for i in eps if eps[i][1] == 'found' and cone[i][1] == 'found']
    n = len(d); m = sum(d) / n; sd = math.sqrt(sum((x - m) ** 2 for x in d) / (n - 1)) if n > 1 else 0
    f = [eps[i][0] for i in eps if eps[i][1] == 'found']
    mf = sum(f) / len(f)
    print(f"{p:18s} n={len(eps)} found={len(f)} mean={mf:.3f} minus cone (both found, {n}): {m:+.3f} +- {1.96*sd/math.sqrt(n):.3f}")
