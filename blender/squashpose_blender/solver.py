"""Solve: sample Blender's evaluated animation, build the squashpose scene,
compile it in the C++ core, and write the result (result.py). Everything that
can fail happens before anything is written, so a refused solve (coincident
poses, a bad σ) changes nothing; its message is the library's own, kept in
Object.squashpose.last_error for the panel.

The sampled animation is kept between solves so that an edit of the add-on's
own data (σ, an instance's frame, a Store) re-solves at once. It is kept per
object for the current file only (handlers.py forgets it when a file is read
or an undo step is loaded) and used only while it still describes the object:
the same object in memory and the same keys (sampling.animation_fingerprint);
anything else samples again."""
import time

import bpy
import numpy as np

_shots = {}        # object name -> (object pointer, the last sampled BlenderShot)
_suspended = [0]   # > 0 while an operator makes several edits at once
timings = {}       # parts of the last solve, seconds (for the benchmark)


class suspended:
    """Edits inside re-solve once, at the end, by the operator's own call."""
    def __enter__(self):
        _suspended[0] += 1

    def __exit__(self, *exc):
        _suspended[0] -= 1


def forget_samples(obj=None):
    if obj is None:
        _shots.clear()
    else:
        _shots.pop(obj.name, None)


def cached_shot(context, obj):
    """The kept samples of obj if they still describe its animation over the scene's range, else None."""
    from . import sampling
    pointer, shot = _shots.get(obj.name, (None, None))
    if shot is None or pointer != obj.as_pointer():
        return None
    if (shot.first, shot.last) != sampling.frame_range(context.scene) or shot.fps != sampling.fps_of(context.scene):
        return None
    if shot.fingerprint != sampling.animation_fingerprint(obj):
        return None
    return shot


def is_stale(context, obj):
    """True when the object was solved from samples that no longer describe its animation."""
    return obj.squashpose.solved and cached_shot(context, obj) is None


def _solve_space(obj, shot, space, spent):
    """(mapping, rig, samples) for the enabled layers of one space; adds to spent["build"], ["core"]."""
    from . import scene_build
    from .sp_module import sp
    start = time.perf_counter()
    scene, mapping = scene_build.build_scene(obj, shot, space)
    built = time.perf_counter()
    rig = sp.Rig(scene, build_refiner=False)
    samples = rig.sample(scene)
    spent["build"] += built - start
    spent["core"] += time.perf_counter() - built
    return mapping, rig, samples


def _report(layer, rig, k, samples):
    from . import diagnostics
    d = rig.diagnostics(k)
    layer.used_sigma, layer.suggested_sigma = d["sigma"], d["suggested_sigma"]
    layer.condition = d["condition_estimate"]
    layer.warnings = "\n".join(d["warnings"])
    layer.flagged_frames = diagnostics.flagged_frames(rig, k, d, samples)


def solve(context, obj, resample=True):
    """Returns None on success, else the error message (nothing written)."""
    from . import instances, result, sampling, scene_build
    from .sp_module import sp
    settings = obj.squashpose
    try:
        start = time.perf_counter()
        shot = None if resample else cached_shot(context, obj)
        resampled = shot is None
        if shot is None:
            shot = sampling.sample_shot(context, obj)
        sampled = time.perf_counter()
        spent = {"build": 0.0, "core": 0.0}
        solved_spaces = [_solve_space(obj, shot, space, spent) for space in scene_build.spaces_of(obj)]
        solved = time.perf_counter()
    except (ValueError, sp.InputError) as e:  # InputError is a ValueError; ours are too
        settings.last_error = str(e)
        return str(e)
    _shots[obj.name] = (obj.as_pointer(), shot)
    terms = []
    for mapping, rig, samples in solved_spaces:
        for k, (layer, layer_instances) in enumerate(mapping):
            for column, scene_index in enumerate(rig.instance_scene_indices(k)):
                inst = layer_instances[scene_index]
                if not inst.is_null:
                    terms.append(result.Term(layer, inst, samples[k]["alphas"][:, column]))
            _report(layer, rig, k, samples[k])
    result.write_result(obj, shot.first, shot.frame_count, terms)
    instances.follow_names(obj)
    settings.last_error = ""
    settings.solved = True
    settings.stale = False
    done = time.perf_counter()
    timings.update(sample=sampled - start if resampled else 0.0, build=spent["build"], core=spent["core"],
                   write=done - solved, total=done - start)
    return None


def resolve_after_edit(obj):
    """Called by property updates: re-solves, with the samples already taken while they still hold."""
    if _suspended[0] or obj is None or not obj.squashpose.solved:
        return
    solve(bpy.context, obj, resample=False)
