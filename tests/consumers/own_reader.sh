#!/usr/bin/env bash
# Our own glTF reader on every GLB that make_rigs.sh wrote: `hskel pose-gltf --at-keys` gives back one pose per
# keyframe, each the rig's reference skinned into that pose (the rig directory's reconstructed_KK.obj), within 1e-5
# of the reference's diagonal. Usage: own_reader.sh HSKEL CONSUMERS_DIR.
set -euo pipefail
case $0 in */*) here=${0%/*} ;; *) here=. ;; esac
here=$(cd "$here" && pwd)
hskel=$1 out=$2
status=0
while read -r name rig glb bvh; do
  "$hskel" pose-gltf "$glb" --animation poses --at-keys -o "$out/posed_$name" > "$out/posed_$name.log"
  python3 "$here/compare_poses.py" "$rig" "$out/posed_$name" || status=1
done < "$out/sets"
exit $status
