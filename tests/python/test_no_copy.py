"""Arrays are views of C++ memory that never moves (the Rig's base cages), C++
results moved into NumPy, or read-only copies of memory that can be replaced:
checked with np.shares_memory, .base and the flags."""
import unittest

import numpy as np
import squashpose as sp
from support import CUBE_POSITIONS, cube_cage, height_layer, rising_cube_scene


class NoCopy(unittest.TestCase):
    def setUp(self):
        self.scene = rising_cube_scene()
        delta = np.zeros((8, 3))
        delta[:, 1] = 0.2
        self.scene.layers = [height_layer([sp.PoseInstance("up", 2, sp.InstanceKind.DELTA, delta),
                                           sp.PoseInstance("rest", 9)])]
        self.rig = sp.Rig(self.scene, level=2)

    def test_cage_positions_and_instance_shapes_are_read_only_copies(self):
        # A view would dangle once the array it views is reassigned (test_lifetimes.py).
        cage = cube_cage()
        instance = sp.PoseInstance("s", 1, sp.InstanceKind.DELTA, np.zeros((8, 3)))
        for first, second in ((cage.positions, cage.positions), (instance.shape, instance.shape)):
            self.assertTrue(first.flags.c_contiguous and first.flags.owndata and not first.flags.writeable)
            self.assertFalse(np.shares_memory(first, second))

    def test_scene_cage_is_the_scenes_own(self):
        positions = self.scene.cage.positions.copy()
        positions[1, 2] = 3.0
        self.scene.cage.positions = positions
        self.assertEqual(self.scene.cage.positions[1, 2], 3.0)

    def test_evaluate_writes_into_the_callers_arrays(self):
        n = self.rig.output_vertex_count
        positions = np.empty((n, 3), dtype=np.float32)
        normals = np.empty((n, 3), dtype=np.float32)
        p, q = self.rig.evaluate(4, positions, normals)
        self.assertIs(p, positions)
        self.assertIs(q, normals)
        fresh, _ = self.rig.evaluate(4)
        np.testing.assert_array_equal(fresh, positions)

    def test_evaluate_cage_writes_into_out(self):
        out = np.empty((8, 3))
        self.assertIs(self.rig.evaluate_cage(5, out), out)

    def test_rig_base_cages_are_read_only_views_that_keep_the_rig_alive(self):
        base = self.rig.base_cage(3)
        delta = self.rig.instance_cage_delta(0, 0)  # a copy: recompile_layer replaces the Rig's
        self.assertIs(base.base, self.rig)
        self.assertFalse(base.flags.writeable or base.flags.owndata)
        self.assertFalse(delta.flags.writeable)
        self.assertTrue(delta.flags.owndata)
        self.assertTrue(np.shares_memory(self.rig.base_cage(3), base))
        np.testing.assert_array_equal(base, CUBE_POSITIONS)
        del self.rig
        np.testing.assert_allclose(delta[:, 1], 0.2)  # still valid: the view holds the rig

    def test_results_are_moved_not_copied(self):
        for array in (self.rig.alphas(0, 3), self.rig.raw_pose(0, 3), self.rig.sample(self.scene)[0]["alphas"]):
            self.assertFalse(array.flags.owndata)  # owned by a capsule holding the C++ result
            self.assertIsNotNone(array.base)
            self.assertNotIsInstance(array.base, np.ndarray)

    def test_sample_matrices_are_column_major_as_computed(self):
        alphas = self.rig.sample(self.scene)[0]["alphas"]
        self.assertTrue(alphas.flags.f_contiguous)
        self.assertEqual(alphas.shape, (11, 2))


if __name__ == "__main__":
    unittest.main()
