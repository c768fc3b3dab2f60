"""Small scenes built from arrays for the module's tests."""
import os
import tempfile

import numpy as np
import squashpose as sp

SOURCE_DIR = os.environ.get("SQUASHPOSE_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))

CUBE_POSITIONS = np.array([[x, y, z] for x in (-1.0, 1.0) for y in (-1.0, 1.0) for z in (-1.0, 1.0)])
# Outward-facing quads of the cube above (vertex index = 4x + 2y + z with 0/1 coordinates).
CUBE_FACES = [[0, 1, 3, 2], [4, 6, 7, 5], [0, 4, 5, 1], [2, 3, 7, 6], [0, 2, 6, 4], [1, 5, 7, 3]]


def cube_cage(scheme=sp.Scheme.CATMULL_CLARK):
    return sp.Cage(CUBE_POSITIONS, [4] * 6, [i for f in CUBE_FACES for i in f], scheme)


def rising_cube_scene(frames=(1, 11), height_per_frame=0.1):
    """A cube translated up linearly from y = 0, one key per frame."""
    scene = sp.Scene(cube_cage(), fps=24.0, frames=frames)
    keys = list(range(frames[0], frames[1] + 1))
    translations = np.array([[0.0, height_per_frame * (f - frames[0]), 0.0] for f in keys])
    scene.set_transform_keys(keys, translations=translations)
    return scene


def height_layer(instances, sigma=1.0, normalisation=sp.Normalisation.NONE):
    pose = sp.PoseSpace(sp.Tracker(sp.TrackerKind.ORIGIN), [sp.Feature(sp.FeatureKind.POSITION, "y")],
                        normalisation)
    return sp.Layer("height", pose, instances, sigma=sigma)


def scratch_dir():
    return tempfile.mkdtemp(prefix="squashpose-python-")
