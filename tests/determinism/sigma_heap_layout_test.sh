#!/bin/sh
# gvins.std must not depend on the heap layout (issue #12, "Deterministic by default"): the same dataset run three
# times, with glibc's default malloc, without its thread cache and with freed memory perturbed (each lays the heap out
# differently, and each made gvins.std of ceres::Covariance differ in its last digits), gives identical files.
# Usage: sigma_heap_layout_test.sh GVINS_PROGRAM SCENARIO WORK_DIR
set -eu
gvins=$1
scenario=$2
work=$3
rm -rf "$work"
mkdir -p "$work"
"$gvins" simulate "$scenario" --out "$work/dataset" > /dev/null
"$gvins" run --dataset "$work/dataset" --out "$work/default" --sigma > /dev/null
GLIBC_TUNABLES=glibc.malloc.tcache_count=0 "$gvins" run --dataset "$work/dataset" --out "$work/no_tcache" --sigma > /dev/null
MALLOC_PERTURB_=165 "$gvins" run --dataset "$work/dataset" --out "$work/perturbed" --sigma > /dev/null
lines=$(grep -vc '^#' "$work/default/gvins.std")
if [ "$lines" -lt 50 ]; then
  echo "gvins.std has $lines records; expected one per optimization (> 50)" >&2
  exit 1
fi
status=0
for variant in no_tcache perturbed; do
  if ! cmp "$work/default/gvins.std" "$work/$variant/gvins.std"; then
    echo "gvins.std differs between the default heap and '$variant'" >&2
    status=1
  fi
done
[ "$status" -eq 0 ] && echo "gvins.std identical under 3 heap layouts ($lines records)"
exit "$status"
