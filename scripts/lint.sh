#!/usr/bin/env bash
# Checks formatting (clang-format) and the checked-in clang-tidy checks on
# the library and the CLI (configuring build-lint/ for clang-tidy).
# With --format, formatting only: what the test command runs (clang-tidy
# takes about 30 s a file here, half an hour for the tree on two cores).
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."

mapfile -t sources < <(git ls-files '*.cpp' '*.hpp')
clang-format --dry-run --Werror "${sources[@]}"
if [[ "${1:-}" == "--format" ]]; then
  exit 0
fi
# The CLI's files are compiled a batch at a time (RHOCOP_UNITY_BUILD), so
# build/'s compile database has no entry of their own and clang-tidy would
# guess their flags: a database of its own, one entry a file, configured
# only.
cmake --preset release -B build-lint -DRHOCOP_UNITY_BUILD=OFF > /dev/null
mapfile -t units < <(git ls-files 'src/*.cpp' 'apps/*.cpp')
clang-tidy -p build-lint --quiet --warnings-as-errors='*' "${units[@]}"
