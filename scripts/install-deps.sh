#!/usr/bin/env bash
# Installs the Debian 12 packages hvg builds with, only if one is missing (no apt call otherwise).
set -euo pipefail

PACKAGES=(
  cmake ninja-build g++ pkg-config
  libompl-dev libcgal-dev libgmp-dev libmpfr-dev libeigen3-dev libboost-dev libboost-filesystem-dev
  libboost-serialization-dev libboost-system-dev
  libgtest-dev libbenchmark-dev libpng-dev libcairo2-dev nlohmann-json3-dev libcli11-dev
  libyaml-cpp-dev doxygen python3-matplotlib time help2man dpkg-dev file
  clang-format-14 clang-tidy-14 clang-14 libclang-rt-14-dev
  pybind11-dev python3-dev python3-numpy python3-pytest python3-distributed python3-setuptools
  python3-wheel python3-pip python3-venv
)

missing=()
for p in "${PACKAGES[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ "${#missing[@]}" -eq 0 ]; then
  echo "hvg: all ${#PACKAGES[@]} build packages are installed"
  exit 0
fi

echo "hvg: installing ${missing[*]}"
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y --no-install-recommends "${missing[@]}"
