"""The add-on's Z-up <-> Y-up conversion (blender/squashpose_blender/axes.py),
which needs no Blender: exact, a proper rotation, and consistent between
points, rotations, scales, masks and explicit scales."""
import importlib.util
import os
import unittest

import numpy as np
from support import SOURCE_DIR

spec = importlib.util.spec_from_file_location(
    "axes", os.path.join(SOURCE_DIR, "blender", "squashpose_blender", "axes.py"))
axes = importlib.util.module_from_spec(spec)
spec.loader.exec_module(axes)


def rotation_matrix(q):
    w, x, y, z = q
    return np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
                     [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
                     [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)]])


class Axes(unittest.TestCase):
    def test_blender_up_is_squashpose_up_and_forward_is_plus_z(self):
        np.testing.assert_array_equal(axes.points_to_squashpose([[0, 0, 1]]), [[0, 1, 0]])
        np.testing.assert_array_equal(axes.points_to_squashpose([[0, -1, 0]]), [[0, 0, 1]])
        self.assertEqual(np.linalg.det(axes.TO_SQUASHPOSE), 1.0)

    def test_there_and_back_is_bit_exact(self):
        p = np.random.default_rng(1).normal(size=(1000, 3)) * 1e3
        self.assertTrue(np.array_equal(axes.points_to_blender(axes.points_to_squashpose(p)), p))
        q = np.random.default_rng(2).normal(size=(50, 4))
        self.assertTrue(np.array_equal(axes.quaternion_to_blender(axes.quaternion_to_squashpose(q)), q))

    def test_rotation_conversion_is_the_conjugated_matrix(self):
        for q in np.random.default_rng(3).normal(size=(20, 4)):
            q /= np.linalg.norm(q)
            expected = axes.TO_SQUASHPOSE @ rotation_matrix(q) @ axes.TO_SQUASHPOSE.T
            np.testing.assert_allclose(rotation_matrix(axes.quaternion_to_squashpose(q)), expected, atol=1e-14)

    def test_transform_conversion_maps_world_points_alike(self):
        rng = np.random.default_rng(4)
        q = rng.normal(size=4)
        q /= np.linalg.norm(q)
        m = np.eye(4)
        m[:3, :3] = rotation_matrix(q) @ np.diag([1.0, 2.0, 3.0])
        m[:3, 3] = [1, 2, 3]
        p = rng.normal(size=3)
        world_b = m[:3, :3] @ p + m[:3, 3]
        ms = axes.matrix_to_squashpose(m)
        ps = axes.points_to_squashpose(p[None])[0]
        np.testing.assert_allclose(ms[:3, :3] @ ps + ms[:3, 3], axes.points_to_squashpose(world_b[None])[0],
                                   atol=1e-13)
        rs = rotation_matrix(axes.quaternion_to_squashpose(q)) @ np.diag(axes.scale_to_squashpose([1.0, 2.0, 3.0]))
        np.testing.assert_allclose(rs, ms[:3, :3], atol=1e-13)

    def test_masks_and_explicit_scales_follow_the_axes(self):
        self.assertEqual(axes.mask_to_squashpose(False, False, True), "y")  # Blender Z = height
        self.assertEqual(axes.mask_to_squashpose(True, True, False), "xz")
        self.assertEqual(axes.mask_to_squashpose(True, True, True), "xyz")
        for mask in ("x", "y", "z", "xy", "xz", "yz", "xyz"):
            self.assertEqual(axes.mask_to_squashpose(*axes.mask_to_blender(mask)), mask)
        # Blender Y's scale goes with squashpose z, Blender Z's with squashpose y; x, y, z order.
        self.assertEqual(axes.scales_to_squashpose(1.0, 2.0, 3.0, "xyz"), [1.0, 3.0, 2.0])
        self.assertEqual(axes.scales_to_squashpose(1.0, 2.0, 3.0, "yz"), [3.0, 2.0])


if __name__ == "__main__":
    unittest.main()
