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
  ffmpeg python3-matplotlib python3-numpy
  chromium
  slurm-wlm munge
)

# install only what is missing, so a set-up machine makes no apt calls
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j "$(nproc)"
