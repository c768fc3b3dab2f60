"""Edits on a solved ball: an added instance re-solves by itself; re-timing and
disabling re-solve through their properties; coincident poses are refused in
the library's words and change nothing; export -> CLI bake -> import
reproduces the shot."""
import os
import sys

import bpy
import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import blender_support as bs  # noqa: E402
from ball_scene import FIRST, LAST, build_ball  # noqa: E402

CLI, OUT = bs.args()
bs.enable_addon()


weight_curves = bs.weight_curves


def shot(obj):
    return {f: bs.evaluated_world(obj, f) for f in range(FIRST, LAST + 1)}


def test_adding_an_instance_re_solves():
    ball = build_ball()
    before = shot(ball)
    layer = ball.squashpose.layers[0]
    bpy.context.scene.frame_set(27)  # the top of the second bounce, a new pose
    bpy.ops.squashpose.instance_add(name="apex")
    bs.sculpt(ball, layer.instances[-1], 1.1, 0.9)
    assert bpy.ops.squashpose.instance_store() == {"FINISHED"}, ball.squashpose.last_error
    assert len(weight_curves(ball)) == 4
    after = shot(ball)
    assert np.abs(after[27] - before[27]).max() > 1e-3, "the apex sculpt shows at its frame"
    # ... and the whole result is again what the CLI bakes from the exported scene.
    path = bs.export(ball, OUT, "ball-apex")
    bs.expect_matches_bake(CLI, ball, path, range(FIRST, LAST + 1), 2, True, match_order=True)


def test_re_timing_and_disabling_re_solve_by_themselves():
    ball = build_ball()
    layer = ball.squashpose.layers[0]
    curves = weight_curves(ball)
    layer.instances["squash"].frame = 39  # the second contact
    moved = weight_curves(ball)
    assert any(not np.array_equal(curves[k], moved[k]) for k in curves), "re-timing re-solved"
    layer.instances["stretch-after"].enabled = False
    assert len(weight_curves(ball)) == 2, "a disabled instance has no weight"


def test_coincident_poses_are_refused_and_change_nothing():
    ball = build_ball()
    layer = ball.squashpose.layers[0]
    curves, before = weight_curves(ball), shot(ball)
    bpy.context.scene.frame_set(15)
    bpy.ops.squashpose.instance_add(name="squash-again")
    try:
        bpy.ops.squashpose.instance_store()
        raise AssertionError("the store was accepted")
    except RuntimeError as e:  # how a script sees the operator's error report
        report = str(e)
    message = ball.squashpose.last_error
    assert message in report, (message, report)
    assert "squash" in message and "squash-again" in message and "15" in message, message
    from squashpose_blender.sp_module import sp
    try:  # the same words as the library's own refusal
        scene = sp.Scene(sp.Cage(np.eye(3), [3], [0, 1, 2]), frames=(1, 2))
        scene.layers = [sp.Layer("l", sp.PoseSpace(sp.Tracker(), [sp.Feature(sp.FeatureKind.POSITION)]),
                                 [sp.PoseInstance("squash", 1), sp.PoseInstance("squash-again", 1)])]
        sp.Rig(scene, build_refiner=False)
        raise AssertionError("the library accepted coincident poses")
    except sp.InputError as e:
        assert str(e).split(":")[-1].strip()[:20] in message, (str(e), message)
    after_curves, after = weight_curves(ball), shot(ball)
    assert after_curves.keys() == curves.keys()
    assert all(np.array_equal(after_curves[k], curves[k]) for k in curves)
    assert all(np.array_equal(after[f], before[f]) for f in before)
    assert [i.name for i in layer.instances] == ["stretch-before", "squash", "stretch-after", "at-rest"], \
        "the refused instance left the list"
    assert "squash-again" in message and "removed" in message, message
    assert "Ball.squash-again" not in bpy.data.objects


def test_export_bake_import_round_trip():
    ball = build_ball()
    path = bs.export(ball, OUT, "round-trip")
    bake_dir = os.path.join(OUT, "round-trip", "bake-2")
    bs.bake(CLI, path, bake_dir, 2, True)
    bs.fresh_file()
    assert bpy.ops.squashpose.import_scene(filepath=path) == {"FINISHED"}
    imported = bpy.context.active_object
    assert imported.squashpose.last_error == "", imported.squashpose.last_error
    names = [i.name for i in imported.squashpose.layers[0].instances]
    assert names == ["stretch-before", "squash", "stretch-after", "at-rest"], names
    f = imported.squashpose.layers[0].features
    assert [(x.kind, x.use_x, x.use_y, x.use_z) for x in f][:2] == [("POSITION", False, False, True),
                                                                    ("DIRECTION", False, False, True)]
    assert (bpy.context.scene.frame_start, bpy.context.scene.frame_end) == (FIRST, LAST)
    worst = bs.compare_every_frame(imported, bake_dir, range(FIRST, LAST + 1), 1e-5, match_order=True)
    print(f"  imported vs bake: worst {worst:.2e} of the bounding box")


bs.run([test_adding_an_instance_re_solves, test_re_timing_and_disabling_re_solve_by_themselves,
        test_coincident_poses_are_refused_and_change_nothing, test_export_bake_import_round_trip])
