"""The zip a user gets works: installed from the zip into a fresh Blender user
folder (BLENDER_USER_SCRIPTS, removed by ctest before Blender starts) through Blender's own "Install
add-on", enabled through the preferences, it solves the bouncing ball, and the
result is what the CLI bakes from the exported scene. Nothing of the source or
build tree is on sys.path: the add-on and the module are the zip's.

  BLENDER_USER_SCRIPTS=DIR blender -b --factory-startup --python addon_zip_install.py -- CLI OUT ZIP"""
import glob
import os
import sys

import addon_utils
import bpy

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import blender_support as bs  # noqa: E402

CLI, OUT = bs.args()
ZIP = sys.argv[sys.argv.index("--") + 3]
USER = os.environ["BLENDER_USER_SCRIPTS"]


def test_the_zip_installs_enables_and_solves():
    assert "squashpose_blender" not in sys.modules
    for path in sys.path:  # the tests' own folder only: no add-on or module from the trees
        assert not os.path.exists(os.path.join(path, "squashpose_blender")), path
        assert not glob.glob(os.path.join(path, "squashpose*.so")), path
    assert not os.path.exists(USER), "ctest empties the user folder before Blender starts"
    os.makedirs(USER)
    assert bpy.ops.preferences.addon_install(filepath=ZIP) == {"FINISHED"}
    installed = os.path.join(USER, "addons", "squashpose_blender")
    assert os.path.isdir(installed), os.listdir(USER)
    assert bpy.ops.preferences.addon_enable(module="squashpose_blender") == {"FINISHED"}
    assert addon_utils.check("squashpose_blender") == (True, True)
    import squashpose_blender
    from squashpose_blender.sp_module import sp
    assert os.path.realpath(squashpose_blender.__file__).startswith(os.path.realpath(installed))
    assert os.path.realpath(sp.__file__).startswith(os.path.realpath(installed)), sp.__file__

    from ball_scene import FIRST, LAST, build_ball
    # A new file as a user starts one (File > New keeps the preferences; the
    # other tests' factory reset would also reset the add-ons).
    bs.fresh_file = lambda: bpy.ops.wm.read_homefile(use_empty=True)
    ball = build_ball()
    assert addon_utils.check("squashpose_blender") == (True, True)
    assert ball.modifiers.get("SquashPose") is not None, [m.name for m in ball.modifiers]
    path = bs.export(ball, OUT, "ball-from-zip")
    bs.expect_matches_bake(CLI, ball, path, range(FIRST, LAST + 1), 2, True, match_order=True)


bs.run([test_the_zip_installs_enables_and_solves])
