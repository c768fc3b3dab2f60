"""Shared by the Blender tests (they run inside `blender -b --factory-startup`).

Arguments after "--": SQUASHPOSE_CLI OUT_DIR. The environment names the add-on
source folder and the module folder (SQUASHPOSE_ADDON_DIR,
SQUASHPOSE_PYTHON_PATH), since Blender does not read PYTHONPATH."""
import os
import subprocess
import sys
import traceback

import numpy
if not hasattr(numpy, "bool"):
    numpy.bool = bool  # Debian's Blender 3.4 glTF importer still uses numpy.bool
import numpy as np

for path in (os.environ.get("SQUASHPOSE_PYTHON_PATH"), os.environ.get("SQUASHPOSE_ADDON_DIR")):
    if path and path not in sys.path:
        sys.path.insert(0, path)

import bmesh  # noqa: E402
import bpy  # noqa: E402


def args():
    argv = sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else []
    if len(argv) < 2:
        raise SystemExit("usage: blender -b --python TEST.py -- SQUASHPOSE_CLI OUT_DIR")
    os.makedirs(argv[1], exist_ok=True)
    return argv[0], argv[1]


def enable_addon():
    import squashpose_blender
    try:
        squashpose_blender.register()
    except ValueError:
        pass  # already registered
    return squashpose_blender


def run(tests):
    """Runs each test function; prints failures; exits 1 if any failed."""
    failed = 0
    for test in tests:
        try:
            test()
            print(f"PASS {test.__name__}")
        except Exception:  # noqa: BLE001 - report every failure, then exit non-zero
            failed += 1
            print(f"FAIL {test.__name__}")
            traceback.print_exc()
    print(f"{len(tests) - failed}/{len(tests)} passed")
    sys.stdout.flush()
    os._exit(1 if failed else 0)


def fresh_file():
    bpy.ops.wm.read_factory_settings(use_empty=True)


def quad_ball(name="Ball", radius=0.25, cuts=3):
    """A cube subdivided and pushed onto a sphere: all quads."""
    bm = bmesh.new()
    bmesh.ops.create_cube(bm, size=2.0)
    bmesh.ops.subdivide_edges(bm, edges=bm.edges[:], cuts=cuts, use_grid_fill=True)
    for v in bm.verts:
        v.co = v.co.normalized() * radius
    mesh = bpy.data.meshes.new(name)
    bm.to_mesh(mesh)
    bm.free()
    obj = bpy.data.objects.new(name, mesh)
    bpy.context.scene.collection.objects.link(obj)
    bpy.context.view_layer.objects.active = obj
    obj.select_set(True)
    return obj


def add_subdivision(obj, level=2):
    sub = obj.modifiers.new("Subdivision", "SUBSURF")
    sub.levels = sub.render_levels = level
    sub.quality = 6  # adaptive isolation as squashpose's refiner uses it
    sub.use_limit_surface = True
    return sub


def sculpt(obj, inst, scale_xy, scale_z):
    """Deforms the instance's sculpt object as an artist would: squash or stretch about its centre."""
    mesh = inst.sculpt_object.data
    for v in mesh.vertices:
        v.co.x *= scale_xy
        v.co.y *= scale_xy
        v.co.z *= scale_z
    mesh.update()


def evaluated_world(obj, frame):
    """Blender's evaluated mesh at `frame`, world space, converted to squashpose's Y-up, (N, 3)."""
    bpy.context.scene.frame_set(frame)
    depsgraph = bpy.context.evaluated_depsgraph_get()
    ev = obj.evaluated_get(depsgraph)
    mesh = ev.to_mesh()
    co = np.empty(len(mesh.vertices) * 3, dtype=np.float32)
    mesh.vertices.foreach_get("co", co)
    m = np.array(ev.matrix_world)
    ev.to_mesh_clear()
    p = co.reshape(-1, 3).astype(np.float64) @ m[:3, :3].T + m[:3, 3]
    return np.stack([p[:, 0], p[:, 2], -p[:, 1]], axis=1)


WEIGHT_PREFIX = "squashpose: "


def weight_curves(obj):
    """The keyed weights, by their property's name without the prefix ("layer / instance")."""
    return {fc.data_path[2 + len(WEIGHT_PREFIX):-2]: np.array([kp.co[1] for kp in fc.keyframe_points])
            for fc in obj.animation_data.action.fcurves if fc.data_path.startswith(f'["{WEIGHT_PREFIX}')}


def driven_input(obj, name):
    """The modifier input identifier the weight "layer / instance" drives."""
    for fc in obj.animation_data.drivers:
        if fc.driver.variables and fc.driver.variables[0].targets[0].data_path == f'["{WEIGHT_PREFIX}{name}"]':
            return fc.data_path.split('"]["')[1].rstrip('"]')
    raise AssertionError(f"no modifier input is driven by {name}")


def read_obj_vertices(path):
    rows = []
    with open(path) as f:
        for line in f:
            if line.startswith("v "):
                rows.append([float(x) for x in line.split()[1:4]])
    return np.array(rows)


def bake(cli, scene_path, out_dir, level, limit):
    os.makedirs(out_dir, exist_ok=True)
    cmd = [cli, "bake", scene_path, "-o", out_dir, "--formats", "obj", "--level", str(level),
           "--limit" if limit else "--no-limit", "--name", "bake", "--quiet"]
    done = subprocess.run(cmd, capture_output=True, text=True)
    if done.returncode != 0:
        raise AssertionError(f"{' '.join(cmd)} failed: {done.stderr}")


def baked_frame(out_dir, frame):
    return read_obj_vertices(os.path.join(out_dir, f"bake_{frame:04d}.obj"))


def nearest_permutation(ours, theirs, tolerance):
    """Index in `theirs` of each row of `ours`, which must be a bijection within tolerance."""
    order = np.empty(len(ours), dtype=np.int64)
    for start in range(0, len(ours), 512):
        d = np.linalg.norm(ours[start:start + 512, None, :] - theirs[None, :, :], axis=2)
        order[start:start + 512] = d.argmin(axis=1)
    assert len(set(order.tolist())) == len(ours), "the vertex sets do not match one to one"
    worst = np.linalg.norm(ours - theirs[order], axis=1).max()
    assert worst <= tolerance, f"nearest vertices {worst:.3g} apart, above {tolerance:.3g}"
    return order


def compare_every_frame(obj, out_dir, frames, relative, match_order):
    """Blender's evaluated mesh against the bake's OBJ at every frame, to `relative` of the
    frame's bounding-box diagonal; returns the worst distance over that diagonal."""
    order = None
    worst = 0.0
    for frame in frames:
        ours = evaluated_world(obj, frame)
        baked = baked_frame(out_dir, frame)
        tolerance = relative * float(np.linalg.norm(baked.max(axis=0) - baked.min(axis=0)))
        assert ours.shape == baked.shape, f"frame {frame}: Blender has {ours.shape[0]} vertices, bake {baked.shape[0]}"
        if match_order:
            if order is None:
                order = nearest_permutation(ours, baked, tolerance)
            baked = baked[order]
        err = np.linalg.norm(ours - baked, axis=1).max()
        assert err <= tolerance, f"frame {frame}: {err:.3g} from the bake, above {tolerance:.3g}"
        worst = max(worst, err / (tolerance / relative))
    return worst



def export(obj, out, name):
    path = os.path.join(out, name, f"{name}.json")
    bpy.context.view_layer.objects.active = obj
    result = bpy.ops.squashpose.export_scene(filepath=path)
    assert result == {"FINISHED"}, result
    return path


def expect_cage_matches_core(obj, path, frames, relative=1e-5):
    """Subdivision off: Blender's evaluated cage against the exported scene's Rig.evaluate_cage."""
    from squashpose_blender.sp_module import sp
    rig = sp.Rig(sp.load_scene(path), build_refiner=False)
    worst = 0.0
    for frame in frames:
        ours, core = evaluated_world(obj, frame), rig.evaluate_cage(frame)
        scale = np.linalg.norm(np.ptp(core, axis=0))
        err = np.linalg.norm(ours - core, axis=1).max()
        assert err <= relative * scale, f"frame {frame}: {err:.3g} from the core, above {relative * scale:.3g}"
        worst = max(worst, err / scale)
    return worst


def expect_matches_bake(cli, obj, path, frames, level, limit, match_order, relative=1e-5):
    out_dir = os.path.join(os.path.dirname(path), f"bake-{level}")
    bake(cli, path, out_dir, level, limit)
    return compare_every_frame(obj, out_dir, frames, relative, match_order)
