# Prints docs/infotaxis.md's table of the 300-episode runs under --source prior:
# `cone` and `robust-infotaxis` on the same episodes, the speed-up being cone's mean over
# robust-infotaxis's mean over its found searches. Usage: python3 table.py (in this folder)
import json
import os

starts = ["0_50", "5_25", "10_50", "20_100"]
print("| start | cone: mean steps, misses | robust-infotaxis: mean steps, speed-up, misses [95% CI] (by cause) |")
print("|---|---|---|")
for s in starts:
    f = f"prior_{s}.json"
    if not os.path.exists(f):
        continue
    cone, robust = json.load(open(f))["results"]
    c, r = cone["search_time"]["mean"], robust["search_time"]["mean"]
    ci, m = robust["miss_rate_ci95"], robust["misses"]
    causes = ", ".join(f"{v} {k.replace('_', ' ')}" for k, v in m.items() if k != "total" and v)
    print(f"| ({s.replace('_', ', ')}) | {c:.1f}, {cone['misses']['total']} of {cone['episodes']} | "
          f"{r:.1f}, x{c / r:.2f}, {m['total']} of {robust['episodes']} [{ci[0]:.3f}, {ci[1]:.3f}]"
          + (f" ({causes})" if causes else "") + " |")

# run_small_odds.sh's and run_exact.sh's runs: every policy against cone on the same episodes.
for f in [f"{prefix}_{s}.json" for prefix in ("small_odds", "exact") for s in starts]:
    if not os.path.exists(f):
        continue
    s = "_".join(f[: -len(".json")].split("_")[-2:])
    results = json.load(open(f))["results"]
    c = results[0]["search_time"]["mean"]
    print(f"\n{f}: ({s.replace('_', ', ')}), cone {c:.1f} steps, {results[0]['misses']['total']} of {results[0]['episodes']} missed:")
    for r in results[1:]:
        spec = ", ".join(f"{k} {r['params'][k]:g}" for k in ("strand_budget", "strand_odds", "strand_odds_blocks"))
        ci, m = r["miss_rate_ci95"], r["misses"]
        print(f"- {r['policy']} ({spec}): {r['search_time']['mean']:.1f}, x{c / r['search_time']['mean']:.2f}, "
              f"{m['total']} of {r['episodes']} [{ci[0]:.3f}, {ci[1]:.3f}] ({m['stranded']} stranded)")
