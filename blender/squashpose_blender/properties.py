"""The add-on's data on the cage object (Object.squashpose): layers, their
pose space and instances. Stored in the .blend as ID properties; the result
that plays (modifier, attributes, keys) does not depend on them.

Enum items carry explicit numbers: Blender stores an EnumProperty as the
item's number, so a renamed identifier (the tracker "GROUP" is now
"CENTROID", the library's word) still reads from files saved before."""
import bpy
from bpy.props import (BoolProperty, CollectionProperty, EnumProperty, FloatProperty, IntProperty,
                       PointerProperty, StringProperty)

from . import solver

TRACKERS = [
    ("ORIGIN", "Object origin", "The object's origin", 0),
    ("VERTEX", "Vertex", "One cage vertex", 1),
    ("CENTROID", "Vertex group centroid", "The centroid of a vertex group's vertices (weight > 0)", 2),
    ("BONE", "Bone head", "The head of a bone of the armature that deforms the mesh", 3),
]
FEATURES = [
    ("POSITION", "Position", "Tracker position", 0),
    ("VELOCITY", "Velocity", "Tracker velocity, units per second", 1),
    ("ACCELERATION", "Acceleration", "Tracker acceleration, units per second squared", 2),
    ("SPEED", "Speed", "Length of the masked velocity", 3),
    ("DIRECTION", "Direction", "Masked velocity over its own length", 4),
    ("CHANNEL", "Channel", "A keyed custom property of the object", 5),
]
NORMALISATIONS = [
    ("STDDEV", "Shot spread", "Each dimension over its standard deviation across the shot", 0),
    ("NONE", "None", "Raw units", 1),
    ("EXPLICIT", "Explicit", "Each dimension over the scale given here", 2),
    ("INSTANCES", "Instance spread", "Each dimension over its spread across the instances' poses", 3),
]
DIFFERENCES = [
    ("CENTRAL", "Central", "Velocity at a frame from the frames either side", 0),
    ("BACKWARD", "Backward", "Velocity arriving at the frame: from the frame before", 1),
    ("FORWARD", "Forward", "Velocity leaving the frame: to the frame after", 2),
]
WEIGHT_MODES = [
    ("EXACT", "Exact", "The RBF weights as solved", 0),
    ("CLAMPED", "Clamped", "Weights clamped to [0, 1]", 1),
    ("NORMALISED", "Normalised", "Weights clamped to [0, 1] and summing to at most 1", 2),
]
SPACES = [
    ("WORLD", "World", "The tracker's motion in world space", 0),
    ("PARENT", "Parent", "The tracker's motion relative to the object's parent (world without one)", 1),
    ("LOCAL", "Local", "The tracker's motion inside the object: the cage's own deformation only", 2),
]
MIRRORS = [
    ("NONE", "As sculpted", "The sculpt as it is", 0),
    ("MIRROR_X", "Mirrored across X", "The sculpt's mirror image across the object's X = 0 plane", 1),
    ("SYMMETRISE", "Symmetrised +X to −X", "The +X half of the sculpt, mirrored onto the −X half", 2),
]


def _edited(self, context):
    solver.resolve_after_edit(self.id_data)


def _instance_renamed(self, context):
    from . import instances
    instances.follow_name(self.id_data, self)
    solver.resolve_after_edit(self.id_data)


def _influence_edited(self, context):
    from . import result
    result.update_influences(self.id_data)


def _mask_edited(self, context):
    from . import instances
    instances.restore_delta(self.id_data, self)
    solver.resolve_after_edit(self.id_data)


def _mute_edited(self, context):
    from . import result
    result.update_mute(self.id_data)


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
    name: StringProperty(name="Name", update=_instance_renamed)
    frame: IntProperty(name="Frame", update=_edited)
    enabled: BoolProperty(name="Enabled", default=True, update=_edited)
    is_null: BoolProperty(name="Null", description="Pins the deformation to zero at this pose")
    stored: BoolProperty(name="Stored", description="The sculpt has been stored as the delta")
    uid: IntProperty(description="Names the delta attribute; never reused on this object")
    sculpt_object: PointerProperty(type=bpy.types.Object, name="Sculpt")
    influence: FloatProperty(name="Influence", description="Multiplies this instance's weight as it plays",
                             default=1.0, soft_min=0.0, soft_max=1.0, update=_influence_edited)
    vertex_group: StringProperty(name="Mask", description="Vertex group: the sculpt acts only where it has "
                                 "weight, scaled by it (empty: everywhere)", update=_mask_edited)
    mirror: EnumProperty(items=MIRRORS, name="Mirror", default="NONE", update=_mask_edited)


class SquashposeLayer(bpy.types.PropertyGroup):
    name: StringProperty(name="Name", default="layer", update=_edited)
    enabled: BoolProperty(name="Enabled", default=True, update=_edited)
    tracker: EnumProperty(items=TRACKERS, default="ORIGIN", update=_edited)
    vertex: IntProperty(name="Vertex", min=0, update=_edited)
    vertex_group: StringProperty(name="Vertex group", update=_edited)
    armature: PointerProperty(type=bpy.types.Object, name="Armature", update=_edited)
    bone: StringProperty(name="Bone", update=_edited)
    space: EnumProperty(items=SPACES, name="Space", default="WORLD", update=_edited,
                        description="The space the tracker's motion is measured in")
    features: CollectionProperty(type=SquashposeFeature)
    active_feature: IntProperty()
    normalisation: EnumProperty(items=NORMALISATIONS, default="STDDEV", update=_edited)
    difference: EnumProperty(items=DIFFERENCES, name="Velocity", default="CENTRAL", update=_edited)
    weights: EnumProperty(items=WEIGHT_MODES, name="Weights", default="EXACT", update=_edited)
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
    # Frames the last solve flagged (diagnostics), "frame:reason" per line.
    flagged_frames: StringProperty()


class SquashposeSettings(bpy.types.PropertyGroup):
    layers: CollectionProperty(type=SquashposeLayer)
    active_layer: IntProperty()
    next_uid: IntProperty(default=1)
    last_error: StringProperty(description="The last solve's error, in the library's words")
    solved: BoolProperty()
    stale: BoolProperty(description="The animation changed since it was last sampled")
    auto_resample: BoolProperty(name="Re-sample automatically", default=False,
                                description="When the animation changes, sample it again and solve at once")
    live: BoolProperty(name="Live sculpt", default=True,
                       description="While a sculpt object is edited, its delta follows it on the cage")
    mute: BoolProperty(name="Mute", description="Plays and renders the cage without the effect",
                       update=_mute_edited)
    editing_uid: IntProperty(description="The instance whose sculpt object is shown for editing (0: none)")
    sculpt_of: PointerProperty(type=bpy.types.Object, name="Sculpt of",
                               description="On a sculpt object: the cage it is an instance of")


CLASSES = (SquashposeFeature, SquashposeInstance, SquashposeLayer, SquashposeSettings)


def register():
    for cls in CLASSES:
        bpy.utils.register_class(cls)
    bpy.types.Object.squashpose = PointerProperty(type=SquashposeSettings)


def unregister():
    del bpy.types.Object.squashpose
    for cls in reversed(CLASSES):
        bpy.utils.unregister_class(cls)
