"""The bouncing ball the Blender tests build: keyed bounces, three sculpted
instances on the first bounce (stretch, squash, stretch) and a null at rest."""
import bpy

import blender_support as bs

FIRST, LAST = 1, 72
# (frame, height): a ball dropped from 2 units bouncing twice, then at rest on the ground.
BOUNCES = [(1, 2.0), (15, 0.25), (27, 1.2), (39, 0.25), (48, 0.6), (57, 0.25), (72, 0.25)]


def build_ball(bounces=BOUNCES, new_file=None):
    (new_file or bs.fresh_file)()
    scene = bpy.context.scene
    scene.frame_start, scene.frame_end = FIRST, LAST
    scene.render.fps = 24
    ball = bs.quad_ball()
    for frame, z in bounces:
        ball.location = (0.03 * (frame - 1), 0.0, z)
        ball.keyframe_insert("location", frame=frame)
    for fc in ball.animation_data.action.fcurves:  # contacts are sharp, flights smooth
        for kp in fc.keyframe_points:
            kp.interpolation = "BEZIER" if kp.co[1] > 0.3 else "LINEAR"
    bs.add_subdivision(ball, 2)
    bpy.ops.squashpose.layer_add()
    layer = ball.squashpose.layers[0]
    layer.name = "squash-stretch"
    # This scene's own pose space, whole: the paper's features over the shot's
    # spread with exact weights, which leave [0, 1] (what the playback tests
    # need to see carried unclamped), not a new layer's defaults.
    layer.normalisation, layer.difference, layer.weights = "STDDEV", "CENTRAL", "EXACT"
    layer.features.clear()
    for kind, axes in (("POSITION", "Z"), ("DIRECTION", "Z"), ("SPEED", "XYZ")):
        f = layer.features.add()
        f.kind = kind
        f.use_x, f.use_y, f.use_z = "X" in axes, "Y" in axes, "Z" in axes
    for frame, name, xy, z in ((14, "stretch-before", 0.85, 1.35), (15, "squash", 1.3, 0.55),
                               (16, "stretch-after", 0.9, 1.25)):
        scene.frame_set(frame)
        bpy.ops.squashpose.instance_add(name=name)
        inst = layer.instances[-1]
        bs.sculpt(ball, inst, xy, z)
        assert bpy.ops.squashpose.instance_store() == {"FINISHED"}, ball.squashpose.last_error
    scene.frame_set(70)
    bpy.ops.squashpose.instance_add(name="at-rest", null=True)
    assert ball.squashpose.last_error == "", ball.squashpose.last_error
    return ball
