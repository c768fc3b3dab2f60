"""Vector helpers and the small mesh builder the cages are made with."""
import math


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
