#!/usr/bin/python3
"""Plots of a Monte Carlo study folder written by `gvins montecarlo` (doc/montecarlo.md).

    /usr/bin/python3 tools/report/plot_montecarlo.py DIR

Reads DIR/metrics.csv (one row per seed) and DIR/anees.csv (ANEES per epoch with its chi-square bounds) and
writes DIR/plots/metrics.png (per metric over the ok seeds: a histogram and a box plot, with the mean, median
and 95th percentile) and DIR/plots/anees.png (ANEES of position, attitude and heading over time against the
95 % bounds). Uses Debian's python3-matplotlib (tools/setup_debian.sh); the C++ side computes every number.
"""

import csv
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")  # files only, no display
import matplotlib.pyplot as plt  # noqa: E402

# The units of the metrics by their name's suffix, as the metric table of the study names them
# (tools/src/montecarlo/seed_result.cpp; summary.json carries them too, read first in main()).
UNITS = {"_m": "m", "_deg": "deg", "_percent": "%", "_ms": "ms"}


def unit_of(name, units=None):
    if units and units.get(name):
        return units[name]
    for suffix, unit in UNITS.items():
        if name.endswith(suffix):
            return unit
    return "-"


def read_units(path):
    """The unit of every metric from summary.json (written before the plots), or {} without one."""
    try:
        with open(path, encoding="utf-8") as f:
            return {k: v.get("unit", "") for k, v in json.load(f).get("metrics", {}).items()}
    except (OSError, ValueError, AttributeError):
        return {}


def percentile(values, fraction):
    """Linear interpolation between order statistics (numpy's default), as the C++ summary computes it."""
    v = sorted(values)
    rank = fraction * (len(v) - 1)
    lo = int(rank)
    if lo + 1 >= len(v):
        return v[-1]
    return v[lo] + (rank - lo) * (v[lo + 1] - v[lo])


def save(fig, out):
    """Whole or not at all, as every output of gvins: a temporary file renamed into place."""
    tmp = out + ".partial.png"
    fig.savefig(tmp, dpi=110)
    plt.close(fig)
    os.replace(tmp, out)


def read_metrics(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    names = [k for k in (rows[0].keys() if rows else []) if k not in ("seed", "status")]
    ok = [r for r in rows if r["status"] == "ok"]
    data = {}
    for n in names:
        values = [float(r[n]) for r in ok if r[n] != ""]
        if values:
            data[n] = values
    return data, len(rows), len(ok)


def plot_metrics(data, n_rows, n_ok, out, units=None):
    if not data:
        return False
    names = list(data)
    fig, axes = plt.subplots(len(names), 2, figsize=(10, 2.6 * len(names)), squeeze=False,
                             gridspec_kw={"width_ratios": [3, 1]})
    for row, name in enumerate(names):
        v = data[name]
        unit = unit_of(name, units)
        mean, median, p95 = sum(v) / len(v), percentile(v, 0.5), percentile(v, 0.95)
        ax = axes[row][0]
        ax.hist(v, bins=max(5, min(30, len(v) // 2)), color="#4c72b0", alpha=0.8, label=f"{len(v)} ok seeds")
        ax.axvline(mean, color="k", linestyle="-", label=f"mean {mean:.4g}")
        ax.axvline(median, color="g", linestyle="--", label=f"median {median:.4g}")
        ax.axvline(p95, color="r", linestyle=":", label=f"p95 {p95:.4g}")
        ax.set_xlabel(f"{name} ({unit})")
        ax.set_ylabel("seeds")
        ax.legend(fontsize=7, loc="best", framealpha=0.6)
        bx = axes[row][1]
        bx.boxplot(v, vert=True, whis=(5, 95), showmeans=True)
        bx.set_xticks([1], [name], fontsize=7)
        bx.set_ylabel(unit)
        bx.set_title("box: quartiles, whiskers 5-95 %", fontsize=7)
    fig.suptitle(f"Per-seed metrics ({n_ok} ok of {n_rows} finished seeds)")
    fig.tight_layout()
    save(fig, out)
    return True


def plot_anees(path, out):
    series = {}
    with open(path, newline="") as f:
        for r in csv.DictReader(f):
            s = series.setdefault(r["quantity"], {"t": [], "a": [], "lo": float(r["lower"]), "hi": float(r["upper"])})
            s["t"].append(float(r["time_s"]))
            s["a"].append(float(r["anees"]))
    if not series:
        return False
    dofs = {"position": 3, "attitude": 3, "heading": 1}
    fig, axes = plt.subplots(len(series), 1, figsize=(10, 2.8 * len(series)), squeeze=False, sharex=True)
    for ax, (name, s) in zip(axes[:, 0], series.items()):
        ax.plot(s["t"], s["a"], ".-", color="#4c72b0", markersize=3, label=f"ANEES {name}")
        ax.axhline(s["lo"], color="r", linestyle="--", label=f"95 % bounds [{s['lo']:.3f}, {s['hi']:.3f}]")
        ax.axhline(s["hi"], color="r", linestyle="--")
        if name in dofs:
            ax.axhline(dofs[name], color="k", linestyle=":", label=f"ideal {dofs[name]} (dof)")
        ax.set_ylabel("ANEES (-)")
        ax.set_yscale("log")
        ax.legend(fontsize=7, loc="best", framealpha=0.6)
    axes[-1][0].set_xlabel("time since the scenario start (s)")
    fig.suptitle("Average NEES over the ok seeds against the chi-square bounds")
    fig.tight_layout()
    save(fig, out)
    return True


def main():
    if len(sys.argv) != 2:
        print(__doc__, file=sys.stderr)
        return 2
    d = sys.argv[1]
    os.makedirs(os.path.join(d, "plots"), exist_ok=True)
    data, n_rows, n_ok = read_metrics(os.path.join(d, "metrics.csv"))
    drawn = []
    units = read_units(os.path.join(d, "summary.json"))
    if plot_metrics(data, n_rows, n_ok, os.path.join(d, "plots", "metrics.png"), units):
        drawn.append("plots/metrics.png")
    if plot_anees(os.path.join(d, "anees.csv"), os.path.join(d, "plots", "anees.png")):
        drawn.append("plots/anees.png")
    print("plots: " + (", ".join(os.path.join(d, p) for p in drawn) if drawn else "nothing to draw (no ok seed)"))
    return 0


if __name__ == "__main__":
    sys.exit(main())
