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
# The exports' consumers in the test run (tests/consumers): Node.js for Khronos glTF-Validator (npm package
# gltf-validator, which the test installs into the build tree; this nodejs brings npm itself, and a separate `npm`
# package conflicts with it), Blender 3.4 headless with the numpy its glTF importer needs, python3 for the checks.
$SUDO apt-get install -y --no-install-recommends nodejs blender python3 python3-numpy
command -v npm > /dev/null || $SUDO apt-get install -y --no-install-recommends npm  # Debian's own nodejs has no npm
