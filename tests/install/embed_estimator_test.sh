#!/bin/sh
# Install test (label "install", registered in tests/CMakeLists.txt): the estimator as a library, end to end.
#  1. `cmake --install` of this build tree into WORK_DIR/prefix; the package must hold no simulator and export no
#     private flag (-Werror, sanitizers);
#  2. examples/embed_estimator configured and built as a project of its own against that prefix (Release);
#  3. a short dataset simulated with the built gvins program (tests/install/embed_short.yaml, about 40 s);
#  4. the example run on it. Its output must be at IMU rate from initialization to the last IMU sample, and its
#     final position within 0.1 m of the truth (RTK fixes at 5 mm).
# Usage: embed_estimator_test.sh CMAKE SOURCE_DIR BUILD_DIR LIBDIR GVINS_PROGRAM WORK_DIR CXX GENERATOR [LAUNCHER]
# (LIBDIR: CMAKE_INSTALL_LIBDIR; LAUNCHER: the build's CMAKE_CXX_COMPILER_LAUNCHER, e.g. ccache, or empty)
set -eu

if [ $# -lt 8 ]; then
  echo "usage: $0 CMAKE SOURCE_DIR BUILD_DIR LIBDIR GVINS_PROGRAM WORK_DIR CXX GENERATOR [LAUNCHER]" >&2
  exit 2
fi
cmake=$1 src=$2 build=$3 libdir=$4 gvins=$5 work=$6 cxx=$7 generator=$8 launcher=${9:-}
prefix=$work/prefix

fail() {
  echo "FAIL: $*" >&2
  exit 1
}

rm -rf "$work/prefix" "$work/example" "$work/dataset"
mkdir -p "$work"

echo "== install into $prefix"
"$cmake" --install "$build" --prefix "$prefix" > "$work/install.log"
cmakedir=$prefix/$libdir/cmake/gvins
for f in "$cmakedir/gvinsConfig.cmake" "$cmakedir/gvinsConfigVersion.cmake" "$cmakedir/gvinsTargets.cmake" \
         "$prefix/$libdir/libgvins_common.a" "$prefix/$libdir/libgvins_estimator.a" \
         "$prefix/include/gvins/estimator/gins_estimator.h" "$prefix/include/gvins/common/io/dataset_reader.h"; do
  [ -f "$f" ] || fail "not installed: $f"
done
[ ! -e "$prefix/$libdir/libgvins_simulator.a" ] && [ ! -e "$prefix/include/gvins/simulator" ] ||
  fail "the simulator was installed"
if grep -E -e '-Werror|-fsanitize' -e "$src" "$cmakedir"/gvinsTargets*.cmake; then
  fail "the exported targets carry a private flag or a path into the source tree (above)"
fi

echo "== build examples/embed_estimator against the prefix"
"$cmake" -S "$src/examples/embed_estimator" -B "$work/example" -G "$generator" -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_CXX_COMPILER="$cxx" ${launcher:+-DCMAKE_CXX_COMPILER_LAUNCHER="$launcher"} \
  -DCMAKE_PREFIX_PATH="$prefix" > "$work/example-configure.log" || { cat "$work/example-configure.log"; exit 1; }
"$cmake" --build "$work/example" > "$work/example-build.log" || { cat "$work/example-build.log"; exit 1; }

echo "== simulate tests/install/embed_short.yaml"
"$gvins" simulate "$src/tests/install/embed_short.yaml" --out "$work/dataset" > "$work/simulate.log"

echo "== run the example"
"$work/example/embed_estimator" "$work/dataset" > "$work/example.out"
tail -n 3 "$work/example.out"

summary=$(grep '^outputs ' "$work/example.out") || fail "no summary line"
# imu.txt: SOW in column 1; truth.txt: SOW x y z qx qy qz qw (w frame of sensors.yaml's origin, as the estimator's)
imu_first=$(awk '!/^#/ { print $1; exit }' "$work/dataset/imu.txt")
imu_last=$(awk '!/^#/ { t = $1 } END { print t }' "$work/dataset/imu.txt")
echo "$summary" | awk -v imu_first="$imu_first" -v imu_last="$imu_last" -v rate=200 -v truth="$work/dataset/truth.txt" '
  function abs(x) { return x < 0 ? -x : x }
  {
    n = $2; first = $4; last = $6; x = $8; y = $9; z = $10
    expected = (last - first) * rate + 1
    printf "outputs %d, expected %.0f (IMU rate from %.3f to %.3f)\n", n, expected, first, last
    if (abs(n - expected) > 0.005 * expected) { print "FAIL: output count is not the IMU rate"; exit 1 }
    if (first - imu_first > 20) { print "FAIL: initialized late, " first - imu_first " s after the first IMU sample"; exit 1 }
    if (abs(last - imu_last) > 0.01) { print "FAIL: the output ends at " last ", the IMU at " imu_last; exit 1 }
    best = -1
    while ((getline line < truth) > 0) {
      if (line ~ /^#/) continue
      split(line, f, " ")
      if (best < 0 || abs(f[1] - last) < best) { best = abs(f[1] - last); tx = f[2]; ty = f[3]; tz = f[4] }
    }
    if (best < 0 || best > 0.01) { print "FAIL: no truth pose at " last; exit 1 }
    err = sqrt((x - tx) ^ 2 + (y - ty) ^ 2 + (z - tz) ^ 2)
    printf "final position error %.4f m (truth %.3f %.3f %.3f)\n", err, tx, ty, tz
    if (err > 0.1) { print "FAIL: final position further than 0.1 m from the truth"; exit 1 }
  }' || exit 1
echo "PASS"
