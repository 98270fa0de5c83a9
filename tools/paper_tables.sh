#!/usr/bin/env bash
# The paper-table study: runs the full-length analogs of the IC-GVINS paper's experiments (and the camera modes on
# the camera scenarios that exist) as Monte Carlo studies and writes the paper-style tables (Tables I-III form) with
# our median (p95) next to the paper's numbers: OUT/paper_tables.md (doc/scenario_library.md).
#
#   tools/paper_tables.sh                          # 10 seeds per study, 1 worker, out/paper_tables
#   tools/paper_tables.sh --runs 3 --jobs 2 --out /tmp/pt
#
# Each study is OUT/NAME.MODE, resumable (rerun the same command after an interruption; the tables are rewritten
# from what has finished). Studies with diverged seeds are reported, not hidden: the tables count them.
set -euo pipefail
cd "$(dirname "$0")/.."

runs=10
jobs=1
out=out/paper_tables
while [ $# -gt 0 ]; do
  case "$1" in
    --runs) runs="$2"; shift 2 ;;
    --jobs) jobs="$2"; shift 2 ;;
    --out) out="$2"; shift 2 ;;
    -h|--help) sed -n '2,10p' "$0"; exit 0 ;;
    *) echo "paper_tables.sh: unknown argument $1" >&2; exit 2 ;;
  esac
done

# SCENARIO:MODE. Full-length GNSS/INS analogs: experiment-1 corridor_tunnel, experiment-2 open_sky_loop,
# experiment-3a campus_1535, experiment-3b campus_2554. Camera modes on the (short) camera scenarios that exist.
studies=(
  open_sky_loop:gins
  campus_1535:gins
  campus_2554:gins
  corridor_tunnel:gins
  ci_camera:gvins
  ci_camera:vins
  bumps_camera:gvins
  bumps_camera:vins
  corridor_tunnel_camera:gvins
  corridor_tunnel_camera:vins
)

gvins="${GVINS:-build/release/tools/gvins}"
[ -x "$gvins" ] || { echo "paper_tables.sh: $gvins not built (cmake --build --preset release --target gvins)" >&2; exit 2; }
mkdir -p "$out"
for s in "${studies[@]}"; do
  IFS=: read -r name mode <<<"$s"
  echo "== $name, mode $mode, $runs seeds -> $out/$name.$mode"
  status=0
  "$gvins" montecarlo "scenarios/$name.yaml" --mode "$mode" --runs "$runs" --jobs "$jobs" --no-plots \
    --render-cache "$out/render_cache" --out "$out/$name.$mode" >/dev/null || status=$?
  # 1: some seeds failed or diverged (the tables say how many); 2: bad input; >= 128: interrupted.
  if [ "$status" -ge 2 ]; then echo "paper_tables.sh: study $name.$mode stopped (exit $status)" >&2; exit "$status"; fi
done
commit="$(git rev-parse --short=12 HEAD 2>/dev/null || echo unknown)"
python3 tools/report/paper_tables.py "$out" "$out/paper_tables.md" --commit "$commit" >/dev/null
echo "paper tables: $out/paper_tables.md"
