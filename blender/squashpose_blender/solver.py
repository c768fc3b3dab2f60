"""Solve: sample Blender's evaluated animation, build the squashpose scene,
compile it in the C++ core, and write the result (result.py). Everything that
can fail happens before anything is written, so a refused solve (coincident
poses, a bad σ) changes nothing; its message is the library's own, kept in
Object.squashpose.last_error for the panel."""
import time

import bpy
import numpy as np

_shots = {}        # object name -> the last sampled BlenderShot, reused by edits of the add-on's own data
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


def solve(context, obj, resample=True):
    """Returns None on success, else the error message (nothing written)."""
    from . import result, sampling, scene_build
    from .sp_module import sp
    settings = obj.squashpose
    try:
        start = time.perf_counter()
        shot = _shots.get(obj.name) if not resample else None
        if shot is None or (shot.first, shot.last) != sampling.frame_range(context.scene):
            shot = sampling.sample_shot(context, obj)
            _shots[obj.name] = shot
        sampled = time.perf_counter()
        scene, mapping = scene_build.build_scene(obj, shot)
        built = time.perf_counter()
        rig = sp.Rig(scene, build_refiner=False)
        samples = rig.sample(scene)
        solved = time.perf_counter()
    except (ValueError, sp.InputError) as e:  # InputError is a ValueError; ours are too
        settings.last_error = str(e)
        return str(e)
    terms, columns = [], []
    for k, (layer, instances) in enumerate(mapping):
        for column, scene_index in enumerate(rig.instance_scene_indices(k)):
            inst = instances[scene_index]
            if not inst.is_null:
                terms.append((f"{layer.name} / {inst.name}", scene_build.delta_attribute(inst)))
                columns.append(samples[k]["alphas"][:, column])
        d = rig.diagnostics(k)
        layer.used_sigma, layer.suggested_sigma = d["sigma"], d["suggested_sigma"]
        layer.condition = d["condition_estimate"]
        layer.warnings = "\n".join(d["warnings"])
    weights = np.stack(columns, axis=1) if columns else np.zeros((shot.frame_count, 0))
    result.write_result(obj, shot.first, terms, weights)
    settings.last_error = ""
    settings.solved = True
    done = time.perf_counter()
    timings.update(sample=sampled - start if resample else 0.0, build=built - sampled, core=solved - built,
                   write=done - solved, total=done - start)
    return None


def resolve_after_edit(obj):
    """Called by property updates: re-solves with the samples already taken."""
    if _suspended[0] or obj is None or not obj.squashpose.solved:
        return
    solve(bpy.context, obj, resample=obj.name not in _shots)
