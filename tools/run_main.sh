#!/usr/bin/env bash
# The README's main command: set up, build, and run the main job.
set -euo pipefail
cd "$(dirname "$0")/.."
jobs="${GVINS_JOBS:-2}"

tools/setup_debian.sh
cmake --preset release -DGVINS_BUILD_TESTS=OFF >/dev/null
cmake --build --preset release -j "$jobs" --target gvins
gvins=build/release/tools/gvins

"$gvins" --help
echo
echo "== gvins eval on the shipped example trajectories (tests/data/eval) =="
"$gvins" eval --truth tests/data/eval/truth.txt --est tests/data/eval/estimate.txt --align se3
