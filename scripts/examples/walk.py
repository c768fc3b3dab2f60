"""The walk cycle (paper Fig. 4, 7): a small creature walking in place under
per-vertex animation, squash and stretch at each weight shift."""
import math
import os

from .settings import ASSETS, FPS
from .text import json_text, obj_text, write_text
from .geometry import Mesh, centroid, rot_axis, rot_x, segment
from . import text


#
# The creature faces +Z, Y up, feet on y = 0; its left is +X. It walks in
# place (a walk cycle), so the right hand's X/Z trace a closed loop (paper
# Fig. 4): Z from the arm swing, X from the body swaying over the stance foot,
# a quarter cycle apart. The half of the loop a point is on says which foot is
# forward — the creature's rigid transform could not tell.

WALK_CYCLE = 24            # frames per cycle (two steps): an energetic 0.5 s step
WALK_FRAMES = (1, 48)      # two cycles, four steps: L R L R
WALK_LEG_SWING = math.radians(28)
WALK_ARM_SWING = math.radians(32)
WALK_SWAY = 0.035          # m, body over the stance foot
WALK_BOB = 0.025           # m, lowest when the legs are spread


def walk_cage():
    """Body box with legs, arms and head extruded from it; returns the mesh
    and, per part, its rings [ring0 (on the body), ring1, ...] for skinning."""
    m = Mesh()
    W, H, D = 0.5, 0.45, 0.3
    y0 = 0.5  # hips
    faces = m.box([6, 4, 2], [-W / 2, y0, -D / 2], [W / 2, y0 + H, D / 2])
    eps = 1e-9
    dx = W / 6
    dy = H / 4
    parts = {}

    def limb(region, direction, segments, name):
        rings = [m.region_vertices(region)]
        for seg in segments:
            ring, _ = m.extrude(region, seg)
            rings.append(ring)
        parts[name] = rings

    down = [0, -1, 0]
    # Legs from the bottom: 2x2 quads each, two columns of quads between them.
    # (Right leg at -X, left at +X: the creature faces +Z.)
    for name, x_lo in (("leg_r", -W / 2), ("leg_l", W / 2 - 2 * dx)):
        reg = m.faces_where(faces, lambda p, lo=x_lo: abs(p[1] - y0) < eps and
                            lo - eps <= p[0] <= lo + 2 * dx + eps)
        limb(reg, down, [segment(down, 0.06, 0.95), segment(down, 0.12, 0.9),
                         segment(down, 0.12, 0.9), segment(down, 0.1, 1.0),
                         segment(down, 0.07, 1.15), segment(down, 0.03, 0.9)], name)
    # Arms from the upper half of each side: out for the shoulder, bent down in
    # two steps, then down to a mitten hand.
    for name, sx in (("arm_r", -1), ("arm_l", 1)):
        out = [sx, 0, 0]
        axis = [0, 0, -sx]  # turning "out" towards "down"
        reg = m.faces_where(faces, lambda p, sx=sx: abs(p[0] - sx * W / 2) < eps and
                            p[1] >= y0 + 2 * dy - eps)
        limb(reg, out, [segment(out, 0.1, 0.9),
                        segment(out, 0.06, 0.9, axis, math.radians(45)),
                        segment(rot_axis(out, axis, math.radians(45)), 0.06, 1.0, axis, math.radians(45)),
                        segment(down, 0.12, 0.9), segment(down, 0.12, 0.95),
                        segment(down, 0.05, 1.25), segment(down, 0.06, 0.95),
                        segment(down, 0.03, 0.7)], name)
    # Head from the middle of the top: neck, then a wide round head.
    up = [0, 1, 0]
    reg = m.faces_where(faces, lambda p: abs(p[1] - (y0 + H)) < eps and abs(p[0]) <= dx + eps)
    limb(reg, up, [segment(up, 0.04, 0.8), segment(up, 0.05, 1.7), segment(up, 0.12, 1.05),
                   segment(up, 0.08, 0.95), segment(up, 0.04, 0.6)], "head")
    m.check_closed()
    return m, parts


def walk_phase(frame):
    return 2 * math.pi * (frame - WALK_FRAMES[0]) / WALK_CYCLE


def walk_pose_cage(rest, parts, frame):
    """Procedural skinning of the rest cage at `frame`. φ = 0 at frame 1;
    left leg forward most at φ = π/2 (frame 7), right at 3π/2 (frame 19).
    Limb rings blend in over their first two rings so joints bend smoothly."""
    phi = walk_phase(frame)
    sway = -WALK_SWAY * math.cos(phi)           # +X (left) at φ = π: weight on the left foot
    bob = WALK_BOB * math.cos(2 * phi)          # lowest at φ = π/2, 3π/2: legs spread
    yaw = math.radians(6) * math.sin(phi)       # hips turn with the stride
    pts = [list(p) for p in rest]

    def limb_rotate(name, angle, pivot, lift_from=None, lift=0.0):
        rings = parts[name]
        for k, ring in enumerate(rings):
            if k == 0:
                continue
            w = min(1.0, k / 2.0)
            for i in ring:
                p = rot_x(rest[i], angle * w, pivot)
                if lift_from is not None and k >= lift_from:
                    p[1] += lift
                pts[i] = p

    y_hip = 0.5
    leg_l = WALK_LEG_SWING * math.sin(phi)      # + = forward (+Z): rotation of -Y towards +Z
    # A swinging leg lifts its foot: the left leg swings forward during
    # φ ∈ (-π/2, π/2), i.e. when its angle is growing.
    lift_l = 0.05 * max(0.0, math.cos(phi))
    lift_r = 0.05 * max(0.0, -math.cos(phi))
    # rot_x with a positive angle turns +Y towards +Z, so -Y (a leg) towards -Z:
    # forward is a negative angle.
    limb_rotate("leg_l", -leg_l, [0, y_hip, 0], 3, lift_l)
    limb_rotate("leg_r", leg_l, [0, y_hip, 0], 3, lift_r)
    y_shoulder = 0.5 + 0.45 * 0.8
    arm_r = WALK_ARM_SWING * math.sin(phi)      # right arm forward with the left leg
    limb_rotate("arm_r", -arm_r, [0, y_shoulder, 0])
    limb_rotate("arm_l", arm_r, [0, y_shoulder, 0])
    # Whole body: yaw about the vertical axis, sway, bob. Feet get the yaw and
    # sway too (they slide a little on the ground) — a cartoon walk cycle.
    c, s = math.cos(yaw), math.sin(yaw)
    out = []
    for x, y, z in pts:
        out.append([c * x + s * z + sway, y + bob * (1 if y > 0.3 else 0.4), -s * x + c * z])
    return out


# Pose instances, three per step: stretch (anticipation), squash (weight
# shift), stretch (follow-through). Frames in the first cycle; the pose repeats
# every WALK_CYCLE frames, so the effect does too.
WALK_INSTANCES = [
    ("left-anticipation", 4, "stretch", +1),
    ("left-squash", 7, "squash", +1),
    ("left-follow-through", 10, "stretch", +1),
    ("right-anticipation", 16, "stretch", -1),
    ("right-squash", 19, "squash", -1),
    ("right-follow-through", 22, "stretch", -1),
]
WALK_SIGMA = 0.75


def walk_sculpt(points, kind, side):
    """Squash: 12% shorter (about the ground), wider to keep volume, leaning
    over the stance foot (side +1 = left = +X). Stretch: 10% taller, thinner,
    leaning the other way — up and off the foot."""
    cx = centroid(points)[0]
    if kind == "squash":
        s, lean = 0.88, 0.06 * side
    else:
        s, lean = 1.10, -0.03 * side
    q = 1 / math.sqrt(s)
    out = []
    for x, y, z in points:
        out.append([cx + (x - cx) * q + lean * y, y * s, z * q])
    return out


def make_walk():
    d = os.path.join(ASSETS, "walk")
    cage, parts = walk_cage()
    header = ["squashpose example: walking creature (body, head, two arms, two legs), %d quads, %d vertices"
              % (len(cage.f), len(cage.v)),
              "generated by scripts/make_examples.py; vertex order = degree-of-freedom order"]
    write_text(os.path.join(d, "walk.obj"), obj_text(header, cage.v, cage.f))
    first, last = WALK_FRAMES
    frames = {}
    for f in range(first, last + 1):
        frames[f] = walk_pose_cage(cage.v, parts, f)
        write_text(os.path.join(d, "frames", "walk_%04d.obj" % f),
                   obj_text(["walk cycle frame %d of walk.obj" % f], frames[f], cage.f))
    # Remove frames a previous run wrote beyond the current range.
    fdir = os.path.join(d, "frames")
    for name in sorted(os.listdir(fdir)):
        if name.startswith("walk_") and name.endswith(".obj"):
            n = int(name[5:9])
            if not first <= n <= last:
                if text.CHECK_ONLY:
                    text.DIFFERENT.append(os.path.join(fdir, name))
                else:
                    os.remove(os.path.join(fdir, name))
    instances = []
    for name, frame, kind, side in WALK_INSTANCES:
        file = "walk_%s.obj" % name
        write_text(os.path.join(d, file),
                   obj_text(["squashpose pose-instance sculpt of walk.obj at frame %d (%s)" % (frame, kind),
                             "generated by scripts/make_examples.py"],
                            walk_sculpt(frames[frame], kind, side), cage.f))
        instances.append({"name": name, "frame": frame, "sculpt": file})
    hand = parts["arm_r"][-1]
    scene = {
        "squashpose": 1,
        "cage": "walk.obj",
        "scheme": "catmark",
        "animation": {
            "fps": FPS,
            "frames": [first, last],
            "vertices": {"pattern": "frames/walk_%04d.obj", "first": first},
        },
        "layers": [
            {"name": "step-squash-stretch", "enabled": True,
             "pose": {"tracker": {"centroid": hand},
                      "features": [{"type": "position", "mask": "xz"}],
                      "normalise": "stddev"},
             "sigma": WALK_SIGMA, "lambda": 0.0, "weights": "normalised",
             "carrier": "cage",
             "instances": instances},
        ],
        "output": {"level": 2, "limit": True, "formats": ["glb", "csv", "png"], "name": "walk"},
    }
    write_text(os.path.join(d, "walk.json"), json_text(scene))
    return scene, frames, hand
