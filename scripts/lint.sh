#!/usr/bin/env bash
# Checks formatting (clang-format) and the checked-in clang-tidy checks on
# the library and the CLI. Needs a configured build/ (scripts/run-tests.sh).
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."

mapfile -t sources < <(git ls-files '*.cpp' '*.hpp')
clang-format --dry-run --Werror "${sources[@]}"
mapfile -t units < <(git ls-files 'src/*.cpp' 'apps/*.cpp')
clang-tidy -p build --quiet --warnings-as-errors='*' "${units[@]}"
