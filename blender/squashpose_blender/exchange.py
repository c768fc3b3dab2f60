"""Export the shot as a squashpose scene, and import one.

Export writes, beside NAME.json: NAME.obj (the cage in Blender's vertex
order, Y-up), NAME_frames/NAME_%04d.obj (the evaluated cage of every frame,
when something deforms it), one sculpt OBJ per stored instance, and the
object transform as one linear key per frame. Import builds the object, its
animation (transform keys; per-frame cages through a Mesh Cache modifier
reading a PC2 file beside the scene), the layers and instances, then solves.
"""
import os
import struct

import bpy
import numpy as np

from . import axes, creases, instances, layer_defaults, sampling, scene_build
from .sp_module import sp


def export_scene(context, obj, path):
    shot = sampling.sample_shot(context, obj)
    scene, _ = scene_build.build_scene(obj, shot)
    rig = sp.Rig(scene, build_refiner=False)  # refuse before writing anything
    folder, stem = os.path.dirname(os.path.abspath(path)), os.path.splitext(os.path.basename(path))[0]
    os.makedirs(folder, exist_ok=True)
    scene.cage_path = f"{stem}.obj"
    sp.save_obj(scene.cage, os.path.join(folder, scene.cage_path))
    if scene.per_vertex_frame_count:
        pattern = f"{stem}_frames/{stem}_%04d.obj"
        os.makedirs(os.path.join(folder, f"{stem}_frames"), exist_ok=True)
        frame_cage = sp.parse_obj(scene.cage.to_obj_text(), scene.cage_path, scene.cage.scheme)
        cages = np.stack([scene.per_vertex_positions(f) for f in range(shot.first, shot.last + 1)])
        for i, frame in enumerate(range(shot.first, shot.last + 1)):
            frame_cage.positions = cages[i]
            sp.save_obj(frame_cage, os.path.join(folder, pattern % frame))
        scene.set_per_vertex(shot.first, cages, pattern)
    layers = scene.layers
    for layer in layers:
        out = []
        for inst in layer.instances:
            if inst.kind == sp.InstanceKind.DELTA:
                sculpt = np.asarray(rig.base_cage(inst.frame)) + inst.shape
                inst = sp.PoseInstance(inst.name, inst.frame, sp.InstanceKind.SCULPT, sculpt, inst.enabled)
            out.append(inst)
        layer.instances = out
    scene.layers = layers
    scene.output_name = stem
    sp.save_scene(scene, os.path.join(folder, f"{stem}.json"))
    return scene


def _write_pc2(path, frames, first, fps):
    """Point Cache 2: header, then float32 (frames, V, 3) in Blender axes."""
    with open(path + ".tmp", "wb") as f:
        f.write(struct.pack("<12siiffi", b"POINTCACHE2\0", 1, frames.shape[1], float(first), 1.0, frames.shape[0]))
        f.write(np.ascontiguousarray(frames, dtype=np.float32).tobytes())
    os.replace(path + ".tmp", path)


def _object_from_cage(context, cage, name):
    if cage.holes:
        raise ValueError(f"{name}: cage: faces {', '.join(map(str, cage.holes[:8]))} are holes; "
                         "a Blender mesh cannot carry holes (delete those faces instead)")
    mesh = bpy.data.meshes.new(name)
    counts = np.array(cage.face_vertex_counts, dtype=np.int32)
    mesh.vertices.add(cage.vertex_count)
    mesh.vertices.foreach_set("co", axes.points_to_blender(cage.positions).astype(np.float32).ravel())
    mesh.loops.add(len(cage.face_vertex_indices))
    mesh.loops.foreach_set("vertex_index", np.array(cage.face_vertex_indices, dtype=np.int32))
    mesh.polygons.add(len(counts))
    mesh.polygons.foreach_set("loop_start", np.concatenate([[0], np.cumsum(counts)[:-1]]).astype(np.int32))
    mesh.polygons.foreach_set("loop_total", counts)
    mesh.update(calc_edges=True)
    mesh.validate()
    creases.write(mesh, cage.creases, cage.corners)
    obj = bpy.data.objects.new(name, mesh)
    context.collection.objects.link(obj)
    return obj


def _key_transform(obj, keys):
    obj.rotation_mode = "QUATERNION"
    t = axes.points_to_blender(keys["translations"])
    q = axes.quaternion_to_blender(keys["quaternions"])
    s = axes.scale_to_blender(keys["scales"])
    obj.animation_data_create()
    action = obj.animation_data.action = bpy.data.actions.new(f"{obj.name}Action")
    for path, values in (("location", t), ("rotation_quaternion", q), ("scale", s)):
        for index in range(values.shape[1]):
            fc = action.fcurves.new(path, index=index)
            fc.keyframe_points.add(len(keys["frames"]))
            co = np.empty(2 * len(keys["frames"]), dtype=np.float32)
            co[0::2], co[1::2] = keys["frames"], values[:, index]
            fc.keyframe_points.foreach_set("co", co)
            for kp in fc.keyframe_points:
                kp.interpolation = "LINEAR"
            fc.update()


def _import_layer(obj, scene, rig, rig_index, layer):
    target = obj.squashpose.layers.add()
    layer_defaults.settings_from_library(obj, target, layer)
    deltas = {}
    if layer.enabled and rig_index < rig.layer_count:
        for i, scene_index in enumerate(rig.instance_scene_indices(rig_index)):
            deltas[scene_index] = np.asarray(rig.instance_cage_delta(rig_index, i))
    for k, inst in enumerate(layer.instances):
        added = target.instances.add()
        added.name, added.frame, added.enabled = inst.name, inst.frame, inst.enabled
        added.uid = obj.squashpose.next_uid
        obj.squashpose.next_uid += 1
        added.is_null = inst.kind == sp.InstanceKind.NULL
        if not added.is_null:
            delta = deltas.get(k)
            if delta is None:  # disabled: the rig did not compile it
                base = (scene.per_vertex_positions(inst.frame) if scene.per_vertex_frame_count
                        else scene.cage.positions)
                delta = inst.shape if inst.kind == sp.InstanceKind.DELTA else inst.shape - base
            instances.set_delta(obj, added, axes.points_to_blender(delta))


def import_scene(context, path):
    from . import solver
    scene = sp.load_scene(path)
    rig = sp.Rig(scene, build_refiner=False)
    name = scene.output_name or os.path.splitext(os.path.basename(path))[0]
    with solver.suspended():
        obj = _object_from_cage(context, scene.cage, name)
        keys = scene.transform_keys()
        if len(keys["frames"]):
            _key_transform(obj, keys)
        context.scene.frame_start, context.scene.frame_end = scene.frames
        context.scene.render.fps = max(1, round(scene.fps))
        context.scene.render.fps_base = context.scene.render.fps / scene.fps
        if scene.per_vertex_frame_count:
            first = scene.per_vertex_first_frame
            frames = np.stack([axes.points_to_blender(scene.per_vertex_positions(first + i))
                               for i in range(scene.per_vertex_frame_count)])
            pc2 = os.path.splitext(os.path.abspath(path))[0] + ".pc2"
            _write_pc2(pc2, frames, first, scene.fps)
            cache = obj.modifiers.new("Per-frame cage", "MESH_CACHE")
            cache.cache_format, cache.filepath = "PC2", pc2
            cache.frame_start, cache.frame_scale = float(first), 1.0
            cache.forward_axis, cache.up_axis = "POS_Y", "POS_Z"
        for name_, values in ((n, scene.channel(n)) for n in scene.channel_names):
            frames_, vals, _ = values
            obj[name_] = 0.0
            obj.animation_data_create()
            if obj.animation_data.action is None:
                obj.animation_data.action = bpy.data.actions.new(f"{obj.name}Action")
            fc = obj.animation_data.action.fcurves.new(f'["{name_}"]')
            for f, v in zip(frames_, vals):
                fc.keyframe_points.insert(f, v).interpolation = "LINEAR"
        sub = obj.modifiers.new("Subdivision", "SUBSURF")
        sub.levels = sub.render_levels = scene.output_level
        sub.use_limit_surface = scene.output_limit
        sub.quality = 6
        if scene.cage.scheme == sp.Scheme.BILINEAR:
            sub.subdivision_type = "SIMPLE"
        layers = scene.layers
        holds_all = rig.layer_count == len(layers)  # else the rig holds the enabled layers only
        enabled_before = 0
        for index, layer in enumerate(layers):
            _import_layer(obj, scene, rig, index if holds_all else enabled_before, layer)
            enabled_before += layer.enabled
        obj.squashpose.solved = True
    context.view_layer.objects.active = obj
    obj.select_set(True)
    return obj
