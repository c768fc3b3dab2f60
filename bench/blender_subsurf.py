"""Blender's time per frame for the work the Refiner does per frame, for the
ratio the refinement benchmark prints (docs/design.md §6): a quad-sphere cage
(K quads per cube side, K = 41 is the reference cage), N shape keys whose
values are keyed on every frame (the pose instances' blend), and a Subdivision
Surface modifier at level L on the limit surface, as Blender evaluates it at
every frame of a playback.

  blender -b --factory-startup --python bench/blender_subsurf.py -- K LEVEL KEYS FRAMES

Prints one line: SUBSURF ms_per_frame=... refined_vertices=..."""
import math
import random
import sys
import time

import bpy

argv = sys.argv[sys.argv.index("--") + 1:]
K, LEVEL, KEYS, FRAMES = (int(a) for a in argv[:4])
bpy.ops.wm.read_factory_settings(use_empty=True)


def quad_sphere(k):
    """The cube's k x k quads per side on the unit sphere, shared vertices once."""
    verts, faces, ids = [], [], {}

    def vertex(p):
        key = tuple(round(c, 9) for c in p)
        if key not in ids:
            ids[key] = len(verts)
            n = math.sqrt(sum(c * c for c in p))
            verts.append([c / n for c in p])
        return ids[key]

    for axis in range(3):
        b, c = (axis + 1) % 3, (axis + 2) % 3
        for side in (-1.0, 1.0):
            order = ((0, 0), (1, 0), (1, 1), (0, 1)) if side > 0 else ((0, 0), (0, 1), (1, 1), (1, 0))
            for i in range(k):
                for j in range(k):
                    quad = []
                    for di, dj in order:
                        p = [0.0, 0.0, 0.0]
                        p[axis] = side
                        p[b] = -1 + 2 * (i + di) / k
                        p[c] = -1 + 2 * (j + dj) / k
                        quad.append(vertex(p))
                    faces.append(quad)
    return verts, faces


verts, faces = quad_sphere(K)
mesh = bpy.data.meshes.new("cage")
mesh.from_pydata(verts, [], faces)
mesh.update()
ob = bpy.data.objects.new("cage", mesh)
bpy.context.scene.collection.objects.link(ob)
ob.shape_key_add(name="Basis")
random.seed(1)
for key in range(KEYS):
    shape = ob.shape_key_add(name="instance%d" % key)
    axis, amount = random.randrange(3), random.uniform(0.2, 0.5)
    for point, rest in zip(shape.data, verts):
        co = list(rest)
        co[axis] *= 1 + amount
        point.co = co
    for frame in range(1, FRAMES + 1):
        shape.value = 0.5 + 0.5 * math.sin(0.1 * frame * (key + 1))
        shape.keyframe_insert("value", frame=frame)

modifier = ob.modifiers.new("subdivision", "SUBSURF")
modifier.levels = modifier.render_levels = LEVEL
modifier.use_limit_surface = True
scene = bpy.context.scene
scene.frame_start, scene.frame_end = 1, FRAMES
graph = bpy.context.evaluated_depsgraph_get()
scene.frame_set(1)
start = time.perf_counter()
refined = 0
for frame in range(1, FRAMES + 1):
    scene.frame_set(frame)
    refined = len(ob.evaluated_get(graph).data.vertices)
elapsed = time.perf_counter() - start
print("SUBSURF ms_per_frame=%.3f refined_vertices=%d" % (1000.0 * elapsed / FRAMES, refined))
