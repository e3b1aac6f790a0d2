# Imports a BVH or glTF file into Blender the way a user would (default axes) and writes
# every bone's world head position on every frame as JSON, converted back to Manimo's
# internal convention (Y-up, centimetres), so a test can compare it with Manimo's own FK:
#   blender -b --factory-startup --python scripts/blender/world_positions.py -- \
#       IN.bvh|IN.glb|IN.gltf FPS OUT.json
# FPS is the clip's frame rate (the glTF importer puts keys on the scene's integer rate).
# OUT.json: {"frames": N, "joints": {"Hips": [[x, y, z], ...], ...}}.
import json
import math
import os
import sys

import bpy
from mathutils import Vector

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from bvh_patch import patch_bvh_importer  # noqa: E402


def main():
    args = sys.argv[sys.argv.index("--") + 1:]
    path, fps, out = args[0], float(args[1]), args[2]
    bpy.ops.wm.read_factory_settings(use_empty=True)
    scene = bpy.context.scene
    scene.render.fps = int(round(fps))
    scene.render.fps_base = scene.render.fps / fps
    ext = os.path.splitext(path)[1].lower()
    if ext == ".bvh":
        patch_bvh_importer()
        bpy.ops.import_anim.bvh(filepath=path, global_scale=1.0, frame_start=1,
                                use_fps_scale=False, update_scene_fps=False,
                                update_scene_duration=True, rotate_mode="NATIVE")
        to_cm = 1.0  # one BVH unit per Blender unit
    else:
        bpy.ops.import_scene.gltf(filepath=path)
        to_cm = 100.0  # glTF metres
    arm = next(o for o in scene.objects if o.type == "ARMATURE")
    action = arm.animation_data.action
    # The glTF importer keys time t at frame t * (integer) scene fps, so a clip whose rate is
    # not a whole number (a blend of walks with their own timing) has its keys between
    # frames: step through them at their own spacing.
    step = 1.0 if ext == ".bvh" else scene.render.fps / fps
    first, last = action.frame_range
    if step == 1.0:
        first, last = round(first), round(last)
    count = int(round((last - first) / step)) + 1
    joints = {b.name: [] for b in arm.pose.bones}
    for k in range(count):
        f = first + k * step
        whole = math.floor(f + 1e-9)
        scene.frame_set(int(whole), subframe=max(0.0, f - whole))
        for b in arm.pose.bones:
            p = arm.matrix_world @ b.head
            # Blender's Z-up (x, y, z) is Manimo's Y-up (x, z, -y).
            joints[b.name].append([to_cm * p.x, to_cm * p.z, -to_cm * p.y])
    with open(out, "w") as fh:
        json.dump({"frames": count, "joints": joints}, fh)
    print("world_positions: wrote", out, count, "frames", flush=True)


main()
