#!/usr/bin/env bash
# Regenerates the stored Monte Carlo distributions of the scenario library and the accuracy bounds derived from
# them (scenarios/bounds/NAME.MODE.yaml, read by `gvins scenario` and the CI scenario tests; doc/scenario_library.md).
# For each entry FILE:MODE:RUNS[:FIRST] it runs `gvins montecarlo scenarios/FILE --mode MODE --runs RUNS` (seeds
# 1..RUNS; with FIRST, seeds FIRST..FIRST+RUNS-1, which must not hold the CI seed 11) (resumable, in
# WORK/NAME.MODE) and then `gvins montecarlo --derive-bounds WORK/NAME.MODE --write scenarios/bounds/NAME.MODE.yaml`
# with the rule worst seed × 1.5 and the commit of this source tree.
#
#   tools/regenerate_bounds.sh                       # every entry of the library list below
#   tools/regenerate_bounds.sh ci_gins.yaml:gins:10  # one entry
#   tools/regenerate_bounds.sh --ci                  # only the short ci_* entries (what CI checks)
#   tools/regenerate_bounds.sh --match 'ci_*world*'   # the entries whose FILE matches the glob (here the CI cuts
#                                                    # of the camera worlds; doc/scenario_library.md)
#   options: --match GLOB, --jobs J (default 1), --work DIR (default out/bounds_studies), --fresh (delete old studies first)
#   wuhan_replay replays ../shared/data/wuhan_rtk_1616s.pos: in a checkout without it there, set GVINS_DATA_DIR.
#
# Run it from a committed tree: the commit is recorded in every file (with "-dirty" when the tree has changes
# outside scenarios/bounds), so that a bound always names the code that measured it.
set -euo pipefail
cd "$(dirname "$0")/.."

# FILE:MODE:RUNS. CI scenarios: 10 seeds (seconds per seed for GNSS/INS, ~10 s for a rendered camera one with the
# render cache). Full-length analogs of the paper's experiments: 3 seeds (minutes each).
library=(
  ci_gins.yaml:gins:10
  ci_gins_offgrid.yaml:gins:10
  ci_outage.yaml:gins:10
  ci_long_outage.yaml:gins:10
  ci_degraded.yaml:gins:10
  ci_wrong_fixes.yaml:gins:10
  ci_imu_gaps.yaml:gins:10
  ci_bumps.yaml:gins:10
  consistency_matched.yaml:gins:10
  default.yaml:gins:10
  ci_camera.yaml:gvins:10
  ci_camera.yaml:vins:10
  ci_camera_calibration.yaml:gvins:10
  ci_camera_calibration.yaml:vins:10
  consistency_matched_camera.yaml:gvins:10
  ci_darkness.yaml:gvins:10
  ci_textureless.yaml:gvins:10
  ci_facade.yaml:gvins:10
  ci_traffic.yaml:gvins:10
  ci_camera_blackout.yaml:gvins:10
  ci_world_camera.yaml:gvins:10
  ci_open_sky_world.yaml:gvins:10
  ci_campus_1535_world.yaml:gvins:10
  ci_campus_2554_world.yaml:gvins:10
  ci_corridor_tunnel_world.yaml:gvins:10
  ci_wuhan_world.yaml:gvins:10
  ci_campus_1535_world.yaml:vins:10
  ci_open_sky_world.yaml:vins:10
  # 20 seeds from 12: seeds 1..10 under-sampled the tail of the online extrinsic rotation of vins on this straight
  # cut (worst 0.39 deg; seeds 11..20 reach 0.85 deg; doc/scenario_library.md, session 19).
  ci_corridor_tunnel_world.yaml:vins:20:12
  ci_campus_2554_world.yaml:vins:10
  bumps_camera.yaml:gvins:10
  campus_traffic_camera.yaml:gvins:10
  tunnel_camera.yaml:gvins:10
  corridor_tunnel_camera.yaml:gvins:10
  open_sky_loop.yaml:gins:3
  campus_1535.yaml:gins:3
  campus_2554.yaml:gins:3
  corridor_tunnel.yaml:gins:3
  wuhan_replay.yaml:gins:3
)

jobs=1
work=out/bounds_studies
fresh=0
ci_only=0
match=''
entries=()
while [ $# -gt 0 ]; do
  case "$1" in
    --jobs) jobs="$2"; shift 2 ;;
    --work) work="$2"; shift 2 ;;
    --fresh) fresh=1; shift ;;
    --ci) ci_only=1; shift ;;
    --match) match="$2"; shift 2 ;;
    -h|--help) sed -n '2,17p' "$0"; exit 0 ;;
    -*) echo "regenerate_bounds.sh: unknown option $1" >&2; exit 2 ;;
    *) entries+=("$1"); shift ;;
  esac
done
if [ ${#entries[@]} -eq 0 ]; then
  for e in "${library[@]}"; do
    if [ "$ci_only" = 1 ] && [[ "$e" != ci_* ]]; then continue; fi
    # shellcheck disable=SC2053  # the glob is meant to match
    if [ -n "$match" ] && [[ "${e%%:*}" != $match ]]; then continue; fi
    entries+=("$e")
  done
fi

gvins="${GVINS:-build/release/tools/gvins}"
[ -x "$gvins" ] || { echo "regenerate_bounds.sh: $gvins not built (cmake --build --preset release --target gvins)" >&2; exit 2; }
commit="$(git rev-parse --short=12 HEAD)"
if [ -n "$(git status --porcelain -- . ':(exclude)scenarios/bounds' ':(exclude)out')" ]; then commit="$commit-dirty"; fi
mkdir -p "$work" scenarios/bounds

for e in "${entries[@]}"; do
  IFS=: read -r file mode runs first <<<"$e"
  seeds=(--runs "$runs")
  if [ -n "$first" ]; then
    if [ "$first" -le 11 ] && [ $((first + runs - 1)) -ge 11 ]; then
      echo "regenerate_bounds.sh: $e holds the CI seed 11" >&2; exit 2
    fi
    seeds=(--seeds "$first:$((first + runs - 1))")
  fi
  [ -f "scenarios/$file" ] || { echo "regenerate_bounds.sh: no scenarios/$file" >&2; exit 2; }
  name="${file%.yaml}"
  dir="$work/$name.$mode"
  [ "$fresh" = 1 ] && rm -rf "$dir"
  echo "== $file, mode $mode, $runs seeds -> scenarios/bounds/$name.$mode.yaml"
  # A study of an older version of the scenario is refused (exit 2): start that one afresh.
  status=0
  "$gvins" montecarlo "scenarios/$file" --mode "$mode" "${seeds[@]}" --jobs "$jobs" --no-plots \
    --render-cache "$work/render_cache" --out "$dir" >/dev/null || status=$?
  if [ "$status" = 2 ]; then
    echo "   the study in $dir is of other settings: starting it afresh"
    rm -rf "$dir"
    "$gvins" montecarlo "scenarios/$file" --mode "$mode" "${seeds[@]}" --jobs "$jobs" --no-plots \
      --render-cache "$work/render_cache" --out "$dir" >/dev/null || status=$?
  fi
  # A study with failed or diverged seeds gives no bounds: --derive-bounds says which seeds and stops here.
  "$gvins" montecarlo --derive-bounds "$dir" --write "scenarios/bounds/$name.$mode.yaml" --rule 'max*1.5' \
    --commit "$commit"
done
