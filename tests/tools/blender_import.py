# Imports a baked GLB into Blender and writes what Blender made of it, for the
# bake tests to compare with squashpose's own evaluation:
#
#   blender -b --factory-startup --python blender_import.py -- FILE.glb FRAME OUT.csv
#
# FRAME is a shot frame; the GLB's scene extras say where the shot starts and
# at what fps (time 0 is the shot's first frame). OUT.csv gets comment lines
# "# key=value" (shape keys, fcurves, frame) and then one row "x,y,z" per
# evaluated vertex in world space, converted back to glTF's Y-up axes.
import json
import struct
import sys

# Blender exits 0 after a failing --python script; exit 1 ourselves so the
# tests see the failure.
try:
    # Debian's Blender 3.4 glTF importer still calls numpy.bool, which numpy
    # 1.24 removed; put the alias back before the addon is imported.
    import numpy
    if not hasattr(numpy, "bool"):
        numpy.bool = bool
    import bpy
except ImportError as e:
    print(f"blender_import: {e} (the glTF importer needs python3-numpy)", file=sys.stderr)
    sys.exit(3)


def glb_json(path):
    with open(path, "rb") as f:
        data = f.read()
    magic, _version, _length = struct.unpack_from("<4sII", data, 0)
    if magic != b"glTF":
        raise SystemExit(f"{path}: not a GLB file")
    chunk_length, chunk_type = struct.unpack_from("<II", data, 12)
    if chunk_type != 0x4E4F534A:
        raise SystemExit(f"{path}: first chunk is not JSON")
    return json.loads(data[20:20 + chunk_length])


def main():
    argv = sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else []
    if len(argv) != 3:
        raise SystemExit("usage: blender -b --factory-startup --python blender_import.py -- FILE.glb FRAME OUT.csv")
    path, frame, out_path = argv[0], int(argv[1]), argv[2]
    info = glb_json(path)["scenes"][0].get("extras", {}).get("squashpose", {})
    fps = float(info.get("fps", 24.0))
    shot_first = int(info.get("shotFirstFrame", 1))

    bpy.ops.wm.read_factory_settings(use_empty=True)
    scene = bpy.context.scene
    # The importer places a key at time t on Blender frame t * render.fps.
    scene.render.fps = max(1, int(round(fps)))
    scene.render.fps_base = scene.render.fps / fps
    bpy.ops.import_scene.gltf(filepath=path, merge_vertices=False)

    meshes = [o for o in scene.objects if o.type == "MESH"]
    if len(meshes) != 1:
        raise SystemExit(f"expected one mesh object, found {len(meshes)}")
    obj = meshes[0]
    keys = obj.data.shape_keys
    blocks = list(keys.key_blocks) if keys else []
    # The 3.4 importer widens a shape key's slider range from the first
    # keyframe only, so later weights outside [0, 1] would be clamped: widen
    # every key to Blender's hard limits, as a user importing a bake must.
    for kb in blocks[1:]:
        kb.slider_min = -10.0
        kb.slider_max = 10.0
    key_fcurves = len(keys.animation_data.action.fcurves) if keys and keys.animation_data and keys.animation_data.action else 0
    node_fcurves = len(obj.animation_data.action.fcurves) if obj.animation_data and obj.animation_data.action else 0

    blender_frame = (frame - shot_first) * scene.render.fps / fps
    whole = int(round(blender_frame))
    scene.frame_set(whole, subframe=blender_frame - whole)
    depsgraph = bpy.context.evaluated_depsgraph_get()
    evaluated = obj.evaluated_get(depsgraph)
    mesh = evaluated.to_mesh()
    world = evaluated.matrix_world.copy()

    with open(out_path, "w") as out:
        out.write(f"# shape_keys={max(0, len(blocks) - 1)}\n")
        for kb in blocks[1:]:
            out.write(f"# shape_key={kb.name}\n")
        out.write(f"# shape_key_fcurves={key_fcurves}\n")
        out.write(f"# object_fcurves={node_fcurves}\n")
        out.write(f"# frame={frame}\n# blender_frame={blender_frame}\n")
        out.write(f"# vertices={len(mesh.vertices)}\n")
        for v in mesh.vertices:
            p = world @ v.co
            # Blender is Z-up: (x, y, z)_blender = (x, -z, y)_gltf.
            out.write(f"{p.x:.9g},{p.z:.9g},{-p.y:.9g}\n")
    evaluated.to_mesh_clear()


try:
    main()
except SystemExit:
    raise
except Exception as e:  # any failure of the import or the evaluation
    import traceback
    traceback.print_exc()
    sys.exit(1)
