#!/usr/bin/env python3
"""Generates the three bundled examples of Roberts & Mallett §IV into assets/.

    scripts/make_examples.py            # (re)writes assets/ball, assets/walk, assets/punch
    scripts/make_examples.py --report   # also prints each layer's α over the shot
    scripts/make_examples.py --check    # writes nothing; exit 1 if any file differs

Everything is built from code (no hand-edited files) so that a change of idea
is a change here, and the bytes are reproducible: numbers are rounded to six
decimals before they are written, so the output does not depend on the last
bit of a platform's sin/cos. Python 3 standard library only.

The examples:
  ball/   a bouncing ball: squash & stretch on (height, vertical direction,
          speed) taught on the first bounce only, plus a secondary wobble on
          (time since contact, speed).
  walk/   a small creature walking in place (per-vertex animation): squash at
          each weight shift, stretch before and after it, on the right hand's
          X/Z position, which tells a left step from a right step.
  punch/  a forearm and fist punching (transform animation) on a 5x3x3
          Bernstein lattice: null, inflate while drawing back, null, stretch
          while gaining momentum, squash as it slows.
"""
import json
import math
import os
import sys

ROOT = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
ASSETS = os.path.join(ROOT, "assets")
FPS = 24
G = 9.81  # m/s², so that the bounces read as real-world timing


# --------------------------------------------------------------------- output

def num(x):
    """Shortest text of x rounded to 6 decimals ("-0" folded into "0")."""
    r = round(float(x), 6)
    if r == 0:
        return "0"
    s = "%.6f" % r
    s = s.rstrip("0").rstrip(".")
    return s


CHECK_ONLY = False   # --check: compare instead of writing
DIFFERENT = []       # files that are not what this script writes


def write_text(path, text):
    """Writes only when the bytes differ, through a temporary file and rename,
    so regenerating leaves unchanged files untouched (and git quiet)."""
    if os.path.exists(path):
        with open(path, "r", encoding="utf-8", newline="") as f:
            if f.read() == text:
                return
    if CHECK_ONLY:
        DIFFERENT.append(path)
        return
    os.makedirs(os.path.dirname(path), exist_ok=True)
    tmp = path + ".tmp"
    with open(tmp, "w", encoding="utf-8", newline="\n") as f:
        f.write(text)
    os.replace(tmp, path)


def obj_text(header, points, faces):
    lines = ["# " + h for h in header]
    lines += ["v %s %s %s" % (num(p[0]), num(p[1]), num(p[2])) for p in points]
    lines += ["f " + " ".join(str(i + 1) for i in f) for f in faces]
    return "\n".join(lines) + "\n"


def json_text(obj):
    """Indented JSON, but short numeric lists (vectors, keys) on one line, so a
    scene stays readable and diffs stay local."""
    def enc(o, indent):
        pad = "  " * indent
        if isinstance(o, dict):
            if not o:
                return "{}"
            items = [pad + "  " + json.dumps(k) + ": " + enc(v, indent + 1) for k, v in o.items()]
            flat = "{" + ", ".join(json.dumps(k) + ": " + enc(v, 0) for k, v in o.items()) + "}"
            if len(flat) <= 100 and all(not isinstance(v, (dict, list)) or _is_flat(v)
                                        for v in o.values()):
                return flat
            return "{\n" + ",\n".join(items) + "\n" + pad + "}"
        if isinstance(o, list):
            if _is_flat(o):
                return "[" + ", ".join(enc(v, 0) for v in o) + "]"
            return "[\n" + ",\n".join(pad + "  " + enc(v, indent + 1) for v in o) + "\n" + pad + "]"
        if isinstance(o, bool) or o is None or isinstance(o, str):
            return json.dumps(o)
        if isinstance(o, int):
            return str(o)
        return num(o)
    return enc(obj, 0) + "\n"


def _is_flat(lst):
    if isinstance(lst, dict):
        return False
    if all(isinstance(v, (int, float, str, bool)) for v in lst):
        return True
    return all(isinstance(v, (int, float, str, bool)) or
               (isinstance(v, list) and all(isinstance(w, (int, float)) for w in v) and len(v) <= 4)
               for v in lst) and len(lst) <= 12


# ----------------------------------------------------------------- vec maths

def add(a, b): return [a[0] + b[0], a[1] + b[1], a[2] + b[2]]
def sub(a, b): return [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
def mul(a, s): return [a[0] * s, a[1] * s, a[2] * s]
def dot(a, b): return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
def norm(a): return math.sqrt(dot(a, a))
def centroid(pts): return mul([sum(p[i] for p in pts) for i in range(3)], 1.0 / len(pts))


def rot_x(p, angle, pivot):
    """Rotates p about the X axis through pivot (positive: +Y towards +Z)."""
    c, s = math.cos(angle), math.sin(angle)
    d = sub(p, pivot)
    return add(pivot, [d[0], c * d[1] - s * d[2], s * d[1] + c * d[2]])


def rot_axis(d, axis, angle):
    """Rodrigues rotation of vector d about unit axis."""
    c, s = math.cos(angle), math.sin(angle)
    cross = [axis[1] * d[2] - axis[2] * d[1], axis[2] * d[0] - axis[0] * d[2],
             axis[0] * d[1] - axis[1] * d[0]]
    k = dot(axis, d) * (1 - c)
    return [d[i] * c + cross[i] * s + axis[i] * k for i in range(3)]


# -------------------------------------------------------------- mesh building

class Mesh:
    """A polygon mesh built by box modelling: a subdivided box, then region
    extrusions. Faces are counter-clockwise seen from outside; every edge is
    shared by exactly two faces, so the result is a closed all-quad cage."""

    def __init__(self):
        self.v = []
        self.f = []

    def box(self, n, lo, hi):
        """Surface of a box lo..hi split into n[0] x n[1] x n[2] cells."""
        index = {}

        def vid(i, j, k):
            key = (i, j, k)
            if key not in index:
                index[key] = len(self.v)
                self.v.append([lo[a] + (hi[a] - lo[a]) * (key[a] / n[a]) for a in range(3)])
            return index[key]

        # For each side: fixed axis a at value 0 or n[a], and two running axes
        # (u, w) ordered so that u x w points outward.
        sides = []
        for a in range(3):
            u, w = (a + 1) % 3, (a + 2) % 3
            sides.append((a, n[a], u, w))   # +a side: u x w = +a
            sides.append((a, 0, w, u))      # -a side: w x u = -a
        first = len(self.f)
        for a, fixed, u, w in sides:
            for iu in range(n[u]):
                for iw in range(n[w]):
                    quad = []
                    for du, dw in ((0, 0), (1, 0), (1, 1), (0, 1)):
                        c = [0, 0, 0]
                        c[a], c[u], c[w] = fixed, iu + du, iw + dw
                        quad.append(vid(*c))
                    self.f.append(quad)
        return list(range(first, len(self.f)))

    def faces_where(self, candidates, pred):
        """Faces among candidates whose every vertex satisfies pred(position)."""
        return [fi for fi in candidates if all(pred(self.v[i]) for i in self.f[fi])]

    def extrude(self, region, move):
        """Extrudes the faces `region` once: their boundary vertices are
        copied, the region's faces move onto the copies, a quad joins each boundary edge to
        its copy, and move(old_positions) gives the copies' positions. Returns
        (ring: new vertex indices in the old vertices' order, new side faces)."""
        edges = set()
        for fi in region:
            f = self.f[fi]
            for k in range(len(f)):
                edges.add((f[k], f[(k + 1) % len(f)]))
        old = sorted({i for fi in region for i in self.f[fi]})
        boundary = {a for a, b in edges if (b, a) not in edges}
        # Boundary vertices are copied (the old ones stay with the faces around
        # the region); interior ones only belong to the region, so they move.
        positions = [list(self.v[i]) for i in old]
        new = {}
        for i in old:
            if i in boundary:
                new[i] = len(self.v)
                self.v.append(list(self.v[i]))
            else:
                new[i] = i
        moved = move(positions)
        for i, p in zip(old, moved):
            self.v[new[i]] = p
        sides = []
        for fi in region:
            f = self.f[fi]
            for k in range(len(f)):
                a, b = f[k], f[(k + 1) % len(f)]
                if (b, a) not in edges:
                    sides.append(len(self.f))
                    self.f.append([a, b, new[b], new[a]])
        for fi in region:
            self.f[fi] = [new[i] for i in self.f[fi]]
        return [new[i] for i in old], sides

    def region_vertices(self, region):
        return sorted({i for fi in region for i in self.f[fi]})

    def check_closed(self):
        edges = {}
        for f in self.f:
            for k in range(len(f)):
                e = (f[k], f[(k + 1) % len(f)])
                assert e not in edges, "edge used twice in one direction: %s" % (e,)
                edges[e] = True
        for a, b in edges:
            assert (b, a) in edges, "boundary edge %d-%d" % (a, b)
        used = {i for f in self.f for i in f}
        assert used == set(range(len(self.v))), "unused vertices"


def segment(direction, length, scale=1.0, bend_axis=None, bend=0.0):
    """A move for Mesh.extrude: the ring is scaled about its centroid within
    its plane, optionally turned by `bend` radians about `bend_axis` through the
    centroid, then pushed `length` along `direction` (turned too)."""
    def move(pts):
        c = centroid(pts)
        d = direction
        out = []
        for p in pts:
            r = sub(p, c)
            along = mul(d, dot(r, d))
            r = add(along, mul(sub(r, along), scale))
            if bend_axis is not None:
                r = rot_axis(r, bend_axis, bend)
            out.append(r)
        dd = rot_axis(d, bend_axis, bend) if bend_axis is not None else d
        cc = add(c, mul(dd, length))
        return [add(cc, r) for r in out]
    return move


# ====================================================================== ball

BALL_R = 0.25       # m
BALL_N = 8          # quads per cube side edge: 6·8² = 384 faces
BALL_CONTACTS = [15, 33, 45, 53, 58, 61]  # frames the ball touches the ground
BALL_FRAMES = (1, 96)
BALL_VX0 = 1.2      # m/s, horizontal speed before the first contact
BALL_FRICTION = 0.75  # horizontal speed kept at each contact


def ball_cage():
    """Quad sphere: a cube with BALL_N² quads per side, spherified with the
    area-balancing map x·sqrt(1 - y²/2 - z²/2 + y²z²/3) (quads of similar size,
    unlike plain normalisation). Poles (0, ±r, 0) are vertices (BALL_N even), so
    the rest vertical extent of the cage is exactly 2r."""
    m = Mesh()
    m.box([BALL_N] * 3, [-1, -1, -1], [1, 1, 1])
    out = []
    for x, y, z in m.v:
        sx = x * math.sqrt(max(0.0, 1 - y * y / 2 - z * z / 2 + y * y * z * z / 3))
        sy = y * math.sqrt(max(0.0, 1 - z * z / 2 - x * x / 2 + z * z * x * x / 3))
        sz = z * math.sqrt(max(0.0, 1 - x * x / 2 - y * y / 2 + x * x * y * y / 3))
        out.append([BALL_R * sx, BALL_R * sy, BALL_R * sz])
    m.v = out
    m.check_closed()
    return m


def ball_trajectory():
    """Centre of the ball per frame (BALL_FRAMES inclusive): a drop from rest
    at frame 1, then parabolas under G between the contact frames. Each flight
    lasts a whole number of frames so that every contact falls on a frame; the
    flight times 28 (the drop, mirrored), 18, 12, 8, 5, 3 frames mean a
    restitution (take-off / landing speed) of 0.64, 0.67, 0.67, 0.63, 0.6 — a
    rubber ball. Horizontal speed drops by BALL_FRICTION at each contact and is
    gone after the last one. Returns [(x, y)] per frame."""
    first, last = BALL_FRAMES
    c = BALL_CONTACTS
    drop = (c[0] - first) / FPS
    h0 = 0.5 * G * drop * drop
    out = []
    x = 0.0
    vx = BALL_VX0
    for f in range(first, last + 1):
        if f <= c[0]:
            t = (f - first) / FPS
            y = BALL_R + h0 - 0.5 * G * t * t
            x = vx * t
        elif f <= c[-1]:
            k = max(i for i in range(len(c) - 1) if c[i] < f)
            t0, t1 = c[k], c[k + 1]
            T = (t1 - t0) / FPS
            t = (f - t0) / FPS
            vy0 = 0.5 * G * T
            y = BALL_R + vy0 * t - 0.5 * G * t * t
            # x: sum of the earlier flights' horizontal travel, then this one's
            xs = BALL_VX0 * drop
            v = BALL_VX0
            for i in range(k):
                v *= BALL_FRICTION
                xs += v * (c[i + 1] - c[i]) / FPS
            v *= BALL_FRICTION
            x = xs + v * t
        else:
            y = BALL_R
        if f == c[-1] or f > c[-1]:
            y = BALL_R
        out.append((x, y))
    return out


def scale_about(points, origin, sx, sy, sz):
    return [[origin[0] + (p[0] - origin[0]) * sx, origin[1] + (p[1] - origin[1]) * sy,
             origin[2] + (p[2] - origin[2]) * sz] for p in points]


def ball_sculpts(rest):
    """The artist's three shapes on the first bounce, and the wobble.
    Stretch and squash keep the volume (y by s, x and z by 1/sqrt(s)). The
    squash is about the contact point (the bottom pole) so the ball stays on
    the ground; the stretches are about the centre (the ball is in the air)."""
    r = BALL_R
    stretch_before = scale_about(rest, [0, 0, 0], 1 / math.sqrt(1.35), 1.35, 1 / math.sqrt(1.35))
    squash = scale_about(rest, [0, -r, 0], 1 / math.sqrt(0.65), 0.65, 1 / math.sqrt(0.65))
    stretch_after = scale_about(rest, [0, 0, 0], 1 / math.sqrt(1.25), 1.25, 1 / math.sqrt(1.25))
    # Secondary action: the middle of the ball lags sideways behind the top and
    # bottom, as a soft body does after an impact (a bulge, not a translation).
    wobble = []
    for p in rest:
        h = p[1] / r
        wobble.append([p[0] + 0.07 * (1 - h * h) * (1 + 0.5 * p[0] / r), p[1], p[2]])
    return {"ball_stretch_before.obj": stretch_before, "ball_squash.obj": squash,
            "ball_stretch_after.obj": stretch_after, "ball_wobble.obj": wobble}


def time_since_contact_keys():
    """Channel `time_since_contact` (seconds): 0 at every contact, growing at
    1 s/s until the next. Before the first contact the ball has been falling
    since frame 1; the channel starts at 1 s there so that the drop reads as
    'long after any contact' (nothing to wobble about). Linear keys, with the
    reset made by a key on the frame before each contact."""
    first, last = BALL_FRAMES
    c = BALL_CONTACTS
    keys = [[first, 1.0], [c[0] - 1, 1.0 + (c[0] - 1 - first) / FPS]]
    for i, f in enumerate(c):
        keys.append([f, 0.0])
        nxt = c[i + 1] - 1 if i + 1 < len(c) else last
        keys.append([nxt, (nxt - f) / FPS])
    return keys


def make_ball():
    d = os.path.join(ASSETS, "ball")
    cage = ball_cage()
    header = ["squashpose example: quad-sphere ball, radius %s m, %d faces, %d vertices"
              % (num(BALL_R), len(cage.f), len(cage.v)),
              "generated by scripts/make_examples.py; vertex order = degree-of-freedom order"]
    write_text(os.path.join(d, "ball.obj"), obj_text(header, cage.v, cage.f))
    for name, pts in ball_sculpts(cage.v).items():
        write_text(os.path.join(d, name),
                   obj_text(["squashpose pose-instance sculpt of ball.obj (same vertices, same order)",
                             "generated by scripts/make_examples.py"], pts, cage.f))
    traj = ball_trajectory()
    first, last = BALL_FRAMES
    keys = [{"frame": f, "translate": [x, y, 0]} for f, (x, y) in zip(range(first, last + 1), traj)]
    c0 = BALL_CONTACTS[0]
    scene = {
        "squashpose": 1,
        "cage": "ball.obj",
        "scheme": "catmark",
        "animation": {
            "fps": FPS,
            "frames": [first, last],
            "transform": {"interpolation": "linear", "keys": keys},
            "channels": {"time_since_contact": {"interpolation": "linear",
                                                "keys": time_since_contact_keys()}},
        },
        "layers": [
            {"name": "squash-stretch", "enabled": True,
             "pose": {"tracker": "origin",
                      "features": [{"type": "position", "mask": "y"},
                                   {"type": "direction", "mask": "y"},
                                   {"type": "speed"}],
                      "normalise": BALL_SCALES},
             "sigma": BALL_SIGMA, "lambda": 0.0,
             "carrier": "cage",
             "instances": [
                 {"name": "stretch-before", "frame": c0 - 1, "sculpt": "ball_stretch_before.obj"},
                 {"name": "squash", "frame": c0, "sculpt": "ball_squash.obj"},
                 {"name": "stretch-after", "frame": c0 + 1, "sculpt": "ball_stretch_after.obj"},
                 {"name": "at-rest", "frame": last, "null": True}]},
            {"name": "wobble", "enabled": True,
             "pose": {"tracker": "origin",
                      "features": [{"type": "channel", "name": "time_since_contact"},
                                   {"type": "speed"}],
                      "normalise": WOBBLE_SCALES},
             "sigma": WOBBLE_SIGMA, "lambda": 0.0,
             "carrier": "cage",
             "instances": [
                 {"name": "impact", "frame": c0, "null": True},
                 {"name": "wobble", "frame": c0 + WOBBLE_DELAY, "sculpt": "ball_wobble.obj"},
                 {"name": "settled", "frame": c0 + 2 * WOBBLE_DELAY + 1, "null": True}]},
        ],
        "output": {"level": 2, "limit": True, "formats": ["glb", "csv", "png"], "name": "ball"},
    }
    write_text(os.path.join(d, "ball.json"), json_text(scene))
    return scene


# Pose-space scales (explicit normalisation), in the units of each dimension:
# height in metres, vertical direction (-1, 0, 1), speed in m/s. The standard
# deviation would measure height against the whole 1.7 m drop, and then a ball
# a few centimetres above the ground on a later, slower bounce sits closer to
# the contact pose than the contact of that bounce does (the contact frame's
# central-difference velocity still points down): it squashes in mid-air.
# Measuring height in 3 cm steps keeps the squash on the ground.
BALL_SCALES = [0.03, 1.5, 0.7]
BALL_SIGMA = 1.0
# Wobble: time since contact in 0.1 s steps, speed in m/s.
WOBBLE_SCALES = [0.1, 1.0]
WOBBLE_SIGMA = 1.0
WOBBLE_DELAY = 4   # frames after contact at which the wobble is sculpted


# ====================================================================== walk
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
                if CHECK_ONLY:
                    DIFFERENT.append(os.path.join(fdir, name))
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
             "sigma": WALK_SIGMA, "lambda": 0.0,
             "carrier": "cage",
             "instances": instances},
        ],
        "output": {"level": 2, "limit": True, "formats": ["glb", "csv", "png"], "name": "walk"},
    }
    write_text(os.path.join(d, "walk.json"), json_text(scene))
    return scene, frames, hand


# ===================================================================== punch
#
# A forearm and fist pointing along +X (the punch direction), elbow at x = 0.
# The object transform carries the punch; the deformation lives on a 5x3x3
# Bernstein lattice around the cage, so five instances cost 45 points each.

PUNCH_FRAMES = (1, 48)
PUNCH_LATTICE = [5, 3, 3]
PUNCH_PADDING = 0.1
PUNCH_SIGMA = 0.5
PUNCH_SCALES = [0.15, 2.0]


def punch_cage():
    m = Mesh()
    h = 0.045  # forearm half-thickness at the elbow
    faces = m.box([1, 4, 4], [-0.04, -h, -h], [0.0, h, h])
    reg = m.faces_where(faces, lambda p: abs(p[0]) < 1e-9)
    x = [1, 0, 0]
    fist_rings = []
    for seg in [segment(x, 0.06, 0.97), segment(x, 0.06, 0.95), segment(x, 0.06, 0.93),
                segment(x, 0.06, 0.9), segment(x, 0.05, 0.88),              # forearm to wrist
                segment(x, 0.025, 0.95),                                    # wrist
                segment(x, 0.03, 1.9), segment(x, 0.035, 1.05),             # fist
                segment(x, 0.035, 1.0), segment(x, 0.03, 0.95),
                segment(x, 0.012, 0.75)]:                                   # knuckles
        ring, _ = m.extrude(reg, seg)
        fist_rings.append(ring)
    m.check_closed()
    fist = sorted({i for r in fist_rings[6:] for i in r})
    return m, fist


def smoothstep(a, b, t):
    u = min(1.0, max(0.0, (t - a) / (b - a)))
    return u * u * (3 - 2 * u)


def punch_x(frame):
    """Fist travel along X (m): guard, draw back (eased), a small wind-up creep,
    strike (constant acceleration from rest), brake hard (constant
    deceleration to rest at full reach), settle back to guard."""
    f = frame
    back = -0.15
    if f <= 5:
        return 0.0
    if f <= 17:
        return back * smoothstep(5, 17, f)
    b = back - 0.01
    if f <= 21:
        return back - 0.01 * smoothstep(17, 21, f)   # a small wind-up creep
    strike_end, strike_x = 27, 0.3
    if f <= strike_end:
        u = (f - 21) / (strike_end - 21)
        return b + (strike_x - b) * u * u
    v0 = 2 * (strike_x - b) / (strike_end - 21)     # per frame at the end of the strike
    brake = 3
    reach = strike_x + v0 * brake / 2
    if f <= strike_end + brake:
        u = (f - strike_end) / brake
        return strike_x + (reach - strike_x) * (1 - (1 - u) ** 2)
    return reach * (1 - smoothstep(strike_end + brake, 46, f))


def lattice_rest(points, dims, padding):
    """Rest lattice as the rig builds it (docs/design.md §3): a regular grid over the
    rest cage's bounding box grown by padding·(largest extent) on every side;
    point order x fastest, then y, then z."""
    lo = [min(p[a] for p in points) for a in range(3)]
    hi = [max(p[a] for p in points) for a in range(3)]
    pad = padding * max(hi[a] - lo[a] for a in range(3))
    lo = [v - pad for v in lo]
    hi = [v + pad for v in hi]
    out = []
    for k in range(dims[2]):
        for j in range(dims[1]):
            for i in range(dims[0]):
                out.append([lo[0] + (hi[0] - lo[0]) * i / (dims[0] - 1),
                            lo[1] + (hi[1] - lo[1]) * j / (dims[1] - 1),
                            lo[2] + (hi[2] - lo[2]) * k / (dims[2] - 1)])
    return out, lo, hi


def punch_lattice_deltas(lat, dims, lo, hi):
    """Lattice-point deltas of the three sculpted instances, by lattice slab
    i along X (i = 0 at the elbow end, 4 beyond the knuckles)."""
    cy, cz = (lo[1] + hi[1]) / 2, (lo[2] + hi[2]) / 2
    n = dims[0]

    def per_slab(fn):
        out = []
        for idx, p in enumerate(lat):
            i = idx % n
            out.append(sub(fn(p, i), p))
        return out

    def widen(p, s):
        return [p[0], cy + (p[1] - cy) * s, cz + (p[2] - cz) * s]

    # Inflate: the fist swells (end slabs), the forearm barely.
    inflate = per_slab(lambda p, i: widen(p, [1.0, 1.0, 1.08, 1.45, 1.6][i]))
    # Stretch: the far slabs pulled forward and thinned, a volume-keeping
    # elongation growing towards the fist.
    stretch = per_slab(lambda p, i: widen([p[0] + [0, 0.03, 0.08, 0.14, 0.2][i], p[1], p[2]],
                                          [1.0, 0.95, 0.88, 0.8, 0.75][i]))
    # Squash: the knuckle slab pushed back into the fist, which bulges.
    squash = per_slab(lambda p, i: widen([p[0] - [0, 0, 0.02, 0.06, 0.11][i], p[1], p[2]],
                                         [1.0, 1.0, 1.1, 1.4, 1.55][i]))
    return inflate, stretch, squash


def make_punch():
    d = os.path.join(ASSETS, "punch")
    cage, fist = punch_cage()
    header = ["squashpose example: forearm and fist pointing along +X, elbow at x = 0, %d quads, %d vertices"
              % (len(cage.f), len(cage.v)),
              "generated by scripts/make_examples.py; vertex order = degree-of-freedom order"]
    write_text(os.path.join(d, "punch.obj"), obj_text(header, cage.v, cage.f))
    lat, lo, hi = lattice_rest(cage.v, PUNCH_LATTICE, PUNCH_PADDING)
    inflate, stretch, squash = punch_lattice_deltas(lat, PUNCH_LATTICE, lo, hi)
    first, last = PUNCH_FRAMES
    keys = [{"frame": f, "translate": [punch_x(f), 0.02 * math.sin(math.pi * smoothstep(5, 21, f)), 0]}
            for f in range(first, last + 1)]
    # A lattice sculpt file as well, for viewing in any OBJ viewer (points only).
    write_text(os.path.join(d, "punch_lattice_rest.obj"),
               obj_text(["rest lattice of punch.obj: %dx%dx%d points, padding %s, x fastest then y then z"
                         % (PUNCH_LATTICE[0], PUNCH_LATTICE[1], PUNCH_LATTICE[2], num(PUNCH_PADDING)),
                         "for reference only; the scene's instances store lattice deltas inline"],
                        lat, []))
    scene = {
        "squashpose": 1,
        "cage": "punch.obj",
        "scheme": "catmark",
        "animation": {
            "fps": FPS,
            "frames": [first, last],
            "transform": {"interpolation": "linear", "keys": keys},
        },
        "layers": [
            {"name": "punch", "enabled": True,
             "pose": {"tracker": {"centroid": fist},
                      "features": [{"type": "position", "mask": "x"},
                                   {"type": "velocity", "mask": "x"}],
                      "normalise": PUNCH_SCALES},
             "sigma": PUNCH_SIGMA, "lambda": 0.0,
             "carrier": {"lattice": {"points": PUNCH_LATTICE, "padding": PUNCH_PADDING,
                                     "basis": "bernstein"}},
             "instances": [
                 {"name": "guard", "frame": 1, "null": True},
                 {"name": "inflate-drawing-back", "frame": 11, "deltas": inflate},
                 {"name": "drawn-back", "frame": 20, "null": True},
                 {"name": "stretch-strike", "frame": 26, "deltas": stretch},
                 {"name": "squash-slowing", "frame": 29, "deltas": squash}]},
        ],
        "output": {"level": 2, "limit": True, "formats": ["glb", "csv", "png"], "name": "punch"},
    }
    write_text(os.path.join(d, "punch.json"), json_text(scene))
    return scene, cage, fist


# ============================================================ pose-space report
#
# A re-implementation of the rig's pose features and RBF (docs/design.md §3), used only
# to choose σ and instance frames while authoring, and to print what each
# instance does over the shot. The C++ rig is the reference; the tests check it.

def differentiate(xs):
    n = len(xs)
    dt = 1.0 / FPS
    v = []
    for t in range(n):
        if n == 1:
            v.append(0.0)
        elif n == 2:
            v.append((xs[1] - xs[0]) / dt)
        elif t == 0:
            v.append((-3 * xs[0] + 4 * xs[1] - xs[2]) / (2 * dt))
        elif t == n - 1:
            v.append((3 * xs[-1] - 4 * xs[-2] + xs[-3]) / (2 * dt))
        else:
            v.append((xs[t + 1] - xs[t - 1]) / (2 * dt))
    return v


def channel_value(curve, frame):
    """Linear and step channels (all this script writes)."""
    keys = curve["keys"]
    if frame <= keys[0][0]:
        return keys[0][1]
    for (f0, v0), (f1, v1) in zip(keys, keys[1:]):
        if f0 <= frame <= f1:
            if curve.get("interpolation") == "step":
                return v1 if frame == f1 else v0
            return v0 + (v1 - v0) * (frame - f0) / (f1 - f0)
    return keys[-1][1]


def pose_table(scene, layer, tracker):
    """Per-frame normalised poses of `layer` (the rig's rules, pose_features.h),
    given the tracker's world trajectory [(x, y, z)] over the shot."""
    first, last = scene["animation"]["frames"]
    axes = lambda f: [a for a, c in enumerate("xyz") if c in f.get("mask", "xyz")]
    vel = [differentiate([p[a] for p in tracker]) for a in range(3)]
    acc = [differentiate(v) for v in vel]
    cols = []
    for f in layer["pose"]["features"]:
        t = f["type"]
        if t == "position":
            cols += [[p[a] for p in tracker] for a in axes(f)]
        elif t == "velocity":
            cols += [vel[a] for a in axes(f)]
        elif t == "acceleration":
            cols += [acc[a] for a in axes(f)]
        elif t in ("speed", "direction"):
            ax = axes(f)
            sp = [math.sqrt(sum(vel[a][i] ** 2 for a in ax)) for i in range(len(tracker))]
            if t == "speed":
                cols.append(sp)
            else:
                big = max(sp)
                cols += [[0.0 if sp[i] < 1e-9 * big else vel[a][i] / sp[i] for i in range(len(sp))]
                         for a in ax]
        elif t == "channel":
            curve = scene["animation"]["channels"][f["name"]]
            cols.append([channel_value(curve, fr) for fr in range(first, last + 1)])
    norm_mode = layer["pose"].get("normalise", "stddev")
    if norm_mode == "stddev":
        scales = []
        for c in cols:
            m = sum(c) / len(c)
            sd = math.sqrt(sum((x - m) ** 2 for x in c) / len(c))
            scales.append(sd if sd > 0 else 1.0)
    elif norm_mode == "none":
        scales = [1.0] * len(cols)
    else:
        scales = norm_mode
    return [[c[i] / s for c, s in zip(cols, scales)] for i in range(len(tracker))]


def solve(a, b):
    """Gauss-Jordan with partial pivoting; a: n x n, b: n x m."""
    n = len(a)
    m = [list(a[i]) + list(b[i]) for i in range(n)]
    for c in range(n):
        p = max(range(c, n), key=lambda r: abs(m[r][c]))
        m[c], m[p] = m[p], m[c]
        for r in range(n):
            if r != c:
                k = m[r][c] / m[c][c]
                m[r] = [x - k * y for x, y in zip(m[r], m[c])]
    return [[x / m[i][i] for x in m[i][n:]] for i in range(n)]


def layer_alphas(scene, layer, tracker):
    """α_i(frame) for every frame of the shot, and the suggested σ (mean
    nearest-neighbour distance of the instance poses, as the rig suggests)."""
    first = scene["animation"]["frames"][0]
    poses = pose_table(scene, layer, tracker)
    inst = [i for i in layer["instances"] if i.get("enabled", True)]
    P = [poses[i["frame"] - first] for i in inst]
    sigma = layer["sigma"]
    n = len(P)
    dist = lambda a, b: math.sqrt(sum((x - y) ** 2 for x, y in zip(a, b)))
    phi = lambda a, b: math.exp(-dist(a, b) ** 2 / (2 * sigma * sigma))
    Phi = [[phi(P[j], P[k]) for k in range(n)] for j in range(n)]
    inv = solve(Phi, [[1.0 if i == j else 0.0 for j in range(n)] for i in range(n)])
    out = []
    for p in poses:
        ph = [phi(p, q) for q in P]
        out.append([sum(inv[i][k] * ph[k] for k in range(n)) for i in range(n)])
    suggested = sum(min(dist(P[i], P[j]) for j in range(n) if j != i) for i in range(n)) / n
    return [i["name"] for i in inst], out, suggested


def report(scene, tracker_of_layer):
    first = scene["animation"]["frames"][0]
    for layer in scene["layers"]:
        names, a, suggested = layer_alphas(scene, layer, tracker_of_layer(layer))
        print("== %s / %s: sigma %s (suggested %.3f)" % (scene["output"]["name"], layer["name"],
                                                          num(layer["sigma"]), suggested))
        print("frame " + " ".join("%9s" % n[:9] for n in names))
        for i, row in enumerate(a):
            print("%5d " % (first + i) + " ".join("%9.3f" % x for x in row))


def ball_report(scene):
    report(scene, lambda layer: [(x, y, 0.0) for x, y in ball_trajectory()])


def walk_report(scene, frames, hand):
    first, last = WALK_FRAMES
    report(scene, lambda layer: [centroid([frames[f][i] for i in hand]) for f in range(first, last + 1)])


def punch_report(scene, cage, fist):
    first, last = PUNCH_FRAMES
    c = centroid([cage.v[i] for i in fist])
    keys = scene["animation"]["transform"]["keys"]
    report(scene, lambda layer: [add(c, k["translate"]) for k in keys])


def main(argv):
    global CHECK_ONLY
    if any(a not in ("--report", "--check") for a in argv):
        print(__doc__.strip().splitlines()[0])
        print("usage: scripts/make_examples.py [--report] [--check]")
        return 2
    CHECK_ONLY = "--check" in argv
    ball = make_ball()
    walk, frames, hand = make_walk()
    punch, cage, fist = make_punch()
    if CHECK_ONLY:
        for path in DIFFERENT:
            print("make_examples: differs from what the script writes: " + os.path.relpath(path, ROOT))
        if DIFFERENT:
            return 1
        print("make_examples: assets are up to date")
    else:
        print("make_examples: wrote assets/ball, assets/walk (%d frames), assets/punch"
              % (WALK_FRAMES[1] - WALK_FRAMES[0] + 1))
    if "--report" in argv:
        ball_report(ball)
        walk_report(walk, frames, hand)
        punch_report(punch, cage, fist)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
