"""No Python code reaches freed memory: every array and sub-object the module
hands out stays valid after what it came from is reassigned, deleted and
garbage-collected. Each array is compared with the values it had when it was
taken (known from the arrays the scene was built from), after the owner's
memory has been replaced, the owner dropped from a reference cycle only the
collector frees, and the heap churned; then written where it is writeable.
Under AddressSanitizer (make test-sanitize) a read of freed memory is a
report, not a silent wrong value."""
import gc
import unittest
import weakref
from collections import namedtuple

import numpy as np
import squashpose as sp
from support import CUBE_FACES, CUBE_POSITIONS, cube_cage, height_layer, rising_cube_scene


def churn():
    """Collects garbage and reuses the freed heap, so a dangling array would
    read someone else's numbers."""
    gc.collect()
    junk = [sp.Cage(np.full((64, 3), 9.0e9), [4] * 6, [i for f in CUBE_FACES for i in f]) for _ in range(50)]
    junk += [np.full((8, 3), -7.0e7) for _ in range(50)]
    del junk
    gc.collect()


def lifted(dy):
    """The cube's 8 rows of (0, dy, 0): a delta instance's shape."""
    delta = np.zeros((8, 3))
    delta[:, 1] = dy
    return delta


def delta_instance(name="up", frame=2, dy=0.2):
    return sp.PoseInstance(name, frame, sp.InstanceKind.DELTA, lifted(dy))


def scene_with_layer():
    scene = rising_cube_scene()
    scene.layers = [height_layer([delta_instance(), sp.PoseInstance("rest", 9)])]
    return scene


def bigger_cage():
    return sp.Cage(np.vstack([CUBE_POSITIONS, CUBE_POSITIONS + 5]), [4] * 12,
                   [i for f in CUBE_FACES for i in f] + [i + 8 for f in CUBE_FACES for i in f])


def per_vertex_scene():
    scene = sp.Scene(cube_cage(), frames=(1, 3))
    scene.set_per_vertex(1, np.stack([CUBE_POSITIONS + f for f in range(3)]))
    return scene


def rig_and_scene():
    scene = scene_with_layer()
    return sp.Rig(scene, level=1), scene


SQUASH = CUBE_POSITIONS * [0.3, -0.5, 0.3]  # not a translation: the normals change too


def recompile_other_layer(rig, scene):
    """Replaces everything the rig compiled for layer 0: three instances with
    other deltas, a two-dimensional pose space."""
    layers = scene.layers
    layers[0].instances = [sp.PoseInstance("squash", 2, sp.InstanceKind.DELTA, SQUASH),
                           delta_instance("down", 6, -0.5), sp.PoseInstance("rest", 9)]
    layers[0].pose_space.features = [sp.Feature(sp.FeatureKind.POSITION, "xy")]
    scene.layers = layers
    rig.recompile_layer(scene, 0)


def reassign_transform(scene, _):
    scene.set_transform_keys([1, 4], translations=np.ones((2, 3)), euler_degrees=[[0, 0, 90], [0, 0, 0]],
                             scales=np.full((2, 3), 2.0))


def evaluate_into(rig):
    rows = rig.output_vertex_count
    positions, normals = np.empty((rows, 3), np.float32), np.empty((rows, 3), np.float32)
    result = rig.evaluate(4, positions, normals)
    assert result[0] is positions and result[1] is normals
    return result


def alone(make):
    """An owner that needs nothing else to be reassigned."""
    return lambda: (make(), None)


# Every array the module hands out (python/bind_*.cpp; python/README.md's
# table): where it comes from, the owner whose memory it was read from, what
# replaces that memory, and what is known of it without the module.
#   make() -> (owner, helper); take(owner) -> array; replace(owner, helper)
#   known: its values when taken; after: a fresh take once replaced (None: it
#   only differs, or with changes=False, it is the same); view: it keeps the
#   owner alive (else the owner is freed although the array lives).
Source = namedtuple("Source", "cls attr make take replace writeable known after changes view",
                    defaults=(None, None, True, False))

SOURCES = [
    Source("Cage", "positions", alone(cube_cage), lambda c: c.positions,
           lambda c, _: setattr(c, "positions", np.zeros((100, 3))), False,
           known=CUBE_POSITIONS, after=np.zeros((100, 3))),
    Source("Scene", "cage.positions", alone(rising_cube_scene), lambda s: s.cage.positions,
           lambda s, _: setattr(s, "cage", bigger_cage()), False, known=CUBE_POSITIONS,
           after=np.vstack([CUBE_POSITIONS, CUBE_POSITIONS + 5])),
    Source("PoseInstance", "shape", alone(lambda: delta_instance(dy=0.25)), lambda i: i.shape,
           lambda i, _: setattr(i, "shape", np.ones((50, 3))), False, known=lifted(0.25), after=np.ones((50, 3))),
    Source("Layer", "instances[0].shape", alone(lambda: scene_with_layer().layers[0]),
           lambda l: l.instances[0].shape, lambda l, _: setattr(l, "instances", [delta_instance(dy=0.7)]), False,
           known=lifted(0.2), after=lifted(0.7)),
    Source("Scene", "layers[0].instances[0].shape", alone(scene_with_layer),
           lambda s: s.layers[0].instances[0].shape,
           lambda s, _: setattr(s, "layers", [height_layer([delta_instance(dy=-0.3), sp.PoseInstance("rest", 9)])]),
           False, known=lifted(0.2), after=lifted(-0.3)),
    Source("Scene", "per_vertex_positions", alone(per_vertex_scene), lambda s: s.per_vertex_positions(2),
           lambda s, _: s.set_per_vertex(1, np.zeros((3, 8, 3))), False, known=CUBE_POSITIONS + 1,
           after=np.zeros((8, 3))),
    Source("Scene", "transform_keys()['frames']", alone(rising_cube_scene), lambda s: s.transform_keys()["frames"],
           reassign_transform, True, known=np.arange(1.0, 12.0), after=np.array([1.0, 4.0])),
    Source("Scene", "transform_keys()['translations']", alone(rising_cube_scene),
           lambda s: s.transform_keys()["translations"], reassign_transform, True,
           known=np.array([[0, 0.1 * k, 0] for k in range(11)]), after=np.ones((2, 3))),
    Source("Scene", "transform_keys()['quaternions']", alone(rising_cube_scene),
           lambda s: s.transform_keys()["quaternions"], reassign_transform, True, known=np.tile([1.0, 0, 0, 0], (11, 1))),
    Source("Scene", "transform_keys()['scales']", alone(rising_cube_scene), lambda s: s.transform_keys()["scales"],
           reassign_transform, True, known=np.ones((11, 3)), after=np.full((2, 3), 2.0)),
    # A Rig's base cages never change: the one view, of memory the Rig keeps.
    Source("Rig", "base_cage", rig_and_scene, lambda r: r.base_cage(3), recompile_other_layer, False,
           known=CUBE_POSITIONS, changes=False, view=True),
    Source("Rig", "instance_cage_delta", rig_and_scene, lambda r: r.instance_cage_delta(0, 0), recompile_other_layer,
           False, known=lifted(0.2), after=SQUASH),
    Source("Rig", "alphas", rig_and_scene, lambda r: r.alphas(0, 3), recompile_other_layer, True),
    Source("Rig", "raw_pose", rig_and_scene, lambda r: r.raw_pose(0, 3), recompile_other_layer, True,
           known=[0.2], after=[0.0, 0.2]),
    Source("Rig", "normalised_pose", rig_and_scene, lambda r: r.normalised_pose(0, 3), recompile_other_layer, True,
           known=[0.2], after=[0.0, 0.2]),
    Source("Rig", "pose_scales", rig_and_scene, lambda r: r.pose_scales(0), recompile_other_layer, True,
           known=[1.0], after=[1.0, 1.0]),
    Source("Rig", "diagnostics()['pose_distances']", rig_and_scene, lambda r: r.diagnostics(0)["pose_distances"],
           recompile_other_layer, True, known=[[0, 0.7], [0.7, 0]]),
    Source("Rig", "sample()['raw']", rig_and_scene, lambda r: r.sample(scene_with_layer())[0]["raw"], recompile_other_layer, True,
           known=np.arange(11.0)[:, None] / 10),
    Source("Rig", "sample()['normalised']", rig_and_scene, lambda r: r.sample(scene_with_layer())[0]["normalised"],
           recompile_other_layer, True, known=np.arange(11.0)[:, None] / 10),
    Source("Rig", "sample()['alphas']", rig_and_scene, lambda r: r.sample(scene_with_layer())[0]["alphas"],
           recompile_other_layer, True),
    Source("Rig", "evaluate_cage", rig_and_scene, lambda r: r.evaluate_cage(4), recompile_other_layer, True),
    Source("Rig", "evaluate_cage(out)", rig_and_scene, lambda r: r.evaluate_cage(4, np.empty((8, 3))),
           recompile_other_layer, True),
    Source("Rig", "evaluate()[0]", rig_and_scene, lambda r: r.evaluate(4)[0], recompile_other_layer, True),
    Source("Rig", "evaluate()[1]", rig_and_scene, lambda r: r.evaluate(4)[1], recompile_other_layer, True),
    Source("Rig", "evaluate(out)[0]", rig_and_scene, lambda r: evaluate_into(r)[0], recompile_other_layer, True),
    Source("Rig", "evaluate(out)[1]", rig_and_scene, lambda r: evaluate_into(r)[1], recompile_other_layer, True),
    Source("Rig", "output_face_indices", rig_and_scene, lambda r: r.output_face_indices, recompile_other_layer, True,
           changes=False),
    Source("Rig", "object_transform", rig_and_scene, lambda r: r.object_transform(4), recompile_other_layer, True,
           known=[[1, 0, 0, 0], [0, 1, 0, 0.3], [0, 0, 1, 0], [0, 0, 0, 1]], changes=False),
]


class EveryArrayOutlivesItsOwner(unittest.TestCase):
    def test_every_array_after_reassignment_deletion_and_collection(self):
        for source in SOURCES:
            with self.subTest(f"{source.cls}.{source.attr}"):
                self.check(source)

    def check(self, source):
        owner, helper = source.make()
        array = source.take(owner)
        self.assertIsInstance(array, np.ndarray)
        self.assertEqual(array.flags.writeable, source.writeable)
        if source.known is not None:
            np.testing.assert_allclose(array, source.known, atol=1e-12)
        expected = array.copy()
        alive = weakref.ref(owner)

        source.replace(owner, helper)
        churn()
        np.testing.assert_array_equal(array, expected)
        fresh = source.take(owner)  # the owner's memory was really replaced (or, for changes=False, kept)
        if source.after is not None:
            np.testing.assert_allclose(fresh, source.after, atol=1e-12)
        self.assertEqual(not np.array_equal(fresh, expected), source.changes)
        del fresh

        cycle = [owner, helper]
        cycle.append(cycle)  # only the collector frees the owner now
        del owner, helper, cycle
        churn()
        self.assertEqual(alive() is not None, source.view, "a view keeps its owner alive, a copy lets it go")
        np.testing.assert_array_equal(array, expected)
        if array.flags.writeable:
            array[...] = 3
            self.assertTrue((array == 3).all())
        else:
            with self.assertRaises(ValueError):
                array[...] = 3
        if source.view:
            del array
            churn()
            self.assertIsNone(alive(), "the view held the only reference")

    def test_every_attribute_that_hands_out_arrays_is_listed(self):
        """A new array-returning attribute fails here until it has its line in
        SOURCES (or, if it hands out no array, in NO_ARRAYS)."""
        listed = {(s.cls, s.attr.split("(")[0].split("[")[0].split(".")[0]) for s in SOURCES}
        public = {(owner, name) for owner in NO_ARRAYS for name in public_names(owner)}
        self.assertLessEqual(listed, public)
        self.assertEqual(public - listed, {(owner, name) for owner, names in NO_ARRAYS.items() for name in names})


def public_names(owner):
    """A class's public attributes, or for "squashpose" the module's functions."""
    if owner == "squashpose":
        return [n for n in dir(sp) if not n.startswith("_") and not isinstance(getattr(sp, n), type)]
    return [n for n in dir(getattr(sp, owner)) if not n.startswith("_")]


# The public attributes that hand out no array (scalars, lists, tuples, dicts
# of those, sub-objects, methods that only take arrays in).
NO_ARRAYS = {
    "squashpose": ["check_limit", "default_sculpt_file", "load_cage", "load_scene", "memory_limit", "new_layer",
                   "parse_obj", "parse_scene", "save_obj", "save_scene", "set_memory_limit", "write_limit_golden"],
    "Tracker": ["joint", "kind", "vertices"],
    "Feature": ["channel", "kind", "mask"],
    "PoseSpace": ["difference", "features", "normalisation", "scales", "tracker"],
    "LatticeSpec": ["basis", "padding", "points"],
    "LimitComparison": ["count", "failures", "passed", "report_json", "summary", "worst_normal", "worst_position"],
    "Cage": ["boundary", "corners", "creases", "face_count", "face_vertex_counts", "face_vertex_indices",
             "holes", "scheme", "to_obj_text", "validate", "vertex_count"],
    "PoseInstance": ["enabled", "frame", "kind", "name", "sculpt_file"],
    "Layer": ["carrier", "enabled", "lambda_", "lattice", "name", "pose_space", "sigma", "weights"],
    "Scene": ["cage_path", "channel", "channel_names", "fps", "frames", "output_formats", "output_level",
              "output_limit", "output_name", "path", "per_vertex_first_frame", "per_vertex_frame_count",
              "scheme_override", "set_channel", "set_per_vertex", "set_transform_keys", "to_json", "validate"],
    "Rig": ["cage_vertex_count", "fps", "frames", "has_refiner", "instance_frames", "instance_names",
            "instance_scene_indices", "layer_count", "output_vertex_count", "output_vertices_per_face",
            "pose_dimension_names", "recompile_layer"],
}


class ArraysOutliveTheirSource(unittest.TestCase):
    def test_cage_positions_are_a_read_only_copy(self):
        cage = cube_cage()
        taken = cage.positions
        self.assertFalse(taken.flags.writeable)
        with self.assertRaises(ValueError):
            taken[0, 0] = 7.5  # silently lost if it were a writeable copy
        edited = taken.copy()
        edited[0, 0] = 7.5
        cage.positions = edited
        self.assertIn("v 7.5 -1 -1", cage.to_obj_text().splitlines())
        self.assertEqual(taken[0, 0], -1.0)

    def test_recompile_after_the_per_vertex_frames_shrank_is_refused(self):
        scene = sp.Scene(cube_cage(), frames=(1, 9))
        scene.set_per_vertex(1, np.stack([CUBE_POSITIONS + [0, 0.1 * f, 0] for f in range(9)]))
        pose = sp.PoseSpace(sp.Tracker(sp.TrackerKind.VERTEX, [0]), [sp.Feature(sp.FeatureKind.POSITION, "y")])
        scene.layers = [sp.Layer("vertex", pose, [delta_instance(), sp.PoseInstance("rest", 9)], sigma=1.0)]
        rig = sp.Rig(scene, build_refiner=False)
        scene.set_per_vertex(1, np.stack([CUBE_POSITIONS] * 3))  # the layer would sample frames 4..9 of 3
        with self.assertRaises(sp.InputError) as caught:
            rig.recompile_layer(scene, 0)
        self.assertIn("animation.vertices: frames 1..3 do not cover the shot's frames 1..9", str(caught.exception))
        np.testing.assert_allclose(rig.base_cage(9), CUBE_POSITIONS + [0, 0.8, 0])

    def test_channels_are_copies(self):
        scene = rising_cube_scene()
        scene.set_channel("exhale", [1, 5], [0.0, 1.0])
        channel = scene.channel("exhale")
        scene.set_channel("exhale", [2], [3.0])
        del scene
        churn()
        self.assertEqual(list(channel[0]), [1, 5])
        self.assertEqual(list(channel[1]), [0.0, 1.0])


class SubObjectsOutliveTheirParent(unittest.TestCase):
    def test_scene_cage_keeps_its_scene_alive(self):
        scene = rising_cube_scene()
        cage = scene.cage
        del scene
        churn()
        self.assertEqual(cage.vertex_count, 8)
        np.testing.assert_array_equal(cage.positions, CUBE_POSITIONS)
        self.assertIn("f 1 2 4 3", cage.to_obj_text())

    def test_scene_cage_after_the_scene_is_rebound_and_reassigned(self):
        scene = rising_cube_scene()
        cage = scene.cage
        scene.cage = sp.Cage(np.zeros((3, 3)), [3], [0, 1, 2])  # copied into the scene's cage
        self.assertEqual(cage.vertex_count, 3)  # `cage` is the scene's own, so it sees the change
        scene = rising_cube_scene()
        churn()
        self.assertEqual(cage.vertex_count, 3)
        self.assertEqual(cage.positions.shape, (3, 3))

    def test_layer_parts_keep_their_layer_alive(self):
        layer = scene_with_layer().layers[0]
        pose, lattice = layer.pose_space, layer.lattice
        tracker = pose.tracker
        features = pose.features
        del layer
        churn()
        self.assertEqual(tracker.kind, sp.TrackerKind.ORIGIN)
        self.assertEqual(features[0].mask, "y")
        self.assertEqual(list(lattice.points), [4, 4, 4])
        self.assertEqual(pose.normalisation, sp.Normalisation.NONE)

    def test_list_elements_are_copies_that_survive_the_list(self):
        scene = scene_with_layer()
        layer = scene.layers[0]
        instance = layer.instances[0]
        scene.layers = []
        layer.instances = []
        del scene, layer
        churn()
        self.assertEqual(instance.name, "up")
        np.testing.assert_allclose(instance.shape[:, 1], 0.2)

    def test_rig_keeps_nothing_of_the_scene(self):
        scene = scene_with_layer()
        rig = sp.Rig(scene, level=1)
        scene.cage = sp.Cage(np.zeros((3, 3)), [3], [0, 1, 2])
        scene.layers = []
        del scene
        churn()
        np.testing.assert_array_equal(rig.base_cage(1), CUBE_POSITIONS)
        self.assertEqual(rig.evaluate(5)[0].shape, (rig.output_vertex_count, 3))

    def test_init_called_again_on_a_live_object(self):
        cage = cube_cage()
        positions = cage.positions
        scene = sp.Scene(cage)
        scene_cage = scene.cage
        try:  # pybind11 may refuse a second __init__; either way nothing dangles
            scene.__init__(sp.Cage(np.zeros((3, 3)), [3], [0, 1, 2]))
        except TypeError:
            pass
        churn()
        np.testing.assert_array_equal(positions, CUBE_POSITIONS)
        self.assertIn(scene_cage.vertex_count, (3, 8))


if __name__ == "__main__":
    unittest.main()
