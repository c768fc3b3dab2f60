"""The walkthrough of docs/blender.md, done literally by script: a 98-vertex
quad sphere with a Subdivision Surface, Location Z keyed as bounces with
Blender's own interpolation (Bézier, auto-clamped handles) or with Vector
handles at the contacts, X keyed 0 -> 3 over the shot; Add layer with every
setting it comes with; sculpts at 12 (stretch), 13 (squash about the bottom)
and 14 (stretch); a null at 70; Solve. Also the frames and the measure
(height over width of the evaluated mesh) the recipe is judged by."""
import bpy
import numpy as np

import blender_support as bs

FIRST, LAST = 1, 72
RADIUS = 0.25
CONTACT = REST = RADIUS  # the ball's centre when its bottom touches the ground
HEIGHTS = [(1, 2.0), (13, CONTACT), (25, 1.2), (37, CONTACT), (46, 0.6), (55, CONTACT), (72, REST)]
CONTACTS, APEXES = (13, 37, 55), (25, 46)
KEYINGS = ("default", "vector")
# Sculpts: (frame, name, height / width, about the bottom)
SCULPTS = ((12, "stretch-before", 1.59, False), (13, "squash", 0.42, True), (14, "stretch-after", 1.48, False))
NULL_FRAME = 70
# The later bounces in pictures (docs/blender.md): before, at and after the contacts, apexes, in-between.
BALL_PICTURE_FRAMES = (37, 41, 46, 50, 55, 56)


def key_bounces(ball, keying):
    scene = bpy.context.scene
    for frame, z in HEIGHTS:
        ball.location.z = z
        ball.keyframe_insert("location", index=2, frame=frame)
    for frame, x in ((FIRST, 0.0), (LAST, 3.0)):
        ball.location.x = x
        ball.keyframe_insert("location", index=0, frame=frame)
    if keying == "vector":  # how animators key a bounce: sharp at the ground
        z = next(fc for fc in ball.animation_data.action.fcurves if fc.data_path == "location" and fc.array_index == 2)
        for kp in z.keyframe_points:
            if int(kp.co[0]) in CONTACTS:
                kp.handle_left_type = kp.handle_right_type = "VECTOR"
        z.update()
    scene.frame_set(FIRST)


def sculpt_to(sculpt, ratio, about_bottom):
    """Volume-keeping: height × s, width × 1/√s, so height / width = ratio (s = ratio^(2/3))."""
    s = ratio ** (2.0 / 3.0)
    mesh = sculpt.data
    bottom = min(v.co.z for v in mesh.vertices) if about_bottom else 0.0
    for v in mesh.vertices:
        v.co.x /= np.sqrt(s)
        v.co.y /= np.sqrt(s)
        v.co.z = bottom + (v.co.z - bottom) * s
    mesh.update()


def build_recipe(keying="default"):
    bs.fresh_file()
    scene = bpy.context.scene
    scene.frame_start, scene.frame_end = FIRST, LAST
    scene.render.fps = 24
    ball = bs.quad_ball(radius=RADIUS)
    assert len(ball.data.vertices) == 98
    bs.add_subdivision(ball, 2)
    key_bounces(ball, keying)
    assert bpy.ops.squashpose.layer_add() == {"FINISHED"}
    layer = ball.squashpose.layers[0]
    for frame, name, ratio, about_bottom in SCULPTS:
        scene.frame_set(frame)
        assert bpy.ops.squashpose.instance_add(name=name) == {"FINISHED"}
        sculpt_to(layer.instances[-1].sculpt_object, ratio, about_bottom)
        assert bpy.ops.squashpose.instance_store() == {"FINISHED"}, ball.squashpose.last_error
    scene.frame_set(NULL_FRAME)
    assert bpy.ops.squashpose.instance_add(null=True, name="rest") == {"FINISHED"}, ball.squashpose.last_error
    assert bpy.ops.squashpose.solve() == {"FINISHED"}, ball.squashpose.last_error
    return ball


def height_over_width(ball, frame):
    """Of the evaluated (subdivided) mesh, object axes: Blender Z over X extent."""
    p = bs.evaluated_world(ball, frame)  # squashpose axes: y up
    return float(np.ptp(p[:, 1]) / np.ptp(p[:, 0]))
