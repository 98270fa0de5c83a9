#!/usr/bin/env python3
"""Draws the figures of a run report folder (written by `gvins scenario --out` or `gvins eval --report`: report.json,
trajectory.csv and, when present, nodes.csv, gnss.csv, frames.csv) and turns report.md into the self-contained
report.html (make_html.py). report.json lists the figures to draw; every one must be drawn.

    python3 tools/report/draw_report.py DIR

Exit codes: 0 done; 2 bad input (a file missing or unreadable); 3 a Debian package missing (python3-matplotlib,
python3-numpy, python3-markdown). The last line printed says why it failed.
"""
import json
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))


def main(argv):
    if len(argv) != 2 or argv[1] in ("-h", "--help"):
        print(__doc__)
        return 0 if len(argv) == 2 else 2
    folder = argv[1]
    try:
        import run_figures  # matplotlib and numpy: Debian python3-matplotlib
        import make_html
    except ImportError as e:
        print(f"{e.name or e} is not installed (Debian: apt-get install python3-matplotlib python3-markdown, "
              "or tools/setup_debian.sh)")
        return 3
    try:
        with open(os.path.join(folder, "report.json"), encoding="utf-8") as f:
            report = json.load(f)
        files = report["files"]
        data = {k: run_figures.read_csv(os.path.join(folder, v)) if v else None for k, v in files.items()}
    except (OSError, ValueError, KeyError, IndexError) as e:
        print(f"draw_report: {folder}: cannot read the report data: {e}")
        return 2
    traj, nodes, gnss, frames = data["trajectory"], data["nodes"], data["gnss"], data["frames"]
    draw = {
        "top_view.png": lambda out: run_figures.top_view(report, traj, out),
        "position_error.png": lambda out: run_figures.position_error(report, traj, nodes, out),
        "attitude_error.png": lambda out: run_figures.attitude_error(report, traj, nodes, out),
        "nees.png": lambda out: run_figures.nees(report, nodes, out),
        "gnss_fix.png": lambda out: run_figures.gnss_fix(report, gnss, out),
        "camera_tracking.png": lambda out: run_figures.camera_tracking(report, traj, frames, out),
    }
    for fig in report["figures"]:
        name = fig["file"]
        if name not in draw:
            print(f"draw_report: report.json asks for an unknown figure {name!r}")
            return 2
        out = os.path.join(folder, name)
        partial = out + ".partial.png"  # whole or not at all
        draw[name](partial)
        os.replace(partial, out)
        print(f"drew {out}")
    try:
        print(f"wrote {make_html.make_html(folder)}")
    except ImportError as e:
        print(f"{e.name or e} is not installed (Debian: apt-get install python3-markdown, or "
              "tools/setup_debian.sh)")
        return 3
    except make_html.ReportError as e:
        print(f"make_html: {e}")
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
