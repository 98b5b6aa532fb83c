#!/usr/bin/env bash
# Checks formatting (clang-format) and the checked-in clang-tidy checks on
# the library, the CLI, the tests, the benchmarks and the Python bindings
# (configuring build-lint/ for clang-tidy), one clang-tidy a core.
# With --format, formatting only: what the test command runs (clang-tidy
# takes 15-90 s a file here, about a quarter of an hour for the tree on
# two cores).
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
# Every file the database compiles (the Python bindings only where
# pybind11 is installed; not the find_package test, a consumer's project
# built on its own); xargs fails if any clang-tidy does.
git ls-files 'src/*.cpp' 'apps/*.cpp' 'tests/*.cpp' 'bench/*.cpp' 'python/*.cpp' |
  while read -r unit; do
    if grep -qF "\"file\": \"$PWD/$unit\"" build-lint/compile_commands.json; then
      echo "$unit"
    fi
  done |
  xargs -P "$(nproc)" -n 1 clang-tidy -p build-lint --quiet --warnings-as-errors='*'
