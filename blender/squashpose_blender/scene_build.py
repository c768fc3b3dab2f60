"""A squashpose Scene from the Blender object, its add-on data and a sampled
shot: the one description both the solve and the export use.

Axes: everything is converted to squashpose's Y-up by axes.py. Object space
stays object space: M_s = C·M_b·Cᵀ, cage and deltas C·p. A bone-head tracker
is not one of the library's trackers (origin, vertex, centroid); it is written
as the origin of the object transform, M_s(t) = T(head(t))·L(t) with L the
object's own rotation and scale, and the per-frame cages relative to it, which
puts every vertex where Blender has it and leaves deltas in object space.
"""
import mathutils
import numpy as np

from . import axes, creases
from .sp_module import sp

FEATURE_KINDS = {
    "POSITION": sp.FeatureKind.POSITION, "VELOCITY": sp.FeatureKind.VELOCITY,
    "ACCELERATION": sp.FeatureKind.ACCELERATION, "SPEED": sp.FeatureKind.SPEED,
    "DIRECTION": sp.FeatureKind.DIRECTION, "CHANNEL": sp.FeatureKind.CHANNEL,
}
NORMALISATIONS = {name: getattr(sp.Normalisation, name) for name in ("STDDEV", "NONE", "EXPLICIT", "INSTANCES")
                  if hasattr(sp.Normalisation, name)}
DIFFERENCES = ({name: getattr(sp.Difference, name) for name in ("CENTRAL", "BACKWARD", "FORWARD")}
               if hasattr(sp, "Difference") else {})
WEIGHT_MODES = {"EXACT": sp.WeightMode.EXACT, "CLAMPED": sp.WeightMode.CLAMPED,
                "NORMALISED": sp.WeightMode.NORMALISED}
SCALAR_FEATURES = {"SPEED", "CHANNEL"}  # one dimension each, one scale
MASKED_FEATURES = {"POSITION", "VELOCITY", "ACCELERATION", "SPEED", "DIRECTION"}


def delta_attribute(instance):
    return f"squashpose_delta_{instance.uid}"


def read_delta(mesh, instance):
    """The instance's stored delta, object space, Blender axes, (V, 3) float64."""
    attr = mesh.attributes.get(delta_attribute(instance))
    if attr is None:
        raise ValueError(f"instance {instance.name}: its delta attribute {delta_attribute(instance)} is missing")
    values = np.empty(len(mesh.vertices) * 3, dtype=np.float32)
    attr.data.foreach_get("vector", values)
    return values.reshape(-1, 3).astype(np.float64)


def cage_of(obj):
    """The mesh as a squashpose cage in Blender's vertex and face order, Y-up, with its creases."""
    mesh = obj.data
    co = np.empty(len(mesh.vertices) * 3, dtype=np.float32)
    mesh.vertices.foreach_get("co", co)
    counts = np.empty(len(mesh.polygons), dtype=np.int32)
    mesh.polygons.foreach_get("loop_total", counts)
    indices = np.empty(len(mesh.loops), dtype=np.int32)
    mesh.loops.foreach_get("vertex_index", indices)
    sub = subdivision_modifier(obj)
    scheme = sp.Scheme.BILINEAR if sub is not None and sub.subdivision_type == "SIMPLE" else sp.Scheme.CATMULL_CLARK
    cage = sp.Cage(axes.points_to_squashpose(co.reshape(-1, 3)), counts.tolist(), indices.tolist(), scheme)
    if sub is not None:
        cage.boundary = (sp.BoundaryInterpolation.EDGE_ONLY if sub.boundary_smooth == "ALL"
                         else sp.BoundaryInterpolation.EDGE_AND_CORNER)
    if sub is None or sub.use_creases:
        cage.creases, cage.corners = creases.read(mesh)
    return cage


def subdivision_modifier(obj):
    return next((m for m in obj.modifiers if m.type == "SUBSURF"), None)


def decompose(matrix):
    """Blender 4 by 4 -> (translation, quaternion w x y z, scale) in Blender axes; refuses shear."""
    m = mathutils.Matrix(matrix.tolist())
    t, q, s = m.decompose()
    rebuilt = mathutils.Matrix.LocRotScale(t, q, s)
    if max(abs(a - b) for ra, rb in zip(m, rebuilt) for a, b in zip(ra, rb)) > 1e-5 * max(1.0, max(s)):
        raise ValueError("the object's world matrix has shear (a parent with non-uniform scale); "
                         "squashpose transforms are translate, rotate, scale")
    return np.array(t), np.array([q.w, q.x, q.y, q.z]), np.array(s)


def bone_tracker_of(layers):
    """(armature name, bone) of the layers' bone-head tracker, or None; at most one, and alone."""
    bones = {(l.armature.name, l.bone) for l in layers if l.tracker == "BONE"}
    if not bones:
        return None
    if len(bones) > 1:
        raise ValueError("layers track different bones; a cage's layers can follow one bone head at most")
    if any(l.tracker == "ORIGIN" for l in layers):
        raise ValueError("a layer tracks the object origin and another a bone head; "
                         "use a vertex or vertex-group tracker beside a bone-head tracker")
    return bones.pop()


def space_matrices(shot, space):
    """(F, 4, 4) Blender matrices S(t) whose inverse takes world space to the layer's `space`."""
    if space == "LOCAL":
        return shot.world
    if space == "PARENT" and shot.parent_world is not None:
        return shot.parent_world
    return None  # world


def transform_and_cages(shot, layers, space="WORLD"):
    """Per-frame squashpose transform keys, in `space`, and (when deformed) object-local cages."""
    n = shot.frame_count
    spaces = space_matrices(shot, space)
    world = shot.world if spaces is None else np.linalg.solve(spaces, shot.world)
    translations, quaternions, scales = np.empty((n, 3)), np.empty((n, 4)), np.empty((n, 3))
    for i in range(n):
        t, q, s = decompose(world[i])
        translations[i], quaternions[i], scales[i] = t, q, s
    cages = None if shot.cages is None else axes.points_to_squashpose(shot.cages)
    bone = bone_tracker_of(layers)
    if bone is not None:
        heads = shot.bone_heads[bone]
        if spaces is not None:
            heads = np.einsum("fij,fj->fi", np.linalg.inv(spaces), np.c_[heads, np.ones(n)])[:, :3]
        for i in range(n):
            # base_s = C·local + L_s⁻¹·C·(T_obj − head): the same world cage, origin at the head.
            rotation = mathutils.Quaternion(quaternions[i]).to_matrix()
            linear = np.array(rotation) @ np.diag(scales[i])
            offset = np.linalg.solve(linear, translations[i] - heads[i])
            cages[i] += axes.points_to_squashpose(offset[None, :])[0]
            translations[i] = heads[i]
    return (axes.points_to_squashpose(translations), axes.quaternion_to_squashpose(quaternions),
            axes.scale_to_squashpose(scales), cages)


def tracker_of(obj, layer):
    if layer.tracker in ("ORIGIN", "BONE"):
        return sp.Tracker(sp.TrackerKind.ORIGIN)
    if layer.tracker == "VERTEX":
        return sp.Tracker(sp.TrackerKind.VERTEX, [layer.vertex])
    group = obj.vertex_groups.get(layer.vertex_group)
    if group is None:
        raise ValueError(f"layer {layer.name}: tracker: {obj.name} has no vertex group \"{layer.vertex_group}\"")
    members = [v.index for v in obj.data.vertices for g in v.groups if g.group == group.index and g.weight > 0]
    if not members:
        raise ValueError(f"layer {layer.name}: tracker: vertex group \"{group.name}\" has no vertices")
    return sp.Tracker(sp.TrackerKind.CENTROID, sorted(members))


def _feature(layer, f):
    """(sp.Feature, its scales in squashpose order) of one add-on feature."""
    if f.kind == "CHANNEL":
        return sp.Feature(FEATURE_KINDS[f.kind], "xyz", f.channel), [f.scale]
    mask = axes.mask_to_squashpose(f.use_x, f.use_y, f.use_z)
    if not mask:
        raise ValueError(f"layer {layer.name}: feature {f.kind.lower()}: no axis is on")
    if f.kind == "SPEED":  # the length of the masked velocity: one dimension
        return sp.Feature(FEATURE_KINDS[f.kind], mask), [f.scale]
    return sp.Feature(FEATURE_KINDS[f.kind], mask), axes.scales_to_squashpose(f.scale_x, f.scale_y, f.scale_z, mask)


def _library_choice(table, value, what, layer):
    if value not in table:
        raise ValueError(f"layer {layer.name}: {what} {value.lower()} is not in this squashpose module")
    return table[value]


def pose_space_of(obj, layer):
    features, scales = [], []
    for f in layer.features:
        feature, feature_scales = _feature(layer, f)
        features.append(feature)
        scales += feature_scales
    normalisation = _library_choice(NORMALISATIONS, layer.normalisation, "normalisation", layer)
    space = sp.PoseSpace(tracker_of(obj, layer), features, normalisation,
                         scales if normalisation == sp.Normalisation.EXPLICIT else [])
    if DIFFERENCES:
        space.difference = DIFFERENCES[layer.difference]
    elif layer.difference != "CENTRAL":
        raise ValueError(f"layer {layer.name}: velocity {layer.difference.lower()} is not in this squashpose module")
    return space


def instances_of(obj, layer):
    """(sp.PoseInstance, add-on instance) for every null or stored instance; DELTA kind, Y-up."""
    out = []
    for inst in layer.instances:
        if inst.is_null:
            out.append((sp.PoseInstance(inst.name, inst.frame, sp.InstanceKind.NULL, enabled=inst.enabled), inst))
        elif inst.stored:
            delta = axes.points_to_squashpose(read_delta(obj.data, inst))
            out.append((sp.PoseInstance(inst.name, inst.frame, sp.InstanceKind.DELTA, delta,
                                        enabled=inst.enabled), inst))
    return out


def spaces_of(obj):
    """The spaces the enabled layers measure their motion in, in the order first used."""
    return list(dict.fromkeys(l.space for l in obj.squashpose.layers if l.enabled)) or ["WORLD"]


def build_scene(obj, shot, space=None):
    """(sp.Scene, layers) where layers[k] is (add-on layer, [add-on instance per scene instance]).
    The scene holds the enabled layers of `space`, its transform in that space; space None: the
    one space of every enabled layer (several are refused: a scene has one transform)."""
    if space is None:
        spaces = spaces_of(obj)
        if len(spaces) > 1:
            raise ValueError(f"{obj.name}: layers measure their motion in different spaces "
                             f"({', '.join(s.lower() for s in spaces)}); a squashpose scene has one")
        space = spaces[0]
    chosen = [l for l in obj.squashpose.layers if l.enabled and l.space == space]
    scene = sp.Scene(cage_of(obj), fps=shot.fps, frames=(shot.first, shot.last))
    frames = list(range(shot.first, shot.last + 1))
    translations, quaternions, scales, cages = transform_and_cages(shot, chosen, space)
    scene.set_transform_keys(frames, translations=translations, quaternions=quaternions, scales=scales,
                             interpolation=sp.Interpolation.LINEAR)
    if cages is not None:
        scene.set_per_vertex(shot.first, cages)
    for name, values in shot.channels.items():
        scene.set_channel(name, frames, values.tolist(), sp.Interpolation.LINEAR)
    layers, mapping = [], []
    for layer in chosen:
        pairs = instances_of(obj, layer)
        layers.append(sp.Layer(layer.name, pose_space_of(obj, layer), [p for p, _ in pairs],
                               sigma=layer.sigma if layer.use_sigma else None, lambda_=layer.lambda_,
                               weights=WEIGHT_MODES[layer.weights]))
        mapping.append((layer, [i for _, i in pairs]))
    scene.layers = layers
    sub = subdivision_modifier(obj)
    scene.output_level = sub.levels if sub is not None else 0
    scene.output_limit = bool(sub.use_limit_surface) if sub is not None else False
    return scene, mapping
