#!/usr/bin/env bash
# The README's main command: set up, build, and run the main job — the default scenario simulated, estimated
# and evaluated in one process, printing its accuracy table; then the camera scenario ci_camera through the whole
# GNSS-visual-inertial system. The dataset and the estimator output are kept in
# out/default/{dataset,estimate} for a look (or for `gvins eval` with other options), and the report of the run in
# out/default/report/report.html (figures: doc/reports.md).
set -euo pipefail
cd "$(dirname "$0")/.."
jobs="${GVINS_JOBS:-2}"

tools/setup_debian.sh
cmake --preset release >/dev/null
cmake --build --preset release -j "$jobs" --target gvins
gvins=build/release/tools/gvins

"$gvins" scenario scenarios/default.yaml --out out/default
# The complete system on a camera scenario: GNSS + rendered camera + IMU (mode gvins), frames rendered in-process.
echo
# Its report (with the landmarks per keyframe, the paper's Fig. 11) is out/ci_camera/report/report.html; the frames
# are kept in out/render_cache, so a second run of this script does not render them again.
"$gvins" scenario scenarios/ci_camera.yaml --mode gvins --out out/ci_camera --render-cache out/render_cache
