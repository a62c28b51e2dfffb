"""Blender as an independent judge of chaoreo-cli fk.

    blender -b --factory-startup --python tests/external/blender/import_fk.py -- \
        FILE OUT.json [--format bvh|gltf] [--rotate-mode NATIVE|QUATERNION] [--frames A,B,C]

Imports FILE with Blender's own importer (io_anim_bvh or io_scene_gltf2), plays the imported
action and writes, at the first, middle and last frame (or --frames), the world position of
every bone head (BVH joint / glTF joint node), every bone tail (BVH only: a leaf bone's tail is
its End Site), and, for glTF, every plain node imported as an object:

    {"tool", "file", "frames", "samples": [{"frame", "joints": {name: xyz}, "tails": {bone: xyz}}]}

Positions are converted back to the file's own axes (Y up): Blender turns Y-up files to Z-up
(BVH: the axis_forward='-Z', axis_up='Y' conversion that the importer bakes into the rest pose;
glTF: the importer's fixed Y-up -> Z-up swizzle), so the inverse is applied here.

Frame numbering: the BVH importer keys BVH frame i at Blender frame frame_start + i (with
use_fps_scale off); the glTF importer keys a sample at time t at frame t * scene fps. Rather than
trust either formula, frame i is taken as the i-th distinct key time of the imported action.
"""

import builtins
import json
import os
import sys

import bpy
from bpy_extras.io_utils import axis_conversion
from mathutils import Matrix, Vector


def parse_args():
    argv = sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else []
    if len(argv) < 2:
        sys.exit("import_fk.py: expected -- FILE OUT.json [--format bvh|gltf] "
                 "[--rotate-mode NATIVE|QUATERNION] [--frames A,B,C]")
    options = {"file": argv[0], "out": argv[1], "format": None, "rotate_mode": "NATIVE",
               "frames": None}
    rest = argv[2:]
    while rest:
        key = rest.pop(0)
        if not rest:
            sys.exit(f"import_fk.py: {key} needs a value")
        value = rest.pop(0)
        if key == "--format":
            options["format"] = value
        elif key == "--rotate-mode":
            options["rotate_mode"] = value
        elif key == "--frames":
            options["frames"] = [int(v) for v in value.split(",")]
        else:
            sys.exit(f"import_fk.py: unknown option {key}")
    if options["format"] is None:
        ext = os.path.splitext(options["file"])[1].lower()
        options["format"] = "gltf" if ext in (".gltf", ".glb") else "bvh"
    return options


def shim_rU_open(module):
    """Python 3.11 removed mode 'U'; Blender 3.4's BVH importer still opens with 'rU'."""
    def open_without_U(file, mode="r", *args, **kwargs):
        return builtins.open(file, mode.replace("U", "") or "r", *args, **kwargs)
    module.open = open_without_U  # a module global shadows the builtin for that module only


def import_bvh(path, rotate_mode):
    from io_anim_bvh import import_bvh as importer
    shim_rU_open(importer)
    forward, up = "-Z", "Y"
    result = bpy.ops.import_anim.bvh(
        filepath=path, target="ARMATURE", global_scale=1.0, frame_start=1,
        use_fps_scale=False, update_scene_fps=False, update_scene_duration=True,
        use_cyclic=False, rotate_mode=rotate_mode, axis_forward=forward, axis_up=up)
    if result != {"FINISHED"}:
        sys.exit(f"import_fk.py: Blender's BVH import of {path} returned {result}")
    # The importer sets matrix_world = conversion and applies it to the rest pose.
    to_blender = axis_conversion(from_forward=forward, from_up=up).to_4x4()
    return to_blender.inverted()


def import_gltf(path):
    import numpy
    if not hasattr(numpy, "bool"):
        numpy.bool = bool  # Blender 3.4's mesh import uses numpy.bool, gone in NumPy 1.24
    result = bpy.ops.import_scene.gltf(filepath=path)
    if result != {"FINISHED"}:
        sys.exit(f"import_fk.py: Blender's glTF import of {path} returned {result}")
    # io_scene_gltf2 converts (x, y, z) glTF to (x, -z, y) Blender.
    to_blender = Matrix(((1, 0, 0, 0), (0, 0, -1, 0), (0, 1, 0, 0), (0, 0, 0, 1)))
    return to_blender.inverted()


def key_frames():
    """Sorted distinct key times over all imported actions: key i is the file's frame i."""
    times = set()
    for action in bpy.data.actions:
        for curve in action.fcurves:
            times.update(round(k.co[0], 6) for k in curve.keyframe_points)
    return sorted(times)


def set_frame(frame):
    whole = int(frame // 1)
    bpy.context.scene.frame_set(whole, subframe=frame - whole)


def sample(to_file, with_tails):
    depsgraph = bpy.context.evaluated_depsgraph_get()
    joints, tails = {}, {}

    def put(table, name, world):
        p = to_file @ Vector(world)
        table[name] = [p.x, p.y, p.z]

    for obj in bpy.context.scene.objects:
        evaluated = obj.evaluated_get(depsgraph)
        if obj.type == "ARMATURE":
            for bone in evaluated.pose.bones:
                put(joints, bone.name, evaluated.matrix_world @ bone.head)
                if with_tails:
                    put(tails, bone.name, evaluated.matrix_world @ bone.tail)
        elif obj.type in ("EMPTY", "MESH"):
            put(joints, obj.name, evaluated.matrix_world.translation)
    return joints, tails


def main():
    options = parse_args()
    bpy.ops.wm.read_factory_settings(use_empty=True)  # no default cube, camera or light
    if options["format"] == "bvh":
        to_file = import_bvh(options["file"], options["rotate_mode"])
        tool = "Blender %s io_anim_bvh (rotate_mode %s)" % (bpy.app.version_string,
                                                             options["rotate_mode"])
    elif options["format"] == "gltf":
        to_file = import_gltf(options["file"])
        tool = "Blender %s io_scene_gltf2" % bpy.app.version_string
    else:
        sys.exit(f"import_fk.py: unknown format {options['format']}")

    keys = key_frames()
    count = len(keys)
    if count == 0:
        sys.exit(f"import_fk.py: Blender imported no animation from {options['file']}")
    frames = options["frames"] or sorted({0, (count - 1) // 2, count - 1})
    samples = []
    for frame in frames:
        if not 0 <= frame < count:
            sys.exit(f"import_fk.py: frame {frame} is outside 0..{count - 1}")
        set_frame(keys[frame])
        joints, tails = sample(to_file, with_tails=options["format"] == "bvh")
        entry = {"frame": frame, "blender_frame": keys[frame], "joints": joints}
        if tails:
            entry["tails"] = tails
        samples.append(entry)

    with open(options["out"], "w", encoding="utf-8") as f:
        json.dump({"tool": tool, "file": options["file"], "frames": count, "samples": samples},
                  f, indent=1)


main()
