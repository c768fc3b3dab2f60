"""The paper's bouncing ball built in Blender by script: keyed bounces, three
sculpted instances on the first bounce and a null at rest. Solved by the
add-on, exported, baked by the squashpose CLI: Blender's evaluated mesh equals
the bake at every frame, subdivision off and on, to 1e-5 of its bounding box.
Weights outside [0, 1] survive; the result plays with the add-on disabled
after save and reopen."""
import os

import bpy
import numpy as np

import sys
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import blender_support as bs  # noqa: E402

CLI, OUT = bs.args()
addon = bs.enable_addon()
from ball_scene import FIRST, LAST, build_ball  # noqa: E402


def test_subdivision_off_matches_the_core_vertex_for_vertex():
    ball = build_ball()
    ball.modifiers["Subdivision"].show_viewport = False
    path = bs.export(ball, OUT, "ball-cage")
    worst = bs.expect_cage_matches_core(ball, path, range(FIRST, LAST + 1))
    print(f"  cage vs core: worst {worst:.2e} of the bounding box")


def test_subdivision_off_matches_the_cli_bake_at_level_zero():
    ball = build_ball()
    ball.modifiers["Subdivision"].show_viewport = False
    path = bs.export(ball, OUT, "ball-cage-cli")
    bs.expect_matches_bake(CLI, ball, path, range(FIRST, LAST + 1), 0, False, match_order=False)


def test_subdivision_on_matches_the_limit_bake():
    ball = build_ball()
    path = bs.export(ball, OUT, "ball")
    worst = bs.expect_matches_bake(CLI, ball, path, range(FIRST, LAST + 1), 2, True, match_order=True)
    print(f"  level 2 limit: worst {worst:.2e} of the bounding box")


def test_squash_deforms_at_contact_and_weights_leave_zero_to_one():
    ball = build_ball()
    curves = bs.weight_curves(ball)
    assert len(curves) == 3, f"one keyed weight per sculpted instance, got {sorted(curves)}"
    values = np.concatenate(list(curves.values()))
    assert values.min() < -1e-3 or values.max() > 1 + 1e-3, "expected RBF weights outside [0, 1]"
    # The evaluated weight is the keyed value, unclamped, at a frame where it leaves [0, 1].
    name, curve = max(curves.items(), key=lambda kv: np.abs(kv[1] - 0.5).max())
    frame = FIRST + int(np.abs(curve - 0.5).argmax())
    bpy.context.scene.frame_set(frame)
    identifier = bs.driven_input(ball, name)
    driven = ball.evaluated_get(bpy.context.evaluated_depsgraph_get()).modifiers["SquashPose"][identifier]
    assert abs(driven - curve[frame - FIRST]) < 1e-6, (driven, curve[frame - FIRST])
    ball.modifiers["Subdivision"].show_viewport = False
    height = np.ptp(bs.evaluated_world(ball, 15)[:, 1])
    assert abs(height - 0.5 * 0.55) < 1e-4, f"squash height {height} at contact"


def test_plays_the_same_with_the_addon_disabled_after_reopening():
    ball = build_ball()
    before = {f: bs.evaluated_world(ball, f) for f in range(FIRST, LAST + 1)}
    path = os.path.join(OUT, "reopen", "ball.blend")
    os.makedirs(os.path.dirname(path), exist_ok=True)
    bpy.ops.wm.save_as_mainfile(filepath=path)
    addon.unregister()
    try:
        bpy.ops.wm.open_mainfile(filepath=path)
        assert not hasattr(bpy.ops.squashpose, "solve") or not hasattr(bpy.types.Object, "squashpose")
        ball = bpy.data.objects["Ball"]
        for f, positions in before.items():
            after = bs.evaluated_world(ball, f)
            assert np.array_equal(after, positions), f"frame {f} differs after reopening without the add-on"
    finally:
        addon.register()


bs.run([test_subdivision_off_matches_the_core_vertex_for_vertex, test_subdivision_off_matches_the_cli_bake_at_level_zero,
        test_subdivision_on_matches_the_limit_bake,
        test_squash_deforms_at_contact_and_weights_leave_zero_to_one,
        test_plays_the_same_with_the_addon_disabled_after_reopening])
