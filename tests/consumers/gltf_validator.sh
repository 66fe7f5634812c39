#!/usr/bin/env bash
# Khronos glTF-Validator (npm package gltf-validator, installed on first use into BUILD_CONSUMERS/node, never into
# the repository) on every GLB of the rigs that make_rigs.sh wrote: 0 errors and 0 warnings each.
# Usage: gltf_validator.sh CONSUMERS_DIR NODE_DIR. Exit 77 (ctest: skipped) without node or npm.
set -euo pipefail
case $0 in */*) here=${0%/*} ;; *) here=. ;; esac
here=$(cd "$here" && pwd)
out=$1 node_dir=$2
version=2.0.0-dev.3.10
if ! command -v node > /dev/null || ! command -v npm > /dev/null; then
  echo "node or npm not found (scripts/install-deps.sh installs nodejs): glTF-Validator test skipped"
  exit 77
fi
if [ ! -f "$node_dir/node_modules/gltf-validator/package.json" ] ||
   ! grep -q "\"version\": \"$version\"" "$node_dir/node_modules/gltf-validator/package.json"; then
  mkdir -p "$node_dir"
  npm install --prefix "$node_dir" --no-audit --no-fund --no-save "gltf-validator@$version" > "$node_dir/npm.log" 2>&1 ||
    { cat "$node_dir/npm.log"; echo "npm could not install gltf-validator@$version"; exit 1; }
fi
glbs=$(awk '{print $3}' "$out/sets")
NODE_PATH="$node_dir/node_modules" node "$here/validate_gltf.js" $glbs
