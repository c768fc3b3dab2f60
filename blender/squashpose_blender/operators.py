"""The add-on's operators. Each edit re-solves at its end (the artist presses
nothing more); a refused solve is reported in the library's words and changes
nothing that plays."""
import bpy
from bpy.props import BoolProperty, StringProperty
from bpy_extras.io_utils import ExportHelper, ImportHelper

from . import instances, solver


def _cage(context):
    obj = context.active_object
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
    """Add a pose-space layer (object origin, position Z, speed)"""
    bl_idname = "squashpose.layer_add"
    bl_label = "Add layer"

    def execute(self, context):
        obj = _cage(context)
        with solver.suspended():
            layer = obj.squashpose.layers.add()
            layer.name = f"layer{len(obj.squashpose.layers)}"
            position = layer.features.add()
            position.kind, position.use_x, position.use_y = "POSITION", False, False
            layer.features.add().kind = "SPEED"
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


class SQUASHPOSE_OT_instance_add(CageOperator, bpy.types.Operator):
    """Add a pose instance at this frame: stores the evaluated cage as a mesh to sculpt"""
    bl_idname = "squashpose.instance_add"
    bl_label = "Add instance at this frame"
    null: BoolProperty(name="Null", description="A null instance: no sculpt, pins the deformation to zero")
    name: StringProperty(name="Name")

    def execute(self, context):
        obj = _cage(context)
        layer = _layer(obj)
        if layer is None:
            self.report({"ERROR"}, "add a layer first")
            return {"CANCELLED"}
        name = self.name or f"{'null' if self.null else 'pose'}-{context.scene.frame_current}"
        try:
            with solver.suspended():
                instances.add_instance(context, obj, layer, name, self.null)
        except ValueError as e:
            self.report({"ERROR"}, str(e))
            return {"CANCELLED"}
        return _finish(self, context, obj) if self.null else {"FINISHED"}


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
        try:
            with solver.suspended():
                instances.store(obj, inst)
        except ValueError as e:
            self.report({"ERROR"}, str(e))
            return {"CANCELLED"}
        return _finish(self, context, obj)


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
           SQUASHPOSE_OT_feature_remove, SQUASHPOSE_OT_instance_add, SQUASHPOSE_OT_instance_store,
           SQUASHPOSE_OT_instance_delete, SQUASHPOSE_OT_instance_goto, SQUASHPOSE_OT_solve,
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
