"""Undo of the add-on's operators, in a Blender with a window (under Xvfb:
headless Blender has no window, so Edit > Undo cannot run there). Each
operator is called as the interface calls it (with an undo step); Edit > Undo
brings back the state before it, what plays included, and a solve after the
undo uses the animation of the restored state.

  xvfb-run -a blender --factory-startup --python window_undo.py -- CLI OUT"""
import os
import sys

import bpy
import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import blender_support as bs  # noqa: E402

CLI, OUT = bs.args()


def clear_file():
    """A new file would replace the window this test drives; the objects go instead."""
    for o in list(bpy.data.objects):
        bpy.data.objects.remove(o)


def window_context():
    win = bpy.context.window_manager.windows[0]
    area = next(a for a in win.screen.areas if a.type == "VIEW_3D")
    return bpy.context.temp_override(window=win, screen=win.screen, area=area)


def undoable(operator, **properties):
    """The operator with an undo step, as a button press makes one."""
    result = operator("EXEC_DEFAULT", True, **properties)
    assert result == {"FINISHED"}, result


def ball():
    return bpy.data.objects["Ball"]


def played():
    return np.stack([bs.evaluated_world(ball(), f) for f in (13, 15, 27, 39)])


def test_undo_brings_back_what_each_operator_changed():
    from ball_scene import build_ball
    bs.fresh_file = clear_file
    build_ball()
    bpy.ops.ed.undo_push(message="ball built")
    before_names = [i.name for i in ball().squashpose.layers[0].instances]
    before = played()
    layer = ball().squashpose.layers[0]
    layer.active_instance = 1
    undoable(bpy.ops.squashpose.instance_delete)
    assert len(ball().squashpose.layers[0].instances) == 3
    assert np.abs(played() - before).max() > 1e-3
    bpy.ops.ed.undo()
    assert [i.name for i in ball().squashpose.layers[0].instances] == before_names
    assert np.array_equal(played(), before), "the deleted instance plays again"
    assert bpy.data.objects.get("Ball.squash") is not None, "its sculpt object is back"
    # Keys edited, solved, undone: a Store after the undo solves with the restored keys.
    z = next(fc for fc in ball().animation_data.action.fcurves if fc.data_path == "location" and fc.array_index == 2)
    z.keyframe_points[2].co[1] = 1.8
    z.update()
    bpy.ops.ed.undo_push(message="keys edited")
    undoable(bpy.ops.squashpose.solve)
    edited = played()
    bpy.ops.ed.undo()
    bpy.ops.ed.undo()
    assert np.array_equal(played(), before)
    ball().squashpose.layers[0].active_instance = 1
    bpy.context.view_layer.objects.active = ball()
    undoable(bpy.ops.squashpose.instance_store)
    assert np.abs(played() - before).max() < 1e-6, "the Store solved with the undone keys"
    assert np.abs(edited - before).max() > 1e-3
    undoable(bpy.ops.squashpose.layer_add)
    assert len(ball().squashpose.layers) == 2
    bpy.ops.ed.undo()
    assert len(ball().squashpose.layers) == 1


def main():
    with window_context():
        bs.enable_addon()
        bs.run([test_undo_brings_back_what_each_operator_changed])


bpy.app.timers.register(main, first_interval=0.1)  # once the window is up
