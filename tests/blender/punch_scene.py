"""The punching arm the Blender tests (and the pictures of docs/blender.md)
build: a two-bone arm and a hand bone, an Armature modifier, five instances
as in the paper (four sculpts and a null), the tracker on the hand bone."""
import math

import bpy

import blender_support as bs

FIRST, LAST = 1, 36
SEGMENTS = [0.0, 0.15, 0.3, 0.45, 0.55, 0.7, 0.85, 0.95, 1.05, 1.15]


def arm_mesh():
    """A square tube along +X (0 .. 1.15), four vertices per ring, capped."""
    r = 0.06
    ring = [(-r, -r), (r, -r), (r, r), (-r, r)]
    verts = [(x, y * (0.8 if x > 1.0 else 1.0), z) for x in SEGMENTS for (y, z) in ring]
    faces = []
    for i in range(len(SEGMENTS) - 1):
        for k in range(4):
            a, b = 4 * i + k, 4 * i + (k + 1) % 4
            faces.append((a, b, b + 4, a + 4))
    faces.append((3, 2, 1, 0))
    n = 4 * (len(SEGMENTS) - 1)
    faces.append((n, n + 1, n + 2, n + 3))
    mesh = bpy.data.meshes.new("Arm")
    mesh.from_pydata(verts, [], faces)
    mesh.update()
    return mesh


def build_punch():
    bs.fresh_file()
    scene = bpy.context.scene
    scene.frame_start, scene.frame_end = FIRST, LAST
    arm_data = bpy.data.armatures.new("Rig")
    rig = bpy.data.objects.new("Rig", arm_data)
    scene.collection.objects.link(rig)
    bpy.context.view_layer.objects.active = rig
    bpy.ops.object.mode_set(mode="EDIT")
    bones = {}
    for name, head, tail, parent in (("upper", 0.0, 0.5, None), ("fore", 0.5, 1.0, "upper"),
                                     ("hand", 1.0, 1.15, "fore")):
        b = arm_data.edit_bones.new(name)
        b.head, b.tail = (head, 0, 0), (tail, 0, 0)
        if parent:
            b.parent = bones[parent]
            b.use_connect = True
        bones[name] = b
    bpy.ops.object.mode_set(mode="OBJECT")
    arm = bpy.data.objects.new("Arm", arm_mesh())
    scene.collection.objects.link(arm)
    arm.parent = rig
    for name in ("upper", "fore", "hand"):
        arm.vertex_groups.new(name=name)
    for v in arm.data.vertices:
        x = v.co.x
        if x < 0.45:
            arm.vertex_groups["upper"].add([v.index], 1.0, "REPLACE")
        elif x < 0.56:  # the elbow ring blends
            arm.vertex_groups["upper"].add([v.index], 0.5, "REPLACE")
            arm.vertex_groups["fore"].add([v.index], 0.5, "REPLACE")
        elif x < 1.0:
            arm.vertex_groups["fore"].add([v.index], 1.0, "REPLACE")
        else:
            arm.vertex_groups["hand"].add([v.index], 1.0, "REPLACE")
    arm.modifiers.new("Armature", "ARMATURE").object = rig
    bs.add_subdivision(arm, 2)
    # The punch: wound up (elbow bent, shoulder back), thrown, held at impact, recovered.
    poses = {1: (-40, 100), 8: (-50, 110), 13: (5, 0), 16: (0, 0), 24: (-20, 40), 36: (-40, 100)}
    for frame, (shoulder, elbow) in poses.items():
        rig.pose.bones["upper"].rotation_mode = "XYZ"
        rig.pose.bones["fore"].rotation_mode = "XYZ"
        rig.pose.bones["upper"].rotation_euler = (0, 0, math.radians(shoulder))
        rig.pose.bones["fore"].rotation_euler = (0, 0, math.radians(elbow))
        rig.pose.bones["upper"].keyframe_insert("rotation_euler", frame=frame)
        rig.pose.bones["fore"].keyframe_insert("rotation_euler", frame=frame)
        rig.location = (0.1 * (frame > 10), 0, 1.0)
        rig.keyframe_insert("location", frame=frame)
    bpy.context.view_layer.objects.active = arm
    arm.select_set(True)
    bpy.ops.squashpose.layer_add()
    layer = arm.squashpose.layers[0]
    layer.name = "punch"
    layer.tracker, layer.armature, layer.bone = "BONE", rig, "hand"
    layer.features.clear()
    for kind in ("VELOCITY", "ACCELERATION"):
        f = layer.features.add()
        f.kind, f.use_z = kind, False
    for frame, name, stretch, fist in ((6, "anticipation", 0.9, 1.1), (10, "stretch", 1.25, 0.9),
                                       (13, "impact", 0.8, 1.4), (18, "follow-through", 1.1, 1.0)):
        scene.frame_set(frame)
        bpy.ops.squashpose.instance_add(name=name)
        sculpt = layer.instances[-1].sculpt_object.data
        for v in sculpt.vertices:  # lengthen or shorten the forearm, widen the fist
            if arm.data.vertices[v.index].co.x > 0.56:
                v.co *= stretch ** 0.2
            if arm.data.vertices[v.index].co.x > 1.0:
                v.co.y *= fist
                v.co.z *= fist
        assert bpy.ops.squashpose.instance_store() == {"FINISHED"}, arm.squashpose.last_error
    scene.frame_set(30)
    bpy.ops.squashpose.instance_add(name="recovered", null=True)
    assert arm.squashpose.last_error == "", arm.squashpose.last_error
    return arm
