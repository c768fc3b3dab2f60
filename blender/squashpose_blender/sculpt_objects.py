"""Where sculpt objects live: one collection, "SquashPose sculpts", never
rendered (the collection and every object in it have render visibility off)
and excluded from the view layer except while one sculpt is being edited; then
that one alone is shown. A sculpt object names its cage (Object.squashpose.sculpt_of)."""
import bpy

COLLECTION = "SquashPose sculpts"


def collection(scene):
    coll = bpy.data.collections.get(COLLECTION)
    if coll is None:
        coll = bpy.data.collections.new(COLLECTION)
    if coll.name not in scene.collection.children:
        scene.collection.children.link(coll)
    coll.hide_render = True
    return coll


def _layer_collection(view_layer, coll):
    todo = [view_layer.layer_collection]
    while todo:
        lc = todo.pop()
        if lc.collection == coll:
            return lc
        todo += list(lc.children)
    return None


def link(context, sculpt, cage):
    coll = collection(context.scene)
    coll.objects.link(sculpt)
    sculpt.hide_render = True
    sculpt.squashpose.sculpt_of = cage


def show_only(context, sculpt):
    """Shows `sculpt` (None: none) and hides every other sculpt object."""
    coll = collection(context.scene)
    for o in coll.objects:
        o.hide_render = True
        o.hide_viewport = o is not sculpt
    lc = _layer_collection(context.view_layer, coll)
    if lc is not None:
        lc.exclude = sculpt is None


def begin_editing(context, cage, inst):
    """The instance's sculpt shown, active and selected, at the instance's frame."""
    sculpt = inst.sculpt_object
    show_only(context, sculpt)
    cage.squashpose.editing_uid = inst.uid
    if context.scene.frame_current != inst.frame:
        context.scene.frame_set(inst.frame)
    for o in context.view_layer.objects.selected:
        o.select_set(False)
    context.view_layer.objects.active = sculpt
    sculpt.select_set(True)


def end_editing(context, cage):
    if context.mode != "OBJECT":
        bpy.ops.object.mode_set(mode="OBJECT")
    show_only(context, None)
    cage.squashpose.editing_uid = 0
    if cage.name in context.view_layer.objects:
        context.view_layer.objects.active = cage
        cage.select_set(True)


def owner(obj):
    """The cage a sculpt object belongs to, or the object itself."""
    if obj is None:
        return None
    return obj.squashpose.sculpt_of or obj
