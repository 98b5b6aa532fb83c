#!/usr/bin/env bash
# Checks formatting (clang-format) and the checked-in clang-tidy checks on
# the library and the CLI. Needs a configured build/ (scripts/run-tests.sh).
# With --format, formatting only: what the test command runs (clang-tidy
# takes about 30 s a file here, half an hour for the tree on two cores).
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."

mapfile -t sources < <(git ls-files '*.cpp' '*.hpp')
clang-format --dry-run --Werror "${sources[@]}"
if [[ "${1:-}" == "--format" ]]; then
  exit 0
fi
mapfile -t units < <(git ls-files 'src/*.cpp' 'apps/*.cpp')
clang-tidy -p build --quiet --warnings-as-errors='*' "${units[@]}"
