"""An animator's session with the add-on, through its operators: files read
between solves, Speed's axis toggles, sculpt objects kept out of renders,
creases, renames and refusals, the weights in the Graph Editor with an
influence and a mute, live sculpting, a stale solve, pose spaces, masks and
mirror, the panel, undo (Edit > Undo itself: window_undo.py). Each check fails on the add-on as it was before these."""
import os
import sys
import time

import bpy
import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import blender_support as bs  # noqa: E402
from ball_scene import BOUNCES, FIRST, LAST, build_ball  # noqa: E402

CLI, OUT = bs.args()
addon = bs.enable_addon()
from squashpose_blender.sp_module import sp  # noqa: E402


def new_file():
    """File > New as a user does it (the add-on stays enabled)."""
    bpy.ops.wm.read_homefile(use_empty=True)


def solve():
    assert bpy.ops.squashpose.solve() == {"FINISHED"}, bpy.context.active_object.squashpose.last_error


def played(obj):
    """The evaluated cage (subdivision off) at every third frame: what the solve made play."""
    return np.stack([cage_at(obj, f) for f in range(FIRST, LAST + 1, 3)])


def test_samples_are_the_current_files_after_file_new_and_open():
    build_ball(new_file=new_file)
    path = os.path.join(OUT, "files", "first.blend")
    os.makedirs(os.path.dirname(path), exist_ok=True)
    bpy.ops.wm.save_as_mainfile(filepath=path)
    # File > New, another "Ball" dropped from higher: each Store solves with its own motion.
    higher = [(f, z * 1.8 if z > 0.3 else z) for f, z in BOUNCES]
    ball = build_ball(higher, new_file=new_file)
    stored = played(ball)
    solve()
    worst = np.abs(played(ball) - stored).max()
    assert worst < 1e-6, f"Store solved with another file's motion: {worst:.3g} from a fresh Solve"
    # File > Open the first file, add a null: solved with that file's ball.
    bpy.ops.wm.open_mainfile(filepath=path)
    ball = bpy.data.objects["Ball"]
    bpy.context.view_layer.objects.active = ball
    bpy.context.scene.frame_set(27)
    assert bpy.ops.squashpose.instance_add(null=True, name="apex") == {"FINISHED"}, ball.squashpose.last_error
    added = played(ball)
    solve()
    worst = np.abs(played(ball) - added).max()
    assert worst < 1e-6, f"the null solved with another file's motion: {worst:.3g} from a fresh Solve"


def test_speed_axis_toggles_reach_the_library():
    ball = build_ball()
    before = bs.weight_curves(ball)
    speed = next(f for f in ball.squashpose.layers[0].features if f.kind == "SPEED")
    speed.use_x = False
    speed.use_y = False  # re-solves by itself: Speed is now the length of the vertical velocity
    after = bs.weight_curves(ball)
    assert any(np.abs(after[k] - before[k]).max() > 1e-3 for k in before), "the toggles changed nothing"
    # The library's own answer for the same scene with the speed masked to squashpose's y.
    path = bs.export(ball, OUT, "speed-mask")
    scene = sp.load_scene(path)
    assert [f.mask for f in scene.layers[0].pose_space.features if f.kind == sp.FeatureKind.SPEED] == ["y"]
    layers = scene.layers
    features = layers[0].pose_space.features
    features[2] = sp.Feature(sp.FeatureKind.SPEED, "xyz")
    space = layers[0].pose_space
    space.features = features
    layers[0].pose_space = space
    scene.layers = layers
    unmasked = sp.Rig(scene, build_refiner=False).sample(scene)[0]["alphas"]
    masked = sp.Rig(sp.load_scene(path), build_refiner=False).sample(sp.load_scene(path))[0]["alphas"]
    names = [f"squash-stretch / {n}" for n in ("stretch-before", "squash", "stretch-after")]
    for column, name in enumerate(names):
        assert np.allclose(after[name], masked[:, column], atol=1e-6), name
        assert np.allclose(before[name], unmasked[:, column], atol=1e-6), name


def render_pixels(scene, name):
    scene.render.filepath = os.path.join(OUT, "render", name)
    bpy.ops.render.render(write_still=True)
    image = bpy.data.images.load(scene.render.filepath)
    pixels = np.array(image.pixels[:])
    bpy.data.images.remove(image)
    return pixels


def setup_render(scene):
    scene.render.engine = "BLENDER_WORKBENCH"
    scene.render.resolution_x, scene.render.resolution_y, scene.render.resolution_percentage = 96, 64, 100
    scene.render.image_settings.file_format = "PNG"
    camera = bpy.data.objects.new("Camera", bpy.data.cameras.new("Camera"))
    scene.collection.objects.link(camera)
    scene.camera = camera
    camera.data.type, camera.data.ortho_scale = "ORTHO", 3.0
    camera.location, camera.rotation_euler = (0.4, -6.0, 0.6), (np.pi / 2, 0.0, 0.0)


def test_sculpt_objects_are_hidden_and_not_rendered():
    ball = build_ball()
    scene = bpy.context.scene
    sculpts = [i.sculpt_object for i in ball.squashpose.layers[0].instances if i.sculpt_object]
    assert len(sculpts) == 3
    assert all(s.hide_render and s.hide_viewport for s in sculpts)
    collection = sculpts[0].users_collection[0]
    assert all(s.users_collection == (collection,) for s in sculpts) and collection not in ball.users_collection
    assert collection.hide_render
    assert bpy.context.view_layer.layer_collection.children[collection.name].exclude
    setup_render(scene)
    scene.frame_set(15)
    render_pixels(scene, "warm-up.png")  # the first render of a session differs by 1/255 in a few pixels
    with_sculpts = render_pixels(scene, "with-sculpts.png")
    # The test can fail: the same sculpts shown and renderable appear in the picture.
    bpy.context.view_layer.layer_collection.children[collection.name].exclude = False
    collection.hide_render = False
    for s in sculpts:
        s.hide_render = s.hide_viewport = False
    shown = render_pixels(scene, "sculpts-shown.png")
    assert np.abs(shown - with_sculpts).max() > 0.1, "the sculpts would be visible in this picture"
    for s in sculpts:
        bpy.data.objects.remove(s)
    without = render_pixels(scene, "without-sculpts.png")
    assert np.abs(with_sculpts - without).max() == 0.0, "the render differs from the one without sculpt objects"


def test_editing_shows_one_sculpt_and_store_hides_it():
    ball = build_ball()
    layer = ball.squashpose.layers[0]
    layer.active_instance = 1
    assert bpy.ops.squashpose.instance_edit() == {"FINISHED"}
    squash = layer.instances[1].sculpt_object
    assert bpy.context.active_object == squash and bpy.context.scene.frame_current == layer.instances[1].frame
    assert not squash.hide_viewport and squash.hide_render
    assert all(i.sculpt_object.hide_viewport for i in layer.instances if i.sculpt_object and i.sculpt_object != squash)
    assert bpy.ops.squashpose.instance_store() == {"FINISHED"}  # the panel follows the sculpt to its cage
    assert squash.hide_viewport and bpy.context.active_object == ball


def creased_cube(crease, corner=None):
    bs.fresh_file()
    bpy.ops.mesh.primitive_cube_add(size=1.0)
    cube = bpy.context.active_object
    import bmesh
    bm = bmesh.new()  # as Blender's Edge Crease tool writes them (Blender 3.4)
    bm.from_mesh(cube.data)
    edge_layer = bm.edges.layers.crease.verify()
    for e in bm.edges:
        e[edge_layer] = crease
    if corner is not None:
        vertex_layer = bm.verts.layers.crease.verify()
        bm.verts.ensure_lookup_table()
        bm.verts[corner][vertex_layer] = 1.0
    bm.to_mesh(cube.data)
    bm.free()
    bpy.context.scene.frame_start, bpy.context.scene.frame_end = 1, 2
    cube.keyframe_insert("location", frame=1)
    cube.location.z = 0.5
    cube.keyframe_insert("location", frame=2)
    bs.add_subdivision(cube, 2)
    return cube


def test_creases_go_to_the_cage_and_back():
    for crease, corner, name in ((1.0, None, "creased-cube"), (0.5, 3, "half-creased-cube")):
        cube = creased_cube(crease, corner)
        path = bs.export(cube, OUT, name)
        cage = sp.load_scene(path).cage
        assert len(cage.creases) == 12, cage.creases
        assert all(abs(s - 10.0 * crease ** 2) < 1e-5 for _, _, s in cage.creases), cage.creases
        assert [v for v, _ in cage.corners] == ([] if corner is None else [corner])
        worst = bs.expect_matches_bake(CLI, cube, path, range(1, 3), 2, True, match_order=True, relative=1e-4)
        print(f"  {name}: Blender vs bake at level 2, worst {worst:.2e} of the diagonal")
        bs.fresh_file()
        assert bpy.ops.squashpose.import_scene(filepath=path) == {"FINISHED"}
        imported = bpy.context.active_object.data
        values = np.empty(len(imported.edges), dtype=np.float32)
        imported.edge_creases[0].data.foreach_get("value", values)
        assert np.allclose(values, crease, atol=1e-6), values
        if corner is not None:
            corners = np.empty(len(imported.vertices), dtype=np.float32)
            imported.vertex_creases[0].data.foreach_get("value", corners)
            assert corners[corner] == 1.0 and np.count_nonzero(corners) == 1, corners


def test_renames_and_refusals():
    ball = build_ball()
    groups = {g.name for g in bpy.data.node_groups}
    ball.name = "Bouncer"
    solve()
    assert ball.modifiers["SquashPose"].node_group.name == "SquashPose Bouncer"
    assert {g.name for g in bpy.data.node_groups} == (groups - {"SquashPose Ball"}) | {"SquashPose Bouncer"}
    assert all(g.users for g in bpy.data.node_groups), "an orphaned node group"
    layer = ball.squashpose.layers[0]
    layer.instances["squash"].name = "impact"
    assert layer.instances["impact"].sculpt_object.name == "Bouncer.impact"
    names = sorted(i.sculpt_object.name for i in layer.instances if i.sculpt_object)
    assert names == ["Bouncer.impact", "Bouncer.stretch-after", "Bouncer.stretch-before"], names
    assert "squash-stretch / impact" in bs.weight_curves(ball)
    # A null at the pose of another null is refused and leaves the list.
    bpy.context.scene.frame_set(70)
    try:
        bpy.ops.squashpose.instance_add(null=True, name="rest-again")
        raise AssertionError("the coincident null was accepted")
    except RuntimeError as e:
        assert "rest-again" in str(e) and "removed" in str(e), str(e)
    assert "rest-again" not in layer.instances


def test_old_files_tracker_group_reads_as_centroid():
    ball = build_ball()
    layer = ball.squashpose.layers[0]
    layer.tracker = "CENTROID"
    assert layer["tracker"] == 2, "Blender stores an enum as its number; GROUP was number 2"
    layer["tracker"] = 2  # what a file saved when the item was called GROUP holds
    assert layer.tracker == "CENTROID"


def cage_at(obj, frame):
    obj.modifiers["Subdivision"].show_viewport = False
    try:
        return bs.evaluated_world(obj, frame)
    finally:
        obj.modifiers["Subdivision"].show_viewport = True


def test_weights_in_the_graph_editor_influence_and_mute():
    ball = build_ball()
    layer = ball.squashpose.layers[0]
    curves = bs.weight_curves(ball)
    assert sorted(curves) == [f"squash-stretch / {n}" for n in ("squash", "stretch-after", "stretch-before")]
    assert all(len(c) == LAST - FIRST + 1 for c in curves.values())
    from squashpose_blender import result
    bpy.context.scene.frame_set(15)
    squash = layer.instances["squash"]
    assert abs(ball["squashpose: squash-stretch / squash"] - curves["squash-stretch / squash"][15 - FIRST]) < 1e-6
    assert abs(result.weight_at(ball, layer, squash, 15) - curves["squash-stretch / squash"][15 - FIRST]) < 1e-6
    ball.squashpose.mute = True
    plain = cage_at(ball, 15)
    ball.squashpose.mute = False
    full = cage_at(ball, 15)
    assert np.abs(full - plain).max() > 1e-2
    for inst in layer.instances:
        inst.influence = 0.5
    half = cage_at(ball, 15)
    assert np.allclose(half - plain, 0.5 * (full - plain), atol=1e-5), "influence 0.5 halves the effect"
    # The Graph Editor's edit of a weight curve is what plays.
    for inst in layer.instances:
        inst.influence = 1.0
    fc = ball.animation_data.action.fcurves.find('["squashpose: squash-stretch / squash"]')
    for kp in fc.keyframe_points:
        kp.co[1] = 0.0
    fc.update()
    without_squash = cage_at(ball, 15)
    assert np.abs(without_squash - full).max() > 1e-2


def test_live_sculpt_shows_on_the_cage_before_store():
    ball = build_ball()
    layer = ball.squashpose.layers[0]
    layer.active_instance = 1
    before = cage_at(ball, 15)
    assert bpy.ops.squashpose.instance_edit() == {"FINISHED"}
    mesh = layer.instances[1].sculpt_object.data
    from squashpose_blender import handlers
    time.sleep(handlers.LIVE_INTERVAL)  # a stroke after the last one (closer ones wait for a timer)
    for v in mesh.vertices:
        v.co.z *= 0.5  # squashed further
    mesh.update()
    bpy.context.view_layer.update()
    live = cage_at(ball, 15)
    assert np.ptp(live[:, 1]) < np.ptp(before[:, 1]) - 0.05, (np.ptp(live[:, 1]), np.ptp(before[:, 1]))
    assert bpy.ops.squashpose.instance_store() == {"FINISHED"}
    assert np.allclose(cage_at(ball, 15), live, atol=1e-6)


def test_an_edit_of_the_keys_marks_the_solve_stale():
    ball = build_ball()
    s = ball.squashpose
    assert not s.stale
    before = bs.weight_curves(ball)
    z = next(fc for fc in ball.animation_data.action.fcurves if fc.data_path == "location" and fc.array_index == 2)
    z.keyframe_points[2].co[1] = 1.6  # the second apex higher
    z.update()
    bpy.context.view_layer.update()
    assert s.stale, "an edit of the keys marks the solve stale"
    assert all(np.array_equal(before[k], v) for k, v in bs.weight_curves(ball).items()), "nothing re-solved yet"
    # An edit that re-solves (a null) uses the keys as they are now, as Solve does.
    bpy.context.scene.frame_set(27)
    assert bpy.ops.squashpose.instance_add(null=True, name="apex") == {"FINISHED"}, s.last_error
    assert not s.stale
    with_null = bs.weight_curves(ball)
    assert any(np.abs(with_null[k] - before[k]).max() > 1e-3 for k in before)
    solve()  # the panel's "Sample again"
    assert all(np.allclose(with_null[k], v, atol=1e-9) for k, v in bs.weight_curves(ball).items())
    s.auto_resample = True
    z.keyframe_points[2].co[1] = 1.0
    z.update()
    bpy.context.view_layer.update()
    assert not s.stale
    automatic = bs.weight_curves(ball)
    solve()
    assert all(np.allclose(automatic[k], v, atol=1e-9) for k, v in bs.weight_curves(ball).items())


def test_pose_features_in_parent_space():
    ball = build_ball()
    reference = bs.weight_curves(ball)  # the ball's own motion, no parent
    cart = bpy.data.objects.new("Cart", None)
    bpy.context.scene.collection.objects.link(cart)
    for frame, x, angle in ((FIRST, 0.0, 0.0), (LAST, 6.0, 0.6)):
        cart.location, cart.rotation_euler = (x, 0.0, 0.0), (0.0, 0.0, angle)
        cart.keyframe_insert("location", frame=frame)
        cart.keyframe_insert("rotation_euler", frame=frame)
    ball.parent = cart
    solve()
    world = bs.weight_curves(ball)
    assert any(np.abs(world[k] - reference[k]).max() > 1e-3 for k in world), "the cart moves the ball in world"
    ball.squashpose.layers[0].space = "PARENT"
    parent = bs.weight_curves(ball)
    for k in parent:
        # Blender's matrices are float32: the cart's inverse is exact to about 1e-7, weights to 1e-5.
        assert np.allclose(parent[k], reference[k], atol=1e-4), f"{k}: in the cart's space the bounce is the same"
    ball.squashpose.layers[0].space = "LOCAL"  # the origin never moves in its own space
    assert ball.squashpose.last_error, "an origin tracker has no motion in the object's own space"


def test_vertex_group_mask_and_mirror():
    ball = build_ball()
    layer = ball.squashpose.layers[0]
    inst = layer.instances["squash"]
    raw = bs_delta(ball, inst)
    top = ball.vertex_groups.new(name="top")
    co = np.array([v.co for v in ball.data.vertices])
    top.add([i for i in range(len(co)) if co[i, 2] > 0], 1.0, "REPLACE")
    inst.vertex_group = "top"
    masked = bs_delta(ball, inst)
    inside = co[:, 2] > 0
    assert np.allclose(masked[inside], raw[inside]) and np.abs(masked[~inside]).max() == 0.0
    inst.vertex_group = ""
    # An asymmetric sculpt: the +X half pulled out.
    mesh = inst.sculpt_object.data
    for v in mesh.vertices:
        if v.co.x > 1e-6:
            v.co.x += 0.1
    mesh.update()
    layer.active_instance = list(layer.instances).index(inst)
    assert bpy.ops.squashpose.instance_store() == {"FINISHED"}
    sculpted = bs_delta(ball, inst)
    from squashpose_blender import shape_edits
    partner, _, _ = shape_edits.mirror_partners(ball.data)
    assert np.allclose(co[partner] * [-1, 1, 1], co, atol=1e-6)
    inst.mirror = "MIRROR_X"
    mirrored = bs_delta(ball, inst)
    assert np.allclose(mirrored, sculpted[partner] * [-1, 1, 1], atol=1e-6)
    assert np.abs(mirrored - sculpted).max() > 0.05
    inst.mirror = "SYMMETRISE"
    symmetric = bs_delta(ball, inst)
    assert np.allclose(symmetric, symmetric[partner] * [-1, 1, 1], atol=1e-6)
    positive = co[:, 0] > 1e-6
    assert np.allclose(symmetric[positive], sculpted[positive], atol=1e-6)


def bs_delta(obj, inst):
    from squashpose_blender import scene_build
    return scene_build.read_delta(obj.data, inst)


class CheckingLayout:
    """Stands in for Blender's UILayout (headless Blender draws no panel): every property and
    operator the panel names must exist, and an operator's settings must be its own."""
    def __init__(self, log):
        self.log = log

    def __getattr__(self, name):  # row, column, box, separator, ...: a sub-layout
        return lambda *args, **kwargs: CheckingLayout(self.log)

    def prop(self, data, name, **kwargs):
        assert name in data.bl_rna.properties, f"{data.bl_rna.identifier} has no property {name}"
        self.log.append(name)

    def prop_search(self, data, name, search_data, search_name, **kwargs):
        self.prop(data, name)
        assert search_name in search_data.bl_rna.properties, search_name

    def template_list(self, list_type, list_id, data, name, active_data, active_name, **kwargs):
        self.prop(data, name)
        self.prop(active_data, active_name)
        ui_list = getattr(bpy.types, list_type)
        for item in getattr(data, name):
            ui_list.draw_item(None, bpy.context, CheckingLayout(self.log), data, item, 0, active_data, active_name)

    def operator(self, idname, **kwargs):
        module, name = idname.split(".")
        rna = getattr(getattr(bpy.ops, module), name).get_rna_type()
        self.log.append(idname)

        class Settings:
            def __setattr__(self, key, value):
                assert key in rna.properties, f"{idname} has no setting {key}"
        return Settings()

    def label(self, text="", **kwargs):
        self.log.append(text)


def draw_panel():
    from squashpose_blender import ui
    log = []
    methods = {k: v for k, v in vars(ui.SQUASHPOSE_PT_panel).items() if k.startswith("draw")}
    panel = type("Panel", (), dict(methods, layout=CheckingLayout(log)))()
    assert ui.SQUASHPOSE_PT_panel.poll(bpy.context)
    ui.SQUASHPOSE_PT_panel.draw(panel, bpy.context)
    return log


def test_the_panel_draws_in_every_state():
    ball = build_ball()
    layer = ball.squashpose.layers[0]
    bpy.context.scene.frame_set(15)
    drawn = draw_panel()
    assert {"squashpose.solve", "squashpose.layer_add", "difference", "normalisation", "weights", "space",
            "mute", "auto_resample"} <= set(drawn), drawn
    weight = ball["squashpose: squash-stretch / squash"]
    assert f"{weight:.2f}" in drawn, "the instance list shows the weight at the current frame"
    speed = next(f for f in layer.features if f.kind == "SPEED")
    assert speed.kind == "SPEED" and drawn.count("use_x") == 3, "Speed shows its axis toggles"
    layer.flagged_frames = "30\tstretch-before acts at frame 30"
    ball.squashpose.stale, ball.squashpose.last_error = True, "first line\nsecond line"
    layer.active_instance = 1
    drawn = draw_panel()
    assert {"squashpose.null_at", "stretch-before acts at frame 30", "second line", "influence", "mirror",
            "vertex_group", "squashpose.instance_edit"} <= set(drawn), drawn
    bpy.ops.squashpose.instance_edit()
    assert bpy.context.active_object.name == "Ball.squash"
    assert "squashpose.instance_store" in draw_panel(), "the panel follows the sculpt to its cage"


def test_every_operator_registers_for_undo():
    import squashpose_blender.operators as ops
    for cls in ops.CLASSES:
        assert {"REGISTER", "UNDO"} <= set(cls.bl_options), cls.bl_idname
    ball = build_ball()
    if bpy.ops.ed.undo.poll():
        bpy.ops.ed.undo_push(message="before")
        bpy.ops.squashpose.instance_delete()
        bpy.ops.ed.undo()
        assert len(bpy.data.objects["Ball"].squashpose.layers[0].instances) == 4
    else:
        print("  undo: ed.undo needs a window, which headless Blender has not; undo itself is not driven here")
    del ball


bs.run([test_samples_are_the_current_files_after_file_new_and_open, test_speed_axis_toggles_reach_the_library,
        test_sculpt_objects_are_hidden_and_not_rendered, test_editing_shows_one_sculpt_and_store_hides_it,
        test_creases_go_to_the_cage_and_back, test_renames_and_refusals, test_old_files_tracker_group_reads_as_centroid,
        test_weights_in_the_graph_editor_influence_and_mute, test_live_sculpt_shows_on_the_cage_before_store,
        test_an_edit_of_the_keys_marks_the_solve_stale, test_pose_features_in_parent_space,
        test_vertex_group_mask_and_mirror, test_the_panel_draws_in_every_state,
        test_every_operator_registers_for_undo])
