"""The library's errors reach Python as squashpose.InputError with the same
one-line message; wrong arrays and indices are refused before any work."""
import os
import unittest

import numpy as np
import squashpose as sp
from support import SOURCE_DIR, height_layer, rising_cube_scene, scratch_dir


class LibraryErrors(unittest.TestCase):
    def test_input_error_is_a_value_error_with_the_json_path(self):
        self.assertTrue(issubclass(sp.InputError, ValueError))
        with self.assertRaises(sp.InputError) as caught:
            sp.parse_scene('{"squashpose": 1, "cage": 3}', "shot.json")
        self.assertEqual(str(caught.exception), "shot.json: cage: expected a string, got 3")

    def test_json_syntax_error_names_line_and_column(self):
        with self.assertRaises(sp.InputError) as caught:
            sp.parse_scene('{\n  "squashpose": 1,\n  ]', "broken.json")
        self.assertRegex(str(caught.exception), r"^broken\.json:3:\d+: JSON syntax error")

    def test_missing_file_names_it(self):
        missing = os.path.join(scratch_dir(), "nowhere.json")
        with self.assertRaises(sp.InputError) as caught:
            sp.load_scene(missing)
        self.assertIn("nowhere.json", str(caught.exception))
        self.assertNotIn("\n", str(caught.exception))

    def test_coincident_poses_name_both_instances_and_frames(self):
        scene = rising_cube_scene()
        scene.layers = [height_layer([sp.PoseInstance("first", 3), sp.PoseInstance("again", 3)])]
        with self.assertRaises(sp.InputError) as caught:
            sp.Rig(scene, build_refiner=False)
        message = str(caught.exception)
        for word in ("first", "again", "frame 3"):
            self.assertIn(word, message)

    def test_failed_recompile_leaves_the_rig_as_it_was(self):
        scene = rising_cube_scene()
        scene.layers = [height_layer([sp.PoseInstance("a", 2), sp.PoseInstance("b", 8)])]
        rig = sp.Rig(scene, build_refiner=False)
        before = rig.alphas(0, 5)
        layers = scene.layers
        layers[0].instances = layers[0].instances + [sp.PoseInstance("c", 8)]
        scene.layers = layers
        with self.assertRaises(sp.InputError):
            rig.recompile_layer(scene, 0)
        np.testing.assert_array_equal(rig.alphas(0, 5), before)
        self.assertEqual(rig.instance_names(0), ["a", "b"])

    def test_sculpt_of_the_wrong_size_is_refused(self):
        scene = rising_cube_scene()
        scene.layers = [height_layer([sp.PoseInstance("s", 2, sp.InstanceKind.DELTA, np.zeros((5, 3)))])]
        with self.assertRaises(sp.InputError) as caught:
            sp.Rig(scene, build_refiner=False)
        self.assertIn("s", str(caught.exception))

    def test_broken_cage_is_refused_with_the_name(self):
        cage = sp.Cage(np.zeros((3, 3)), [3], [0, 1, 7])
        with self.assertRaises(sp.InputError) as caught:
            cage.validate("tri.obj")
        self.assertIn("tri.obj", str(caught.exception))

    def test_the_scene_on_disk_message_is_the_cli_message(self):
        path = os.path.join(SOURCE_DIR, "tests", "scene", "broken_scenes")
        if not os.path.isdir(path):
            self.skipTest("no broken scenes")
        name = sorted(f for f in os.listdir(path) if f.endswith(".json"))[0]
        with self.assertRaises(sp.InputError) as caught:
            sp.load_scene(os.path.join(path, name))
        self.assertIn(name, str(caught.exception))


class ArgumentErrors(unittest.TestCase):
    def setUp(self):
        self.scene = rising_cube_scene()
        self.scene.layers = [height_layer([sp.PoseInstance("a", 2), sp.PoseInstance("b", 8)])]
        self.rig = sp.Rig(self.scene, level=1)

    def test_wrong_array_shape_names_the_argument(self):
        with self.assertRaises(sp.InputError) as caught:
            self.scene.set_transform_keys([1, 2], translations=np.zeros((3, 3)))
        self.assertEqual(str(caught.exception),
                         "translations: expected shape (2, 3), got float64 array of shape (3, 3)")

    def test_output_array_of_the_wrong_dtype_is_refused_not_converted(self):
        out = np.zeros((self.rig.output_vertex_count, 3), dtype=np.float64)
        with self.assertRaises(sp.InputError) as caught:
            self.rig.evaluate(3, positions=out)
        self.assertIn("positions: expected a writeable C-contiguous float32 array", str(caught.exception))

    def test_read_only_and_strided_outputs_are_refused(self):
        out = np.zeros((self.rig.cage_vertex_count, 3))
        out.flags.writeable = False
        with self.assertRaises(sp.InputError):
            self.rig.evaluate_cage(3, out)
        wide = np.zeros((self.rig.cage_vertex_count, 6))
        with self.assertRaises(sp.InputError):
            self.rig.evaluate_cage(3, wide[:, :3])

    def test_a_frame_outside_the_shot_is_bad_input(self):
        # A frame is a value the user gives, as in a scene file: the library's InputError, not IndexError.
        calls = [lambda f: self.rig.alphas(0, f), lambda f: self.rig.raw_pose(0, f),
                 lambda f: self.rig.normalised_pose(0, f), self.rig.evaluate, self.rig.evaluate_cage,
                 self.rig.base_cage, self.rig.object_transform]
        for call in calls:
            for frame in (0, 12, -2**31, 2**31 - 1):
                with self.assertRaises(sp.InputError) as caught:
                    call(frame)
                self.assertNotIsInstance(caught.exception, IndexError)
                self.assertEqual(str(caught.exception), f"frame {frame}: outside the shot's frames 1:11")
        with self.assertRaises(sp.InputError) as caught:
            self.rig.sample(self.scene, frames=(5, 12))
        self.assertEqual(str(caught.exception), "frame range 5:12: outside the shot's frames 1:11")
        with self.assertRaises(sp.InputError) as caught:
            self.rig.sample(self.scene, frames=(6, 5))
        self.assertEqual(str(caught.exception), "frame range 6:5: the first frame is after the last")
        with self.assertRaises(sp.InputError) as caught:
            self.scene.per_vertex_positions(3)
        self.assertEqual(str(caught.exception), "frame 3 has no per-vertex positions (the scene has none)")

    def test_layer_and_instance_indices_out_of_range(self):
        with self.assertRaises(IndexError):
            self.rig.alphas(1, 3)
        with self.assertRaises(IndexError):
            self.rig.instance_cage_delta(0, 2)
        with self.assertRaises(IndexError):
            self.rig.diagnostics(-1)
        with self.assertRaises(IndexError) as caught:
            sp.default_sculpt_file(self.scene, 0, 2)
        self.assertEqual(str(caught.exception), "instance 2 out of range (layer 0 has 2)")

    def test_bad_mask_letters(self):
        with self.assertRaises(sp.InputError) as caught:
            sp.Feature(sp.FeatureKind.VELOCITY, "yw")
        self.assertEqual(str(caught.exception), 'mask: expected letters from "xyz", got "yw"')

    def test_rig_without_refiner_says_so(self):
        rig = sp.Rig(self.scene, build_refiner=False)
        with self.assertRaises(sp.InputError):
            rig.evaluate(3)


if __name__ == "__main__":
    unittest.main()
