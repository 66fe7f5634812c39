#!/usr/bin/env bash
# The test command: installs the dependencies, builds, and runs the whole test suite with ctest.
# Tests that need ../shared/data skip with a message when it is missing.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
scripts/build.sh
ctest --test-dir build --output-on-failure --parallel "$(nproc)"
