# Makes FBX, glTF (.glb) and Collada (.dae) copies of BVH clips the way an animator would:
# import the BVH into Blender with its default axes (centimetres scaled to Blender's metres),
# skin a small mesh to the armature (a character file has one; it is what carries the bind
# pose, the rest, into FBX, whose bone nodes hold the current frame's pose instead), and
# export with the exporters' defaults for axes and units (baking every frame). Run headless:
#   blender -b --factory-startup --python scripts/blender/make_fixtures.py -- \
#       OUT_DIR FORMATS [--frames N] [--no-skin] CLIP.bvh...
# FORMATS: comma-separated fbx,glb,dae,bvh, or "cycle" (clip i gets fbx, glb, dae by i mod 3).
# bvh is Blender's BVH export after the default import: Z-up, and metres here.
# --frames N keeps the first N frames (small fixtures); --no-skin exports the bare armature.
# Prints one line per file written. Used for the committed demo fixtures
# (tests/fixtures/interop/) and, at test time, for Bandai copies (never committed).
import os
import sys

import bpy
from mathutils import Vector

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from bvh_patch import patch_bvh_importer  # noqa: E402

FORMATS = ["fbx", "glb", "dae"]


def clear_scene():
    bpy.ops.wm.read_factory_settings(use_empty=True)


def add_skin(arm):
    """One small triangle at each bone's rest head, bound to that bone alone."""
    size = 0.01  # metres
    verts, faces = [], []
    for i, bone in enumerate(arm.data.bones):
        h = bone.head_local
        verts += [h, h + Vector((size, 0, 0)), h + Vector((0, size, 0))]
        faces.append((3 * i, 3 * i + 1, 3 * i + 2))
    mesh = bpy.data.meshes.new("Skin")
    mesh.from_pydata(verts, [], faces)
    skin = bpy.data.objects.new("Skin", mesh)
    bpy.context.scene.collection.objects.link(skin)
    skin.parent = arm
    for i, bone in enumerate(arm.data.bones):
        skin.vertex_groups.new(name=bone.name).add([3 * i, 3 * i + 1, 3 * i + 2], 1.0, "REPLACE")
    skin.modifiers.new("Armature", "ARMATURE").object = arm


def export(path, fmt, first, last):
    if fmt == "fbx":
        bpy.ops.export_scene.fbx(filepath=path, object_types={"ARMATURE", "MESH"},
                                 add_leaf_bones=False,
                                 bake_anim=True, bake_anim_use_all_bones=True,
                                 bake_anim_use_nla_strips=False, bake_anim_use_all_actions=False,
                                 bake_anim_force_startend_keying=True,
                                 bake_anim_simplify_factor=0.0)
    elif fmt == "glb":
        bpy.ops.export_scene.gltf(filepath=path, export_format="GLB", export_animations=True,
                                  export_force_sampling=True, export_frame_range=True,
                                  export_optimize_animation_size=False)
    elif fmt == "dae":
        bpy.ops.wm.collada_export(filepath=path, include_animations=True,
                                  export_animation_type_selection="sample", sampling_rate=1,
                                  keep_smooth_curves=False, selected=False)
    elif fmt == "bvh":
        bpy.ops.export_anim.bvh(filepath=path, frame_start=first, frame_end=last,
                                rotate_mode="NATIVE")
    else:
        raise SystemExit("unknown format " + fmt)


def main():
    args = sys.argv[sys.argv.index("--") + 1:]
    out_dir, formats, clips = args[0], args[1], args[2:]
    frames, skin = 0, True
    while clips[:1] in (["--frames"], ["--no-skin"]):
        if clips[0] == "--frames":
            frames, clips = int(clips[1]), clips[2:]
        else:
            skin, clips = False, clips[1:]
    os.makedirs(out_dir, exist_ok=True)
    patch_bvh_importer()
    for i, clip in enumerate(clips):
        wanted = [FORMATS[i % 3]] if formats == "cycle" else formats.split(",")
        for fmt in wanted:
            clear_scene()
            bpy.ops.import_anim.bvh(filepath=clip, global_scale=0.01, frame_start=1,
                                    use_fps_scale=False, update_scene_fps=True,
                                    update_scene_duration=True, rotate_mode="NATIVE")
            # The scene keeps its default 1-250 unless told the clip's range.
            action = bpy.context.object.animation_data.action
            first, last = action.frame_range
            bpy.context.scene.frame_start = int(round(first))
            bpy.context.scene.frame_end = int(round(last))
            if frames:
                end = int(round(first)) + frames - 1
                bpy.context.scene.frame_end = end
                # The glTF exporter takes the action's range: cut the keys past the end.
                for curve in action.fcurves:
                    for key in [k for k in curve.keyframe_points if k.co.x > end + 0.5][::-1]:
                        curve.keyframe_points.remove(key)
            if skin and fmt != "bvh":
                add_skin(bpy.context.object)
            stem = os.path.splitext(os.path.basename(clip))[0]
            path = os.path.join(out_dir, stem + "." + fmt)
            export(path, fmt, bpy.context.scene.frame_start, bpy.context.scene.frame_end)
            print("wrote", path, flush=True)


main()
