"""docs/blender.md's walkthrough, scripted literally through the add-on's
operators, both keyings (Blender's default Bézier, and Vector handles at the
contacts), judged on the evaluated mesh's height over width:

- the second contact (37) squashed to at most 0.85; each later contact no
  more squashed than the one before, but still below 0.95;
- every apex within 5% of the rest shape;
- not squashed the frame before touching the ground and stretched the frame
  after, with the outcome's own 5% for "squashed" and "stretched"; the last
  contact is where the ball comes to rest, so it does not leave the ground;
- no frame beyond the sculpts' range [0.42, 1.59].

The same keys in squashpose alone: tests/deformer/test_bouncing_ball.cpp
(`FirstShot`), whose closed-form curves are Blender's to within 3e-7."""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import blender_support as bs  # noqa: E402
from recipe_scene import (APEXES, CONTACTS, FIRST, KEYINGS, LAST, SCULPTS, build_recipe,  # noqa: E402
                          height_over_width)

CLI, OUT = bs.args()
bs.enable_addon()

LOW, HIGH = min(s[2] for s in SCULPTS), max(s[2] for s in SCULPTS)
SLACK = 0.01  # the subdivided sculpts' own extents differ from the cage's by about this


def table(keying):
    ball = build_recipe(keying)
    ratios = {f: height_over_width(ball, f) for f in range(FIRST, LAST + 1)}
    shown = sorted({1, 12, 13, 14, 19, 25, 31, 36, 37, 38, 41, 46, 50, 54, 55, 56, 60, 70})
    print(f"  {keying}: " + " ".join(f"{f}:{ratios[f]:.2f}" for f in shown))
    return ratios


def check(ratios):
    failures = []
    later = CONTACTS[1:]
    if ratios[later[0]] > 0.85:
        failures.append(f"second contact {later[0]}: {ratios[later[0]]:.3f} > 0.85")
    for before, after in zip(later, later[1:]):
        if ratios[after] < ratios[before] - 1e-3:
            failures.append(f"contact {after} ({ratios[after]:.3f}) more squashed than {before} ({ratios[before]:.3f})")
    for c in later:
        if ratios[c] >= 0.95:
            failures.append(f"contact {c}: {ratios[c]:.3f} not below 0.95")
    for a in APEXES:
        if abs(ratios[a] - 1.0) > 0.05:
            failures.append(f"apex {a}: {ratios[a]:.3f} not within 5% of rest")
    for c in CONTACTS:
        if ratios[c - 1] < 0.95:
            failures.append(f"frame {c - 1}, before contact {c}: squashed ({ratios[c - 1]:.3f})")
    for c in CONTACTS[:-1]:
        if ratios[c + 1] <= 1.05:
            failures.append(f"frame {c + 1}, leaving contact {c}: not stretched ({ratios[c + 1]:.3f})")
    for f, r in ratios.items():
        if not LOW - SLACK <= r <= HIGH + SLACK:
            failures.append(f"frame {f}: {r:.3f} beyond the sculpts' range [{LOW}, {HIGH}]")
    return failures


def test_add_layer_takes_the_librarys_new_layer():
    """Every setting of Add layer's layer is sp.new_layer's, as the exported scene shows."""
    import bpy
    from squashpose_blender.sp_module import sp
    bs.fresh_file()
    ball = bs.quad_ball()
    ball.keyframe_insert("location", frame=1)
    ball.location.z = 1.0
    ball.keyframe_insert("location", frame=10)
    bpy.context.scene.frame_start, bpy.context.scene.frame_end = 1, 10
    assert bpy.ops.squashpose.layer_add() == {"FINISHED"}
    path = bs.export(ball, OUT, "new-layer")
    ours, theirs = sp.load_scene(path).layers[0], sp.new_layer("layer1")
    assert [(f.kind, f.mask, f.channel) for f in ours.pose_space.features] == \
        [(f.kind, f.mask, f.channel) for f in theirs.pose_space.features]
    for name in ("normalisation", "difference", "scales"):
        assert getattr(ours.pose_space, name) == getattr(theirs.pose_space, name), name
    assert ours.pose_space.tracker.kind == theirs.pose_space.tracker.kind
    assert (ours.weights, ours.sigma, ours.lambda_) == (theirs.weights, theirs.sigma, theirs.lambda_)


def make_test(keying):
    def test():
        failures = check(table(keying))
        assert not failures, "; ".join(failures)
    test.__name__ = f"test_the_recipe_with_{keying}_keys"
    return test


bs.run([test_add_layer_takes_the_librarys_new_layer] + [make_test(k) for k in KEYINGS])
