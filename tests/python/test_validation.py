"""A scene built from arrays is refused for exactly what the scene loader
refuses, in the loader's words: each case is made twice, once in Python and
once as a scene file read by load_scene, and the two messages must agree after
their "NAME: " prefix. Rig(), save_scene, Scene.to_json and Scene.validate
refuse it; save_scene writes nothing then. The frame limit and the memory estimate are the CLI's."""
import json
import os
import unittest

import numpy as np
import squashpose as sp
from support import cube_cage, height_layer, rising_cube_scene, scratch_dir


def message_after_name(error):
    """'scene: animation.frames: ...' -> 'animation.frames: ...' (first line)."""
    return str(error).splitlines()[0].split(": ", 1)[1]


class SameRefusalAsTheLoader(unittest.TestCase):
    def setUp(self):
        self.folder = scratch_dir()
        sp.save_obj(cube_cage(), os.path.join(self.folder, "cube.obj"))

    def file_refusal(self, animation=None, layers=None):
        doc = {"squashpose": 1, "cage": "cube.obj", "animation": animation or {"frames": [1, 11]}}
        if layers is not None:
            doc["layers"] = layers
        path = os.path.join(self.folder, "case.json")
        with open(path, "w") as f:
            json.dump(doc, f)
        with self.assertRaises(sp.InputError) as caught:
            sp.load_scene(path)
        return message_after_name(caught.exception)

    def assert_refused_like_the_file(self, scene, file_message):
        """Rig, validate and save_scene refuse `scene` with `file_message`; nothing is written."""
        before = sorted(os.listdir(self.folder))
        for attempt in (lambda: sp.Rig(scene, build_refiner=False), scene.validate, scene.to_json):
            with self.assertRaises(sp.InputError) as caught:
                attempt()
            self.assertEqual(message_after_name(caught.exception), file_message)
        scene.cage_path = "cube.obj"
        out = os.path.join(self.folder, "saved.json")
        with self.assertRaises(sp.InputError) as caught:
            sp.save_scene(scene, out)
        self.assertEqual(message_after_name(caught.exception), file_message)
        self.assertFalse(os.path.exists(out))
        self.assertEqual(sorted(os.listdir(self.folder)), before)

    def test_unsorted_transform_keys(self):
        scene = sp.Scene(cube_cage(), frames=(1, 11))
        scene.set_transform_keys([1, 5, 3], translations=np.zeros((3, 3)))
        expected = self.file_refusal({"frames": [1, 11], "transform": {"keys": [
            {"frame": 1}, {"frame": 5}, {"frame": 3}]}})
        self.assertIn("keys[2].frame: 3 is not after", expected)
        self.assert_refused_like_the_file(scene, expected)

    def test_zero_quaternion(self):
        scene = sp.Scene(cube_cage(), frames=(1, 11))
        scene.set_transform_keys([1, 5], quaternions=np.array([[1.0, 0, 0, 0], [0.0, 0, 0, 0]]))
        expected = self.file_refusal({"frames": [1, 11], "transform": {"keys": [
            {"frame": 1, "quaternion": [1, 0, 0, 0]}, {"frame": 5, "quaternion": [0, 0, 0, 0]}]}})
        self.assertIn("keys[1].quaternion: must not be zero", expected)
        self.assert_refused_like_the_file(scene, expected)

    def test_zero_scale(self):
        scene = sp.Scene(cube_cage(), frames=(1, 11))
        scene.set_transform_keys([1], scales=np.array([[1.0, 0.0, 1.0]]))
        expected = self.file_refusal({"frames": [1, 11], "transform": {"keys": [
            {"frame": 1, "scale": [1, 0, 1]}]}})
        self.assertIn("keys[0].scale: a zero scale", expected)
        self.assert_refused_like_the_file(scene, expected)

    def test_duplicate_channel_frames(self):
        scene = sp.Scene(cube_cage(), frames=(1, 11))
        scene.set_channel("exhale", [1, 4, 4], [0.0, 1.0, 2.0])
        expected = self.file_refusal({"frames": [1, 11], "channels": {"exhale": {"keys": [[1, 0], [4, 1], [4, 2]]}}})
        self.assertIn("exhale.keys[2]: frame 4.0 is not after", expected)
        self.assert_refused_like_the_file(scene, expected)

    def test_empty_channel_name(self):
        scene = sp.Scene(cube_cage(), frames=(1, 11))
        scene.set_channel("", [1], [0.0])
        expected = self.file_refusal({"frames": [1, 11], "channels": {"": {"keys": [[1, 0]]}}})
        self.assertEqual(expected, "animation.channels: a channel needs a non-empty name")
        self.assert_refused_like_the_file(scene, expected)

    def test_duplicate_instance_names(self):
        scene = rising_cube_scene()
        scene.layers = [height_layer([sp.PoseInstance("a", 2), sp.PoseInstance("a", 9)])]
        expected = self.file_refusal(layers=[{"name": "height", "pose": {"features": [
            {"type": "position", "mask": "y"}]}, "instances": [
            {"name": "a", "frame": 2, "null": True}, {"name": "a", "frame": 9, "null": True}]}])
        self.assertEqual(expected, 'layers[0].instances[1].name: "a" is already the name of instances[0]')
        self.assert_refused_like_the_file(scene, expected)

    def test_duplicate_and_empty_layer_names(self):
        scene = rising_cube_scene()
        scene.layers = [height_layer([]), height_layer([])]
        self.assert_refused_like_the_file(scene, 'layers[1].name: "height" is already the name of layers[0]')
        scene.layers = [sp.Layer("", height_layer([]).pose_space)]
        self.assert_refused_like_the_file(scene, "layers[0].name: must not be empty")

    def test_wrong_number_of_deltas(self):
        scene = rising_cube_scene()
        scene.layers = [height_layer([sp.PoseInstance("d", 2, sp.InstanceKind.DELTA, np.zeros((7, 3)))])]
        expected = self.file_refusal(layers=[{"name": "height", "pose": {"features": [
            {"type": "position", "mask": "y"}]}, "instances": [
            {"name": "d", "frame": 2, "deltas": [[0, 0, 0]] * 7}]}])
        self.assertIn("7 deltas, the carrier has 8 points", expected)
        self.assert_refused_like_the_file(scene, expected)

    def test_inf_channel_value_and_nan_translation(self):
        # JSON holds neither, so there is no file to compare with: the words are the validation's.
        scene = sp.Scene(cube_cage(), frames=(1, 11))
        scene.set_channel("exhale", [1, 2], [0.0, float("inf")])
        with self.assertRaises(sp.InputError) as caught:
            sp.Rig(scene, build_refiner=False)
        self.assertEqual(str(caught.exception),
                         "scene: animation.channels.exhale.keys[1]: expected finite numbers, got frame 2, value inf")
        scene = sp.Scene(cube_cage(), frames=(1, 11))
        scene.set_transform_keys([1], translations=np.array([[0.0, float("nan"), 0.0]]))
        with self.assertRaises(sp.InputError) as caught:
            scene.validate()
        self.assertIn("animation.transform.keys[0].translate: expected finite numbers, got [0, nan, 0]",
                      str(caught.exception))

    def test_every_problem_is_listed_as_the_loader_lists_them(self):
        scene = sp.Scene(cube_cage(), frames=(1, 11))
        scene.set_transform_keys([1, 1], scales=np.zeros((2, 3)))
        with self.assertRaises(sp.InputError) as caught:
            scene.validate()
        lines = str(caught.exception).splitlines()
        self.assertEqual(len(lines), 3)
        self.assertTrue(all(line.startswith("scene: animation.transform.keys[") for line in lines))

    def test_a_broken_cage_is_refused_before_it_is_refined(self):
        for counts, indices, words in (([3], [0, 1, 7], "face vertex index 7 out of range"),
                                       ([4], [0, 1, 2], "add up to more than the 3 face vertex indices"),
                                       ([], [], "empty mesh")):
            scene = sp.Scene(sp.Cage(np.zeros((3 if counts else 0, 3)), counts, indices))
            with self.assertRaises(sp.InputError) as caught:
                sp.Rig(scene)
            self.assertIn("scene: cage: ", str(caught.exception))
            self.assertIn(words, str(caught.exception))

    def test_a_valid_scene_saves_and_loads(self):
        scene = rising_cube_scene()
        scene.layers = [height_layer([sp.PoseInstance("a", 2), sp.PoseInstance("b", 9)])]
        scene.validate()
        scene.cage_path = "cube.obj"
        path = os.path.join(self.folder, "good.json")
        sp.save_scene(scene, path)
        self.assertEqual(sp.load_scene(path).frames, (1, 11))

    def test_save_without_a_cage_path_is_refused(self):
        out = os.path.join(self.folder, "nocage.json")
        with self.assertRaises(sp.InputError) as caught:
            sp.save_scene(rising_cube_scene(), out)
        self.assertIn("cage: expected a file name", str(caught.exception))
        self.assertFalse(os.path.exists(out))


class FrameLimitAndMemory(unittest.TestCase):
    def test_a_million_and_one_frames_are_refused_at_once(self):
        with self.assertRaises(sp.InputError) as caught:
            sp.Scene(cube_cage(), frames=(1, 1000001))
        self.assertEqual(str(caught.exception),
                         "frames: [1, 1000001] spans 1000001 frames, over the limit of 1000000 frames per shot")
        scene = sp.Scene(cube_cage(), frames=(1, 1000000))  # the limit itself is a shot
        with self.assertRaises(sp.InputError):
            scene.frames = (0, 1000000)
        self.assertEqual(scene.frames, (1, 1000000))

    def test_the_whole_int_range_is_refused_before_anything_is_allocated(self):
        with self.assertRaises(sp.InputError) as caught:
            sp.Rig(sp.Scene(cube_cage(), frames=(-2**31, 2**31 - 1)))
        self.assertIn("spans 4294967296 frames, over the limit of 1000000 frames per shot", str(caught.exception))

    def test_reversed_frames(self):
        with self.assertRaises(sp.InputError) as caught:
            sp.Scene(cube_cage(), frames=(5, 1))
        self.assertIn("reversed range [5, 1]", str(caught.exception))

    def test_the_memory_estimate_is_the_bakes(self):
        scene = rising_cube_scene(frames=(1, 200000), height_per_frame=1e-5)
        scene.layers = [height_layer([sp.PoseInstance("a", 2), sp.PoseInstance("b", 90000)])]
        before = sp.memory_limit()
        try:
            sp.set_memory_limit("10M")
            self.assertEqual(sp.memory_limit(), 10 * 1000 * 1000)
            with self.assertRaises(sp.InputError) as caught:
                sp.Rig(scene, build_refiner=False)
            message = str(caught.exception)
            self.assertIn("compiling 200000 frames of 1 layers needs an estimated", message)
            self.assertIn("over the limit of 10.0 MB", message)
            with self.assertRaises(sp.InputError):
                sp.set_memory_limit("lots")
        finally:
            sp.set_memory_limit(0)
        self.assertEqual(sp.memory_limit(), before)


if __name__ == "__main__":
    unittest.main()
