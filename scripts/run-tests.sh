#!/usr/bin/env bash
# Quick start, part two (and CI): install what is missing, check the
# formatting, then build and run the whole test suite three ways: Release;
# AddressSanitizer + UndefinedBehaviorSanitizer (warnings are errors there,
# and in the fuzz build); ThreadSanitizer on the parallel planner's tests.
# Then fuzz every parser for a short while (FUZZ_SECONDS, default 15 s a
# target). Any failure or sanitizer report fails the script.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."

# Each stage's wall time goes to standard error at its end, so that a slow
# CI run shows where its minutes went.
stage() {
  local start=$SECONDS
  "$@"
  echo "run-tests: '$*' took $((SECONDS - start)) s" >&2
}

stage bash scripts/install-deps.sh
stage bash scripts/lint.sh --format

stage cmake --preset release
stage cmake --build --preset release
stage ctest --preset release

stage cmake --preset asan
stage cmake --build --preset asan
stage ctest --preset asan  # the sanitizers' options and suppressions are in the preset

stage cmake --preset tsan
stage cmake --build --preset tsan --target rhocop_thread_tests
stage ctest --preset tsan

stage bash scripts/fuzz.sh "${FUZZ_SECONDS:-15}"
