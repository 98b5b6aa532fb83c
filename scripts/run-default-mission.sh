#!/usr/bin/env bash
# Quick start, part one: install what is missing, build rhocop (Release) and
# run a default coverage mission on the embedded workspace.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."

bash scripts/install-deps.sh
cmake --preset release
cmake --build --preset release --target rhocop_cli
./build/apps/rhocop run
