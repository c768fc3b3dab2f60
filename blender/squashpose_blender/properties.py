"""The add-on's data on the cage object (Object.squashpose): layers, their
pose space and instances. Stored in the .blend as ID properties; the result
that plays (modifier, attributes, keys) does not depend on them."""
import bpy
from bpy.props import (BoolProperty, CollectionProperty, EnumProperty, FloatProperty, IntProperty,
                       PointerProperty, StringProperty)

from . import solver

TRACKERS = [
    ("ORIGIN", "Object origin", "The object's origin in world space"),
    ("VERTEX", "Vertex", "One cage vertex in world space"),
    ("GROUP", "Vertex group centroid", "The centroid of a vertex group's vertices (weight > 0)"),
    ("BONE", "Bone head", "The head of a bone of the armature that deforms the mesh"),
]
FEATURES = [
    ("POSITION", "Position", "Tracker position"),
    ("VELOCITY", "Velocity", "Tracker velocity, units per second"),
    ("ACCELERATION", "Acceleration", "Tracker acceleration, units per second squared"),
    ("SPEED", "Speed", "Length of the masked velocity"),
    ("DIRECTION", "Direction", "Masked velocity over its own length"),
    ("CHANNEL", "Channel", "A keyed custom property of the object"),
]
NORMALISATIONS = [
    ("STDDEV", "Standard deviation", "Each dimension over its deviation across the shot"),
    ("NONE", "None", "Raw units"),
    ("EXPLICIT", "Explicit", "Each dimension over the scale given here"),
]


def _edited(self, context):
    solver.resolve_after_edit(self.id_data)


class SquashposeFeature(bpy.types.PropertyGroup):
    kind: EnumProperty(items=FEATURES, default="POSITION", update=_edited)
    use_x: BoolProperty(name="X", default=True, update=_edited)
    use_y: BoolProperty(name="Y", default=True, update=_edited)
    use_z: BoolProperty(name="Z", default=True, update=_edited)
    channel: StringProperty(name="Channel", description="Custom property of the object", update=_edited)
    scale_x: FloatProperty(name="Scale X", default=1.0, min=1e-9, update=_edited)
    scale_y: FloatProperty(name="Scale Y", default=1.0, min=1e-9, update=_edited)
    scale_z: FloatProperty(name="Scale Z", default=1.0, min=1e-9, update=_edited)
    scale: FloatProperty(name="Scale", default=1.0, min=1e-9, update=_edited)


class SquashposeInstance(bpy.types.PropertyGroup):
    name: StringProperty(name="Name", update=_edited)
    frame: IntProperty(name="Frame", update=_edited)
    enabled: BoolProperty(name="Enabled", default=True, update=_edited)
    is_null: BoolProperty(name="Null", description="Pins the deformation to zero at this pose")
    stored: BoolProperty(name="Stored", description="The sculpt has been stored as the delta")
    uid: IntProperty(description="Names the delta attribute; never reused on this object")
    sculpt_object: PointerProperty(type=bpy.types.Object, name="Sculpt")


class SquashposeLayer(bpy.types.PropertyGroup):
    name: StringProperty(name="Name", default="layer", update=_edited)
    enabled: BoolProperty(name="Enabled", default=True, update=_edited)
    tracker: EnumProperty(items=TRACKERS, default="ORIGIN", update=_edited)
    vertex: IntProperty(name="Vertex", min=0, update=_edited)
    vertex_group: StringProperty(name="Vertex group", update=_edited)
    armature: PointerProperty(type=bpy.types.Object, name="Armature", update=_edited)
    bone: StringProperty(name="Bone", update=_edited)
    features: CollectionProperty(type=SquashposeFeature)
    active_feature: IntProperty()
    normalisation: EnumProperty(items=NORMALISATIONS, default="STDDEV", update=_edited)
    use_sigma: BoolProperty(name="Set σ", description="Off: the suggested σ", default=False, update=_edited)
    sigma: FloatProperty(name="σ", default=1.0, min=1e-6, update=_edited)
    lambda_: FloatProperty(name="λ", default=0.0, min=0.0, update=_edited)
    instances: CollectionProperty(type=SquashposeInstance)
    active_instance: IntProperty()
    # The last solve's report, in the library's words.
    suggested_sigma: FloatProperty(name="Suggested σ")
    used_sigma: FloatProperty(name="σ used")
    condition: FloatProperty(name="Condition")
    warnings: StringProperty()


class SquashposeSettings(bpy.types.PropertyGroup):
    layers: CollectionProperty(type=SquashposeLayer)
    active_layer: IntProperty()
    next_uid: IntProperty(default=1)
    last_error: StringProperty(description="The last solve's error, in the library's words")
    solved: BoolProperty()


CLASSES = (SquashposeFeature, SquashposeInstance, SquashposeLayer, SquashposeSettings)


def register():
    for cls in CLASSES:
        bpy.utils.register_class(cls)
    bpy.types.Object.squashpose = PointerProperty(type=SquashposeSettings)


def unregister():
    del bpy.types.Object.squashpose
    for cls in reversed(CLASSES):
        bpy.utils.unregister_class(cls)
