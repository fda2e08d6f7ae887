"""Prints each compare report of this folder as table rows: every policy after the first
(cone) with its mean steps over found searches, the ratio cone / policy of those means,
and its misses. Usage: python3 table.py FILE.json [FILE.json ...]"""
import json
import sys

for path in sys.argv[1:]:
    results = json.load(open(path))["results"]
    cone = results[0]
    start = tuple(cone["start"]) if "start" in cone else "?"
    for r in results[1:]:
        spec = r["policy_spec"].split(":", 1)[-1] if ":" in r["policy_spec"] else "(defaults)"
        changed = [kv for kv in spec.split(",") if kv.split("=")[0] in ("tie_margin", "lookahead_upwind", "horizon")]
        label = ",".join(kv for kv in changed if not kv.endswith("=0") and kv != "horizon=1") or "defaults"
        print(f"| {start} | {r['episodes']} | {cone['search_time']['mean']:.1f} | {label} | "
              f"{r['search_time']['mean']:.1f} | x{cone['search_time']['mean'] / r['search_time']['mean']:.2f} | "
              f"{r['misses']['total']} of {r['episodes']} |")
