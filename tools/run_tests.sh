#!/usr/bin/env bash
# The README's test command: set up, build and run the whole test suite.
#   1. install the Debian packages (tools/setup_debian.sh; quick when present)
#   2. release build, all tests (unit + scenario) through CTest
#   3. ASan+UBSan build, unit tests
# Build directories: build/release and build/asan (see CMakePresets.json).
set -euo pipefail
cd "$(dirname "$0")/.."
jobs="${GVINS_JOBS:-2}"

tools/setup_debian.sh

# A compiler cache, when the machine has a usable one (not installed by setup_debian.sh): paths are made relative
# to the checkout, so a clean clone elsewhere reuses what an earlier build compiled. Results are identical.
launcher=()
if command -v ccache >/dev/null 2>&1; then
  cache_dir="$(ccache -k cache_dir 2>/dev/null || true)"
  if [ -n "$cache_dir" ] && mkdir -p "$cache_dir" 2>/dev/null && [ -w "$cache_dir" ]; then
    export CCACHE_BASEDIR="$PWD"
    # The sanitizer build's -g objects would otherwise be hashed with the build folder, so a clean clone in a new
    # folder recompiled them all (session 8: 20 of the 27 CI minutes). The debug info then names the folder of
    # the first build; only the line tables of sanitizer reports use it, with paths relative to the checkout.
    export CCACHE_NOHASHDIR=1
    launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
  fi
fi

start=$(date +%s)
cmake --preset release "${launcher[@]}" >/dev/null
cmake --build --preset release -j "$jobs"
ctest --preset release -j "$jobs"
echo "tests: release build and tests took $(( $(date +%s) - start )) s"

if [ "${GVINS_SKIP_ASAN:-0}" != "1" ]; then
  start=$(date +%s)
  # The sanitizer build compiles at -O1 -g1 (CMakePresets.json): half the compile time of -O2 -g, line tables
  # are enough for the reports' stack traces.
  cmake --preset asan "${launcher[@]}" >/dev/null
  # Only the unit-test programs: benchmarks and scenario tests are not run under the sanitizers.
  cmake --build --preset asan -j "$jobs" --target \
    gvins_common_tests gvins_estimator_tests gvins_simulator_tests gvins_tools_tests gvins_fuzz_replay_tests
  ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
    ctest --preset asan -j "$jobs"
  echo "tests: ASan+UBSan build and unit tests took $(( $(date +%s) - start )) s"
fi
