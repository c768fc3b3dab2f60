#!/usr/bin/env python3
"""Writes assets/fox/fox.json: the Khronos Fox (assets/fox/Fox.gltf, CC-BY 4.0 rig
and animation by @tomkranis, CC0 mesh by PixelMannen; see assets/fox/README.md)
squashed at the Walk's footfalls, for viewing on the Run (`bake --clip Run`).

Each instance is a bind-space delta (docs/scene-format.md, glTF characters):
the body flattened towards the ground and widened, so it rides the bones on any
clip. The deltas are per cage vertex, in the order squashpose welds the file's
vertices: a vertex of the file starts a cage vertex when no earlier one has the
same position and skin weights (cage/gltf_mesh.cpp).

    scripts/make_fox_example.py        # rewrites assets/fox/fox.json
"""
import base64
import json
import os
import struct

HERE = os.path.dirname(os.path.abspath(__file__))
FOX = os.path.join(HERE, "..", "assets", "fox")
# Frames of the Walk (24 fps, frame 1 = 0 s) where a foot's joint is lowest: the
# heights of b_RightFoot02_022 and b_LeftFoot02_018 as a joint tracker reads
# them (raw:position.y of a CSV bake) are 0.0 at frame 8 and 0.6 at frame 17.
FOOTFALLS = {"right-footfall": 8, "left-footfall": 17}
SQUASH = 0.12


def accessor(doc, buffers, index):
    a = doc["accessors"][index]
    view = doc["bufferViews"][a["bufferView"]]
    code, size = {5126: ("f", 4), 5123: ("H", 2), 5121: ("B", 1)}[a["componentType"]]
    width = {"SCALAR": 1, "VEC3": 3, "VEC4": 4}[a["type"]]
    stride = view.get("byteStride", size * width)
    start = view.get("byteOffset", 0) + a.get("byteOffset", 0)
    data = buffers[view["buffer"]]
    return [struct.unpack_from("<" + code * width, data, start + i * stride) for i in range(a["count"])]


def cage_positions():
    with open(os.path.join(FOX, "Fox.gltf")) as f:
        doc = json.load(f)
    buffers = [base64.b64decode(b["uri"].split(",", 1)[1]) for b in doc["buffers"]]
    attributes = doc["meshes"][0]["primitives"][0]["attributes"]
    positions = accessor(doc, buffers, attributes["POSITION"])
    joints = accessor(doc, buffers, attributes["JOINTS_0"])
    weights = accessor(doc, buffers, attributes["WEIGHTS_0"])
    seen, cage = set(), []
    for p, j, w in zip(positions, joints, weights):
        total = sum(w)
        skin = tuple(sorted((int(jj), ww / total) for jj, ww in zip(j, w) if ww > 0))
        if (p, skin) not in seen:
            seen.add((p, skin))
            cage.append(p)
    return cage


def squash_deltas(cage):
    """Flattened towards the ground (y = 0 in bind space), widened in x."""
    return [[round(SQUASH * 0.5 * x, 6), round(-SQUASH * y, 6), 0] for x, y, _z in cage]


def main():
    cage = cage_positions()
    assert len(cage) == 290, len(cage)
    deltas = squash_deltas(cage)
    scene = {
        "squashpose": 1,
        "cage": "Fox.gltf",
        "mesh": "fox1",
        "animation": {"fps": 24, "frames": [1, 18], "clip": "Walk"},
        "layers": [{
            "name": "footfall-squash",
            "pose": {"tracker": {"joint": "b_Hip_01"},
                     "features": [{"type": "position", "mask": "y"}, {"type": "velocity", "mask": "y"}],
                     "normalise": "stddev"},
            "lambda": 0,
            "weights": "clamped",
            "carrier": "cage",
            "instances": [{"name": name, "frame": frame, "deltas": deltas} for name, frame in FOOTFALLS.items()],
        }],
        "output": {"level": 2, "limit": True, "formats": ["obj", "csv", "png"], "name": "fox"},
    }
    text = json.dumps(scene, indent=2)
    with open(os.path.join(FOX, "fox.json"), "w") as f:
        f.write(text + "\n")


if __name__ == "__main__":
    main()
