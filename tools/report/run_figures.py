"""The figures of a run report (`gvins scenario --out`, `gvins eval --report`), drawn with matplotlib from the files
writeReportData wrote (tools/src/report_data.cpp; columns in doc/reports.md). One function per figure; each takes the
report folder's data and the output path. Axes carry units, every series a legend entry, GNSS outages the same
colour everywhere."""
import csv
import math

import matplotlib

matplotlib.use("Agg")  # files only: no display needed (CI, headless machines)
import matplotlib.patches  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

TRUTH = "#222222"
ESTIMATE = "#1f77b4"
OUTAGE = "#d62728"        # estimate path inside an outage (top view)
OUTAGE_SPAN = "#f4a6a6"   # outage stretches in time plots
SIGMA = "#ff7f0e"
DPI = 110
# χ²(3) quantiles 0.025 and 0.975 (any χ² table, e.g. NIST/SEMATECH e-Handbook, 1.3.6.7.4): the two-sided 95 %
# interval of the NEES of one 3-DoF state of a consistent estimator (Bar-Shalom et al. 2001, §5.4).
CHI2_3_LOW, CHI2_3_HIGH = 0.2158, 9.3484

plt.rcParams.update({"font.size": 10, "axes.grid": True, "grid.alpha": 0.35, "axes.titlesize": 11,
                     "legend.fontsize": 9, "legend.framealpha": 0.9})


# At most this many rows of one table are plotted: a figure 1600 px wide cannot show more, and a 6 h run's trajectory
# (435,000 rows) read whole would make the plotting script's memory grow with the data (doc/memory.md).
MAX_PLOTTED_ROWS = 40000


def _numeric(v):
    try:
        return float(v)
    except ValueError:
        return None


def _envelope(bucket):
    """The rows of one bucket that keep its shape in every plot: the first and the last row and, per numeric column,
    the row of its smallest and of its largest value (a spike stays visible), in their order in the file."""
    keep = {0, len(bucket) - 1}
    ncols = len(bucket[0][1])
    for k in range(ncols):
        values = [(x, i) for i, (_, row) in enumerate(bucket) if k < len(row) and (x := _numeric(row[k])) is not None
                  and not math.isnan(x)]
        if values:
            keep.add(min(values)[1])
            keep.add(max(values)[1])
    return [bucket[i][1] for i in sorted(keep)]


def read_csv(path, max_rows=MAX_PLOTTED_ROWS):
    """Columns of a report CSV as numpy arrays (numbers) or lists (text), keyed by header name. A table of more than
    max_rows rows is read in one streaming pass and decimated to a min/max envelope per bucket of consecutive rows
    (at most max_rows kept), so that memory does not grow with the data; smaller tables are read whole."""
    with open(path, newline="") as f:
        n = sum(1 for _ in f) - 1
    with open(path, newline="") as f:
        reader = csv.reader(f)
        header = next(reader)
        if n <= max_rows:
            body = list(reader)
        else:
            # Each bucket keeps at most 2 + 2 per column rows.
            per_bucket = 2 + 2 * len(header)
            size = max(per_bucket, math.ceil(n * per_bucket / max_rows))
            body, bucket = [], []
            for i, row in enumerate(reader):
                bucket.append((i, row))
                if len(bucket) == size:
                    body.extend(_envelope(bucket))
                    bucket = []
            if bucket:
                body.extend(_envelope(bucket))
    cols = {}
    for k, name in enumerate(header):
        values = [r[k] for r in body]
        try:
            cols[name] = np.array([float(v) for v in values], dtype=float)
        except ValueError:
            cols[name] = values
    return cols


def _outage_spans(ax, outages, label=True):
    for k, o in enumerate(outages):
        ax.axvspan(o["start_s"], o["start_s"] + o["duration_s"], color=OUTAGE_SPAN, alpha=0.45, lw=0,
                   label="GNSS outage" if (label and k == 0) else None)


def _stats_text(metrics, key, unit):
    s = metrics[key]
    return f"RMSE {s['rmse']:.3g} {unit}, max {s['max']:.3g} {unit}"


def _worst_error_zoom(ax, zoom, traj, in_out):
    """A zoom (its own axes beside the route) on the pose with the largest horizontal error, so that centimetre
    errors on a 100 m route can be seen; the zoomed square is marked on the route."""
    err = traj["err_horizontal_m"]
    k = int(np.argmax(err))
    half = max(4.0 * float(err[k]), 0.05)  # m: the error spans an eighth of the zoom
    east, north = traj["truth_y_m"][k], traj["truth_x_m"][k]
    near = (np.abs(traj["truth_y_m"] - east) < 3 * half) & (np.abs(traj["truth_x_m"] - north) < 3 * half)
    zoom.plot(traj["truth_y_m"][near], traj["truth_x_m"][near], "-", lw=2.0, color=TRUTH, label="truth")
    zoom.plot(traj["est_y_m"][near], traj["est_x_m"][near], "-", lw=1.3, color=OUTAGE if in_out[k] else ESTIMATE,
              label="estimate")
    zoom.plot([east, traj["est_y_m"][k]], [north, traj["est_x_m"][k]], color="black", lw=1.2, ls=":", marker="o",
              ms=5, mfc="white", zorder=5, label="truth → estimate at that time")
    zoom.set_xlim(east - half, east + half)
    zoom.set_ylim(north - half, north + half)
    zoom.set_aspect("equal")
    zoom.set_xlabel("east (m)")
    zoom.set_title(f"zoom: largest horizontal error\n{err[k]:.3g} m at {traj['t_s'][k]:.0f} s", fontsize=10)
    zoom.legend(loc="upper left", fontsize=8)
    ax.add_patch(matplotlib.patches.Rectangle((east - half, north - half), 2 * half, 2 * half, fill=False,
                                              ec="black", lw=1.0))
    ax.annotate("zoom", (east + half, north + half), xytext=(4, 4), textcoords="offset points", fontsize=9)


def top_view(report, traj, out):
    """Estimate vs truth seen from above (east right, north up), start marked, outage stretches coloured."""
    fig, (ax, zoom) = plt.subplots(1, 2, figsize=(12, 7.2), gridspec_kw={"width_ratios": [2.6, 1]})
    north_t, east_t = traj["truth_x_m"], traj["truth_y_m"]
    north_e, east_e = traj["est_x_m"], traj["est_y_m"]
    ax.plot(east_t, north_t, color=TRUTH, lw=2.4, label="truth", zorder=2)
    ax.plot(east_e, north_e, color=ESTIMATE, lw=1.3, label="estimate", zorder=3)
    in_out = traj["in_outage"] > 0.5
    if in_out.any():
        masked = np.where(in_out, north_e, np.nan)
        ax.plot(east_e, masked, color=OUTAGE, lw=2.6, label="estimate in a GNSS outage", zorder=4)
        for o in report["outages"]:
            k = int(np.searchsorted(traj["t_s"], o["start_s"]))
            if k < len(east_e):
                ax.annotate(f"outage {o['duration_s']:.0f} s", (east_e[k], north_e[k]), xytext=(-8, 8),
                            textcoords="offset points", color=OUTAGE, fontsize=9, ha="right")
    ax.plot(east_t[0], north_t[0], marker="^", ms=13, color="#2ca02c", mec="black", ls="none", label="start",
            zorder=5)
    ax.plot(east_t[-1], north_t[-1], marker="s", ms=10, color="white", mec="black", ls="none", label="end", zorder=5)
    ax.set_xlabel("east (m)")
    ax.set_ylabel("north (m)")
    ax.set_aspect("equal", adjustable="datalim")
    _worst_error_zoom(ax, zoom, traj, in_out)
    metrics = report["metrics"]
    ax.set_title(f"Top view — ATE {_stats_text(metrics, 'ate_m', 'm')} (alignment {report['alignment']})")
    ax.legend(loc="best")
    fig.tight_layout()
    fig.savefig(out, dpi=DPI)
    plt.close(fig)


def _error_figure(report, traj, nodes, out, names, unit, columns, sigma_columns, title):
    fig, axes = plt.subplots(len(names), 1, figsize=(11, 7.8), sharex=True)
    t = traj["t_s"]
    for k, (ax, name) in enumerate(zip(axes, names)):
        _outage_spans(ax, report["outages"], label=(k == 0))
        if nodes is not None and sigma_columns is not None:
            s = nodes[sigma_columns[k]]
            ok = np.isfinite(s)
            if ok.any():
                ax.fill_between(nodes["t_s"][ok], -3 * s[ok], 3 * s[ok], color=SIGMA, alpha=0.28, lw=0,
                                label="±3σ (estimator)" if k == 0 else None)
                ax.plot(nodes["t_s"][ok], 3 * s[ok], color=SIGMA, lw=0.8)
                ax.plot(nodes["t_s"][ok], -3 * s[ok], color=SIGMA, lw=0.8)
        e = traj[columns[k]]
        ax.plot(t, e, color=ESTIMATE, lw=1.0, label="error (estimate − truth)" if k == 0 else None)
        ax.axhline(0.0, color="black", lw=0.6)
        rms = math.sqrt(float(np.mean(e ** 2))) if len(e) else float("nan")
        ax.set_ylabel(f"{name} ({unit})")
        ax.text(0.005, 0.95, f"RMS {rms:.3g} {unit}, max |e| {np.max(np.abs(e)):.3g} {unit}", transform=ax.transAxes,
                va="top", fontsize=9, bbox={"facecolor": "white", "alpha": 0.8, "lw": 0})
        # The σ band can dwarf the error right after initialization: zoom on the error, not on the band.
        lim = max(float(np.max(np.abs(e))) * 1.6, 1e-6)
        if nodes is not None and sigma_columns is not None:
            s = nodes[sigma_columns[k]]
            s = s[np.isfinite(s)]
            if len(s):
                lim = max(lim, min(3.3 * float(np.median(s)), 4 * lim))
        ax.set_ylim(-lim, lim)
    axes[-1].set_xlabel("time since start (s)")
    axes[0].set_title(title)
    axes[0].legend(loc="upper right", ncol=3)
    fig.tight_layout()
    fig.savefig(out, dpi=DPI)
    plt.close(fig)


def position_error(report, traj, nodes, out):
    sigma = ["sigma_x_m", "sigma_y_m", "sigma_z_m"] if report["sigma"] else None
    _error_figure(report, traj, nodes, out, ["north", "east", "down"], "m", ["err_x_m", "err_y_m", "err_z_m"], sigma,
                  f"Position error — ATE {_stats_text(report['metrics'], 'ate_m', 'm')}")


def attitude_error(report, traj, nodes, out):
    sigma = ["sigma_roll_deg", "sigma_pitch_deg", "sigma_yaw_deg"] if report["sigma"] else None
    _error_figure(report, traj, nodes, out, ["roll", "pitch", "yaw"], "deg",
                  ["err_roll_deg", "err_pitch_deg", "err_yaw_deg"], sigma,
                  f"Attitude error — ARE {_stats_text(report['metrics'], 'are_deg', 'deg')}")


def nees(report, nodes, out):
    """NEES per node (log scale) against the χ²(3) 95 % interval; the share inside is the consistency at a glance."""
    fig, axes = plt.subplots(2, 1, figsize=(11, 6.2), sharex=True)
    for k, (ax, col, name) in enumerate(zip(axes, ["nees_position", "nees_attitude"], ["position", "attitude"])):
        v = nodes[col]
        ok = np.isfinite(v) & (v > 0)
        _outage_spans(ax, report["outages"], label=(k == 0))
        ax.semilogy(nodes["t_s"][ok], v[ok], ".", ms=3.5, color=ESTIMATE, label="NEES per node")
        ax.axhspan(CHI2_3_LOW, CHI2_3_HIGH, color="#2ca02c", alpha=0.12, lw=0,
                   label="χ²(3) 95 % interval" if k == 0 else None)
        ax.axhline(3.0, color="#2ca02c", lw=1.0, ls="--", label="ideal mean 3" if k == 0 else None)
        inside = float(np.mean((v[ok] >= CHI2_3_LOW) & (v[ok] <= CHI2_3_HIGH))) * 100 if ok.any() else float("nan")
        mean = float(np.mean(v[ok])) if ok.any() else float("nan")
        ax.set_ylabel(f"{name} NEES (3 DoF)")
        ax.text(0.005, 0.95, f"mean {mean:.3g} (ideal 3); {inside:.0f} % inside [{CHI2_3_LOW}, {CHI2_3_HIGH}]",
                transform=ax.transAxes, va="top", fontsize=9, bbox={"facecolor": "white", "alpha": 0.8, "lw": 0})
    axes[-1].set_xlabel("time since start (s)")
    axes[0].set_title("Consistency: normalized estimation error squared at the estimator nodes")
    # Below the axes: NEES points fill the whole height, a legend inside would hide some.
    handles, labels = axes[0].get_legend_handles_labels()
    axes[-1].legend(handles, labels, loc="upper center", bbox_to_anchor=(0.5, -0.22), ncol=4)
    fig.tight_layout()
    fig.savefig(out, dpi=DPI)
    plt.close(fig)


FIX_NAMES = ["none", "single", "float", "fixed"]
FIX_COLOURS = ["#d62728", "#ff7f0e", "#bcbd22", "#2ca02c"]


def gnss_fix(report, gnss, out):
    fig, ax = plt.subplots(figsize=(11, 3.3))
    t, state = gnss["t_s"], gnss["state"].astype(int)
    _outage_spans(ax, report["outages"])
    ax.step(t, state, where="post", color="#7f7f7f", lw=0.8)
    for s in range(4):
        sel = state == s
        if sel.any():
            ax.plot(t[sel], state[sel], "|", ms=9, mew=1.6, color=FIX_COLOURS[s],
                    label=f"{FIX_NAMES[s]} ({int(sel.sum())} epochs)")
    ax.set_yticks(range(4))
    ax.set_yticklabels(FIX_NAMES)
    ax.set_ylim(-0.5, 3.5)
    ax.set_xlabel("time since start (s)")
    ax.set_ylabel("fix state")
    ax.set_title("GNSS fix state per epoch")
    # Below the axes: the markers fill every row that has epochs.
    ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.32), ncol=5)
    fig.tight_layout()
    fig.savefig(out, dpi=DPI)
    plt.close(fig)


def truth_speed(traj):
    """Speed of the truth (m/s) between consecutive poses, at the later pose."""
    t = traj["t_s"]
    d = np.hypot(np.hypot(np.diff(traj["truth_x_m"]), np.diff(traj["truth_y_m"])), np.diff(traj["truth_z_m"]))
    return t[1:], d / np.maximum(np.diff(t), 1e-9)


def camera_tracking(report, traj, frames, out):
    fig, axes = plt.subplots(2, 1, figsize=(11, 6.0), sharex=True)
    t, kind = frames["t_s"], np.array(frames["type"])
    key = kind == "K"
    ax = axes[0]
    _outage_spans(ax, report["outages"])
    ax.plot(t[key], frames["landmarks"][key], "-o", ms=2.5, lw=1.0, color=ESTIMATE, label="landmarks in the keyframe")
    ax.set_ylabel("landmarks")
    n_key = int(key.sum())
    ax.set_title(f"Landmarks in the latest keyframe ({n_key} keyframes) — cf. the paper's Fig. 11")
    ax.set_ylim(bottom=0)
    # The speed explains the gaps: no parallax, no new keyframe while the vehicle stands.
    speed_ax = ax.twinx()
    speed_ax.grid(False)
    ts, v = truth_speed(traj)
    speed_ax.plot(ts, v, color="#7f7f7f", lw=0.9, ls="--", label="speed (truth)")
    speed_ax.set_ylabel("speed (m/s)", color="#555555")
    speed_ax.set_ylim(bottom=0)
    lines = ax.get_legend_handles_labels()
    lines2 = speed_ax.get_legend_handles_labels()
    ax.legend(lines[0] + lines2[0], lines[1] + lines2[1], loc="upper right")
    ax = axes[1]
    ax.plot(t, frames["features"], lw=0.9, color="#9467bd", label="features tracked per frame")
    ax.plot(t, frames["landmarks"], lw=0.9, color=ESTIMATE, alpha=0.7, label="of which with a landmark")
    obs = kind == "O"
    if obs.any():
        ax.plot(t[obs], frames["features"][obs], "x", ms=4, color="#8c564b", label="observation frame")
    ax.set_ylabel("features")
    ax.set_ylim(bottom=0)
    ax.set_xlabel("time since start (s)")
    ax.set_title(f"Features per frame ({len(t)} frames)")
    ax.legend(loc="upper right", ncol=3)
    fig.tight_layout()
    fig.savefig(out, dpi=DPI)
    plt.close(fig)
