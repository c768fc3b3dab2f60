"""Limit-surface regression checks from Python: goldens written and compared as
`squashpose limit` does. The moved-vertex case is checked against the closed
form of Catmull-Clark's limit mask: an interior vertex of valence 4 moves its
limit point by 4/9 of its own move."""
import json
import os
import unittest

import squashpose as sp
from support import SOURCE_DIR, scratch_dir

BALL_CAGE = os.path.join(SOURCE_DIR, "assets", "cages", "ball.obj")
BALL_SCENE = os.path.join(SOURCE_DIR, "assets", "ball", "ball.json")


def valence_four_vertex(obj_text):
    faces_of = {}
    for line in obj_text.splitlines():
        if line.startswith("f "):
            for token in line.split()[1:]:
                index = int(token.split("/")[0]) - 1
                faces_of[index] = faces_of.get(index, 0) + 1
    return min(v for v, count in faces_of.items() if count == 4)


def moved_cage(folder, dy):
    with open(BALL_CAGE) as f:
        text = f.read()
    vertex = valence_four_vertex(text)
    lines, seen = [], -1
    for line in text.splitlines():
        if line.startswith("v "):
            seen += 1
            if seen == vertex:
                x, y, z = (float(t) for t in line.split()[1:4])
                line = "v %r %r %r" % (x, y + dy, z)
        lines.append(line)
    path = os.path.join(folder, "moved.obj")
    with open(path, "w") as f:
        f.write("\n".join(lines) + "\n")
    return path


class LimitGoldens(unittest.TestCase):
    def setUp(self):
        self.dir = scratch_dir()

    def test_a_golden_written_then_compared_has_zero_error(self):
        golden = os.path.join(self.dir, "ball.csv")
        sp.write_limit_golden(BALL_CAGE, golden, samples="vertices:2")
        result = sp.check_limit(BALL_CAGE, golden, samples="vertices:2", tolerance=0.0)
        self.assertTrue(result.passed)
        self.assertTrue(result)
        self.assertEqual(result.failures, 0)
        # vertices:2 of a closed all-quad cage: V' = V + E + F, E' = 2E + 4F, F' = 4F, twice.
        with open(BALL_CAGE) as f:
            lines = f.read().splitlines()
        v = sum(1 for line in lines if line.startswith("v "))
        f = sum(1 for line in lines if line.startswith("f "))
        e = 2 * f
        for _ in range(2):
            v, e, f = v + e + f, 2 * e + 4 * f, 4 * f
        self.assertEqual(result.count, v)
        self.assertEqual(result.worst_position["position_error"], 0.0)

    def test_a_moved_vertex_fails_by_four_ninths_of_its_move(self):
        dy = 0.01
        golden = os.path.join(self.dir, "v.csv")
        sp.write_limit_golden(BALL_CAGE, golden, samples="vertices:2")
        moved = moved_cage(self.dir, dy)

        def check(factor):
            return sp.check_limit(moved, golden, samples="vertices:2", tolerance=4.0 / 9.0 * dy * factor,
                                  relative_to="absolute", normal_degrees=180.0)

        self.assertTrue(check(1.0001).passed)
        below = check(0.9999)
        self.assertFalse(below.passed)
        self.assertEqual(below.failures, 1)
        self.assertAlmostEqual(below.worst_position["position_error"], 4.0 / 9.0 * dy, delta=1e-7)
        self.assertIn("1 beyond tolerance", below.summary)
        report = json.loads(below.report_json)
        self.assertFalse(report["passed"])
        self.assertEqual(report["failures"], 1)

    def test_scene_frames_round_trip(self):
        golden = os.path.join(self.dir, "shot.csv")
        sp.write_limit_golden(BALL_SCENE, golden, samples="grid:1", frames=(14, 16))
        result = sp.check_limit(BALL_SCENE, golden, samples="grid:1", frames=(14, 16))
        self.assertTrue(result.passed, result.summary)
        self.assertEqual(result.worst_position["frame"] in (14, 15, 16), True)
        with self.assertRaises(sp.InputError) as caught:
            sp.check_limit(BALL_SCENE, golden, samples="grid:1", frames=(14, 17))
        self.assertIn("shot.csv", str(caught.exception))

    def test_bad_arguments_are_input_errors(self):
        golden = os.path.join(self.dir, "g.csv")
        sp.write_limit_golden(BALL_CAGE, golden, samples="grid:1")
        with self.assertRaises(sp.InputError) as caught:
            sp.check_limit(BALL_CAGE, golden, samples="grid:1", relative_to="box")
        self.assertIn("relative_to", str(caught.exception))
        with self.assertRaises(sp.InputError) as caught:
            sp.check_limit(BALL_CAGE, golden, samples="grid:1", frames=(1, 2))
        self.assertNotIn("\n", str(caught.exception))
        with self.assertRaises(sp.InputError):
            sp.check_limit(BALL_CAGE, golden, samples="grid:1", tolerance=-1.0)
        with self.assertRaises(sp.InputError):
            sp.check_limit(BALL_CAGE, os.path.join(self.dir, "missing.csv"), samples="grid:1")
        self.assertEqual(sorted(os.listdir(self.dir)), ["g.csv"])


if __name__ == "__main__":
    unittest.main()
