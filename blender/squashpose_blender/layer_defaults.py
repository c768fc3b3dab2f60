"""A library Layer's settings onto the add-on's layer, converting axes: what
Import reads and what Add layer starts from (the library's sp.new_layer, the
one place the defaults of a new layer are written)."""
from . import axes, scene_build
from .sp_module import sp

FEATURE_NAMES = {v: k for k, v in scene_build.FEATURE_KINDS.items()}
NORMALISATION_NAMES = {v: k for k, v in scene_build.NORMALISATIONS.items()}
DIFFERENCE_NAMES = {v: k for k, v in scene_build.DIFFERENCES.items()}
WEIGHT_MODE_NAMES = {v: k for k, v in scene_build.WEIGHT_MODES.items()}


def _tracker(obj, target, layer):
    tracker = layer.pose_space.tracker
    if tracker.kind == sp.TrackerKind.VERTEX:
        target.tracker, target.vertex = "VERTEX", tracker.vertices[0]
    elif tracker.kind == sp.TrackerKind.CENTROID:
        group = obj.vertex_groups.new(name=f"squashpose {layer.name}")
        group.add(list(tracker.vertices), 1.0, "REPLACE")
        target.tracker, target.vertex_group = "CENTROID", group.name
    else:
        target.tracker = "ORIGIN"


def _features(target, layer):
    scales = list(layer.pose_space.scales)
    target.features.clear()
    for feature in layer.pose_space.features:
        f = target.features.add()
        f.kind = FEATURE_NAMES[feature.kind]
        f.channel = feature.channel
        if f.kind != "CHANNEL":
            f.use_x, f.use_y, f.use_z = axes.mask_to_blender(feature.mask)
        if f.kind in scene_build.SCALAR_FEATURES:
            f.scale = scales.pop(0) if scales else 1.0
        else:
            per_axis = {a: (scales.pop(0) if scales else 1.0) for a in "xyz" if a in feature.mask}
            f.scale_x, f.scale_z, f.scale_y = (per_axis.get(a, 1.0) for a in "xyz")


def settings_from_library(obj, target, layer):
    """Every setting of sp.Layer `layer` but its instances onto the add-on layer `target`."""
    target.name, target.enabled = layer.name, layer.enabled
    _tracker(obj, target, layer)
    _features(target, layer)
    target.normalisation = NORMALISATION_NAMES[layer.pose_space.normalisation]
    if DIFFERENCE_NAMES:
        target.difference = DIFFERENCE_NAMES[layer.pose_space.difference]
    target.weights = WEIGHT_MODE_NAMES[layer.weights]
    target.use_sigma, target.sigma = layer.sigma is not None, layer.sigma or 1.0
    target.lambda_ = layer.lambda_


def _hand_defaults(name):
    """Until the module offers new_layer: origin, position up, speed."""
    space = sp.PoseSpace(sp.Tracker(sp.TrackerKind.ORIGIN),
                         [sp.Feature(sp.FeatureKind.POSITION, "y"), sp.Feature(sp.FeatureKind.SPEED)])
    return sp.Layer(name, space)


def apply(obj, target, name):
    new_layer = getattr(sp, "new_layer", None)
    settings_from_library(obj, target, new_layer(name) if new_layer is not None else _hand_defaults(name))
