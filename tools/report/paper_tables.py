#!/usr/bin/env python3
"""The paper-style tables of the study tools/paper_tables.sh runs: our medians (p95) next to the paper's numbers.

Reads ROOT/<scenario>.<mode>/summary.json (gvins montecarlo; every number is computed there) and writes the tables
in the form of Tables I, II and III of Tang et al., "IC-GVINS", IEEE RA-L 2023 (the paper's numbers are copied from
those tables below), saying for each paper row whether we have an analog yet.

usage: paper_tables.py ROOT OUT.md [--commit TEXT]
"""
import json
import os
import sys

# The paper's Tables I-III (RRE deg / RTE % per distance; ARE deg / ATE m per experiment).
DISTANCES = (50, 100, 150, 200)
PAPER_RELATIVE = {
    "exp-2": {  # Table I
        "VINS-Mono": ((0.31, 1.65), (0.47, 1.31), (0.59, 1.16), (0.69, 1.01)),
        "OpenVINS": ((0.43, 0.83), (0.59, 0.71), (0.72, 0.70), (0.76, 0.67)),
        "IC-VINS": ((0.23, 0.61), (0.35, 0.45), (0.45, 0.39), (0.51, 0.37)),
    },
    "exp-3a": {  # Table II
        "VINS-Mono": ((0.38, 1.72), (0.58, 1.29), (0.78, 1.21), (0.97, 1.27)),
        "OpenVINS": ((0.55, 1.39), (0.79, 1.20), (0.96, 1.26), (1.12, 1.34)),
        "IC-VINS": ((0.19, 0.53), (0.24, 0.44), (0.29, 0.39), (0.34, 0.38)),
    },
    "exp-3b": {  # Table II
        "VINS-Mono": ((0.33, 2.17), (0.46, 1.87), (0.54, 1.71), (0.60, 1.61)),
        "OpenVINS": ((0.55, 1.49), (0.89, 1.42), (1.18, 1.46), (1.47, 1.55)),
        "IC-VINS": ((0.20, 0.78), (0.29, 0.63), (0.35, 0.56), (0.40, 0.52)),
    },
}
PAPER_ABSOLUTE = {  # Table III: (ARE deg, ATE m) for exp-2, exp-3a, exp-3b
    "VINS-Mono": ((0.724, 2.052), (1.847, 6.877), (0.655, 4.610)),
    "OpenVINS": ((0.527, 1.241), (1.247, 4.470), (2.338, 4.228)),
    "IC-VINS": ((0.468, 0.877), (0.532, 1.205), (0.350, 1.642)),
    "IC-GVINS": ((0.180, 0.029), (0.233, 0.500), (0.305, 0.875)),
}
EXPERIMENTS = ("exp-2", "exp-3a", "exp-3b")

# Our analogs: (experiment, mode) -> scenario. GNSS/INS on the full-length routes (scenarios/); the camera modes on
# the full-length camera worlds generated along the same routes (scenarios/worlds/).
ANALOGS = {
    ("exp-1", "gins"): "corridor_tunnel",
    ("exp-2", "gins"): "open_sky_loop",
    ("exp-3a", "gins"): "campus_1535",
    ("exp-3b", "gins"): "campus_2554",
}
WORLDS = {
    "exp-1": "corridor_tunnel_world",
    "exp-2": "open_sky_loop_world",
    "exp-3a": "campus_1535_world",
    "exp-3b": "campus_2554_world",
}
for _exp, _world in WORLDS.items():
    ANALOGS[(_exp, "gvins")] = _world
    ANALOGS[(_exp, "vins")] = _world
# Paper rows and the mode that would be their analog.
PAPER_MODES = {"IC-VINS": "vins", "IC-GVINS": "gvins"}
# Short camera scenarios that exist (not analogs of a paper experiment's length): the camera modes' own table.
CAMERA_SCENARIOS = ("ci_camera", "bumps_camera", "corridor_tunnel_camera")


def load(root, scenario, mode):
    path = os.path.join(root, "%s.%s" % (scenario, mode), "summary.json")
    if not os.path.exists(path):
        return None
    with open(path) as f:
        return json.load(f)


def cell(summary, metric, digits=3):
    """median (p95) of a metric over the ok seeds, or a dash when the study has none."""
    if summary is None:
        return "—"
    m = summary["metrics"].get(metric)
    if not m or m["n"] == 0:
        return "—"
    return "%.*g (%.*g)" % (digits, m["median"], digits, m["p95"])


def seeds_note(summary):
    s = summary["seeds"]
    note = "%d/%d ok" % (s["ok"], s["expected"])
    if s["diverged"]:
        note += ", %d diverged" % s["diverged"]
    if s["failures"]:
        note += ", %d failed" % s["failures"]
    return note


def relative_table(root, experiments, title):
    lines = ["### %s" % title, "",
             "| RRE / RTE | " + " | ".join("%d m (deg / %%)" % d for d in DISTANCES) + " |",
             "|---|" + "---|" * len(DISTANCES)]
    for exp in experiments:
        if len(experiments) > 1:
            lines.append("| **%s** |%s" % (exp, " |" * len(DISTANCES)))
        for method, values in PAPER_RELATIVE[exp].items():
            lines.append("| %s (paper) | " % method + " | ".join("%.2f / %.2f" % v for v in values) + " |")
        scenario = ANALOGS[(exp, "gins")]
        s = load(root, scenario, "gins")
        if s is None:
            lines.append("| GNSS/INS, ours (`%s`, mode gins) | not run |%s" % (scenario, " |" * (len(DISTANCES) - 1)))
        else:
            lines.append("| GNSS/INS, ours (`%s`, gins; %s) | " % (scenario, seeds_note(s)) + " | ".join(
                "%s / %s" % (cell(s, "rre_%dm_deg" % d), cell(s, "rte_%dm_percent" % d)) for d in DISTANCES) + " |")
        for method, mode in (("IC-VINS", "vins"), ("IC-GVINS", "gvins")):
            world = ANALOGS[(exp, mode)]
            s = load(root, world, mode)
            if s is None:
                lines.append("| %s, ours (`%s`, %s) | not run |%s" % (method, world, mode, " |" * (len(DISTANCES) - 1)))
            else:
                lines.append("| %s, ours (`%s`, %s; %s) | " % (method, world, mode, seeds_note(s)) + " | ".join(
                    "%s / %s" % (cell(s, "rre_%dm_deg" % d), cell(s, "rte_%dm_percent" % d)) for d in DISTANCES) +
                    " |")
    return lines + [""]


def absolute_table(root):
    lines = ["### Table III form: absolute rotation and translation error", "",
             "| ARE / ATE | " + " | ".join("%s (deg / m)" % e.capitalize() for e in EXPERIMENTS) + " |",
             "|---|" + "---|" * len(EXPERIMENTS)]
    for method, values in PAPER_ABSOLUTE.items():
        lines.append("| %s (paper) | " % method + " | ".join("%.3f / %.3f" % v for v in values) + " |")
    row = []
    for exp in EXPERIMENTS:
        s = load(root, ANALOGS[(exp, "gins")], "gins")
        row.append("not run" if s is None else "%s / %s" % (cell(s, "are_deg"), cell(s, "ate_m")))
    lines.append("| GNSS/INS, ours (mode gins; " + ", ".join(ANALOGS[(e, "gins")] for e in EXPERIMENTS) + ") | " +
                 " | ".join(row) + " |")
    for method, mode in PAPER_MODES.items():
        row = []
        for exp in EXPERIMENTS:
            s = load(root, ANALOGS[(exp, mode)], mode)
            row.append("not run" if s is None else "%s / %s (%s)" % (cell(s, "are_deg"), cell(s, "ate_m"),
                                                                     seeds_note(s)))
        lines.append("| %s, ours (mode %s; " % (method, mode) + ", ".join(ANALOGS[(e, mode)] for e in EXPERIMENTS) +
                     ") | " + " | ".join(row) + " |")
    return lines + [""]


def experiment1_table(root):
    s = load(root, ANALOGS[("exp-1", "gins")], "gins")
    lines = ["### Experiment-1 (narrow corridors and a tunnel; the paper shows figures, no table)", "",
             "| run | ATE (m) | ARE (deg) | outage drift RMS (m) | RTE 100 m (%) | seeds |", "|---|---|---|---|---|---|"]
    if s is None:
        lines.append("| GNSS/INS, ours (`corridor_tunnel`, gins) | not run | | | | |")
    else:
        lines.append("| GNSS/INS, ours (`corridor_tunnel`, gins) | %s | %s | %s | %s | %s |" % (
            cell(s, "ate_m"), cell(s, "are_deg"), cell(s, "outage_drift_rms_m"), cell(s, "rte_100m_percent"),
            seeds_note(s)))
    for method, mode in (("IC-VINS", "vins"), ("IC-GVINS", "gvins")):
        world = ANALOGS[("exp-1", mode)]
        s = load(root, world, mode)
        if s is None:
            lines.append("| %s, ours (`%s`, %s) | not run | | | | |" % (method, world, mode))
        else:
            lines.append("| %s, ours (`%s`, %s) | %s | %s | %s | %s | %s |" % (
                method, world, mode, cell(s, "ate_m"), cell(s, "are_deg"), cell(s, "outage_drift_rms_m"),
                cell(s, "rte_100m_percent"), seeds_note(s)))
    return lines + [""]


def camera_table(root):
    lines = ["### Camera modes on the camera scenarios that exist (short; not the paper's full-length experiments)", "",
             "| scenario | mode | ATE (m) | ARE (deg) | RRE / RTE 50 m (deg / %) | seeds |",
             "|---|---|---|---|---|---|"]
    for scenario in CAMERA_SCENARIOS:
        for mode, name in (("gvins", "IC-GVINS"), ("vins", "IC-VINS")):
            s = load(root, scenario, mode)
            if s is None:
                lines.append("| `%s` | %s (%s) | not run | | | |" % (scenario, mode, name))
                continue
            lines.append("| `%s` | %s (%s) | %s | %s | %s / %s | %s |" % (
                scenario, mode, name, cell(s, "ate_m"), cell(s, "are_deg"), cell(s, "rre_50m_deg"),
                cell(s, "rte_50m_percent"), seeds_note(s)))
    return lines + [""]


def main(argv):
    args = [a for a in argv[1:] if not a.startswith("--")]
    commit = ""
    if "--commit" in argv:
        commit = argv[argv.index("--commit") + 1]
        args = [a for a in args if a != commit]
    if len(args) != 2:
        sys.stderr.write(__doc__)
        return 2
    root, out = args
    studies = [(sc, m) for (_, m), sc in ANALOGS.items()] + [(c, md) for c in CAMERA_SCENARIOS
                                                                for md in ("gvins", "vins")]
    seeds = sorted({"%s.%s %s" % (sc, m, load(root, sc, m)["study"]["seeds"]) for (sc, m) in studies
                    if load(root, sc, m) is not None})
    lines = ["# Paper-style tables: our simulated analogs next to IC-GVINS (Tang et al., RA-L 2023, Tables I-III)", "",
             "Ours: median (p95) over the ok sensor seeds of each study (`gvins montecarlo`; seeds: %s%s); studies in "
             "`%s`. Relative errors are the means over 50-200 m sub-trajectories (rpg/evo); ATE/ARE unaligned for "
             "gins and gvins, position + yaw aligned for vins, as the paper scores IC-VINS. The paper's numbers come "
             "from real data with a camera; ours come from simulation: GNSS/INS on the full-length routes (mode gins: "
             "the paper has no such row) and IC-VINS / IC-GVINS on the camera worlds generated along the same "
             "routes (scenarios/worlds/, 640x512 at 10 Hz)." % (
                 ", ".join(seeds) if seeds else "none", (", commit " + commit) if commit else "", root), ""]
    lines += relative_table(root, ["exp-2"], "Table I form: relative rotation and translation error in experiment-2")
    lines += relative_table(root, ["exp-3a", "exp-3b"],
                            "Table II form: relative rotation and translation error in experiment-3")
    lines += absolute_table(root)
    lines += experiment1_table(root)
    lines += camera_table(root)
    missing = ["%s (%s): study not run" % (sc, m) for (_, m), sc in sorted(ANALOGS.items())
               if load(root, sc, m) is None]
    missing.append("VINS-Mono and OpenVINS rows: other systems, not part of this project")
    lines += ["### Paper rows without an analog yet", ""] + ["- " + m for m in missing] + [""]
    text = "\n".join(lines)
    tmp = out + ".partial"
    with open(tmp, "w") as f:
        f.write(text)
    os.replace(tmp, out)
    print(text)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
