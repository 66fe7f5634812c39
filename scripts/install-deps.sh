#!/usr/bin/env bash
# Installs every build, test and benchmark dependency of hskel from Debian packages.
# Usage: sudo scripts/install-deps.sh   (root in CI and on the dev machines)
set -euo pipefail
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update
# gnuplot-nox draws hskel retrieve's precision/recall plot (without it the numbers are still written).
$SUDO apt-get install -y --no-install-recommends \
  build-essential cmake ninja-build pkg-config \
  libeigen3-dev libsuitesparse-dev libceres-dev \
  libcli11-dev nlohmann-json3-dev libspdlog-dev libfmt-dev \
  libtinygltf-dev libstb-dev libassimp-dev \
  libgtest-dev libgmock-dev googletest libbenchmark-dev \
  libnanoflann-dev libembree-dev \
  libcgal-dev libgmp-dev libmpfr-dev libboost-dev \
  gnuplot-nox
