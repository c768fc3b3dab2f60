"""A scene built from arrays, compiled, evaluated: α, poses and cages checked
against closed forms computed here with NumPy."""
import unittest

import numpy as np
import squashpose as sp
from support import CUBE_POSITIONS, cube_cage, height_layer, rising_cube_scene


def gaussian(r, sigma):
    return np.exp(-r * r / (2.0 * sigma * sigma))


class RigFromArrays(unittest.TestCase):
    def setUp(self):
        self.scene = rising_cube_scene()
        self.squash = np.zeros((8, 3))
        self.squash[:, 1] = -0.5 * CUBE_POSITIONS[:, 1]
        self.stretch = np.zeros((8, 3))
        self.stretch[:, 1] = 0.25 * CUBE_POSITIONS[:, 1]
        self.scene.layers = [height_layer([
            sp.PoseInstance("squash", 1, sp.InstanceKind.DELTA, self.squash),
            sp.PoseInstance("stretch", 6, sp.InstanceKind.DELTA, self.stretch),
            sp.PoseInstance("rest", 11, sp.InstanceKind.NULL),
        ], sigma=0.3)]
        self.rig = sp.Rig(self.scene, build_refiner=False)

    def test_raw_pose_is_the_keyed_height_and_velocity_in_units_per_second(self):
        for frame in (1, 4, 11):
            np.testing.assert_allclose(self.rig.raw_pose(0, frame), [0.1 * (frame - 1)], atol=1e-12)
        velocity = sp.Layer("v", sp.PoseSpace(sp.Tracker(), [sp.Feature(sp.FeatureKind.VELOCITY, "y")],
                                              sp.Normalisation.NONE))
        scene = rising_cube_scene()
        scene.layers = [velocity]
        rig = sp.Rig(scene, build_refiner=False)
        for frame in (1, 5, 11):  # 0.1 units per frame at 24 fps, ends one-sided
            np.testing.assert_allclose(rig.raw_pose(0, frame), [2.4], rtol=1e-9)

    def test_alphas_match_the_gaussian_system_solved_with_numpy(self):
        poses = np.array([0.0, 0.5, 1.0])  # heights at frames 1, 6, 11
        phi = gaussian(np.abs(poses[:, None] - poses[None, :]), 0.3)
        for frame in range(1, 12):
            p = 0.1 * (frame - 1)
            expected = np.linalg.solve(phi, gaussian(np.abs(p - poses), 0.3))
            np.testing.assert_allclose(self.rig.alphas(0, frame), expected, atol=1e-12)
        np.testing.assert_allclose(self.rig.alphas(0, 6), [0, 1, 0], atol=1e-12)

    def test_deformed_cage_is_transform_of_rest_plus_weighted_deltas(self):
        for frame in (1, 3, 6, 9):
            a = self.rig.alphas(0, frame)
            local = CUBE_POSITIONS + a[0] * self.squash + a[1] * self.stretch
            expected = local + [0.0, 0.1 * (frame - 1), 0.0]
            np.testing.assert_allclose(self.rig.evaluate_cage(frame), expected, atol=1e-12)

    def test_sample_holds_every_frame_of_the_shot(self):
        layers = self.rig.sample(self.scene)
        self.assertEqual(len(layers), 1)
        self.assertEqual(layers[0]["instance_names"], ["squash", "stretch", "rest"])
        self.assertEqual(layers[0]["alphas"].shape, (11, 3))
        for frame in range(1, 12):
            np.testing.assert_array_equal(layers[0]["alphas"][frame - 1], self.rig.alphas(0, frame))
        sub = self.rig.sample(self.scene, (4, 5))
        np.testing.assert_array_equal(sub[0]["raw"], layers[0]["raw"][3:5])

    def test_diagnostics_report_sigma_and_distances(self):
        d = self.rig.diagnostics(0)
        self.assertEqual(d["sigma"], 0.3)
        np.testing.assert_allclose(d["suggested_sigma"], 0.5)  # mean nearest-neighbour distance
        np.testing.assert_allclose(d["pose_distances"], [[0, .5, 1], [.5, 0, .5], [1, .5, 0]], atol=1e-12)
        self.assertGreaterEqual(d["condition_estimate"], 1.0)

    def test_weight_modes_clamp_or_normalise_the_numpy_solve(self):
        poses = np.array([0.0, 0.5, 1.0])
        phi = gaussian(np.abs(poses[:, None] - poses[None, :]), 0.3)
        seen_negative = False
        for mode in (sp.WeightMode.CLAMPED, sp.WeightMode.NORMALISED):
            layers = self.scene.layers
            layers[0].weights = mode
            self.scene.layers = layers
            rig = sp.Rig(self.scene, build_refiner=False)
            for frame in range(1, 12):
                exact = np.linalg.solve(phi, gaussian(np.abs(0.1 * (frame - 1) - poses), 0.3))
                seen_negative |= bool(exact.min() < -1e-3)
                if mode == sp.WeightMode.CLAMPED:
                    expected = np.clip(exact, 0.0, 1.0)
                else:
                    expected = np.maximum(exact, 0.0)
                    expected /= max(1.0, expected.sum())
                np.testing.assert_allclose(rig.alphas(0, frame), expected, atol=1e-12)
                a = rig.alphas(0, frame)
                local = CUBE_POSITIONS + a[0] * self.squash + a[1] * self.stretch
                np.testing.assert_allclose(rig.evaluate_cage(frame), local + [0.0, 0.1 * (frame - 1), 0.0],
                                           atol=1e-12)
            low, high = rig.diagnostics(0)["weight_range"]
            self.assertGreaterEqual(low, 0.0)
            self.assertLessEqual(high, 1.0)
        self.assertTrue(seen_negative, "the exact weights should go negative between instances")
        self.assertLess(self.rig.diagnostics(0)["exact_weight_range"][0], 0.0)

    def test_object_transform_is_the_keyed_translation(self):
        m = self.rig.object_transform(6)
        np.testing.assert_allclose(m, [[1, 0, 0, 0], [0, 1, 0, 0.5], [0, 0, 1, 0], [0, 0, 0, 1]], atol=1e-12)

    def test_recompile_layer_after_disabling_an_instance(self):
        layers = self.scene.layers
        instances = layers[0].instances
        instances[1].enabled = False
        layers[0].instances = instances
        self.scene.layers = layers
        self.rig.recompile_layer(self.scene, 0)
        self.assertEqual(self.rig.instance_names(0), ["squash", "rest"])
        self.assertEqual(self.rig.instance_scene_indices(0), [0, 2])

    def test_per_vertex_frames_are_the_base_cage(self):
        scene = sp.Scene(cube_cage(), fps=24.0, frames=(1, 3))
        frames = np.stack([CUBE_POSITIONS * (1 + 0.1 * f) for f in range(3)])
        scene.set_per_vertex(1, frames)
        scene.layers = [height_layer([])]
        rig = sp.Rig(scene, build_refiner=False)
        for f in range(3):
            np.testing.assert_array_equal(rig.base_cage(1 + f), frames[f])
            np.testing.assert_array_equal(scene.per_vertex_positions(1 + f), frames[f])


class RefinedOutput(unittest.TestCase):
    def test_bilinear_level_one_is_corners_edge_midpoints_and_face_centres(self):
        scene = sp.Scene(cube_cage(sp.Scheme.BILINEAR), frames=(1, 1))
        scene.set_transform_keys([1], translations=[[2.0, 0.0, 0.0]])
        rig = sp.Rig(scene, level=1, limit=False)
        positions, normals = rig.evaluate(1)
        expected = {tuple(p) for p in CUBE_POSITIONS}
        faces = [[0, 1, 3, 2], [4, 6, 7, 5], [0, 4, 5, 1], [2, 3, 7, 6], [0, 2, 6, 4], [1, 5, 7, 3]]
        for f in faces:
            expected.add(tuple(CUBE_POSITIONS[f].mean(axis=0)))
            for k in range(4):
                expected.add(tuple((CUBE_POSITIONS[f[k]] + CUBE_POSITIONS[f[(k + 1) % 4]]) / 2))
        got = {tuple(np.round(p - [2.0, 0.0, 0.0], 6)) for p in positions.astype(np.float64)}
        self.assertEqual(got, {tuple(np.round(p, 6)) for p in expected})
        self.assertEqual(positions.shape, (26, 3))
        np.testing.assert_allclose(np.linalg.norm(normals, axis=1), 1.0, rtol=1e-6)
        self.assertEqual(rig.output_face_indices.shape, (24, 4))

    def test_levels_zero_to_six_give_the_catmull_clark_vertex_counts(self):
        scene = sp.Scene(cube_cage(), frames=(1, 1))
        for level in range(7):
            rig = sp.Rig(scene, level=level, limit=True)
            # V_L = 2 + 6·4^L for a closed cube (Euler: V - E + F = 2, F = 6·4^L, E = 12·4^L).
            self.assertEqual(rig.output_vertex_count, 2 + 6 * 4 ** level)
            positions, _ = rig.evaluate(1)
            self.assertTrue(np.all(np.isfinite(positions)))

    def test_one_frame_shot_without_layers(self):
        scene = sp.Scene(cube_cage(), frames=(5, 5))
        rig = sp.Rig(scene, build_refiner=False)
        self.assertEqual(rig.frames, (5, 5))
        self.assertEqual(rig.layer_count, 0)
        np.testing.assert_array_equal(rig.evaluate_cage(5), CUBE_POSITIONS)


if __name__ == "__main__":
    unittest.main()
