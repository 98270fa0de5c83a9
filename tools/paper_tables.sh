#!/usr/bin/env bash
# The paper-table study: runs the full-length analogs of the IC-GVINS paper's experiments (and the camera modes on
# the camera scenarios that exist) as Monte Carlo studies and writes the paper-style tables (Tables I-III form) with
# our median (p95) next to the paper's numbers: OUT/paper_tables.md (doc/scenario_library.md).
#
#   tools/paper_tables.sh                          # 10 seeds per study (2 on the camera worlds), 1 worker
#   tools/paper_tables.sh --runs 3 --jobs 2 --out /tmp/pt
#   tools/paper_tables.sh --world-runs 0           # without the full-length camera worlds (hours: see below)
#
# The full-length camera worlds (scenarios/worlds/, IC-VINS and IC-GVINS rows) render 11-18k frames each: about
# 15 min for the first seed of a world (frames cached in OUT/render_cache_WORLD, 4-6 GB, deleted after the world)
# and 5-10 min for each further seed and mode on one core.
#
# Each study is OUT/NAME.MODE, resumable (rerun the same command after an interruption; the tables are rewritten
# from what has finished). Studies with diverged seeds are reported, not hidden: the tables count them.
set -euo pipefail
cd "$(dirname "$0")/.."

runs=10
world_runs=2
jobs=1
out=out/paper_tables
while [ $# -gt 0 ]; do
  case "$1" in
    --runs) runs="$2"; shift 2 ;;
    --world-runs) world_runs="$2"; shift 2 ;;
    --jobs) jobs="$2"; shift 2 ;;
    --out) out="$2"; shift 2 ;;
    -h|--help) sed -n '2,16p' "$0"; exit 0 ;;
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
# IC-VINS and IC-GVINS on the full-length camera worlds of the same experiments (vins diverges when its error
# passes 100 m, not 10 m: a 1-2.5 km route without GNSS after 5 s).
worlds=(open_sky_loop_world campus_1535_world campus_2554_world corridor_tunnel_world)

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
if [ "$world_runs" -gt 0 ]; then
  for w in "${worlds[@]}"; do
    for mode in gvins vins; do
      divergence=10; [ "$mode" = vins ] && divergence=100
      echo "== $w, mode $mode, $world_runs seeds -> $out/$w.$mode"
      status=0
      "$gvins" montecarlo "scenarios/worlds/$w.yaml" --mode "$mode" --runs "$world_runs" --jobs "$jobs" --no-plots \
        --divergence-m "$divergence" --render-cache "$out/render_cache_$w" --out "$out/$w.$mode" >/dev/null || status=$?
      if [ "$status" -ge 2 ]; then echo "paper_tables.sh: study $w.$mode stopped (exit $status)" >&2; exit "$status"; fi
    done
    rm -rf "$out/render_cache_$w"
  done
fi
commit="$(git rev-parse --short=12 HEAD 2>/dev/null || echo unknown)"
python3 tools/report/paper_tables.py "$out" "$out/paper_tables.md" --commit "$commit" >/dev/null
echo "paper tables: $out/paper_tables.md"
