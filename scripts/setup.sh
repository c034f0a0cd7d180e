#!/usr/bin/env bash
# Installs odori's Debian 12 dependencies (idempotent) and builds the project.
# Usage: scripts/setup.sh            (as root on a fresh Debian 12 machine)
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(
  build-essential cmake pkg-config
  libmujoco-dev libqhull-dev libceres-dev libeigen3-dev
  libosmesa6-dev libyaml-cpp-dev nlohmann-json3-dev libpng-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  coinor-libipopt-dev
  ffmpeg python3-matplotlib python3-numpy
  chromium
  slurm-wlm munge
)

source scripts/install_missing.sh
install_missing setup "${packages[@]}"

cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j "$(nproc)"
