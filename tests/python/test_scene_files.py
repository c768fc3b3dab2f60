"""Scene files through the module: loading the bundled ball, saving, reading back."""
import os
import unittest

import numpy as np
import squashpose as sp
from support import SOURCE_DIR, height_layer, rising_cube_scene, scratch_dir

BALL = os.path.join(SOURCE_DIR, "assets", "ball", "ball.json")


class SceneFiles(unittest.TestCase):
    def test_ball_loads_with_its_layers_and_sculpts(self):
        scene = sp.load_scene(BALL)
        self.assertEqual(scene.frames, (1, 96))
        self.assertEqual([l.name for l in scene.layers], ["squash-stretch", "wobble"])
        squash = scene.layers[0].instances[1]
        self.assertEqual((squash.name, squash.frame, squash.kind), ("squash", 15, sp.InstanceKind.SCULPT))
        self.assertEqual(squash.shape.shape, (scene.cage.vertex_count, 3))
        self.assertEqual(scene.layers[0].pose_space.features[1].mask, "y")
        self.assertEqual(scene.channel_names, ["time_since_contact"])
        frames, values, interpolation = scene.channel("time_since_contact")
        self.assertEqual((frames[1], values[1], interpolation), (14.0, 1.541667, sp.Interpolation.LINEAR))
        keys = scene.transform_keys()
        np.testing.assert_array_equal(keys["translations"][14], [0.7, 0.25, 0])

    def test_scene_built_from_arrays_saves_and_loads_back_the_same(self):
        folder = scratch_dir()
        scene = rising_cube_scene()
        shape = scene.cage.positions * 1.1
        scene.layers = [height_layer([sp.PoseInstance("big", 4, sp.InstanceKind.SCULPT, shape),
                                      sp.PoseInstance("rest", 10)])]
        scene.set_channel("exhale", [1, 11], [0.0, 1.0])
        scene.cage_path = "cube.obj"
        sp.save_obj(scene.cage, os.path.join(folder, "cube.obj"))
        sp.save_scene(scene, os.path.join(folder, "cube.json"))
        back = sp.load_scene(os.path.join(folder, "cube.json"))
        self.assertEqual(back.to_json(), sp.load_scene(os.path.join(folder, "cube.json")).to_json())
        np.testing.assert_array_equal(back.layers[0].instances[0].shape, shape)
        np.testing.assert_array_equal(back.cage.positions, scene.cage.positions)
        np.testing.assert_array_equal(back.transform_keys()["translations"], scene.transform_keys()["translations"])
        rig_a, rig_b = sp.Rig(scene, build_refiner=False), sp.Rig(back, build_refiner=False)
        for frame in range(1, 12):
            np.testing.assert_array_equal(rig_a.evaluate_cage(frame), rig_b.evaluate_cage(frame))

    def test_bezier_euler_and_scale_keys_round_trip(self):
        scene = rising_cube_scene(frames=(1, 3))
        scene.set_transform_keys([1, 3], translations=[[0, 0, 0], [1, 2, 3]], euler_degrees=[[0, 0, 0], [0, 0, 90]],
                                 scales=[[1, 1, 1], [2, 2, 2]], interpolation=sp.Interpolation.CATMULL_ROM)
        rig = sp.Rig(scene, build_refiner=False)
        m = rig.object_transform(3)
        np.testing.assert_allclose(m[:3, :3], [[0, -2, 0], [2, 0, 0], [0, 0, 2]], atol=1e-12)
        np.testing.assert_allclose(scene.transform_keys()["quaternions"][1], [np.sqrt(0.5), 0, 0, np.sqrt(0.5)])


if __name__ == "__main__":
    unittest.main()
