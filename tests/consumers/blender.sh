#!/usr/bin/env bash
# Blender (Debian's blender 3.4, headless) imports the GLB and the BVH of every rig that make_rigs.sh wrote and
# checks them (check_blender.py). Usage: blender.sh CONSUMERS_DIR. Exit 77 (ctest: skipped) without blender or
# its python3-numpy.
set -euo pipefail
case $0 in */*) here=${0%/*} ;; *) here=. ;; esac
here=$(cd "$here" && pwd)
out=$1
if ! command -v blender > /dev/null; then
  echo "blender not found (scripts/install-deps.sh installs Debian's blender and python3-numpy): Blender test skipped"
  exit 77
fi
status=0
while read -r name rig glb bvh; do
  echo "== $name"
  start=$(date +%s)
  # Blender's own lines (add-on registration, import timings) go to a log; the checks' lines are printed.
  if ! blender -b --factory-startup --python "$here/check_blender.py" -- "$rig" "$glb" "$bvh" > "$out/blender_$name.log" 2>&1; then
    status=1
  fi
  if grep -q "No module named 'numpy'" "$out/blender_$name.log"; then
    echo "Blender's python has no numpy (install python3-numpy): Blender test skipped"
    exit 77
  fi
  grep -E "^(ok|FAIL|GLB|BVH|rig |[0-9]+ checks)|Error|Traceback" "$out/blender_$name.log" || true
  echo "$name: $(( $(date +%s) - start )) s"
done < "$out/sets"
exit $status
