#!/usr/bin/python3
# SPDX-License-Identifier: BSD-3-Clause
"""The trade-off of docs/infotaxis.md on a prior 800 rows deep: for each start, each strand
rule's speed-up over cone on the same episodes (cone's mean search time over the rule's
mean over its found searches) against its miss rate with the exact 95% interval, from the
compare reports of docs/data/robust_odds/ (its README says how they were made). The
shaded corner is the target: at least 1.5x at most 1% misses.

usage: robust_tradeoff.py DIR OUT.png [--table]   (--table also prints the markdown table)
"""
import json
import re
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

STARTS = [(0, 25), (5, 25), (0, 50), (10, 50), (0, 100), (20, 100), (0, 200)]
# (directory, index of the policy in its compare, label, marker)
SETTINGS = [
    ("spare_budget", 1, "budget 0.01", "o"),
    ("final", 1, "budget 0.01 + odds 0.05", "s"),
    ("final", 2, "budget 0.01 + odds 0.1", "D"),
    ("spare_budget", 3, "budget 0.02 + odds 0.05 (odds moves spare the budget)", "^"),
]


def results(path):
    data = json.load(open(path))
    return data["results"] if isinstance(data, dict) and "results" in data else data


def point(directory, setting, start):
    sub, index, _, _ = setting
    rows = results(f"{directory}/{sub}/fixed_{start[0]}_{start[1]}.json")
    cone, rule = rows[0], rows[index]
    assert cone["policy"] == "cone", cone["policy"]
    assert rule["episodes"] == cone["episodes"]
    return {
        "speedup": cone["search_time"]["mean"] / rule["search_time"]["mean"],
        "cone": cone["search_time"]["mean"],
        "mean": rule["search_time"]["mean"],
        "miss": rule["miss_rate"],
        "ci": rule["miss_rate_ci95"],
        "misses": rule["misses"]["total"],
        "episodes": rule["episodes"],
        "spec": rule["policy_spec"],
    }


def draw(point, settings, target, legend_title, suptitle, xmin, ylim, cap_line):
    """The seven starts' panels: for each setting (label, marker), point(setting, start)
    gives its speed-up and miss rate with the interval (None: not run there)."""
    fig, axes = plt.subplots(2, 4, figsize=(14, 6.5), sharey=True)
    flat = axes.ravel()
    for ax, start in zip(flat, STARTS):
        ax.fill_between([1.5, 2.6], 0.0, 0.01, color="tab:green", alpha=0.25, lw=0)
        episodes = set()
        for setting in settings:
            p = point(setting, start)
            if p is None:
                continue
            episodes.add(p["episodes"])
            ax.errorbar([p["speedup"]], [p["miss"]], yerr=[[p["miss"] - p["ci"][0]], [p["ci"][1] - p["miss"]]],
                        marker=setting[-1], capsize=3, ls="none", label=setting[-2])
        ax.axvline(1.0, color="grey", lw=0.8, ls=":")
        ax.set_title(f"start ({start[0]}, {start[1]}), {'/'.join(map(str, sorted(episodes)))} episodes", fontsize=9)
        ax.set_xlim(xmin, 2.6)
        # Linear below 1% (the target), logarithmic above: both the cap and tens of % of misses show.
        ax.set_yscale("symlog", linthresh=0.01, linscale=1.0)
        ax.set_ylim(0.0, ylim)
        ax.axhline(cap_line, color="tab:green", lw=0.8, ls="--")
        ax.set_xlabel("speed-up over cone (same episodes)", fontsize=8)
    for ax in axes[:, 0]:
        ax.set_ylabel("miss rate (exact 95% interval)", fontsize=8)
    handles, labels = flat[0].get_legend_handles_labels()
    flat[-1].axis("off")
    flat[-1].legend(handles, labels, loc="center", fontsize=8, title=legend_title, title_fontsize=8)
    fig.suptitle(suptitle, fontsize=10)
    fig.tight_layout()
    fig.savefig(target, dpi=100)


def main(directory, target, table=False):
    draw(lambda setting, start: point(directory, setting, start), SETTINGS, target,
         "strand rule (prior 800 rows deep)",
         "Overshoot-aware infotaxis against cone on a prior that does not know the distance "
         "(target: shaded, >= 1.5x at <= 1% misses)", 0.4, 0.6, 0.01)
    if table:
        print("| start | cone: mean steps | " + " | ".join(s[2] for s in SETTINGS) + " |")
        print("|---|---|" + "---|" * len(SETTINGS))
        for start in STARTS:
            cells = []
            for s in SETTINGS:
                p = point(directory, s, start)
                cells.append(f"{p['mean']:.1f}, x{p['speedup']:.2f}, {p['misses']} of {p['episodes']}"
                             f" [{p['ci'][0]:.3f}, {p['ci'][1]:.3f}]")
            c = point(directory, SETTINGS[0], start)["cone"]
            print(f"| ({start[0]}, {start[1]}) | {c:.1f} | " + " | ".join(cells) + " |")


if __name__ == "__main__":
    args = [a for a in sys.argv[1:] if a != "--table"]
    if len(args) != 2:
        print(__doc__, file=sys.stderr)
        sys.exit(2)
    main(args[0], args[1], "--table" in sys.argv)
