#!/usr/bin/env bash
# Peak memory of `gvins run` against the length of the data (doc/memory.md): simulates ci_gins (96 s),
# wuhan_replay (1650 s; needs wuhan_rtk_1616s.pos, see scenarios/wuhan_replay.yaml and GVINS_DATA_DIR) and
# long_drive_3h (12060 s, about a minute to simulate, 0.9 GB on disk) once into WORK, runs `gvins run --mode gins`
# on each under GNU time and prints data seconds, peak RSS, wall and CPU time. A measurement, not a test.
#
# usage: tools/measure_run_memory.sh [--gvins PATH] [--work DIR] [--sigma] [--skip-long]
#   --gvins PATH  the gvins program (default build/release/tools/gvins); give an older build to compare
#   --work DIR    where the datasets and outputs go (default /tmp/gvins_memory); datasets are reused
#   --sigma       run with --sigma (covariances and gvins.std)
#   --skip-long   leave out the 3 h dataset
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
gvins="$root/build/release/tools/gvins"
work=/tmp/gvins_memory
sigma=()
long=1
while [ $# -gt 0 ]; do
  case "$1" in
    --gvins) gvins="$2"; shift 2 ;;
    --work) work="$2"; shift 2 ;;
    --sigma) sigma=(--sigma); shift ;;
    --skip-long) long=0; shift ;;
    -h|--help) sed -n '2,12p' "$0"; exit 0 ;;
    *) echo "measure_run_memory: unknown argument $1" >&2; exit 2 ;;
  esac
done
[ -x /usr/bin/time ] || { echo "measure_run_memory: needs GNU time (/usr/bin/time; Debian package 'time')" >&2; exit 2; }
[ -x "$gvins" ] || { echo "measure_run_memory: $gvins not found (build the gvins target)" >&2; exit 2; }
mkdir -p "$work"
scenarios=(ci_gins wuhan_replay)
[ "$long" = 1 ] && scenarios+=(long_drive_3h)
printf '%-14s %10s %12s %9s %9s\n' dataset data_s peak_rss_MB wall_s cpu_s
for s in "${scenarios[@]}"; do
  ds="$work/$s"
  if [ ! -f "$ds/.simulated" ]; then
    rm -rf "$ds"
    # The 3 h drive is a measurement input, not a library scenario (no accuracy bounds): it lives in tools/memory/.
    file="scenarios/$s.yaml"
    [ "$s" = long_drive_3h ] && file="tools/memory/$s.yaml"
    if ! (cd "$root" && "$gvins" simulate "$file" --out "$ds" >/dev/null 2>"$work/$s.simulate.err"); then
      echo "$s: simulation failed: $(head -1 "$work/$s.simulate.err")" >&2
      continue
    fi
    touch "$ds/.simulated"
  fi
  out="$work/out_$s"
  /usr/bin/time -v "$gvins" run --dataset "$ds" --out "$out" --mode gins "${sigma[@]}" >/dev/null 2>"$work/$s.time"
  rss_kb=$(awk -F: '/Maximum resident set size/ {gsub(/ /, "", $2); print $2}' "$work/$s.time")
  user=$(awk -F: '/User time/ {print $2}' "$work/$s.time")
  sys=$(awk -F: '/System time/ {print $2}' "$work/$s.time")
  data_s=$(awk '/^# wall_s/ {print $5}' "$out/statistics.txt")
  wall_s=$(awk '/^# wall_s/ {print $3}' "$out/statistics.txt")
  awk -v s="$s" -v d="$data_s" -v r="$rss_kb" -v w="$wall_s" -v u="$user" -v y="$sys" \
    'BEGIN { printf "%-14s %10.0f %12.0f %9.1f %9.1f\n", s, d, r / 1024, w, u + y }'
done
