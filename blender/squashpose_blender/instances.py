"""Pose instances the way corrective shapes are made in Blender: store the
evaluated cage at a frame as a separate mesh object (sculpt_objects.py keeps
it out of sight and out of renders), sculpt it with Blender's own tools, then
store sculpted minus original (object space), mirrored and masked as the
instance says (shape_edits.py), as the delta. A sculpt object is named
"<cage>.<instance>" and follows renames of either."""
import bpy
import numpy as np

from . import sampling, scene_build, sculpt_objects, shape_edits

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
        inst.sculpt_object = make_sculpt_object(context, obj, sculpt_name(obj, inst))
    return inst


def sculpt_name(obj, inst):
    return f"{obj.name}.{inst.name}"


def follow_name(obj, inst):
    sculpt = inst.sculpt_object
    if sculpt is not None and sculpt.name != sculpt_name(obj, inst):
        sculpt.name = sculpt.data.name = sculpt_name(obj, inst)


def follow_names(obj):
    for layer in obj.squashpose.layers:
        for inst in layer.instances:
            follow_name(obj, inst)


def find(obj, uid):
    for layer in obj.squashpose.layers:
        for inst in layer.instances:
            if inst.uid == uid:
                return layer, inst
    return None, None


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
    mesh.name = name
    sculpt = bpy.data.objects.new(name, mesh)
    sculpt.matrix_world = obj.matrix_world.copy()
    sculpt_objects.link(context, sculpt, obj)
    return sculpt


def store(obj, inst):
    """Delta = sculpted − original, object space, mirrored and masked, onto the cage mesh as a point attribute."""
    sculpt = inst.sculpt_object
    if sculpt is None or sculpt.type != "MESH":
        raise ValueError(f"instance {inst.name}: it has no sculpt object to store")
    if sculpt.mode == "EDIT":
        sculpt.update_from_editmode()  # edit mode keeps its changes off the mesh until then
    original = sculpt.data.attributes.get(ORIGINAL)
    if original is None or len(sculpt.data.vertices) != len(obj.data.vertices):
        raise ValueError(f"instance {inst.name}: {sculpt.name} is not the cage's topology any more "
                         f"({len(sculpt.data.vertices)} vertices, the cage {len(obj.data.vertices)})")
    base = np.empty(len(sculpt.data.vertices) * 3, dtype=np.float32)
    original.data.foreach_get("vector", base)
    delta = _positions(sculpt.data).astype(np.float64) - base.reshape(-1, 3)
    set_delta(obj, inst, shape_edits.shaped(obj, inst, delta))


def restore_delta(obj, inst):
    """After a change of the mask or the mirror: the stored delta again from the sculpt object."""
    if inst.stored and inst.sculpt_object is not None:
        try:
            store(obj, inst)
        except ValueError as e:
            obj.squashpose.last_error = str(e)


def set_delta(obj, inst, delta):
    _vector_attribute(obj.data, scene_build.delta_attribute(inst), delta)
    obj.data.update_tag()  # foreach_set alone does not tell the depsgraph
    inst.stored = True


def unstore(obj, inst):
    attr = obj.data.attributes.get(scene_build.delta_attribute(inst))
    if attr is not None:
        obj.data.attributes.remove(attr)
    inst.stored = False


def delete(obj, layer, index):
    inst = layer.instances[index]
    unstore(obj, inst)
    if obj.squashpose.editing_uid == inst.uid:
        sculpt_objects.end_editing(bpy.context, obj)
    sculpt = inst.sculpt_object
    if sculpt is not None:
        mesh = sculpt.data
        bpy.data.objects.remove(sculpt)
        if mesh.users == 0:
            bpy.data.meshes.remove(mesh)
    layer.instances.remove(index)
    layer.active_instance = min(layer.active_instance, len(layer.instances) - 1)
