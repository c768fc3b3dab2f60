# Imports a glTF character with Blender's own importer (armature, skin, shape
# keys, node animation) and writes its evaluated mesh at shot frames, for the
# tests to compare with squashpose's skinning of the same clip:
#
#   blender -b --factory-startup --python blender_gltf_frames.py -- FILE CLIP FPS FIRST:LAST OUT.csv
#
# CLIP is the clip as a scene names it: its name, or its index when unnamed
# (Blender calls that one "Anim_<index>"). Shot frame f is clip time
# (f - FIRST) / FPS, Blender frame (f - FIRST) at render.fps = FPS (the importer
# keys time t on frame t * fps). OUT.csv: "# frame=F" before each frame, then
# one row "x,y,z" per vertex of every mesh in world space, converted back to
# glTF's Y-up axes. A .glb is taken to be squashpose's bake (LINEAR keys at
# every frame) and imported as it is.
#
# Blender 3.4's importer departs from the glTF specification in two samplers:
# it gives CUBICSPLINE keys AUTO Bezier handles (the file's tangents are
# dropped) and interpolates LINEAR rotations per quaternion component (not
# slerp). So before importing, this script resamples those channels at the
# shot's frames as the specification defines them (its Appendix C formulas,
# written here in Python apart from squashpose's C++), into LINEAR keys at
# exactly the frames evaluated; everything else — node hierarchy, bone
# conversion, skinning, shape keys, axes — is Blender's own.
import base64
import json
import math
import os
import struct
import sys
import tempfile

try:
    # Debian's Blender 3.4 glTF importer still calls numpy.bool, which numpy
    # 1.24 removed; put the alias back before the addon is imported.
    import numpy
    if not hasattr(numpy, "bool"):
        numpy.bool = bool
    import bpy
except ImportError as e:
    print(f"blender_gltf_frames: {e} (the glTF importer needs python3-numpy)", file=sys.stderr)
    sys.exit(3)


COMPONENTS = {5120: ("b", 1, 127.0), 5121: ("B", 1, 255.0), 5122: ("h", 2, 32767.0),
              5123: ("H", 2, 65535.0), 5125: ("I", 4, None), 5126: ("f", 4, None)}
WIDTH = {"SCALAR": 1, "VEC2": 2, "VEC3": 3, "VEC4": 4, "MAT4": 16}


def read_buffers(doc, folder):
    out = []
    for b in doc["buffers"]:
        uri = b.get("uri", "")
        if uri.startswith("data:"):
            out.append(base64.b64decode(uri.split(",", 1)[1]))
        else:
            with open(os.path.join(folder, uri), "rb") as f:
                out.append(f.read())
    return out


def accessor(doc, buffers, index):
    """The accessor's elements as lists of floats (normalised integers as the spec says)."""
    a = doc["accessors"][index]
    view = doc["bufferViews"][a["bufferView"]]
    code, size, scale = COMPONENTS[a["componentType"]]
    width = WIDTH[a["type"]]
    stride = view.get("byteStride", size * width)
    data = buffers[view["buffer"]]
    start = view.get("byteOffset", 0) + a.get("byteOffset", 0)
    rows = []
    for i in range(a["count"]):
        row = struct.unpack_from("<" + code * width, data, start + i * stride)
        if scale and a.get("normalized", False):
            row = tuple(max(x / scale, -1.0) for x in row)
        rows.append(list(row))
    return rows


def slerp(a, b, s):
    d = sum(x * y for x, y in zip(a, b))
    if d < 0:
        b, d = [-x for x in b], -d
    if d > 1 - 1e-12:
        q = [x + s * (y - x) for x, y in zip(a, b)]
    else:
        theta = math.acos(d)
        wa, wb = math.sin((1 - s) * theta) / math.sin(theta), math.sin(s * theta) / math.sin(theta)
        q = [wa * x + wb * y for x, y in zip(a, b)]
    n = math.sqrt(sum(x * x for x in q))
    return [x / n for x in q]


def sample(times, values, width, cubic, rotation, t):
    """The glTF sampler at time t (Appendix C): ends held, Hermite with tangents times the interval."""
    key = lambda k: values[3 * k + 1] if cubic else values[k]
    if t <= times[0]:
        return key(0)
    if t >= times[-1]:
        return key(len(times) - 1)
    k = max(i for i in range(len(times) - 1) if times[i] <= t)
    td = times[k + 1] - times[k]
    s = (t - times[k]) / td
    if cubic:
        v0, b0, a1, v1 = values[3 * k + 1], values[3 * k + 2], values[3 * k + 3], values[3 * k + 4]
        out = [(2 * s**3 - 3 * s**2 + 1) * v0[c] + td * (s**3 - 2 * s**2 + s) * b0[c] +
               (-2 * s**3 + 3 * s**2) * v1[c] + td * (s**3 - s**2) * a1[c] for c in range(width)]
        if rotation:
            n = math.sqrt(sum(x * x for x in out))
            out = [x / n for x in out]
        return out
    return slerp(key(k), key(k + 1), s)


def resampled_file(path, fps, first, last):
    """A copy of the file whose CUBICSPLINE and LINEAR rotation channels are LINEAR keys at every shot frame."""
    with open(path, "rb") as f:
        doc = json.load(f)
    buffers = read_buffers(doc, os.path.dirname(os.path.abspath(path)))
    extra = bytearray()

    def add(rows, kind):
        while len(extra) % 4:
            extra.append(0)
        offset = len(extra)
        for row in rows:
            extra.extend(struct.pack("<" + "f" * len(row), *row))
        doc["bufferViews"].append({"buffer": len(doc["buffers"]), "byteOffset": offset,
                                   "byteLength": len(extra) - offset})
        entry = {"bufferView": len(doc["bufferViews"]) - 1, "componentType": 5126, "count": len(rows), "type": kind}
        if kind == "SCALAR":
            entry["min"], entry["max"] = [min(r[0] for r in rows)], [max(r[0] for r in rows)]
        doc["accessors"].append(entry)
        return len(doc["accessors"]) - 1

    times = [(f - first) / fps for f in range(first, last + 1)]
    for anim in doc.get("animations", []):
        for channel in anim["channels"]:
            sampler = anim["samplers"][channel["sampler"]]
            mode = sampler.get("interpolation", "LINEAR")
            path_kind = channel["target"]["path"]
            if not (mode == "CUBICSPLINE" or (mode == "LINEAR" and path_kind == "rotation")):
                continue
            keys = [r[0] for r in accessor(doc, buffers, sampler["input"])]
            values = accessor(doc, buffers, sampler["output"])
            kind = doc["accessors"][sampler["output"]]["type"]
            if path_kind == "weights":  # SCALAR rows: regroup per key
                width = len(values) // (len(keys) * (3 if mode == "CUBICSPLINE" else 1))
                values = [sum(values[i:i + width], []) for i in range(0, len(values), width)]
            else:
                width = WIDTH[kind]
            rows = [sample(keys, values, width, mode == "CUBICSPLINE", path_kind == "rotation", t) for t in times]
            if path_kind == "weights":
                rows = [[x] for row in rows for x in row]
            anim["samplers"].append({"input": add([[t] for t in times], "SCALAR"),
                                     "output": add(rows, "SCALAR" if path_kind == "weights" else kind),
                                     "interpolation": "LINEAR"})
            channel["sampler"] = len(anim["samplers"]) - 1
    doc["buffers"].append({"byteLength": len(extra),
                           "uri": "data:application/octet-stream;base64," + base64.b64encode(bytes(extra)).decode()})
    for b, data in zip(doc["buffers"], buffers):  # every buffer embedded, so the copy stands alone
        b["uri"] = "data:application/octet-stream;base64," + base64.b64encode(data).decode()
    out = tempfile.NamedTemporaryFile("w", suffix=".gltf", delete=False)
    json.dump(doc, out)
    out.close()
    return out.name


def choose_clip(clip):
    """Makes the clip's action the active one on every object it animates."""
    names = {clip}
    if clip.isdigit():
        names.add(f"Anim_{clip}")
    found = False
    for obj in bpy.context.scene.objects:
        data = obj.animation_data
        if data is None:
            continue
        data.action = None
        for track in data.nla_tracks:
            track.mute = True
            if track.name in names and track.strips:
                data.action = track.strips[0].action
                found = True
        keys = obj.data.shape_keys if obj.type == "MESH" else None
        if keys is not None and keys.animation_data is not None:
            keys.animation_data.action = None
            for track in keys.animation_data.nla_tracks:
                track.mute = True
                if track.name in names and track.strips:
                    keys.animation_data.action = track.strips[0].action
                    found = True
    if not found:
        raise SystemExit(f"no clip {clip} among the imported animations")


def main():
    argv = sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else []
    if len(argv) != 5:
        raise SystemExit("usage: ... -- FILE CLIP FPS FIRST:LAST OUT.csv")
    path, clip, fps, frames, out_path = argv[0], argv[1], float(argv[2]), argv[3], argv[4]
    first, last = (int(x) for x in frames.split(":"))
    bpy.ops.wm.read_factory_settings(use_empty=True)
    scene = bpy.context.scene
    scene.render.fps = max(1, int(round(fps)))
    scene.render.fps_base = scene.render.fps / fps
    if path.endswith(".glb"):
        # squashpose's own GLB: every channel is LINEAR with a key at each
        # baked frame already, so there is nothing to resample.
        bpy.ops.import_scene.gltf(filepath=path, merge_vertices=False)
    else:
        copy = resampled_file(path, fps, first, last)
        bpy.ops.import_scene.gltf(filepath=copy, merge_vertices=False)
        os.unlink(copy)
    choose_clip(clip)
    meshes = [o for o in scene.objects if o.type == "MESH"]
    with open(out_path, "w") as out:
        for frame in range(first, last + 1):
            scene.frame_set(frame - first)
            depsgraph = bpy.context.evaluated_depsgraph_get()
            out.write(f"# frame={frame}\n")
            for obj in meshes:
                evaluated = obj.evaluated_get(depsgraph)
                mesh = evaluated.to_mesh()
                world = evaluated.matrix_world.copy()
                for v in mesh.vertices:
                    p = world @ v.co
                    out.write(f"{p.x!r},{p.z!r},{-p.y!r}\n")  # Blender Z-up back to glTF Y-up
                evaluated.to_mesh_clear()


try:
    main()
except SystemExit as e:
    if e.code not in (None, 0):
        print(f"FAIL {e.code}", file=sys.stderr)
        sys.exit(1)
    raise
except Exception as e:  # noqa: BLE001 - any failure must fail the test
    import traceback
    traceback.print_exc()
    sys.exit(1)
