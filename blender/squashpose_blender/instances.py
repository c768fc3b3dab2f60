"""Pose instances the way corrective shapes are made in Blender: store the
evaluated cage at a frame as a separate mesh object, sculpt it with Blender's
own tools, then store sculpted minus original (object space) as the delta."""
import bpy
import numpy as np

from . import sampling, scene_build

ORIGINAL = "squashpose_original"


def _positions(mesh):
    co = np.empty(len(mesh.vertices) * 3, dtype=np.float32)
    mesh.vertices.foreach_get("co", co)
    return co.reshape(-1, 3)


def _vector_attribute(mesh, name, values):
    attr = mesh.attributes.get(name)
    if attr is not None and (attr.data_type != "FLOAT_VECTOR" or attr.domain != "POINT"):
        mesh.attributes.remove(attr)
        attr = None
    if attr is None:
        attr = mesh.attributes.new(name, "FLOAT_VECTOR", "POINT")
    attr.data.foreach_set("vector", np.ascontiguousarray(values, dtype=np.float32).ravel())


def add_instance(context, obj, layer, name, null=False):
    """A new instance at the current frame; unless null, with a sculpt object holding the evaluated cage."""
    settings = obj.squashpose
    inst = layer.instances.add()
    inst.name, inst.frame, inst.is_null = name, context.scene.frame_current, null
    inst.uid = settings.next_uid
    settings.next_uid += 1
    layer.active_instance = len(layer.instances) - 1
    if not null:
        inst.sculpt_object = make_sculpt_object(context, obj, f"{obj.name}.{name}")
    return inst


def make_sculpt_object(context, obj, name):
    with sampling.cage_only(obj):
        depsgraph = context.evaluated_depsgraph_get()
        evaluated = obj.evaluated_get(depsgraph)
        mesh = bpy.data.meshes.new_from_object(evaluated)
        original = sampling.evaluated_cage(obj, depsgraph)
    for attr in [a.name for a in mesh.attributes if a.name.startswith("squashpose_")]:
        mesh.attributes.remove(mesh.attributes[attr])
    if len(mesh.vertices) != len(original):
        raise ValueError(f"{obj.name}: the evaluated cage has {len(mesh.vertices)} vertices, "
                         f"the mesh {len(original)}")
    _vector_attribute(mesh, ORIGINAL, original)
    sculpt = bpy.data.objects.new(name, mesh)
    sculpt.matrix_world = obj.matrix_world.copy()
    for collection in obj.users_collection:
        collection.objects.link(sculpt)
    return sculpt


def store(obj, inst):
    """Delta = sculpted − original, object space, onto the cage mesh as a point attribute."""
    sculpt = inst.sculpt_object
    if sculpt is None or sculpt.type != "MESH":
        raise ValueError(f"instance {inst.name}: it has no sculpt object to store")
    original = sculpt.data.attributes.get(ORIGINAL)
    if original is None or len(sculpt.data.vertices) != len(obj.data.vertices):
        raise ValueError(f"instance {inst.name}: {sculpt.name} is not the cage's topology any more "
                         f"({len(sculpt.data.vertices)} vertices, the cage {len(obj.data.vertices)})")
    base = np.empty(len(sculpt.data.vertices) * 3, dtype=np.float32)
    original.data.foreach_get("vector", base)
    set_delta(obj, inst, _positions(sculpt.data).astype(np.float64) - base.reshape(-1, 3))


def set_delta(obj, inst, delta):
    _vector_attribute(obj.data, scene_build.delta_attribute(inst), delta)
    inst.stored = True


def delete(obj, layer, index):
    inst = layer.instances[index]
    attr = obj.data.attributes.get(scene_build.delta_attribute(inst))
    if attr is not None:
        obj.data.attributes.remove(attr)
    sculpt = inst.sculpt_object
    if sculpt is not None:
        mesh = sculpt.data
        bpy.data.objects.remove(sculpt)
        if mesh.users == 0:
            bpy.data.meshes.remove(mesh)
    layer.instances.remove(index)
    layer.active_instance = min(layer.active_instance, len(layer.instances) - 1)
