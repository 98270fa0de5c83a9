#!/usr/bin/env bash
# Peak memory of a Monte Carlo study against the length of the data (doc/memory.md, "Studies of long logs"): runs
# `gvins montecarlo SCENARIO --runs 1 --jobs 1 --no-plots` under GNU time on ci_gins (96 s) and the long_drive
# circuits of tools/memory/ (1 h, 3 h, 6 h; 24 h with --hours) and prints data seconds, peak RSS (the largest of the
# study process and its worker; worker_MB: the worker's own peak, from its log; aggregate_MB: the study process
# reading the finished study again, `gvins montecarlo --aggregate DIR --no-plots`, which is what the study process
# does at its end), wall and CPU time of the study. With --scenario-command, `gvins scenario SCENARIO` instead; with
# --scenario-out, `gvins scenario SCENARIO --out DIR` (dataset, estimate and report written; DIR removed after).
# A measurement, not a test: the 24 h study takes 16 min of CPU (49 min before the route profile sums were linear).
#
# usage: tools/measure_montecarlo_memory.sh [--gvins PATH] [--work DIR] [--hours "1 3 6"] [--scenario-command]
#                                          [--scenario-out] [--no-figures]
#   --gvins PATH          the gvins program (default build/release/tools/gvins); give an older build to compare
#   --work DIR            where the study folders go (default /tmp/gvins_mc_memory)
#   --hours LIST          which long_drive circuits (tools/memory/long_drive_<H>h.yaml; default "1 3 6")
#   --scenario-command    measure `gvins scenario` (one seed, printed table) instead of `gvins montecarlo`
#   --scenario-out        measure `gvins scenario --out` (the folder takes ~300 MB of disk per hour of data)
#   --no-figures          with --scenario-out: no report figures (GVINS_PYTHON=/bin/false), so that the peak is
#                         gvins's own, not that of the plotting script it starts (which reads the tables whole)
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
gvins="$root/build/release/tools/gvins"
work=/tmp/gvins_mc_memory
hours="1 3 6"
command=montecarlo
while [ $# -gt 0 ]; do
  case "$1" in
    --gvins) gvins="$2"; shift 2 ;;
    --work) work="$2"; shift 2 ;;
    --hours) hours="$2"; shift 2 ;;
    --scenario-command) command=scenario; shift ;;
    --scenario-out) command=scenario_out; shift ;;
    --no-figures) export GVINS_PYTHON=/bin/false; shift ;;
    -h|--help) sed -n '2,20p' "$0"; exit 0 ;;
    *) echo "measure_montecarlo_memory: unknown argument $1" >&2; exit 2 ;;
  esac
done
[ -x /usr/bin/time ] || { echo "measure_montecarlo_memory: needs GNU time (/usr/bin/time; Debian package 'time')" >&2; exit 2; }
[ -x "$gvins" ] || { echo "measure_montecarlo_memory: $gvins not found (build the gvins target)" >&2; exit 2; }
mkdir -p "$work"
files=("$root/scenarios/ci_gins.yaml")
for h in $hours; do
  f="$root/tools/memory/long_drive_${h}h.yaml"
  [ -f "$f" ] || (cd "$root" && python3 tools/memory/make_long_drive.py "$h" >/dev/null)
  files+=("$f")
done
printf '%-16s %-10s %10s %12s %10s %12s %9s %9s\n' scenario command data_s peak_rss_MB worker_MB aggregate_MB wall_s cpu_s
for f in "${files[@]}"; do
  s="$(basename "$f" .yaml)"
  log="$work/$s.$command.time"
  if [ "$command" = montecarlo ]; then
    out="$work/mc_$s"
    rm -rf "$out"
    /usr/bin/time -v "$gvins" montecarlo "$f" --runs 1 --jobs 1 --no-plots --out "$out" >/dev/null 2>"$log"
    data_s=$(awk '/s of data in/ {for (i = 1; i <= NF; ++i) if ($i == "s" && $(i+1) == "of") print $(i-1)}' \
      "$out/seeds/seed_1.log" | head -1)
    worker=$(awk '/worker peak resident memory/ {print $5}' "$out/seeds/seed_1.log")
    /usr/bin/time -v "$gvins" montecarlo --aggregate "$out" --no-plots >/dev/null 2>"$log.aggregate"
    aggregate=$(awk -F: '/Maximum resident set size/ {gsub(/ /, "", $2); printf "%.0f", $2 / 1024}' "$log.aggregate")
  else
    worker=""
    aggregate=""
    out_args=()
    [ "$command" = scenario_out ] && out_args=(--out "$work/out_$s")
    /usr/bin/time -v "$gvins" scenario "$f" "${out_args[@]}" >"$work/$s.$command.out" 2>"$log" || true
    rm -rf "$work/out_$s"
    data_s=$(awk '/s of data,/ {for (i = 1; i <= NF; ++i) if ($i == "s" && $(i+1) == "of") print $(i-1)}' \
      "$work/$s.$command.out" | head -1)
  fi
  rss_kb=$(awk -F: '/Maximum resident set size/ {gsub(/ /, "", $2); print $2}' "$log")
  wall=$(awk '/Elapsed \(wall clock\)/ {n = split($NF, p, ":"); w = 0; for (i = 1; i <= n; ++i) w = w * 60 + p[i]; print w}' "$log")
  user=$(awk -F: '/User time/ {print $2}' "$log")
  sys=$(awk -F: '/System time/ {print $2}' "$log")
  awk -v s="$s" -v c="$command" -v d="${data_s:-0}" -v r="$rss_kb" -v k="${worker:--}" -v a="${aggregate:--}" -v w="$wall" -v u="$user" \
    -v y="$sys" 'BEGIN { printf "%-16s %-10s %10.0f %12.0f %10s %12s %9.1f %9.1f\n", s, c, d, r / 1024, k, a, w, u + y }'
done
