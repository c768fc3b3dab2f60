"""The bouncing ball (paper Fig. 1, 6): quad-sphere cage, its bounce as
transform keys, squash and stretch taught on the first bounce, a wobble."""
import math
import os

from .settings import ASSETS, FPS, G
from .text import json_text, num, obj_text, write_text
from .geometry import Mesh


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
             # A new layer's pose space as it comes (docs/design.md §3.9):
             # nothing here is tuned by hand.
             "pose": {"tracker": "origin",
                      "features": [{"type": "velocity", "mask": "y"},
                                   {"type": "speed", "mask": "y"},
                                   {"type": "acceleration", "mask": "y"}],
                      "difference": "central",
                      "normalise": "instances"},
             "lambda": 0.0, "weights": "normalised",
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
             # Clamped: the exact weights dip to -0.06 between the wobble and its
             # nulls, an inverted wobble no one sculpted.
             "sigma": WOBBLE_SIGMA, "lambda": 0.0, "weights": "clamped",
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


# Wobble: time since contact in 0.1 s steps, speed in m/s.
WOBBLE_SCALES = [0.1, 1.0]
WOBBLE_SIGMA = 1.0
WOBBLE_DELAY = 4   # frames after contact at which the wobble is sculpted
