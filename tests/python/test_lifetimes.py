"""No Python code reaches freed memory: every array and sub-object the module
hands out stays valid after what it came from is reassigned, deleted and
garbage-collected. Each array is compared with the values it had when it was
taken (known from the arrays the scene was built from), after the owner's
memory has been released and the heap churned, and written where it is
writeable. Under AddressSanitizer (make test-python-asan) a read of freed
memory is a report, not a silent wrong value."""
import gc
import unittest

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


def delta_instance(name="up", frame=2, dy=0.2):
    delta = np.zeros((8, 3))
    delta[:, 1] = dy
    return sp.PoseInstance(name, frame, sp.InstanceKind.DELTA, delta)


def scene_with_layer():
    scene = rising_cube_scene()
    scene.layers = [height_layer([delta_instance(), sp.PoseInstance("rest", 9)])]
    return scene


class ArraysOutliveTheirSource(unittest.TestCase):
    def assert_still(self, array, expected):
        np.testing.assert_array_equal(array, expected)
        self.assertTrue(array.flags.owndata or array.base is not None)

    def test_cage_positions_after_reassignment_and_deletion(self):
        cage = cube_cage()
        taken = cage.positions
        cage.positions = np.zeros((100, 3))  # another size: the cage's array is replaced
        churn()
        self.assert_still(taken, CUBE_POSITIONS)
        del cage
        churn()
        self.assert_still(taken, CUBE_POSITIONS)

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

    def test_scene_cage_positions_after_the_scene_cage_is_replaced(self):
        scene = rising_cube_scene()
        taken = scene.cage.positions
        bigger = sp.Cage(np.vstack([CUBE_POSITIONS, CUBE_POSITIONS + 5]), [4] * 12,
                         [i for f in CUBE_FACES for i in f] + [i + 8 for f in CUBE_FACES for i in f])
        scene.cage = bigger
        churn()
        self.assert_still(taken, CUBE_POSITIONS)
        self.assertEqual(scene.cage.vertex_count, 16)

    def test_instance_shape_after_reassignment_and_deletion(self):
        instance = delta_instance(dy=0.25)
        taken = instance.shape
        instance.shape = np.ones((50, 3))
        churn()
        expected = np.zeros((8, 3))
        expected[:, 1] = 0.25
        self.assert_still(taken, expected)
        self.assertFalse(taken.flags.writeable)
        del instance
        churn()
        self.assert_still(taken, expected)

    def test_instance_shape_taken_through_the_scene(self):
        scene = scene_with_layer()
        taken = scene.layers[0].instances[0].shape
        scene.layers = []
        del scene
        churn()
        self.assertEqual(taken.shape, (8, 3))
        np.testing.assert_array_equal(taken[:, 1], 0.2)

    def test_per_vertex_positions_after_set_per_vertex_and_deletion(self):
        scene = sp.Scene(cube_cage(), frames=(1, 3))
        frames = np.stack([CUBE_POSITIONS + f for f in range(3)])
        scene.set_per_vertex(1, frames)
        taken = scene.per_vertex_positions(2)
        scene.set_per_vertex(1, np.zeros((3, 8, 3)))
        churn()
        self.assert_still(taken, CUBE_POSITIONS + 1)
        del scene
        churn()
        self.assert_still(taken, CUBE_POSITIONS + 1)

    def test_rig_views_outlive_the_rig_and_its_scene(self):
        scene = scene_with_layer()
        rig = sp.Rig(scene, level=1)
        base = rig.base_cage(3)
        delta = rig.instance_cage_delta(0, 0)
        results = [rig.alphas(0, 3), rig.raw_pose(0, 3), rig.normalised_pose(0, 3), rig.pose_scales(0),
                   rig.diagnostics(0)["pose_distances"], rig.sample(scene)[0]["alphas"], rig.evaluate_cage(4),
                   rig.evaluate(4)[0], rig.output_face_indices, rig.object_transform(4)]
        copies = [np.array(a) for a in results]
        del rig, scene
        churn()
        self.assert_still(base, CUBE_POSITIONS)
        np.testing.assert_allclose(delta[:, 1], 0.2)
        for array, copy in zip(results, copies):
            np.testing.assert_array_equal(array, copy)

    def test_instance_cage_delta_after_recompile_layer(self):
        scene = scene_with_layer()
        rig = sp.Rig(scene, build_refiner=False)
        delta = rig.instance_cage_delta(0, 0)
        layers = scene.layers
        layers[0].instances = [delta_instance(dy=0.5), delta_instance("down", 6, -0.5), sp.PoseInstance("rest", 9)]
        scene.layers = layers
        rig.recompile_layer(scene, 0)  # the layer's compiled deltas are replaced
        churn()
        np.testing.assert_allclose(delta[:, 1], 0.2)
        np.testing.assert_allclose(rig.instance_cage_delta(0, 0)[:, 1], 0.5)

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

    def test_transform_keys_and_channels_are_copies(self):
        scene = rising_cube_scene()
        scene.set_channel("exhale", [1, 5], [0.0, 1.0])
        keys = scene.transform_keys()
        channel = scene.channel("exhale")
        scene.set_transform_keys([1], translations=np.zeros((1, 3)))
        scene.set_channel("exhale", [2], [3.0])
        del scene
        churn()
        self.assertEqual(len(keys["frames"]), 11)
        np.testing.assert_allclose(keys["translations"][10], [0, 1.0, 0])
        self.assertEqual(list(channel[0]), [1, 5])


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
