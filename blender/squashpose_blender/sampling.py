"""Samples Blender's own evaluated animation over the scene's frame range —
whatever made it (keys, constraints, an armature, drivers): the object's world
matrix, the evaluated cage (after every deformer, before the squashpose
modifier and the subdivision), bone heads and custom-property channels."""
import contextlib
from dataclasses import dataclass, field

import numpy as np

MODIFIER_NAME = "SquashPose"
SUBDIVISION_TYPES = {"SUBSURF", "MULTIRES"}


def result_modifier(obj):
    mod = obj.modifiers.get(MODIFIER_NAME)
    return mod if mod is not None and mod.type == "NODES" else None


def first_subdivision_index(obj):
    for i, mod in enumerate(obj.modifiers):
        if mod.type in SUBDIVISION_TYPES:
            return i
    return len(obj.modifiers)


def cut_index(obj):
    """Modifiers from this index on are not part of the cage: ours and what follows it, or the subdivision on."""
    mod = result_modifier(obj)
    return list(obj.modifiers).index(mod) if mod is not None else first_subdivision_index(obj)


def is_deformed(obj):
    """True when something before the cut moves vertices relative to the object (then per-frame cages)."""
    before = list(obj.modifiers)[:cut_index(obj)]
    return any(m.show_viewport for m in before) or obj.data.shape_keys is not None


@contextlib.contextmanager
def cage_only(obj):
    """Evaluates the object without the squashpose modifier and whatever follows it."""
    mods = list(obj.modifiers)[cut_index(obj):]
    saved = [m.show_viewport for m in mods]
    try:
        for m in mods:
            m.show_viewport = False
        yield
    finally:
        for m, shown in zip(mods, saved):
            m.show_viewport = shown


def evaluated_cage(obj, depsgraph):
    """Object-space positions of the evaluated cage, (V, 3) float64."""
    evaluated = obj.evaluated_get(depsgraph)
    mesh = evaluated.to_mesh()
    try:
        if len(mesh.vertices) != len(obj.data.vertices):
            raise ValueError(f"{obj.name}: the modifiers before the subdivision change the vertex count "
                             f"({len(obj.data.vertices)} -> {len(mesh.vertices)}); a pose-space cage needs "
                             "the same vertices at every frame")
        co = np.empty(len(mesh.vertices) * 3, dtype=np.float32)
        mesh.vertices.foreach_get("co", co)
    finally:
        evaluated.to_mesh_clear()
    return co.reshape(-1, 3).astype(np.float64)


@dataclass
class BlenderShot:
    fps: float
    first: int
    last: int
    world: np.ndarray                 # (F, 4, 4), Blender axes
    parent_world: np.ndarray = None   # (F, 4, 4) the parent's world matrix, or None without a parent
    cages: np.ndarray = None          # (F, V, 3) object space, or None when not deformed
    bone_heads: dict = field(default_factory=dict)  # (armature name, bone) -> (F, 3) world
    channels: dict = field(default_factory=dict)    # custom property -> (F,)
    seconds: float = 0.0
    fingerprint: bytes = b""          # animation_fingerprint() when sampled

    @property
    def frame_count(self):
        return self.last - self.first + 1


def frame_range(scene):
    return scene.frame_start, scene.frame_end


def fps_of(scene):
    return scene.render.fps / scene.render.fps_base


def wanted_bones(obj):
    bones = set()
    for layer in obj.squashpose.layers:
        if layer.enabled and layer.tracker == "BONE":
            if layer.armature is None or layer.armature.type != "ARMATURE":
                raise ValueError(f"layer {layer.name}: tracker: choose the armature whose bone it follows")
            if layer.bone not in layer.armature.pose.bones:
                raise ValueError(f"layer {layer.name}: tracker: armature {layer.armature.name} has no bone "
                                 f"\"{layer.bone}\"")
            bones.add((layer.armature.name, layer.bone))
    return bones


def wanted_channels(obj):
    names = set()
    for layer in obj.squashpose.layers:
        for feature in layer.features:
            if layer.enabled and feature.kind == "CHANNEL":
                if feature.channel not in obj.keys():
                    raise ValueError(f"layer {layer.name}: channel \"{feature.channel}\" is not a custom "
                                     f"property of {obj.name}")
                names.add(feature.channel)
    return names


def sample_shot(context, obj, deformed=None):
    """Every frame of the scene's range, restoring the current frame afterwards."""
    import time
    import bpy
    start = time.perf_counter()
    scene = context.scene
    first, last = frame_range(scene)
    if last < first:
        raise ValueError(f"scene {scene.name}: frame range {first}..{last} is empty")
    deformed = is_deformed(obj) if deformed is None else deformed
    bones, channels = wanted_bones(obj), wanted_channels(obj)
    if bones:
        deformed = True  # a bone-head tracker is exported with per-frame cages (see scene_build)
    n = last - first + 1
    shot = BlenderShot(fps_of(scene), first, last, np.empty((n, 4, 4)), fingerprint=animation_fingerprint(obj))
    if obj.parent is not None:
        shot.parent_world = np.empty((n, 4, 4))
    if deformed:
        shot.cages = np.empty((n, len(obj.data.vertices), 3))
    for key in bones:
        shot.bone_heads[key] = np.empty((n, 3))
    for name in channels:
        shot.channels[name] = np.empty(n)
    current = scene.frame_current, scene.frame_subframe
    try:
        with cage_only(obj):
            for i, frame in enumerate(range(first, last + 1)):
                scene.frame_set(frame)
                depsgraph = context.evaluated_depsgraph_get()
                evaluated = obj.evaluated_get(depsgraph)
                shot.world[i] = np.array(evaluated.matrix_world)
                if shot.parent_world is not None:
                    shot.parent_world[i] = np.array(obj.parent.evaluated_get(depsgraph).matrix_world)
                if deformed:
                    shot.cages[i] = evaluated_cage(obj, depsgraph)
                for (armature, bone) in bones:
                    arm = bpy.data.objects[armature].evaluated_get(depsgraph)
                    shot.bone_heads[(armature, bone)][i] = np.array(arm.matrix_world @ arm.pose.bones[bone].head)
                for name in channels:
                    shot.channels[name][i] = float(evaluated[name])
    finally:
        scene.frame_set(current[0], subframe=current[1])
    shot.seconds = time.perf_counter() - start
    return shot


OWN_PATH_PREFIXES = ('modifiers["SquashPose"]', '["squashpose: ')


def animation_sources(obj):
    """The objects whose animation moves the cage: itself, its parents, the armatures and
    other objects its modifiers and the layers' bone trackers use, their parents."""
    found, todo = [], [obj]
    while todo:
        o = todo.pop()
        if o is None or o in found:
            continue
        found.append(o)
        todo.append(o.parent)
        todo += [getattr(m, "object", None) for m in getattr(o, "modifiers", ())]
        todo += [getattr(c, "target", None) for c in getattr(o, "constraints", ())]
        if o is obj:
            todo += [l.armature for l in obj.squashpose.layers if l.tracker == "BONE"]
    return found


def animation_fingerprint(obj):
    """Bytes that change when the keys (or, for an object without animation, the transform) of
    anything that moves the cage change; the add-on's own weight curves are left out."""
    import hashlib
    digest = hashlib.sha1()
    for o in animation_sources(obj):
        digest.update(o.name.encode())
        action = o.animation_data.action if o.animation_data is not None else None
        if action is None:
            digest.update(np.array(o.matrix_basis, dtype=np.float64).tobytes())
            continue
        for fc in action.fcurves:
            if fc.data_path.startswith(OWN_PATH_PREFIXES):
                continue
            points = fc.keyframe_points
            values = np.empty(6 * len(points), dtype=np.float32)
            for name, part in (("co", 0), ("handle_left", 1), ("handle_right", 2)):
                flat = np.empty(2 * len(points), dtype=np.float32)
                points.foreach_get(name, flat)
                values[2 * part * len(points):2 * (part + 1) * len(points)] = flat
            digest.update(f"{fc.data_path}[{fc.array_index}]{fc.mute}{fc.extrapolation}".encode())
            digest.update(values.tobytes())
            digest.update("".join(k.interpolation for k in points).encode())
    return digest.digest()
