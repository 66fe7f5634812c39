#!/usr/bin/env bash
# The rigs the consumer tests open (ctest fixture hskel_rigs): the bundled example (the synthetic figure: `hskel
# example` writes its rig, GLB and BVH), and, when ../shared/data is present, the wolf of the hyperspectral-skinning
# set rigged by `hskel rig` and exported by `hskel export` (the two ways a user gets the files).
# Usage: make_rigs.sh HSKEL OUT_DIR SHARED_DATA_DIR. Writes OUT_DIR/sets: one "NAME RIG_DIR GLB BVH" line per set.
set -euo pipefail
hskel=$1 out=$2 data=$3
rm -rf "$out"
mkdir -p "$out"
start=$(date +%s)
"$hskel" example -o "$out/example" > "$out/example.log"
echo "example $out/example/rig $out/example/rig.glb $out/example/rig.bvh" > "$out/sets"
wolf="$data/hyperspectral-skinning-gt/wolf-all"
if [ -f "$wolf/wolf_clean.obj" ]; then
  "$hskel" rig "$wolf/wolf_clean.obj" "$wolf"/poses-1/wolf-{1,2,3,4,5,6}.obj -o "$out/wolf/rig" > "$out/wolf.log"
  "$hskel" export "$out/wolf/rig" --glb "$out/wolf/wolf.glb" --bvh "$out/wolf/wolf.bvh" --rignet "$out/wolf/wolf_rignet.txt" >> "$out/wolf.log"
  echo "wolf $out/wolf/rig $out/wolf/wolf.glb $out/wolf/wolf.bvh" >> "$out/sets"
else
  echo "make_rigs: $wolf not present: the wolf is left out"
fi
cat "$out"/*.log | grep -E "^rig|GLB|BVH|RigNet" || true
echo "make_rigs: $(wc -l < "$out/sets") rigs in $(( $(date +%s) - start )) s"
