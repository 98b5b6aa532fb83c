#!/usr/bin/env bash
# Quick start, part two (and CI): install what is missing, build everything
# (Release) and run the whole test suite.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."

bash scripts/install-deps.sh
cmake --preset release
cmake --build --preset release
ctest --preset release
