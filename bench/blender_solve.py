"""Measures the Blender add-on on the reference workload (docs/design.md §6): a
10,088-vertex quad-sphere cage, 8 instances, 240 frames, Subdivision level 3.

  blender -b --factory-startup --python bench/blender_solve.py -- BUILD_DIR [PLAYBACK_FRAMES]

Reports the solve's parts (sampling Blender's animation, building the scene,
the C++ core: compile + α for every frame, writing the keys) as ratios to the
sampling, and the playback frame time with the result against the same object
without it, and against the same object deformed every frame by something
else (so that Blender evaluates its subdivision again at every frame, as it
must for the result or for any rig). Times vary with the machine; the ratios
are the result."""
import os
import sys
import time

import bmesh
import bpy
import numpy as np

argv = sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else []
build = os.path.abspath(argv[0] if argv else "build")
playback_frames = int(argv[1]) if len(argv) > 1 else 24
here = os.path.dirname(os.path.abspath(__file__))
sys.path[:0] = [os.path.join(build, "python"), os.path.join(here, "..", "blender")]
import squashpose_blender  # noqa: E402
from squashpose_blender import instances, solver  # noqa: E402

squashpose_blender.register()
bpy.ops.wm.read_factory_settings(use_empty=True)
scene = bpy.context.scene
scene.frame_start, scene.frame_end = 1, 240

bm = bmesh.new()
bmesh.ops.create_cube(bm, size=2.0)
bmesh.ops.subdivide_edges(bm, edges=bm.edges[:], cuts=40, use_grid_fill=True)
for v in bm.verts:
    v.co = v.co.normalized()
mesh = bpy.data.meshes.new("Sphere")
bm.to_mesh(mesh)
bm.free()
obj = bpy.data.objects.new("Sphere", mesh)
scene.collection.objects.link(obj)
bpy.context.view_layer.objects.active = obj
for frame in range(1, 241, 20):
    obj.location = (0.02 * frame, 0, 1.0 + 2.0 * abs(np.sin(frame / 40.0)))
    obj.keyframe_insert("location", frame=frame)
sub = obj.modifiers.new("Subdivision", "SUBSURF")
sub.levels = sub.render_levels = 3
bpy.ops.squashpose.layer_add()
layer = obj.squashpose.layers[0]
co = np.array([v.co for v in mesh.vertices])
with solver.suspended():
    for k in range(8):
        scene.frame_set(1 + 30 * k)
        inst = instances.add_instance(bpy.context, obj, layer, f"pose{k}", null=True)
        inst.is_null = False
        instances.set_delta(obj, inst, co * (0.05 * (k + 1)) * [1, 1, -1])
print(f"cage: {len(mesh.vertices)} vertices, {len(mesh.polygons)} faces; 8 instances; 240 frames")

assert bpy.ops.squashpose.solve() == {"FINISHED"}, obj.squashpose.last_error
t = dict(solver.timings)
print("solve parts (s):", {k: round(v, 4) for k, v in t.items()})
print(f"  core (compile + alpha at every frame) / sampling = {t['core'] / t['sample']:.4f}")
print(f"  writing the keys / sampling = {t['write'] / t['sample']:.4f}")
print(f"  building the scene / sampling = {t['build'] / t['sample']:.4f}")


def playback(frames):
    start = time.perf_counter()
    for f in range(1, frames + 1):
        scene.frame_set(f)
        dg = bpy.context.evaluated_depsgraph_get()
        ev = obj.evaluated_get(dg)
        m = ev.to_mesh()
        ev.to_mesh_clear()
    return (time.perf_counter() - start) / frames


def plain_copy(name):
    """The same object without the result: no SquashPose modifier, no delta attributes."""
    plain_mesh = mesh.copy()
    for attr in [a.name for a in plain_mesh.attributes if a.name.startswith("squashpose_")]:
        plain_mesh.attributes.remove(plain_mesh.attributes[attr])
    plain = bpy.data.objects.new(name, plain_mesh)
    scene.collection.objects.link(plain)
    plain.animation_data_create()
    plain.animation_data.action = result_obj.animation_data.action
    return plain


def key_no_op_deformer(plain):
    """A Geometry Nodes modifier that changes nothing but has a keyed input, so
    Blender evaluates the object's geometry again at every frame, as for any
    deformed cage (an armature, a lattice, keyed shape keys)."""
    tree = bpy.data.node_groups.new("No-op", "GeometryNodeTree")
    if hasattr(tree, "interface"):  # Blender 4.0 and later
        tree.interface.new_socket("Geometry", in_out="INPUT", socket_type="NodeSocketGeometry")
        tree.interface.new_socket("Geometry", in_out="OUTPUT", socket_type="NodeSocketGeometry")
        identifier = tree.interface.new_socket("Keyed", in_out="INPUT", socket_type="NodeSocketFloat").identifier
    else:
        tree.inputs.new("NodeSocketGeometry", "Geometry")
        tree.outputs.new("NodeSocketGeometry", "Geometry")
        identifier = tree.inputs.new("NodeSocketFloat", "Keyed").identifier
    tree.links.new(tree.nodes.new("NodeGroupInput").outputs[0], tree.nodes.new("NodeGroupOutput").inputs[0])
    mod = plain.modifiers.new("No-op", "NODES")
    mod.node_group = tree
    for f in (1, 240):
        mod[identifier] = float(f)
        plain.keyframe_insert(f'modifiers["No-op"]["{identifier}"]', frame=f)


def show_only(shown):
    for o in (result_obj, still, deformed):
        o.hide_viewport = o is not shown


result_obj = obj
still = plain_copy("Plain")  # only its transform is animated: its subdivision is evaluated once
deformed = plain_copy("Deformed")
key_no_op_deformer(deformed)
for o in (still, deformed):
    o.modifiers.new("Subdivision", "SUBSURF").levels = 3
times = {"without": 0.0, "deformed": 0.0, "with": 0.0}
# Each played twice, in one order then the other, so that a drift of the
# machine's load weighs on all three alike.
runs = (("without", still), ("deformed", deformed), ("with", result_obj))
for name, o in runs + tuple(reversed(runs)):
    show_only(o)
    obj = o
    playback(2)  # the first evaluation builds the subdivision's topology
    times[name] += playback(playback_frames) / 2
print(f"playback at level 3 (ms/frame): {times['with'] * 1e3:.1f} with the result, "
      f"{times['without'] * 1e3:.1f} without it, {times['deformed'] * 1e3:.1f} without it but deformed every frame")
print(f"  with / without = {times['with'] / times['without']:.3f} (the subdivision is evaluated again at every "
      "frame only when something deforms the cage)")
print(f"  with / deformed every frame = {times['with'] / times['deformed']:.3f} (what the result itself costs)")
sys.stdout.flush()
os._exit(0)
