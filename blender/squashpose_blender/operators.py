"""The add-on's operators. Each edit re-solves at its end (the artist presses
nothing more); a refused solve is reported in the library's words and changes
nothing that plays."""
import bpy
from bpy.props import BoolProperty, IntProperty, StringProperty
from bpy_extras.io_utils import ExportHelper, ImportHelper

from . import instances, sculpt_objects, solver


def _cage(context):
    """The active mesh, or the cage of the active sculpt object."""
    obj = sculpt_objects.owner(context.active_object)
    return obj if obj is not None and obj.type == "MESH" else None


def _layer(obj):
    s = obj.squashpose
    return s.layers[s.active_layer] if 0 <= s.active_layer < len(s.layers) else None


def _finish(op, context, obj, resample=False):
    error = solver.solve(context, obj, resample=resample)
    if error:
        op.report({"ERROR"}, error)
        return {"CANCELLED"}
    return {"FINISHED"}


class CageOperator:
    bl_options = {"REGISTER", "UNDO"}

    @classmethod
    def poll(cls, context):
        return _cage(context) is not None


class SQUASHPOSE_OT_layer_add(CageOperator, bpy.types.Operator):
    """Add a pose-space layer with the library's defaults for a new layer"""
    bl_idname = "squashpose.layer_add"
    bl_label = "Add layer"

    def execute(self, context):
        from . import layer_defaults
        obj = _cage(context)
        with solver.suspended():
            layer = obj.squashpose.layers.add()
            layer_defaults.apply(obj, layer, f"layer{len(obj.squashpose.layers)}")
            obj.squashpose.active_layer = len(obj.squashpose.layers) - 1
        return {"FINISHED"}


class SQUASHPOSE_OT_layer_remove(CageOperator, bpy.types.Operator):
    """Remove the active layer and its instances"""
    bl_idname = "squashpose.layer_remove"
    bl_label = "Remove layer"

    def execute(self, context):
        obj = _cage(context)
        layer = _layer(obj)
        if layer is None:
            return {"CANCELLED"}
        with solver.suspended():
            while len(layer.instances):
                instances.delete(obj, layer, len(layer.instances) - 1)
            obj.squashpose.layers.remove(obj.squashpose.active_layer)
            obj.squashpose.active_layer = max(0, obj.squashpose.active_layer - 1)
        return _finish(self, context, obj) if obj.squashpose.solved else {"FINISHED"}


class SQUASHPOSE_OT_feature_add(CageOperator, bpy.types.Operator):
    """Add a pose feature to the active layer"""
    bl_idname = "squashpose.feature_add"
    bl_label = "Add feature"

    def execute(self, context):
        layer = _layer(_cage(context))
        if layer is None:
            return {"CANCELLED"}
        layer.features.add()
        return {"FINISHED"}


class SQUASHPOSE_OT_feature_remove(CageOperator, bpy.types.Operator):
    """Remove the active feature"""
    bl_idname = "squashpose.feature_remove"
    bl_label = "Remove feature"

    def execute(self, context):
        layer = _layer(_cage(context))
        if layer is None or not len(layer.features):
            return {"CANCELLED"}
        layer.features.remove(layer.active_feature)
        layer.active_feature = max(0, layer.active_feature - 1)
        return {"FINISHED"}


def _refused(op, context, obj, layer, inst):
    """A solve refused the instance just added or first stored: it leaves the list again."""
    message = obj.squashpose.last_error
    name = inst.name
    if sculpt_objects.owner(context.active_object) is obj and context.active_object is not obj:
        sculpt_objects.end_editing(context, obj)
    with solver.suspended():
        instances.delete(obj, layer, list(layer.instances).index(inst))
    obj.squashpose.last_error = f"{message} ({name} was removed)"
    op.report({"ERROR"}, obj.squashpose.last_error)
    return {"CANCELLED"}


def _add_instance(op, context, null, name, frame):
    obj = _cage(context)
    layer = _layer(obj)
    if layer is None:
        op.report({"ERROR"}, "add a layer first")
        return {"CANCELLED"}
    if frame >= 0 and frame != context.scene.frame_current:
        context.scene.frame_set(frame)
    name = name or f"{'null' if null else 'pose'}-{context.scene.frame_current}"
    try:
        with solver.suspended():
            inst = instances.add_instance(context, obj, layer, name, null)
    except ValueError as e:
        op.report({"ERROR"}, str(e))
        return {"CANCELLED"}
    if not null:
        sculpt_objects.begin_editing(context, obj, inst)
        return {"FINISHED"}
    if solver.solve(context, obj, resample=False):
        return _refused(op, context, obj, layer, inst)
    return {"FINISHED"}


class SQUASHPOSE_OT_instance_add(CageOperator, bpy.types.Operator):
    """Add a pose instance at this frame: the evaluated cage as a mesh to sculpt, shown for editing"""
    bl_idname = "squashpose.instance_add"
    bl_label = "Add instance at this frame"
    null: BoolProperty(name="Null", description="A null instance: no sculpt, pins the deformation to zero")
    name: StringProperty(name="Name")
    frame: IntProperty(name="Frame", description="The instance's frame (-1: the current frame)", default=-1)

    def execute(self, context):
        return _add_instance(self, context, self.null, self.name, self.frame)


class SQUASHPOSE_OT_instance_edit(CageOperator, bpy.types.Operator):
    """Show the active instance's sculpt object (and only it), at its frame, to edit it"""
    bl_idname = "squashpose.instance_edit"
    bl_label = "Edit sculpt"

    def execute(self, context):
        obj = _cage(context)
        layer = _layer(obj)
        if layer is None or not (0 <= layer.active_instance < len(layer.instances)):
            return {"CANCELLED"}
        inst = layer.instances[layer.active_instance]
        if inst.sculpt_object is None:
            self.report({"ERROR"}, f"instance {inst.name}: it has no sculpt object")
            return {"CANCELLED"}
        sculpt_objects.begin_editing(context, obj, inst)
        return {"FINISHED"}


class SQUASHPOSE_OT_instance_store(CageOperator, bpy.types.Operator):
    """Store the sculpt: its difference from the original cage at the instance's frame becomes the delta"""
    bl_idname = "squashpose.instance_store"
    bl_label = "Store"

    def execute(self, context):
        obj = _cage(context)
        layer = _layer(obj)
        if layer is None or not (0 <= layer.active_instance < len(layer.instances)):
            return {"CANCELLED"}
        inst = layer.instances[layer.active_instance]
        if context.mode != "OBJECT":
            bpy.ops.object.mode_set(mode="OBJECT")  # sculpt and edit modes keep changes off the mesh
        first_store = not inst.stored
        try:
            with solver.suspended():
                instances.store(obj, inst)
        except ValueError as e:
            self.report({"ERROR"}, str(e))
            return {"CANCELLED"}
        if solver.solve(context, obj, resample=False):
            if first_store:
                return _refused(self, context, obj, layer, inst)
            self.report({"ERROR"}, obj.squashpose.last_error)
            return {"CANCELLED"}
        sculpt_objects.end_editing(context, obj)
        return {"FINISHED"}


class SQUASHPOSE_OT_instance_delete(CageOperator, bpy.types.Operator):
    """Delete the active instance, its delta and its sculpt object"""
    bl_idname = "squashpose.instance_delete"
    bl_label = "Delete instance"

    def execute(self, context):
        obj = _cage(context)
        layer = _layer(obj)
        if layer is None or not (0 <= layer.active_instance < len(layer.instances)):
            return {"CANCELLED"}
        with solver.suspended():
            instances.delete(obj, layer, layer.active_instance)
        return _finish(self, context, obj) if obj.squashpose.solved else {"FINISHED"}


class SQUASHPOSE_OT_instance_goto(CageOperator, bpy.types.Operator):
    """Go to the active instance's frame"""
    bl_idname = "squashpose.instance_goto"
    bl_label = "Go to frame"

    def execute(self, context):
        layer = _layer(_cage(context))
        if layer is None or not (0 <= layer.active_instance < len(layer.instances)):
            return {"CANCELLED"}
        context.scene.frame_set(layer.instances[layer.active_instance].frame)
        return {"FINISHED"}


class SQUASHPOSE_OT_null_at(CageOperator, bpy.types.Operator):
    """Add a null instance at a frame the solve flagged (the effect must not act there)"""
    bl_idname = "squashpose.null_at"
    bl_label = "Add null here"
    frame: IntProperty(name="Frame")
    layer: IntProperty(name="Layer", default=-1, description="Layer index (-1: the active layer)")

    def execute(self, context):
        obj = _cage(context)
        if 0 <= self.layer < len(obj.squashpose.layers):
            obj.squashpose.active_layer = self.layer
        return _add_instance(self, context, True, f"null-{self.frame}", self.frame)


class SQUASHPOSE_OT_solve(CageOperator, bpy.types.Operator):
    """Sample the animation over the frame range, solve every layer and key the weights"""
    bl_idname = "squashpose.solve"
    bl_label = "Solve"

    def execute(self, context):
        return _finish(self, context, _cage(context), resample=True)


class SQUASHPOSE_OT_export(CageOperator, ExportHelper, bpy.types.Operator):
    """Export the shot as a squashpose scene (JSON, cage OBJ, per-frame cages or keys, sculpts)"""
    bl_idname = "squashpose.export_scene"
    bl_label = "Export squashpose scene"
    filename_ext = ".json"
    filter_glob: StringProperty(default="*.json", options={"HIDDEN"})

    def execute(self, context):
        from . import exchange
        try:
            exchange.export_scene(context, _cage(context), self.filepath)
        except ValueError as e:
            self.report({"ERROR"}, str(e))
            return {"CANCELLED"}
        return {"FINISHED"}


class SQUASHPOSE_OT_import(ImportHelper, bpy.types.Operator):
    """Import a squashpose scene: the cage, its animation, layers and instances"""
    bl_idname = "squashpose.import_scene"
    bl_label = "Import squashpose scene"
    bl_options = {"REGISTER", "UNDO"}
    filename_ext = ".json"
    filter_glob: StringProperty(default="*.json", options={"HIDDEN"})

    def execute(self, context):
        from . import exchange
        try:
            obj = exchange.import_scene(context, self.filepath)
        except ValueError as e:
            self.report({"ERROR"}, str(e))
            return {"CANCELLED"}
        return _finish(self, context, obj, resample=True)


CLASSES = (SQUASHPOSE_OT_layer_add, SQUASHPOSE_OT_layer_remove, SQUASHPOSE_OT_feature_add,
           SQUASHPOSE_OT_feature_remove, SQUASHPOSE_OT_instance_add, SQUASHPOSE_OT_instance_edit,
           SQUASHPOSE_OT_instance_store, SQUASHPOSE_OT_instance_delete, SQUASHPOSE_OT_instance_goto,
           SQUASHPOSE_OT_null_at, SQUASHPOSE_OT_solve,
           SQUASHPOSE_OT_export, SQUASHPOSE_OT_import)


def menu_export(self, context):
    self.layout.operator(SQUASHPOSE_OT_export.bl_idname, text="squashpose scene (.json)")


def menu_import(self, context):
    self.layout.operator(SQUASHPOSE_OT_import.bl_idname, text="squashpose scene (.json)")


def register():
    for cls in CLASSES:
        bpy.utils.register_class(cls)
    bpy.types.TOPBAR_MT_file_export.append(menu_export)
    bpy.types.TOPBAR_MT_file_import.append(menu_import)


def unregister():
    bpy.types.TOPBAR_MT_file_import.remove(menu_import)
    bpy.types.TOPBAR_MT_file_export.remove(menu_export)
    for cls in reversed(CLASSES):
        bpy.utils.unregister_class(cls)
