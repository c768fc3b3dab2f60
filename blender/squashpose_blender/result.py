"""The solve's result, in plain Blender data so it plays without the add-on:
a Geometry Nodes modifier "SquashPose" right before the subdivision that adds
Σ α_i·delta_i (each delta a point attribute of the mesh, object space) to the
evaluated cage. Each weight α_i is a custom property of the object,
"squashpose: <layer> / <instance>", keyed once per frame with linear keys (so
the Graph Editor shows and edits them by name); the modifier's input is driven
by it times the instance's influence (a driver's simple expression, evaluated
without Python). Muting turns the modifier off in the viewport and the render.
Socket limits are Blender's widest, so nothing clamps a weight outside [0, 1]."""
from dataclasses import dataclass

import bpy
import numpy as np

from .sampling import MODIFIER_NAME, first_subdivision_index, result_modifier

WIDEST = 3.4028234663852886e38
WEIGHT_PREFIX = "squashpose: "


@dataclass
class Term:
    layer: object      # the add-on's layer
    instance: object   # the add-on's instance
    weights: np.ndarray  # (frames,) α

    @property
    def input_name(self):
        return f"{self.layer.name} / {self.instance.name}"

    @property
    def attribute(self):
        from .scene_build import delta_attribute
        return delta_attribute(self.instance)


def weight_property(layer, inst):
    return f"{WEIGHT_PREFIX}{layer.name} / {inst.name}"


def _new_input(tree, socket_type, name):
    if hasattr(tree, "interface"):  # Blender 4.0 and later
        return tree.interface.new_socket(name, in_out="INPUT", socket_type=socket_type)
    return tree.inputs.new(socket_type, name)


def _new_output(tree, socket_type, name):
    if hasattr(tree, "interface"):
        return tree.interface.new_socket(name, in_out="OUTPUT", socket_type=socket_type)
    return tree.outputs.new(socket_type, name)


def _vector_output(node):
    return next(o for o in node.outputs if o.type == "VECTOR" and o.enabled)


def build_tree(tree, terms):
    """Fills a node group: Geometry -> Set Position(offset = Σ weight_k · attribute_k) -> remove the
    attributes. terms: [(input name, attribute name)]. Returns (tree, [input identifier per term])."""
    tree.nodes.clear()
    if hasattr(tree, "interface"):
        tree.interface.clear()
    else:
        tree.inputs.clear()
        tree.outputs.clear()
    if hasattr(tree, "is_modifier"):
        tree.is_modifier = True
    _new_input(tree, "NodeSocketGeometry", "Geometry")
    _new_output(tree, "NodeSocketGeometry", "Geometry")
    sockets = []
    for input_name, _ in terms:
        s = _new_input(tree, "NodeSocketFloat", input_name)
        s.min_value, s.max_value, s.default_value = -WIDEST, WIDEST, 0.0
        sockets.append(s)
    group_in = tree.nodes.new("NodeGroupInput")
    group_out = tree.nodes.new("NodeGroupOutput")
    group_in.location, group_out.location = (-600, 0), (600 + 200 * len(terms), 0)
    geometry = group_in.outputs[0]
    total = None
    for k, (_, attribute) in enumerate(terms):
        read = tree.nodes.new("GeometryNodeInputNamedAttribute")
        read.data_type = "FLOAT_VECTOR"
        read.inputs["Name"].default_value = attribute
        read.location = (-400, -200 * k - 200)
        scaled = tree.nodes.new("ShaderNodeVectorMath")
        scaled.operation = "SCALE"
        scaled.location = (-200, -200 * k - 200)
        tree.links.new(_vector_output(read), scaled.inputs[0])
        tree.links.new(group_in.outputs[k + 1], scaled.inputs["Scale"])
        if total is None:
            total = scaled.outputs[0]
        else:
            add = tree.nodes.new("ShaderNodeVectorMath")
            add.operation = "ADD"
            add.location = (0, -200 * k - 200)
            tree.links.new(total, add.inputs[0])
            tree.links.new(scaled.outputs[0], add.inputs[1])
            total = add.outputs[0]
    if total is not None:
        move = tree.nodes.new("GeometryNodeSetPosition")
        move.location = (200, 0)
        tree.links.new(geometry, move.inputs["Geometry"])
        tree.links.new(total, move.inputs["Offset"])
        geometry = move.outputs[0]
    # The deltas are inputs of this modifier only: the subdivision need not carry them.
    for k, (_, attribute) in enumerate(terms):
        remove = tree.nodes.new("GeometryNodeRemoveAttribute")
        remove.inputs["Name"].default_value = attribute
        remove.location = (400 + 200 * k, 0)
        tree.links.new(geometry, remove.inputs["Geometry"])
        geometry = remove.outputs[0]
    tree.links.new(geometry, group_out.inputs[0])
    return tree, [s.identifier for s in sockets]


def _call_operator(idname, **properties):
    """An operator without bpy.ops' view-layer evaluation before and after it."""
    from _bpy import ops as operators
    result = operators.call(idname, None, properties)
    if "FINISHED" not in result:
        raise RuntimeError(f"{idname} did not finish: {result}")
    return result


def ensure_modifier(obj):
    mod = result_modifier(obj)
    if mod is None:
        mod = obj.modifiers.new(MODIFIER_NAME, "NODES")
    # Right before the subdivision: after the armature and every other deformer.
    target = first_subdivision_index(obj)
    current = list(obj.modifiers).index(mod)
    if current < target - 1 or current > target:
        index = target - 1 if current < target else target
        if hasattr(obj.modifiers, "move"):  # Blender 3.5 and later: no evaluation
            obj.modifiers.move(current, index)
            return mod
        # Blender 3.4: only the operator moves a modifier. Called through bpy.ops,
        # it first and last evaluates the whole view layer (bpy/ops.py), which on
        # a subdivided cage is most of the solve's time (3 s of 4.7 on a 10,088-
        # vertex cage at level 3); the operator itself only reorders the stack,
        # so it is called directly and the stack is evaluated when next shown.
        with bpy.context.temp_override(object=obj):
            _call_operator("object.modifier_move_to_index", modifier=mod.name, index=index)
    return mod


def _action(obj):
    if obj.animation_data is None:
        obj.animation_data_create()
    if obj.animation_data.action is None:
        obj.animation_data.action = bpy.data.actions.new(f"{obj.name}Action")
    return obj.animation_data.action


def remove_weights(obj):
    """The previous solve's weight keys, properties and drivers (and keys on the inputs, as once written)."""
    ad = obj.animation_data
    if ad is not None and ad.action is not None:
        for fc in [fc for fc in ad.action.fcurves if fc.data_path.startswith(
                (f'modifiers["{MODIFIER_NAME}"]', f'["{WEIGHT_PREFIX}'))]:
            ad.action.fcurves.remove(fc)
    if ad is not None:
        for fc in [fc for fc in ad.drivers if fc.data_path.startswith(f'modifiers["{MODIFIER_NAME}"]')]:
            ad.drivers.remove(fc)
    for name in [k for k in obj.keys() if k.startswith(WEIGHT_PREFIX)]:
        del obj[name]


def _key_property(action, name, frames, values):
    fc = action.fcurves.new(f'["{name}"]', index=0, action_group=MODIFIER_NAME)
    fc.keyframe_points.add(len(frames))
    co = np.empty(2 * len(frames), dtype=np.float32)
    co[0::2], co[1::2] = frames, values
    fc.keyframe_points.foreach_set("co", co)
    for kp in fc.keyframe_points:
        kp.interpolation = "LINEAR"
    fc.extrapolation = "CONSTANT"
    fc.update()


def _expression(influence):
    return "w" if influence == 1.0 else f"w * {influence!r}"


def _drive(obj, identifier, name, influence):
    fc = obj.driver_add(f'modifiers["{MODIFIER_NAME}"]["{identifier}"]')
    driver = fc.driver
    driver.type = "SCRIPTED"
    var = driver.variables.new()
    var.name, var.type = "w", "SINGLE_PROP"
    var.targets[0].id_type, var.targets[0].id = "OBJECT", obj
    var.targets[0].data_path = f'["{name}"]'
    driver.expression = _expression(influence)
    for m in list(fc.modifiers):  # driver_add adds a Generator; the value is the expression's
        fc.modifiers.remove(m)
    return fc


def key_weights(obj, first, terms, identifiers):
    """One linear key per frame on each weight property, each driving its modifier input."""
    remove_weights(obj)
    action = _action(obj)
    frames = np.arange(first, first + (len(terms[0].weights) if terms else 0), dtype=np.float32)
    for term, identifier in zip(terms, identifiers):
        name = weight_property(term.layer, term.instance)
        obj[name] = 0.0
        obj.id_properties_ui(name).update(min=-WIDEST, max=WIDEST, soft_min=-1.0, soft_max=2.0,
                                          description=f"SquashPose weight of {term.input_name}")
        _key_property(action, name, frames, term.weights)
        _drive(obj, identifier, name, term.instance.influence)


def _tree_of(obj, mod):
    """The modifier's own node group, named after the object (it follows a rename)."""
    name = f"SquashPose {obj.name}"
    tree = mod.node_group
    if tree is None or tree.users > 1:
        tree = bpy.data.node_groups.get(name)
        if tree is not None and tree.users > 0 and tree is not mod.node_group:
            tree = None
    if tree is None:
        tree = bpy.data.node_groups.new(name, "GeometryNodeTree")
    if tree.name != name:
        tree.name = name
    return tree


def write_result(obj, first, frame_count, terms):
    """terms: [Term]; each Term's weights (frame_count,) float64."""
    mod = ensure_modifier(obj)
    tree, identifiers = build_tree(_tree_of(obj, mod), [(t.input_name, t.attribute) for t in terms])
    mod.node_group = tree
    for identifier in identifiers:
        mod[identifier] = 0.0
    key_weights(obj, first, terms, identifiers)
    update_mute(obj)
    obj.update_tag()


def _driver_of(obj, identifier):
    ad = obj.animation_data
    return None if ad is None else ad.drivers.find(f'modifiers["{MODIFIER_NAME}"]["{identifier}"]')


def update_influences(obj):
    """Each instance's influence into its driver's expression (no solve: the weights stay)."""
    mod = result_modifier(obj)
    if mod is None or mod.node_group is None:
        return
    by_property = {weight_property(l, i): i for l in obj.squashpose.layers for i in l.instances}
    for fc in (obj.animation_data.drivers if obj.animation_data else ()):
        if not fc.data_path.startswith(f'modifiers["{MODIFIER_NAME}"]') or not fc.driver.variables:
            continue
        inst = by_property.get(fc.driver.variables[0].targets[0].data_path[2:-2])
        if inst is not None:
            fc.driver.expression = _expression(inst.influence)
    obj.update_tag()


def update_mute(obj):
    mod = result_modifier(obj)
    if mod is not None:
        mod.show_viewport = mod.show_render = not obj.squashpose.mute
        obj.update_tag()


def weight_at(obj, layer, inst, frame):
    """The keyed weight of an instance at a frame, or None before it has one."""
    ad = obj.animation_data
    fc = None if ad is None or ad.action is None else ad.action.fcurves.find(f'["{weight_property(layer, inst)}"]')
    return None if fc is None else fc.evaluate(frame)
