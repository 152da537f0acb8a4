#!/usr/bin/env bash
# Builds ethoarena and runs the whole test suite. Exit code 0 iff every test passed.
#   1. the Release build (build/): unit, integration and system tests;
#   2. a clang AddressSanitizer + UBSan build of core/ (build-san/): the unit tests again and every
#      libFuzzer target for a bounded time.
# The sanitizer build compiles while the Release tests run, at the lowest CPU priority (nice 19):
# many of those tests are real-time runs or run alone (RUN_SERIAL) and leave a core idle, which the
# compiler then takes without slowing them; its own tests start when both are done.
set -uo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
jobs="$(nproc)"
"$root/deploy/setup.sh" || exit 1

san="$root/build-san"
san_log="$san/build.log"
mkdir -p "$san"
(
  # Line tables are all the sanitizers' reports need (file:line in every frame) and compile
  # faster than full debug information.
  CC=clang CXX=clang++ cmake -S "$root" -B "$san" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O2 -gline-tables-only -DNDEBUG" \
    -DCMAKE_C_FLAGS_RELWITHDEBINFO="-O2 -gline-tables-only -DNDEBUG" \
    -DETHOARENA_CORE_ONLY=ON -DETHOARENA_SANITIZE=ON -DETHOARENA_FUZZ=ON -DETHOARENA_BENCH=OFF &&
    nice -n 19 cmake --build "$san" -j "$jobs"
) >"$san_log" 2>&1 &
san_build=$!

release_failed=0
san_failed=0
echo "test: release build"
ctest --test-dir "$root/build" -j "$jobs" --output-on-failure --timeout 900 || release_failed=1

echo "test: sanitizer + fuzz build of core/ (compiled beside the Release tests; log $san_log)"
if ! wait "$san_build"; then
  san_failed=1
  tail -60 "$san_log"
fi
if [[ -f "$san/CTestTestfile.cmake" ]]; then
  ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 \
    ctest --test-dir "$san" -j "$jobs" --output-on-failure --timeout 900 || san_failed=1
fi

# A digest at the very end, where a CI log's tail shows it: which tests failed in which stage, and
# the Release failures once more with their output (a rerun: a test that passes now is still
# counted as failed, the digest only says so).
if ((release_failed)); then
  echo "test: failed in the Release build:"
  sed 's/^/  /' "$root/build/Testing/Temporary/LastTestsFailed.log" 2>/dev/null
  echo "test: the Release failures run again, with their output:"
  ctest --test-dir "$root/build" --rerun-failed --output-on-failure --timeout 900 2>&1 | tail -150
fi
if ((san_failed)); then
  echo "test: failed in the sanitizer build (build or tests):"
  sed 's/^/  /' "$san/Testing/Temporary/LastTestsFailed.log" 2>/dev/null
fi
if ((release_failed || san_failed)); then
  echo "test: FAILED"
  exit 1
fi
echo "test: all passed"
