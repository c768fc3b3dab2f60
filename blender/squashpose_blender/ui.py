"""The panel: View3D sidebar, tab "SquashPose", on the active mesh object
(or, while a sculpt object is active, on its cage)."""
import bpy

from . import diagnostics, result, sculpt_objects


class SQUASHPOSE_UL_layers(bpy.types.UIList):
    def draw_item(self, context, layout, data, item, icon, active_data, active_property, index=0):
        row = layout.row(align=True)
        row.prop(item, "enabled", text="")
        row.prop(item, "name", text="", emboss=False)


class SQUASHPOSE_UL_instances(bpy.types.UIList):
    def draw_item(self, context, layout, data, item, icon, active_data, active_property, index=0):
        obj = data.id_data
        row = layout.row(align=True)
        row.prop(item, "enabled", text="")
        row.prop(item, "name", text="", emboss=False)
        row.prop(item, "frame", text="")
        if item.is_null:
            row.label(text="null")
        elif not item.stored:
            row.label(text="sculpt, not stored")
        else:
            weight = result.weight_at(obj, data, item, context.scene.frame_current)
            row.label(text="—" if weight is None else f"{weight:.2f}")


class SQUASHPOSE_PT_panel(bpy.types.Panel):
    bl_label = "SquashPose"
    bl_space_type = "VIEW_3D"
    bl_region_type = "UI"
    bl_category = "SquashPose"

    @classmethod
    def poll(cls, context):
        obj = sculpt_objects.owner(context.active_object)
        return obj is not None and obj.type == "MESH"

    def draw(self, context):
        obj = sculpt_objects.owner(context.active_object)
        s = obj.squashpose
        col = self.layout.column()
        if s.last_error:
            box = col.box()
            for line in s.last_error.splitlines():
                box.label(text=line, icon="ERROR")
        if s.stale:
            row = col.box().row()
            row.label(text="The animation changed since it was sampled", icon="TIME")
            row.operator("squashpose.solve", text="Sample again", icon="FILE_REFRESH")
        row = col.row()
        row.template_list("SQUASHPOSE_UL_layers", "", s, "layers", s, "active_layer", rows=2)
        ops = row.column(align=True)
        ops.operator("squashpose.layer_add", icon="ADD", text="")
        ops.operator("squashpose.layer_remove", icon="REMOVE", text="")
        if 0 <= s.active_layer < len(s.layers):
            self.draw_layer(col, obj, s.active_layer, s.layers[s.active_layer])
        col.separator()
        row = col.row(align=True)
        row.operator("squashpose.solve", icon="FILE_REFRESH")
        row.prop(s, "mute", toggle=True, icon="HIDE_ON" if s.mute else "HIDE_OFF")
        row = col.row(align=True)
        row.prop(s, "auto_resample")
        row.prop(s, "live")
        row = col.row(align=True)
        row.operator("squashpose.export_scene", icon="EXPORT", text="Export")
        row.operator("squashpose.import_scene", icon="IMPORT", text="Import")

    def draw_features(self, box, layer):
        for f in layer.features:
            row = box.row(align=True)
            row.prop(f, "kind", text="")
            if f.kind == "CHANNEL":
                row.prop(f, "channel", text="")
            else:
                for axis in ("use_x", "use_y", "use_z"):
                    row.prop(f, axis, toggle=True)
            if layer.normalisation == "EXPLICIT":
                if f.kind in ("SPEED", "CHANNEL"):
                    row.prop(f, "scale", text="")
                else:
                    for axis in ("scale_x", "scale_y", "scale_z"):
                        row.prop(f, axis, text="")
        row = box.row(align=True)
        row.operator("squashpose.feature_add", icon="ADD", text="Feature")
        row.operator("squashpose.feature_remove", icon="REMOVE", text="")

    def draw_layer(self, col, obj, layer_index, layer):
        box = col.box()
        box.prop(layer, "tracker")
        if layer.tracker == "VERTEX":
            box.prop(layer, "vertex")
        elif layer.tracker == "CENTROID":
            box.prop_search(layer, "vertex_group", obj, "vertex_groups")
        elif layer.tracker == "BONE":
            box.prop(layer, "armature")
            if layer.armature is not None and layer.armature.type == "ARMATURE":
                box.prop_search(layer, "bone", layer.armature.data, "bones")
        box.prop(layer, "space")
        self.draw_features(box, layer)
        box.prop(layer, "difference")
        box.prop(layer, "normalisation")
        box.prop(layer, "weights")
        row = box.row(align=True)
        row.prop(layer, "use_sigma")
        sub = row.row()
        sub.enabled = layer.use_sigma
        sub.prop(layer, "sigma")
        box.label(text=f"σ used {layer.used_sigma:.4g}, suggested {layer.suggested_sigma:.4g}, "
                       f"condition {layer.condition:.3g}")
        for line in layer.warnings.splitlines():
            box.label(text=line, icon="INFO")
        for frame, message in diagnostics.parse(layer.flagged_frames):
            row = box.row()
            row.label(text=message, icon="ERROR")
            op = row.operator("squashpose.null_at", text=f"Null at {frame}")
            op.frame, op.layer = frame, layer_index
        box.prop(layer, "lambda_")
        self.draw_instances(box, obj, layer)

    def draw_instances(self, box, obj, layer):
        row = box.row()
        row.template_list("SQUASHPOSE_UL_instances", "", layer, "instances", layer, "active_instance", rows=3)
        ops = row.column(align=True)
        ops.operator("squashpose.instance_add", icon="ADD", text="")
        ops.operator("squashpose.instance_add", icon="PANEL_CLOSE", text="").null = True
        ops.operator("squashpose.instance_delete", icon="REMOVE", text="")
        ops.operator("squashpose.instance_goto", icon="TIME", text="")
        if not (0 <= layer.active_instance < len(layer.instances)):
            return
        inst = layer.instances[layer.active_instance]
        if inst.is_null:
            return
        row = box.row(align=True)
        row.prop(inst, "sculpt_object", text="")
        row.operator("squashpose.instance_edit", icon="SCULPTMODE_HLT", text="Edit")
        row.operator("squashpose.instance_store", icon="CHECKMARK")
        box.prop(inst, "influence", slider=True)
        box.prop_search(inst, "vertex_group", obj, "vertex_groups")
        box.prop(inst, "mirror")


CLASSES = (SQUASHPOSE_UL_layers, SQUASHPOSE_UL_instances, SQUASHPOSE_PT_panel)


def register():
    for cls in CLASSES:
        bpy.utils.register_class(cls)


def unregister():
    for cls in reversed(CLASSES):
        bpy.utils.unregister_class(cls)
