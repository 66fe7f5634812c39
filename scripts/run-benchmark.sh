#!/usr/bin/env bash
# The one-run benchmark (issue 4): every shared data set remeshed per pose (fixed seed), skeletons extracted from
# the poses as given and remeshed, scored against ground truth and CGAL's mean-curvature-flow skeleton.
# Writes benchmark-out/benchmark.md and benchmark-out/benchmark.json. Needs ../shared/data and a build
# (scripts/build.sh); about a minute on the 2-core build machine. Extra arguments go to `hskel benchmark`.
set -euo pipefail
cd "$(dirname "$0")/.."
[ -x build/hskel ] || scripts/build.sh
build/hskel benchmark --data ../shared/data -o benchmark-out "$@"
