#!/usr/bin/env bash
# Installs the Debian 12 packages rhocop builds, tests and benchmarks with,
# and does nothing when all of them are already there.
set -euo pipefail

packages=(
  g++ make cmake ninja-build pkg-config clang libclang-rt-14-dev clang-format git
  libz3-dev libeigen3-dev libtbb-dev libfmt-dev libspdlog-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libcli11-dev nlohmann-json3-dev libyaml-cpp-dev libcairo2-dev libpng-dev chromium
  python3-dev pybind11-dev python3-numpy python3-pytest parallel valgrind
)

missing=()
for package in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$package")
  fi
done

if ((${#missing[@]} == 0)); then
  exit 0
fi
if [[ $(id -u) -ne 0 ]]; then
  echo "install-deps: missing Debian packages (run as root to install): ${missing[*]}" >&2
  exit 1
fi
echo "install-deps: installing ${missing[*]}" >&2
apt-get update
DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends "${missing[@]}"
