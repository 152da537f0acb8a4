#!/usr/bin/env bash
# Builds ethoarena and runs the whole test suite. Exit code 0 iff every test passed.
#   1. the Release build (build/): unit, integration and system tests;
#   2. a clang AddressSanitizer + UBSan build of core/ (build-san/): the unit tests again and every
#      libFuzzer target for a bounded time.
set -uo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
jobs="$(nproc)"
"$root/deploy/setup.sh" || exit 1

status=0
echo "test: release build"
ctest --test-dir "$root/build" -j "$jobs" --output-on-failure --timeout 900 || status=1

echo "test: sanitizer + fuzz build of core/"
san="$root/build-san"
# Line tables are all the sanitizers' reports need (file:line in every frame) and compile faster
# than full debug information.
CC=clang CXX=clang++ cmake -S "$root" -B "$san" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O2 -gline-tables-only -DNDEBUG" \
  -DCMAKE_C_FLAGS_RELWITHDEBINFO="-O2 -gline-tables-only -DNDEBUG" \
  -DETHOARENA_CORE_ONLY=ON -DETHOARENA_SANITIZE=ON -DETHOARENA_FUZZ=ON -DETHOARENA_BENCH=OFF >/dev/null &&
  cmake --build "$san" -j "$jobs" || status=1
if [[ -d "$san" ]]; then
  ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 \
    ctest --test-dir "$san" -j "$jobs" --output-on-failure --timeout 900 || status=1
fi

# A digest at the very end, where a CI log's tail shows it: which tests failed in which stage, and
# the Release failures once more with their output (a rerun: a test that passes now is still
# counted as failed, the digest only says so).
if ((status != 0)); then
  for stage in "$root/build" "$san"; do
    failed="$stage/Testing/Temporary/LastTestsFailed.log"
    if [[ -s "$failed" ]]; then
      echo "test: failed in $stage:"
      sed 's/^/  /' "$failed"
    fi
  done
  if [[ -s "$root/build/Testing/Temporary/LastTestsFailed.log" ]]; then
    echo "test: the Release failures run again, with their output:"
    ctest --test-dir "$root/build" --rerun-failed --output-on-failure --timeout 900 2>&1 | tail -150
  fi
fi
if ((status == 0)); then echo "test: all passed"; else echo "test: FAILED"; fi
exit "$status"
