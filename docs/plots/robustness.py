#!/usr/bin/python3
# SPDX-License-Identifier: BSD-3-Clause
"""The robustness figure of docs/turbulence.md: mean search time (found searches, with
its 95% interval) and miss rate (with its exact 95% interval) of infotaxis, space-aware
infotaxis and counterturning against the factor by which the posterior's D, V or R is
wrong, from the JSON reports of docs/data/robustness/run_robustness.sh (the windy
benchmark, or the filament plume with its WORLD argument).

usage: robustness.py DIR OUT.png [--table]   (--table also prints the markdown table)
"""
import json
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

FACTORS = [0.25, 0.5, 1, 2, 4]
KINDS = [("d", "diffusivity D"), ("v", "wind speed V"), ("r", "emission rate R")]
POLICIES = ["infotaxis", "space-aware-infotaxis", "counterturning"]


def label(f):
    return f"{f:g}"


def results(path):
    """The reports of one JSON file: a list (compare) or one report (evaluate), bare or
    under the provenance header's "results"."""
    data = json.load(open(path))
    if isinstance(data, dict) and "results" in data:
        data = data["results"]
    return data if isinstance(data, list) else [data]


def reports(directory, kind, f):
    out = {r["policy"]: r for r in results(f"{directory}/{kind}_{label(f)}.json")}
    out["counterturning"] = results(f"{directory}/{kind}_{label(f)}_counterturning.json")[0]
    return out


def main(directory, target, table=False):
    data = {(k, f): reports(directory, k, f) for k, _ in KINDS for f in FACTORS}
    fig, axes = plt.subplots(2, 3, figsize=(12, 6.5), sharex=True)
    for col, (kind, name) in enumerate(KINDS):
        for policy, marker in zip(POLICIES, "osd"):
            rows = [data[(kind, f)][policy] for f in FACTORS]
            means = [r["search_time"]["mean"] if r["found"] else float("nan") for r in rows]
            lo = [m - r["search_time"]["mean_ci95"][0] if r["found"] > 1 else 0 for m, r in zip(means, rows)]
            hi = [r["search_time"]["mean_ci95"][1] - m if r["found"] > 1 else 0 for m, r in zip(means, rows)]
            axes[0, col].errorbar(FACTORS, means, yerr=[lo, hi], marker=marker, capsize=3, label=policy)
            miss = [r["miss_rate"] for r in rows]
            mlo = [m - r["miss_rate_ci95"][0] for m, r in zip(miss, rows)]
            mhi = [r["miss_rate_ci95"][1] - m for m, r in zip(miss, rows)]
            axes[1, col].errorbar(FACTORS, miss, yerr=[mlo, mhi], marker=marker, capsize=3, label=policy)
        axes[0, col].set_title(f"model {name} x factor")
        axes[1, col].set_xlabel(f"factor on the model's {name.split()[-1]}")
        for ax in axes[:, col]:
            ax.set_xscale("log", base=2)
            ax.set_xticks(FACTORS)
            ax.set_xticklabels([label(f) for f in FACTORS])
            ax.axvline(1, color="grey", lw=0.5)
        axes[0, col].set_yscale("log")
        axes[1, col].set_ylim(-0.02, 1.02)
    axes[0, 0].set_ylabel("mean steps of the found searches")
    axes[1, 0].set_ylabel("miss rate")
    axes[0, 0].legend(fontsize=8)
    any_report = data[("d", 1)]["infotaxis"]
    scenario = any_report["scenario"]
    if scenario["world"] == "filament":
        world = (f"filament plume, start {scenario['start_m'][1]:g} m downwind, posterior on the windy formula "
                 f"(factor 1: D {scenario['windy']['D']:.3g} m^2/s, V {scenario['windy']['V']:g} m/s, "
                 f"R {scenario['windy']['R']:g} /s)")
    else:
        world = f"windy benchmark (R_bar {scenario['r_bar']:g})"
    fig.suptitle(f"{world}\n{any_report['episodes']} episodes per point, censored at {any_report['max_steps']} steps; "
                 "counterturning ignores R")
    fig.tight_layout()
    fig.savefig(target, dpi=110)
    if table:
        print("| model error | policy | episodes | found | mean steps [95% CI] | miss rate [95% CI] |")
        print("|---|---|---|---|---|---|")
        for kind, name in KINDS:
            for f in FACTORS:
                for policy in POLICIES:
                    r = data[(kind, f)][policy]
                    t = r["search_time"]
                    mean = (f"{t['mean']:.1f} [{t['mean_ci95'][0]:.1f}, {t['mean_ci95'][1]:.1f}]"
                            if r["found"] > 1 else "-")
                    lo, hi = r["miss_rate_ci95"]
                    print(f"| {name.split()[-1]} x {label(f)} | {policy} | {r['episodes']} | {r['found']} | {mean} | "
                          f"{r['miss_rate']:.3f} [{lo:.3f}, {hi:.3f}] |")


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2], "--table" in sys.argv[3:])
