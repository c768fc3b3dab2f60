"""Blender's application handlers the add-on runs while it is enabled (none
is left in the .blend: a file plays without them).

- A file read (File ▸ New, Open, Revert) or an undo step: the kept samples
  describe another file or another state, so they are forgotten.
- After a depsgraph update:
  * a sculpt object whose mesh changed is stored again on its cage at once
    ("live": the cage shows the edit without Store), at most every
    LIVE_INTERVAL seconds, the last change of a burst caught by a timer;
  * a solved cage whose animation changed (its keys or those of what moves
    it) is marked stale, and with auto_resample sampled again and solved."""
import time

import bpy

from . import solver

LIVE_INTERVAL = 0.1  # seconds between two live updates of one sculpt
_last_live = {}      # sculpt object name -> time of its last live update
_busy = [False]      # the handler's own writes cause depsgraph updates


@bpy.app.handlers.persistent
def forget_samples(*_args):
    solver.forget_samples()
    _last_live.clear()


def _cages(scene):
    return [o for o in scene.objects if o.type == "MESH" and len(o.squashpose.layers)]


def _live_update(context, sculpt):
    from . import instances
    cage = sculpt.squashpose.sculpt_of
    if cage is None or not cage.squashpose.live:
        return
    layer, inst = next(((l, i) for l in cage.squashpose.layers for i in l.instances
                        if i.sculpt_object == sculpt), (None, None))
    if inst is None:
        return
    now = time.perf_counter()
    if now - _last_live.get(sculpt.name, -1e9) < LIVE_INTERVAL:
        if not bpy.app.timers.is_registered(_deferred):
            bpy.app.timers.register(_deferred, first_interval=LIVE_INTERVAL)
        _pending.add(sculpt.name)
        return
    _last_live[sculpt.name] = now
    was_stored = inst.stored
    try:
        instances.store(cage, inst)
    except ValueError as e:
        cage.squashpose.last_error = str(e)
        return
    if not was_stored and cage.squashpose.solved:  # a new column of weights
        if solver.solve(context, cage, resample=False):
            instances.unstore(cage, inst)  # refused: Store will say so and remove it
    cage.update_tag()


_pending = set()


def _deferred():
    names = list(_pending)
    _pending.clear()
    for name in names:
        sculpt = bpy.data.objects.get(name)
        if sculpt is not None:
            _last_live.pop(name, None)
            _run(lambda: _live_update(bpy.context, sculpt))
    return None


def _run(action):
    if _busy[0]:
        return
    _busy[0] = True
    try:
        action()
    finally:
        _busy[0] = False


def _check_stale(context, scene):
    for cage in _cages(scene):
        s = cage.squashpose
        if not s.solved or s.stale or not solver.is_stale(context, cage):
            continue
        if s.auto_resample:
            solver.solve(context, cage, resample=True)
        else:
            s.stale = True


@bpy.app.handlers.persistent
def after_update(scene, depsgraph):
    if _busy[0]:
        return
    context = bpy.context
    edited, animation = [], False
    for update in depsgraph.updates:
        original = update.id.original if hasattr(update.id, "original") else update.id
        if isinstance(original, bpy.types.Object) and update.is_updated_geometry \
                and original.squashpose.sculpt_of is not None:
            edited.append(original)
        elif isinstance(original, bpy.types.Action):
            animation = True
    for sculpt in edited:
        _run(lambda: _live_update(context, sculpt))
    if animation:
        _run(lambda: _check_stale(context, scene))


HANDLERS = ((bpy.app.handlers.load_pre, forget_samples), (bpy.app.handlers.load_post, forget_samples),
            (bpy.app.handlers.undo_post, forget_samples), (bpy.app.handlers.redo_post, forget_samples),
            (bpy.app.handlers.depsgraph_update_post, after_update))


def register():
    for handlers, fn in HANDLERS:
        if fn not in handlers:
            handlers.append(fn)


def unregister():
    for handlers, fn in HANDLERS:
        if fn in handlers:
            handlers.remove(fn)
