#!/usr/bin/env bash
# Quick start, part two (and CI): install what is missing, then build and
# run the whole test suite three ways: Release; AddressSanitizer +
# UndefinedBehaviorSanitizer; ThreadSanitizer on the parallel planner's
# tests. Then fuzz every parser for a short while (FUZZ_SECONDS, default
# 15 s a target). Any failure or sanitizer report fails the script.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."

bash scripts/install-deps.sh

cmake --preset release
cmake --build --preset release
ctest --preset release

cmake --preset asan
cmake --build --preset asan
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  LSAN_OPTIONS=suppressions=$PWD/tests/lsan.supp ctest --preset asan

cmake --preset tsan
cmake --build --preset tsan --target rhocop_tests
TSAN_OPTIONS=halt_on_error=1:second_deadlock_stack=1:suppressions=$PWD/tests/tsan.supp \
  ctest --preset tsan

bash scripts/fuzz.sh "${FUZZ_SECONDS:-15}"
