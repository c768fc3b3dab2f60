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
    cages: np.ndarray = None          # (F, V, 3) object space, or None when not deformed
    bone_heads: dict = field(default_factory=dict)  # (armature name, bone) -> (F, 3) world
    channels: dict = field(default_factory=dict)    # custom property -> (F,)
    seconds: float = 0.0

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
    shot = BlenderShot(fps_of(scene), first, last, np.empty((n, 4, 4)))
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
