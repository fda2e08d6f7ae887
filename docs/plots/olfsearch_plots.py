#!/usr/bin/python3
# SPDX-License-Identifier: BSD-3-Clause
"""Draws the paper's figures from a reproduction output directory.

    /usr/bin/python3 docs/plots/olfsearch_plots.py OUT_DIR [--to DIR] [--only NAME,...]
    /usr/bin/python3 docs/plots/olfsearch_plots.py --db FILE [--experiments ID,...] --to DIR

reads the CSV files that `olfsearch reproduce --out OUT_DIR` writes (their columns are
described in docs/plots/README.md), or with --db the per-episode records of a results
store (docs/results-store.md, through store.StoreSource: every experiment, or the chosen
ones), and writes each figure as PNG and SVG into DIR (default OUT_DIR/figures, or
./figures with --db). A figure whose input is missing or empty is skipped with a
note on stderr; a malformed file (a missing column, a value that is not a number) is
reported and makes the script exit with status 1 once every other figure is drawn.

Data flow: every figure is drawn by plot_<name>(data, ...) from what load_<name>(source)
returns, and every load_* reads its tables only through source.table(name, columns).
CsvSource reads OUT_DIR/<name>.csv; store.StoreSource derives the same tables from a
results store.

Needs matplotlib and numpy (Debian: python3-matplotlib, which brings python3-numpy).
"""

import argparse
import csv
import math
import os
import sys
import traceback

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import matplotlib.ticker  # noqa: E402
import numpy as np  # noqa: E402

DEFAULT_DIFFUSIVITY = 1.0 / 3.0
FIGSIZE = (6.0, 4.0)
# Legends readable at the size the figures are shown (docs, report.md).
LEGEND_SIZE = 8
WIDE_FIGSIZE = (9.0, 3.8)
DPI = 100
POLICY_STYLE = {  # colour and line style per policy, so a policy looks the same everywhere
    "passive": ("tab:red", "-"),
    "cone": ("tab:blue", "--"),
    "pruned": ("tab:green", "-."),
    "max-likelihood": ("tab:orange", ":"),
    "infotaxis": ("tab:purple", (0, (5, 1, 1, 1))),
    "robust-infotaxis": ("tab:brown", "-"),
}
PAPER_EXPONENT_TEXT = {1.5: "3/2", 1.25: "5/4", 7.0 / 6.0: "7/6"}


class Missing(Exception):
    """An input that is absent or holds no rows: the figure is skipped."""


class Malformed(Exception):
    """An input that cannot be read as specified: the run fails."""


# --------------------------------------------------------------------------- sources

# Column types: "str", "float" (empty or nan allowed: NaN), "int" (0/1 flags as well).
def _convert(value, kind, where):
    text = value.strip()
    if kind == "str":
        return text
    if kind == "float":
        if text == "" or text.lower() == "nan":
            return math.nan
        try:
            return float(text)
        except ValueError:
            raise Malformed(f"{where}: '{text}' is not a number") from None
    if kind == "int":
        lowered = text.lower()
        if lowered in ("true", "false"):
            return int(lowered == "true")
        try:
            return int(text)
        except ValueError:
            raise Malformed(f"{where}: '{text}' is not an integer") from None
    raise ValueError(f"unknown column type {kind}")


class CsvSource:
    """Tables as OUT_DIR/<name>.csv, with a header row naming the columns."""

    def __init__(self, directory):
        self.directory = directory

    def has(self, name):
        return os.path.isfile(self._path(name))

    def _path(self, name):
        return os.path.join(self.directory, name + ".csv")

    def table(self, name, columns):
        """Rows of table `name` as dicts of the `columns` ({column: type}); extra columns
        are ignored. Raises Missing if the file is absent or has no rows, Malformed if a
        column is missing or a value has the wrong type."""
        path = self._path(name)
        if not os.path.isfile(path):
            raise Missing(f"{path} not found")
        with open(path, newline="") as handle:
            reader = csv.DictReader(handle)
            if reader.fieldnames is None:
                raise Missing(f"{path} is empty")
            header = [field.strip() for field in reader.fieldnames]
            absent = [c for c in columns if c not in header]
            if absent:
                raise Malformed(f"{path}: missing column(s) {', '.join(absent)} "
                                f"(has {', '.join(header)})")
            rows = []
            for line, raw in enumerate(reader, start=2):
                raw = {k.strip(): v for k, v in raw.items() if k is not None}
                row = {}
                for column, kind in columns.items():
                    value = raw.get(column)
                    if value is None:
                        raise Malformed(f"{path}:{line}: row too short for column {column}")
                    row[column] = _convert(value, kind, f"{path}:{line} column {column}")
                rows.append(row)
        if not rows:
            raise Missing(f"{path} has a header but no rows")
        return rows


def run_info(source):
    """The optional key,value table run_info (diffusivity, seed, ...) as a dict of strings."""
    try:
        return {r["key"]: r["value"] for r in source.table("run_info", {"key": "str", "value": "str"})}
    except Missing:
        return {}


def diffusivity_of(source, override):
    if override is not None:
        return override
    value = run_info(source).get("diffusivity")
    if value is None:
        return DEFAULT_DIFFUSIVITY
    try:
        return float(value)
    except ValueError:
        raise Malformed(f"run_info: diffusivity '{value}' is not a number") from None


# --------------------------------------------------------------------------- loaders

def load_fig1(source):
    snapshot = source.table("fig1_plume_snapshot", {"x": "float", "y": "float"})
    profile = source.table("fig1_profile", {"y": "float", "x": "float", "empirical": "float",
                                            "exact": "float", "eq1": "float"})
    return {"snapshot": snapshot, "profile": profile}


def load_fig2(source):
    return source.table("fig2_cone", {"x": "float", "y": "float", "in_cone": "int",
                                      "in_parabola": "int", "p_c": "float"})


def load_fig3(source):
    return source.table("fig3_trajectories", {"policy": "str", "step": "int", "x": "float",
                                              "y": "float", "hit": "int"})


def load_fig4(source):
    histograms = source.table("fig4_histograms", {
        "policy": "str", "start_x": "float", "start_y": "float", "bin_lo": "float",
        "bin_hi": "float", "density": "float"})
    try:
        fits = source.table("fig4_fits", {"policy": "str", "start_x": "float",
                                          "start_y": "float", "t_s": "float", "b": "float"})
    except Missing:
        fits = []
    try:  # the exact laws on the same bins (the reproduction's exact experiment)
        exact = source.table("exact_fig4", {
            "policy": "str", "start_x": "float", "start_y": "float", "bin_lo": "float",
            "bin_hi": "float", "density": "float"})
    except Missing:
        exact = []
    return {"histograms": histograms, "fits": fits, "exact": exact}


def load_deep_prior(source):
    histograms = source.table("deep_prior_histograms", {
        "policy": "str", "start_x": "float", "start_y": "float", "prior": "str", "prior_depth": "int",
        "bin_lo": "float", "bin_hi": "float", "density": "float"})
    try:
        summary = source.table("deep_prior_summary", {
            "policy": "str", "start_x": "float", "start_y": "float", "prior": "str", "prior_depth": "int",
            "episodes": "int", "found": "int", "mean": "float"})
    except Missing:
        summary = []
    return {"histograms": histograms, "summary": summary}


def load_scaling(source):
    points = source.table("scaling", {
        "policy": "str", "y0": "float", "median": "float", "median_lo": "float",
        "median_hi": "float", "mean": "float", "mean_se": "float", "t_s": "float",
        "t_s_se": "float"})
    try:
        fits = source.table("scaling_fits", {
            "policy": "str", "statistic": "str", "exponent": "float", "exponent_se": "float",
            "exponent_se_scatter": "float",
            "prefactor": "float", "paper_exponent": "float"})
    except Missing:
        fits = []
    return {"points": points, "fits": fits}


def load_x0_dependence(source):
    return source.table("x0_dependence", {"policy": "str", "x0": "float", "y0": "float",
                                          "mean": "float", "mean_se": "float",
                                          "median": "float"})


def load_pruned_tradeoff(source):
    rows = source.table("pruned_tradeoff", {"p_c": "float", "miss_rate": "float",
                                            "miss_lo": "float", "miss_hi": "float",
                                            "mean": "float", "mean_se": "float"})
    try:
        table = source.table("exact_tradeoff", {"policy": "str", "p_c": "float", "miss_rate": "float",
                                                "mean": "float", "mc_mean": "float", "mc_mean_se": "float"})
    except Missing:
        table = []
    exact = [r for r in table if r["policy"] == "pruned"]
    cone = [r for r in table if r["policy"] == "cone"]
    return {"rows": rows, "exact": exact, "cone": cone[0] if cone else None}


def load_exact_exponents(source):
    exact = source.table("exact_scaling", {"policy": "str", "y0": "float", "mean": "float",
                                           "median": "float", "paper_exponent": "float"})
    try:  # the Monte Carlo study's medians, for their local exponents beside the exact ones
        monte_carlo = source.table("scaling", {"policy": "str", "y0": "float", "median": "float",
                                               "median_lo": "float", "median_hi": "float"})
    except Missing:
        monte_carlo = []
    return {"exact": exact, "monte_carlo": monte_carlo}


# --------------------------------------------------------------------------- helpers

def style(policy):
    """The policy's colour and line style, by its name (a spec's parameters dropped)."""
    return POLICY_STYLE.get(policy.split(":")[0], ("black", "-"))


def group(rows, *keys):
    """Rows grouped by the values of `keys`, in order of first appearance."""
    groups = {}
    for row in rows:
        groups.setdefault(tuple(row[k] for k in keys), []).append(row)
    return groups


def column(rows, name):
    return np.array([r[name] for r in rows], dtype=float)


def exponent_text(exponent):
    for value, text in PAPER_EXPONENT_TEXT.items():
        if abs(value - exponent) < 1e-6:
            return text
    return f"{exponent:g}"


def law_density(t, t_s, b):
    """The paper's Eq. 3 normalised (its printed form integrates to 1/sqrt(2)):
    (1 + t_s/t) exp(-(t - t_s)^2 / (2 b t)) / (2 sqrt(2 pi b t))."""
    t = np.asarray(t, dtype=float)
    return (1.0 + t_s / t) * np.exp(-(t - t_s) ** 2 / (2.0 * b * t)) / (2.0 * np.sqrt(2.0 * np.pi * b * t))


def plume_boundary(axis, diffusivity, y_max, label=True, factors=(1.0,)):
    """The parabolic region |x| = c sqrt(D y), drawn with y pointing down the page (downwind)."""
    y = np.linspace(0.0, y_max, 200)
    for i, c in enumerate(factors):
        x = c * np.sqrt(diffusivity * y)
        name = (r"$|x| = \sqrt{Dy}$" if c == 1.0 else rf"$|x| = {c:g}\sqrt{{Dy}}$") if label else None
        line_style = "--" if i == 0 else ":"
        axis.plot(x, y, color="0.3", linestyle=line_style, linewidth=1.0, label=name)
        axis.plot(-x, y, color="0.3", linestyle=line_style, linewidth=1.0)


def wind_axes(axis):
    """y grows downwind: draw it downward, with the source at the top."""
    axis.invert_yaxis()
    lattice_ticks(axis.xaxis)
    lattice_ticks(axis.yaxis)
    axis.set_xlabel("x (crosswind)")
    axis.set_ylabel("y (downwind)")


PLAIN = matplotlib.ticker.FuncFormatter(lambda value, _: f"{value:g}")


def lattice_ticks(axis):
    """Ticks on lattice sites only (no 22.5 on an integer lattice)."""
    axis.set_major_locator(matplotlib.ticker.MaxNLocator(integer=True))


def plain_log_ticks(axis, limits):
    """On a log axis spanning under ~1.5 decades, label ticks as plain numbers (and the
    minor ones at 2 and 5 times a power of ten), so that the axis is not left with one label."""
    lo, hi = limits
    if lo > 0 and hi / lo < 30:
        axis.set_major_formatter(PLAIN)
        axis.set_minor_formatter(matplotlib.ticker.FuncFormatter(
            lambda value, _: f"{value:g}" if f"{value:e}"[0] in "25" else ""))


def save(figure, out_dir, name):
    figure.tight_layout()
    for extension in ("png", "svg"):
        figure.savefig(os.path.join(out_dir, f"{name}.{extension}"), dpi=DPI)
    plt.close(figure)
    return [os.path.join(out_dir, f"{name}.{e}") for e in ("png", "svg")]


# --------------------------------------------------------------------------- figures

def plot_fig1(data, diffusivity, out_dir):
    snapshot, profile = data["snapshot"], data["profile"]
    figure, (top, bottom) = plt.subplots(2, 1, figsize=(6.0, 6.0),
                                         gridspec_kw={"height_ratios": [2.2, 1.0]})
    xs, ys = column(snapshot, "x"), column(snapshot, "y")
    y_max = float(ys.max())
    top.scatter(xs, ys, s=6, color="tab:blue", label="odor patches")
    plume_boundary(top, diffusivity, y_max, factors=(1.0, 2.0))
    top.plot([0], [0], marker="*", color="black", markersize=10, linestyle="none", label="source")
    top.annotate("", xy=(0.92, 0.70), xytext=(0.92, 0.94), xycoords="axes fraction",
                 arrowprops={"arrowstyle": "->", "color": "0.2"})
    top.text(0.94, 0.82, "wind", transform=top.transAxes, fontsize=8, rotation=-90, va="center")
    wind_axes(top)
    top.set_title(f"Plume snapshot (D = {diffusivity:.3g})")
    top.legend(fontsize=LEGEND_SIZE, loc="lower left")

    row = profile[0]["y"]
    px = column(profile, "x")
    bottom.bar(px, column(profile, "empirical"), width=0.9, color="0.8", label="empirical")
    bottom.plot(px, column(profile, "exact"), color="tab:blue", marker=".", linewidth=1.0,
                label="lattice law $P_y(x)$")
    bottom.plot(px, column(profile, "eq1"), color="tab:red", linestyle="--", linewidth=1.0,
                label="Eq. 1")
    lattice_ticks(bottom.xaxis)
    bottom.set_xlabel("x")
    bottom.set_ylabel(f"p(x, y={row:g})")
    bottom.legend(fontsize=LEGEND_SIZE)
    reach = max(np.abs(xs).max(), np.abs(px).max()) + 1.0
    for axis in (top, bottom):
        axis.set_xlim(-reach, reach)
    return save(figure, out_dir, "fig1_plume")


def plot_fig2(rows, diffusivity, out_dir):
    cone = [r for r in rows if r["in_cone"]]
    if not cone:
        raise Malformed("fig2_cone: no row has in_cone = 1 (the vertex P must be one)")
    vertex = max(cone, key=lambda r: r["y"])
    xp, yp, p_c = vertex["x"], vertex["y"], vertex["p_c"]
    inside = [r for r in cone if r["in_parabola"]]
    outside = [r for r in cone if not r["in_parabola"]]
    figure, axis = plt.subplots(figsize=FIGSIZE)
    axis.scatter(column(outside, "x"), column(outside, "y"), s=22, facecolors="none",
                 edgecolors="0.3", linewidths=0.8, label="possible source (cone)")
    axis.scatter(column(inside, "x"), column(inside, "y"), s=22, color="tab:blue",
                 label=rf"inside the parabola ($p_c$ = {p_c:g})")
    axis.plot([xp], [yp], marker="s", color="tab:red", linestyle="none", label="P (vertex)")
    # The pruned region's boundary (x - xP)^2 = 4 D k ln(1 / (p_c sqrt(4 pi D k))), k = yP - y.
    k = np.linspace(1e-3, yp - column(cone, "y").min(), 400)
    argument = 1.0 / (p_c * np.sqrt(4.0 * np.pi * diffusivity * k))
    valid = argument > 1.0
    half_width = np.sqrt(4.0 * diffusivity * k[valid] * np.log(argument[valid]))
    axis.plot(xp + half_width, yp - k[valid], "k--", linewidth=1.0, label="parabolic region")
    axis.plot(xp - half_width, yp - k[valid], "k--", linewidth=1.0)
    wind_axes(axis)
    axis.set_aspect("equal", adjustable="datalim")
    axis.set_title("Causality cone of a contact at P")
    axis.legend(fontsize=LEGEND_SIZE, loc="lower right")
    return save(figure, out_dir, "fig2_cone")


def plot_fig3(rows, diffusivity, out_dir):
    by_policy = group(rows, "policy")
    figure, axes = plt.subplots(1, len(by_policy), figsize=(4.0 * len(by_policy) + 1.0, 4.5),
                                squeeze=False)
    y_max = max(r["y"] for r in rows)
    for axis, ((policy,), path) in zip(axes[0], by_policy.items()):
        path = sorted(path, key=lambda r: r["step"])
        colour, _ = style(policy)
        plume_boundary(axis, diffusivity, y_max)
        axis.plot(column(path, "x"), column(path, "y"), color=colour, linewidth=0.8,
                  label=f"{policy} ({path[-1]['step']} steps)")
        hits = [r for r in path if r["hit"]]
        axis.plot(column(hits, "x"), column(hits, "y"), "o", color="black", markersize=3.5,
                  label="odor contacts")
        axis.plot([path[0]["x"]], [path[0]["y"]], "^", color=colour, markersize=7, label="start")
        axis.plot([0], [0], "*", color="black", markersize=10, label="source")
        wind_axes(axis)
        axis.set_title(policy)
        axis.legend(fontsize=LEGEND_SIZE, loc="best")
    return save(figure, out_dir, "fig3_trajectories")


def plot_fig4(data, out_dir):
    fits = {(f["policy"], f["start_x"], f["start_y"]): f for f in data["fits"]}
    starts = group(data["histograms"], "start_x", "start_y")
    figure, axes = plt.subplots(1, len(starts), figsize=(4.6 * len(starts) + 0.6, 3.8),
                                squeeze=False)
    for index, (axis, ((sx, sy), rows)) in enumerate(zip(axes[0], starts.items())):
        for (policy,), bins in group(rows, "policy").items():
            bins = sorted(bins, key=lambda r: r["bin_lo"])
            lo, hi, density = column(bins, "bin_lo"), column(bins, "bin_hi"), column(bins, "density")
            if (lo <= 0).any():
                raise Malformed(f"fig4_histograms: a bin of {policy} starts at t <= 0, "
                                "which a log time axis cannot show")
            # Probability per unit ln t (= t rho(t)): on a log axis the areas are then the
            # bins' probabilities, as in a histogram with log-spaced bins.
            per_log = density * (hi - lo) / np.log(hi / lo)
            colour, line_style = style(policy)
            edges = np.append(lo, hi[-1])
            axis.stairs(per_log, edges, color=colour, linestyle=line_style, label=policy)
            law = sorted((r for r in data["exact"] if r["policy"] == policy
                          and r["start_x"] == sx and r["start_y"] == sy), key=lambda r: r["bin_lo"])
            if law:
                e_lo, e_hi = column(law, "bin_lo"), column(law, "bin_hi")
                e_per_log = column(law, "density") * (e_hi - e_lo) / np.log(e_hi / e_lo)
                axis.plot(np.sqrt(e_lo * e_hi), e_per_log, color=colour, marker="o", markersize=4,
                          markerfacecolor="none",
                          linestyle="none", label=f"{policy}: exact law")
            fit = fits.get((policy, sx, sy))
            # Eq. 3 is the paper's law for the cone-like searches; passive's search time is
            # not claimed to follow it (docs/reproduction.md), so no fit is drawn for it.
            if policy != "passive" and fit is not None and fit["t_s"] > 0 and fit["b"] > 0:
                t = np.geomspace(lo[0], hi[-1], 400)
                axis.plot(t, t * law_density(t, fit["t_s"], fit["b"]), color=colour,
                          linewidth=0.8, alpha=0.7,
                          label=rf"fit: $t_s$={fit['t_s']:.3g}, b={fit['b']:.3g}")
        axis.set_xscale("log")
        axis.set_xlabel("search time t (steps)")
        axis.set_ylabel(r"$t\,\rho(t)$ (probability per unit $\ln t$)")
        axis.set_title(f"{'abcdefgh'[index % 8]}) start ({sx:g}, {sy:g})")
        axis.legend(fontsize=LEGEND_SIZE)
    return save(figure, out_dir, "fig4_histograms")


def plot_deep_prior(data, out_dir):
    """Fig. 4's panels (t rho(t) on a log time axis) for each start (columns) and each prior
    (rows: a depth fixed for every start, then the default 2 y0), one line per policy."""
    summary = {(r["policy"], r["start_x"], r["start_y"], r["prior"]): r for r in data["summary"]}
    priors = group(data["histograms"], "prior", "prior_depth")
    kinds = list(dict.fromkeys(kind for kind, _ in priors))
    starts = list(group(data["histograms"], "start_x", "start_y"))
    figure, axes = plt.subplots(len(kinds), len(starts), figsize=(4.6 * len(starts) + 0.6, 3.6 * len(kinds)),
                                squeeze=False, sharex=True, sharey=True)
    # The time axis spans the bins that hold an episode (the empty ones from t = 1 up say nothing).
    held = [r for r in data["histograms"] if r["density"] > 0]
    if held:
        axes[0][0].set_xlim(min(r["bin_lo"] for r in held) / 1.25, max(r["bin_hi"] for r in held) * 1.25)
    top = 0.0
    for (kind, depth), rows in priors.items():
        r = kinds.index(kind)
        for (sx, sy), start_rows in group(rows, "start_x", "start_y").items():
            c = starts.index((sx, sy))
            axis = axes[r][c]
            for (policy,), bins in group(start_rows, "policy").items():
                bins = sorted(bins, key=lambda b: b["bin_lo"])
                lo, hi, density = column(bins, "bin_lo"), column(bins, "bin_hi"), column(bins, "density")
                if (lo <= 0).any():
                    raise Malformed(f"deep_prior_histograms: a bin of {policy} starts at t <= 0, "
                                    "which a log time axis cannot show")
                per_log = density * (hi - lo) / np.log(hi / lo)  # as Fig. 4: probability per unit ln t
                colour, line_style = style(policy)
                label = policy
                row = summary.get((policy, sx, sy, kind))
                if row is not None:
                    label += f": mean {row['mean']:.4g}, misses {row['episodes'] - row['found']}/{row['episodes']}"
                axis.stairs(per_log, np.append(lo, hi[-1]), color=colour, linestyle=line_style, label=label)
            prior = f"prior {depth} rows (every start)" if kind == "fixed" else f"prior 2 y0 = {depth} rows"
            axis.set_title(f"{'abcdefgh'[(r * len(starts) + c) % 8]}) start ({sx:g}, {sy:g}), {prior}",
                           fontsize=10)
            axis.set_xscale("log")
            axis.legend(fontsize=LEGEND_SIZE - 1, loc="upper left")
            top = max(top, axis.get_ylim()[1])
    axes[0][0].set_ylim(0.0, 1.4 * top)  # room for the legends above the peaks
    for axis in axes[-1]:
        axis.set_xlabel("search time t (steps)")
    for axis in axes.flat:
        plain_log_ticks(axis.xaxis, axis.get_xlim())
    for row in axes:
        row[0].set_ylabel(r"$t\,\rho(t)$ (per unit $\ln t$)")
    return save(figure, out_dir, "deep_prior_histograms")


STATISTIC_LABEL = {"median": "median search time", "mean": "mean search time",
                   "t_s": r"fitted $t_s$"}


def plot_scaling(data, out_dir):
    points, fits = data["points"], data["fits"]
    fit_of = {(f["policy"], f["statistic"]): f for f in fits}
    statistics = [s for s in ("median", "mean", "t_s")
                  if any(math.isfinite(r[s]) for r in points)]
    # One panel per statistic, and the local exponents: on a log-log plot the paper's slope
    # and the fit coincide, so the approach to 5/4 and 7/6 shows only as d ln t / d ln y0.
    figure, axes = plt.subplots(1, len(statistics) + 1, figsize=(3.6 * (len(statistics) + 1) + 0.6, 3.8),
                                squeeze=False)
    plot_local_exponents(axes[0][-1], points, fits)
    for axis, statistic in zip(axes[0], statistics):
        for (policy,), rows in group(points, "policy").items():
            rows = sorted((r for r in rows if math.isfinite(r[statistic])), key=lambda r: r["y0"])
            if not rows:
                continue
            colour, _ = style(policy)
            y0, value = column(rows, "y0"), column(rows, statistic)
            if statistic == "median":
                error = [value - column(rows, "median_lo"), column(rows, "median_hi") - value]
            else:
                error = column(rows, statistic + "_se")
            error = np.nan_to_num(np.asarray(error, dtype=float), nan=0.0)
            label = policy
            fit = fit_of.get((policy, statistic))
            if fit is not None and math.isfinite(fit["exponent"]):
                # The error widened by the points' scatter, as report.md quotes it.
                se = fit["exponent_se_scatter"]
                label = rf"{policy}: $k$={fit['exponent']:.3f}$\pm${se:.2g}"
                grid = np.geomspace(y0.min(), y0.max(), 50)
                axis.plot(grid, fit["prefactor"] * grid ** fit["exponent"], color=colour,
                          linewidth=1.0)
                paper = fit["paper_exponent"]
                if math.isfinite(paper):
                    # The paper's slope through the geometric centre of the points.
                    centre_y0 = math.exp(np.mean(np.log(y0)))
                    centre = fit["prefactor"] * centre_y0 ** fit["exponent"]
                    axis.plot(grid, centre * (grid / centre_y0) ** paper, color=colour,
                              linestyle=":", linewidth=1.0)
                    label += f" (paper {exponent_text(paper)})"
            axis.errorbar(y0, value, yerr=error, fmt="o", color=colour, markersize=4,
                          capsize=2, label=label)
        axis.set_xscale("log")
        axis.set_yscale("log")
        axis.set_xticks(sorted({r["y0"] for r in points}))
        axis.xaxis.set_major_formatter(PLAIN)
        axis.xaxis.set_minor_formatter(matplotlib.ticker.NullFormatter())
        plain_log_ticks(axis.yaxis, axis.get_ylim())
        axis.set_xlabel("$y_0$")
        axis.set_ylabel(STATISTIC_LABEL[statistic])
        axis.legend(fontsize=LEGEND_SIZE - 1, title="dotted: paper's slope", title_fontsize=LEGEND_SIZE - 1)
    return save(figure, out_dir, "scaling")


def plot_local_exponents(axis, points, fits):
    """The mean's local exponent between successive y0, its error from the two means'
    standard errors, with the paper's exponent of each policy as a dotted line."""
    papers = {}
    for (policy,), rows in group(points, "policy").items():
        colour, _ = style(policy)
        slopes = successive_slopes(rows, "mean")
        if not slopes:
            continue
        error = [math.hypot(a["mean_se"] / a["mean"], b["mean_se"] / b["mean"]) / math.log(b["y0"] / a["y0"])
                 for _, _, a, b in slopes]
        axis.errorbar([m for m, *_ in slopes], [k for _, k, *_ in slopes], yerr=np.nan_to_num(error, nan=0.0),
                      fmt="o-", color=colour, markersize=4, capsize=2, linewidth=1.0, label=policy)
        paper = next((f["paper_exponent"] for f in fits if f["policy"] == policy), math.nan)
        if math.isfinite(paper):
            papers[paper] = colour
    for paper, colour in papers.items():
        axis.axhline(paper, color=colour, linestyle=":", linewidth=1.0)
    axis.set_xscale("log")
    axis.xaxis.set_major_formatter(PLAIN)
    axis.xaxis.set_minor_formatter(matplotlib.ticker.FuncFormatter(
        lambda value, _: f"{value:g}" if f"{value:e}"[0] in "25" else ""))
    axis.set_xlabel("$y_0$ (midpoint of successive starts)")
    axis.set_ylabel(r"local exponent of the mean, $d\ln t / d\ln y_0$")
    axis.grid(True, which="both", alpha=0.3)
    if axis.get_legend_handles_labels()[0]:
        axis.legend(fontsize=LEGEND_SIZE - 1, title="dotted: paper", title_fontsize=LEGEND_SIZE - 1)


def plot_x0_dependence(rows, diffusivity, out_dir):
    figure, axis = plt.subplots(figsize=FIGSIZE)
    y0_values = sorted({r["y0"] for r in rows})
    if len(y0_values) > 1:
        print(f"olfsearch_plots: x0_dependence has several y0 ({y0_values}); each is a line",
              file=sys.stderr)
    for (policy, y0), points in group(rows, "policy", "y0").items():
        points = sorted(points, key=lambda r: r["x0"])
        colour, line_style = style(policy)
        x0, mean = column(points, "x0"), column(points, "mean")
        error = np.nan_to_num(column(points, "mean_se"), nan=0.0)
        suffix = f", $y_0$={y0:g}" if len(y0_values) > 1 else ""
        axis.errorbar(x0, mean, yerr=error, fmt="o", linestyle=line_style, color=colour,
                      markersize=4, capsize=2, label=f"{policy} mean{suffix}")
        if policy == "passive":
            # The paper's t_s ~ exp(x0^2 / (4 D y0)), through the point nearest the axis.
            grid = np.linspace(x0.min(), x0.max(), 100)
            reference = mean[0] * np.exp((grid ** 2 - x0[0] ** 2) / (4.0 * diffusivity * y0))
            axis.plot(grid, reference, color="0.4", linestyle=":", linewidth=1.2,
                      label=rf"$\propto \exp(x_0^2 / 4Dy_0)${suffix}")
        if policy != "passive":
            axis.axhline(mean[0], color=colour, linewidth=0.5, alpha=0.5)
    axis.set_yscale("log")
    plain_log_ticks(axis.yaxis, axis.get_ylim())
    offsets = sorted({r["x0"] for r in rows})
    if len(offsets) <= 12:
        axis.set_xticks(offsets)  # the starts themselves
        axis.xaxis.set_major_formatter(PLAIN)
    else:
        lattice_ticks(axis.xaxis)
    axis.set_xlabel("$x_0$ (crosswind offset of the start)")
    axis.set_ylabel("search time (steps)")
    title_y0 = f" at $y_0$ = {y0_values[0]:g}" if len(y0_values) == 1 else ""
    axis.set_title(f"Dependence on the start's offset{title_y0}")
    axis.legend(fontsize=LEGEND_SIZE)
    return save(figure, out_dir, "x0_dependence")


def plot_pruned_tradeoff(data, out_dir):
    rows = sorted(data["rows"], key=lambda r: r["p_c"])
    p_c = column(rows, "p_c")
    miss = column(rows, "miss_rate")
    miss_error = np.nan_to_num([miss - column(rows, "miss_lo"), column(rows, "miss_hi") - miss],
                               nan=0.0)
    figure, left = plt.subplots(figsize=FIGSIZE)
    left.errorbar(p_c, miss, yerr=np.clip(miss_error, 0.0, None), fmt="o-", color="tab:red",
                  markersize=4, capsize=2, label="miss rate (95% CI)")
    left.set_xscale("log")
    left.set_xlabel("$p_c$ (pruning threshold)")
    left.set_ylabel("miss rate", color="tab:red")
    left.tick_params(axis="y", colors="tab:red")
    left.set_ylim(bottom=0.0)
    right = left.twinx()
    right.errorbar(p_c, column(rows, "mean"), yerr=np.nan_to_num(column(rows, "mean_se"), nan=0.0),
                   fmt="s--", color="tab:blue", markersize=4, capsize=2,
                   label="mean search time")
    exact = sorted((r for r in data["exact"] if r["p_c"] > 0), key=lambda r: r["p_c"])
    if exact:
        left.plot(column(exact, "p_c"), column(exact, "miss_rate"), "x", color="black",
                  markersize=6, label="exact P(miss)")
        right.plot(column(exact, "p_c"), column(exact, "mean"), "+", color="black",
                   markersize=8, label="exact E[T | found]")
    cone = data["cone"]
    if cone is not None:
        # The claim is about this line: pruning buys time against cone, at a miss rate.
        right.axhline(cone["mean"], color="black", linestyle=":", linewidth=1.2,
                      label=f"cone, exact E[T] = {cone['mean']:.4g}")
        if math.isfinite(cone["mc_mean"]) and math.isfinite(cone["mc_mean_se"]):
            right.axhspan(cone["mc_mean"] - 1.96 * cone["mc_mean_se"], cone["mc_mean"] + 1.96 * cone["mc_mean_se"],
                          color="0.5", alpha=0.2, label="cone, Monte Carlo mean (95% CI)")
    right.set_ylabel("mean search time (found episodes)", color="tab:blue")
    right.tick_params(axis="y", colors="tab:blue")
    handles = left.get_legend_handles_labels()[0] + right.get_legend_handles_labels()[0]
    labels = left.get_legend_handles_labels()[1] + right.get_legend_handles_labels()[1]
    left.legend(handles, labels, fontsize=LEGEND_SIZE, loc="center left")
    left.set_title("Pruned strategy: misses against speed")
    return save(figure, out_dir, "pruned_tradeoff")


def successive_slopes(rows, key):
    """(geometric midpoint, local exponent) between successive y0 of `rows` whose `key`
    is finite and positive."""
    rows = sorted((r for r in rows if math.isfinite(r[key]) and r[key] > 0), key=lambda r: r["y0"])
    return [(math.sqrt(a["y0"] * b["y0"]), math.log(b[key] / a[key]) / math.log(b["y0"] / a["y0"]), a, b)
            for a, b in zip(rows, rows[1:])]


def plot_exact_exponents(data, out_dir):
    figure, axis = plt.subplots(figsize=(6.6, 4.2))
    papers = {}
    for (policy,), rows in group(data["exact"], "policy").items():
        colour, _ = style(policy)
        for key, marker, line_style, what in (("mean", "o", "-", "exact mean"),
                                              ("median", "s", "--", "exact median")):
            slopes = successive_slopes(rows, key)
            if slopes:
                axis.plot([s[0] for s in slopes], [s[1] for s in slopes], marker=marker,
                          linestyle=line_style, color=colour, markersize=4,
                          label=f"{policy}: {what}")
        paper = rows[0]["paper_exponent"]
        if math.isfinite(paper):
            papers[paper] = colour
        mc = [r for r in data["monte_carlo"] if r["policy"] == policy]
        slopes = successive_slopes(mc, "median")
        if slopes:
            # The order-statistic interval's half width over 1.96 as the median's se.
            def rel(r):
                return (r["median_hi"] - r["median_lo"]) / (2 * 1.959964) / r["median"]
            error = [math.hypot(rel(a), rel(b)) / math.log(b["y0"] / a["y0"]) for _, _, a, b in slopes]
            axis.errorbar([s[0] for s in slopes], [s[1] for s in slopes], yerr=error, fmt="^",
                          color=colour, alpha=0.45, markersize=4, capsize=2,
                          label=f"{policy}: Monte Carlo median")
    for paper, colour in papers.items():
        axis.axhline(paper, color=colour, linewidth=1.0, linestyle=":",
                     label=f"paper: {exponent_text(paper)}")
    axis.set_xscale("log")
    axis.set_xlabel("$y_0$ (geometric midpoint of successive starts)")
    axis.set_ylabel(r"local exponent $d \ln t / d \ln y_0$")
    axis.set_title("Local exponents of the search time, start (0, $y_0$)")
    axis.grid(True, which="both", alpha=0.3)
    axis.legend(fontsize=LEGEND_SIZE, ncol=2)
    return save(figure, out_dir, "exact_exponents")


# --------------------------------------------------------------------------- driver

def figures(diffusivity):
    """name -> function drawing it from a source into a directory."""
    return {
        "fig1": lambda s, d: plot_fig1(load_fig1(s), diffusivity, d),
        "fig2": lambda s, d: plot_fig2(load_fig2(s), diffusivity, d),
        "fig3": lambda s, d: plot_fig3(load_fig3(s), diffusivity, d),
        "fig4": lambda s, d: plot_fig4(load_fig4(s), d),
        "deep_prior": lambda s, d: plot_deep_prior(load_deep_prior(s), d),
        "scaling": lambda s, d: plot_scaling(load_scaling(s), d),
        "x0_dependence": lambda s, d: plot_x0_dependence(load_x0_dependence(s), diffusivity, d),
        "pruned_tradeoff": lambda s, d: plot_pruned_tradeoff(load_pruned_tradeoff(s), d),
        "exact_exponents": lambda s, d: plot_exact_exponents(load_exact_exponents(s), d),
    }


def main(argv):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("out_dir", nargs="?", help="the directory `olfsearch reproduce --out` wrote")
    parser.add_argument("--db", help="draw from this results store instead of OUT_DIR's CSV files")
    parser.add_argument("--experiments", help="with --db: comma-separated experiment ids (default: all)")
    parser.add_argument("--to", help="where to write the figures (default OUT_DIR/figures)")
    parser.add_argument("--only", help="comma-separated figure names (default: all)")
    parser.add_argument("--diffusivity", type=float,
                        help="eddy diffusivity D (default: run_info.csv, else 1/3)")
    args = parser.parse_args(argv)

    if args.db is not None:
        if args.out_dir is not None:
            print("olfsearch_plots: give OUT_DIR or --db, not both", file=sys.stderr)
            return 2
        try:
            ids = None if not args.experiments else [int(i) for i in args.experiments.split(",")]
        except ValueError:
            print(f"olfsearch_plots: --experiments expects ids like 1,3, got '{args.experiments}'",
                  file=sys.stderr)
            return 2
        import store  # docs/plots/store.py, beside this script
        try:
            source = store.StoreSource(args.db, ids, missing=Missing)
        except store.StoreError as error:
            print(f"olfsearch_plots: {error}", file=sys.stderr)
            return 2
        out_dir = args.to or "figures"
    else:
        if args.out_dir is None or not os.path.isdir(args.out_dir):
            print(f"olfsearch_plots: {args.out_dir or 'OUT_DIR (or --db FILE)'} is not a directory",
                  file=sys.stderr)
            return 2
        source = CsvSource(args.out_dir)
        out_dir = args.to or os.path.join(args.out_dir, "figures")
    os.makedirs(out_dir, exist_ok=True)
    try:
        diffusivity = diffusivity_of(source, args.diffusivity)
    except Malformed as error:
        print(f"olfsearch_plots: {error}", file=sys.stderr)
        return 1
    table = figures(diffusivity)
    wanted = list(table) if not args.only else [n.strip() for n in args.only.split(",")]
    unknown = [n for n in wanted if n not in table]
    if unknown:
        print(f"olfsearch_plots: unknown figure(s) {', '.join(unknown)}; "
              f"known: {', '.join(table)}", file=sys.stderr)
        return 2

    failed = False
    for name in wanted:
        try:
            written = table[name](source, out_dir)
            print(f"{name}: {' '.join(written)}")
        except Missing as why:
            print(f"olfsearch_plots: skipping {name}: {why}", file=sys.stderr)
        except Malformed as error:
            print(f"olfsearch_plots: {name}: malformed input: {error}", file=sys.stderr)
            failed = True
        except Exception:  # a figure that cannot be drawn must not stop the others
            print(f"olfsearch_plots: {name}: could not be drawn:", file=sys.stderr)
            traceback.print_exc()
            failed = True
        finally:
            plt.close("all")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
