#!/usr/bin/env bash
# Quick start, part two (and CI): install what is missing, check the
# formatting, then build and run the whole test suite three ways: Release;
# AddressSanitizer + UndefinedBehaviorSanitizer (warnings are errors there,
# and in the fuzz build); ThreadSanitizer on the parallel planner's tests.
# Then fuzz every parser for a short while (FUZZ_SECONDS, default 15 s a
# target). Any failure or sanitizer report fails the script.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."

bash scripts/install-deps.sh
bash scripts/lint.sh --format

cmake --preset release
cmake --build --preset release
ctest --preset release

cmake --preset asan
cmake --build --preset asan
ctest --preset asan  # the sanitizers' options and suppressions are in the preset

cmake --preset tsan
cmake --build --preset tsan --target rhocop_tests
ctest --preset tsan

bash scripts/fuzz.sh "${FUZZ_SECONDS:-15}"
