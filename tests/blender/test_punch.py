"""An armature-deformed cage: a two-bone arm (and a hand bone) throwing a punch,
five instances as in the paper, the tracker on the hand bone's head. The
deltas are added after the armature, before the subdivision; Blender's
evaluated mesh equals the exported scene's bake at every frame."""
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import blender_support as bs  # noqa: E402
from punch_scene import FIRST, LAST, build_punch  # noqa: E402

CLI, OUT = bs.args()
bs.enable_addon()


def test_cage_after_the_armature_matches_the_core():
    arm = build_punch()
    assert [m.type for m in arm.modifiers] == ["ARMATURE", "NODES", "SUBSURF"]
    arm.modifiers["Subdivision"].show_viewport = False
    path = bs.export(arm, OUT, "punch-cage")
    worst = bs.expect_cage_matches_core(arm, path, range(FIRST, LAST + 1))
    print(f"  cage vs core: worst {worst:.2e} of the bounding box")
    # The deltas act: at impact the cage differs from the armature alone.
    arm.modifiers["SquashPose"].show_viewport = False
    plain = bs.evaluated_world(arm, 13)
    arm.modifiers["SquashPose"].show_viewport = True
    assert np.abs(bs.evaluated_world(arm, 13) - plain).max() > 1e-3


def test_cage_matches_the_cli_bake_at_level_zero():
    arm = build_punch()
    arm.modifiers["Subdivision"].show_viewport = False
    path = bs.export(arm, OUT, "punch-cage-cli")
    bs.expect_matches_bake(CLI, arm, path, range(FIRST, LAST + 1), 0, False, match_order=False)


def test_subdivided_arm_matches_the_limit_bake():
    arm = build_punch()
    path = bs.export(arm, OUT, "punch")
    worst = bs.expect_matches_bake(CLI, arm, path, range(FIRST, LAST + 1), 2, True, match_order=True)
    print(f"  level 2 limit: worst {worst:.2e} of the bounding box")


bs.run([test_cage_after_the_armature_matches_the_core, test_cage_matches_the_cli_bake_at_level_zero,
        test_subdivided_arm_matches_the_limit_bake])
