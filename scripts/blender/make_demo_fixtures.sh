#!/usr/bin/env bash
# Remakes the committed interop fixtures (tests/fixtures/interop/): Blender's FBX, glTF,
# Collada and (Z-up, metres) BVH copies of the first 30 frames of a demo walk.
set -euo pipefail
root="$(cd "$(dirname "$0")/../.." && pwd)"
blender -b --factory-startup --python "$root/scripts/blender/make_fixtures.py" -- \
  "$root/tests/fixtures/interop" fbx,glb,dae,bvh --frames 30 \
  "$root/assets/demo/walk/walk_catwalk_1.bvh"
mv "$root/tests/fixtures/interop/walk_catwalk_1.bvh" "$root/tests/fixtures/interop/walk_catwalk_1_zup_m.bvh"
