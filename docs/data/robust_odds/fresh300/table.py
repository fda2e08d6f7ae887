import json, sys, os
starts = ["0_25","5_25","0_50","10_50","0_100","20_100","0_200"]
tags = sys.argv[1:]
print("| start | cone: mean steps | " + " | ".join(tags) + " |")
print("|---|---|" + "---|"*len(tags))
for s in starts:
    cells = []; cone = None
    for t in tags:
        f = f"{t}_{s}.json"
        if not os.path.exists(f): cells.append("-"); continue
        c, r = json.load(open(f))['results']
        cone = c['search_time']['mean']
        ci = r['miss_rate_ci95']; m = r['misses']
        cells.append(f"{r['search_time']['mean']:.1f}, x{cone/r['search_time']['mean']:.2f}, {m['total']} of {r['episodes']} [{ci[0]:.3f}, {ci[1]:.3f}]")
    print(f"| ({s.replace('_', ', ')}) | {cone:.1f} | " + " | ".join(cells) + " |")
