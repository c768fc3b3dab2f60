"""Blender's axes (Z up) and squashpose's (Y up), exactly.

The map is the rotation C(x, y, z) = (x, z, -y): Blender's up (+Z) becomes
squashpose's up (+Y) and Blender's forward (-Y) becomes +Z. C only permutes
and negates, so every conversion here is exact in floating point, and a
conversion there and back returns the same bits. Pure NumPy: no bpy.
"""
import numpy as np

# Rows: squashpose x, y, z in terms of Blender x, y, z.
TO_SQUASHPOSE = np.array([[1.0, 0.0, 0.0], [0.0, 0.0, 1.0], [0.0, -1.0, 0.0]])
TO_BLENDER = TO_SQUASHPOSE.T


def points_to_squashpose(points):
    """(N, 3) Blender points or vectors -> squashpose's axes (a new array)."""
    p = np.asarray(points, dtype=np.float64)
    return np.stack([p[..., 0], p[..., 2], -p[..., 1]], axis=-1)


def points_to_blender(points):
    """(N, 3) squashpose points or vectors -> Blender's axes (a new array)."""
    p = np.asarray(points, dtype=np.float64)
    return np.stack([p[..., 0], -p[..., 2], p[..., 1]], axis=-1)


def quaternion_to_squashpose(q):
    """(w, x, y, z) rotation in Blender axes -> the same rotation in squashpose axes: C·R·Cᵀ."""
    q = np.asarray(q, dtype=np.float64)
    return np.stack([q[..., 0], q[..., 1], q[..., 3], -q[..., 2]], axis=-1)


def quaternion_to_blender(q):
    q = np.asarray(q, dtype=np.float64)
    return np.stack([q[..., 0], q[..., 1], -q[..., 3], q[..., 2]], axis=-1)


def scale_to_squashpose(s):
    """Per-axis scale: C·diag(s)·Cᵀ = diag(sx, sz, sy)."""
    s = np.asarray(s, dtype=np.float64)
    return np.stack([s[..., 0], s[..., 2], s[..., 1]], axis=-1)


def scale_to_blender(s):
    return scale_to_squashpose(s)  # the axis swap is its own inverse


def matrix_to_squashpose(m):
    """4 by 4 Blender transform -> C·M·C⁻¹."""
    c = np.eye(4)
    c[:3, :3] = TO_SQUASHPOSE
    return c @ np.asarray(m, dtype=np.float64) @ c.T


def mask_to_squashpose(x, y, z):
    """X/Y/Z toggles in Blender's axes -> squashpose's mask string ("y" for Blender's Z)."""
    return "".join(a for a, on in zip("xyz", (x, z, y)) if on)


def mask_to_blender(mask):
    """squashpose mask string -> (x, y, z) toggles in Blender's axes."""
    return ("x" in mask, "z" in mask, "y" in mask)


def scales_to_squashpose(x, y, z, mask):
    """Explicit scales given per Blender axis -> the squashpose dimensions of `mask`, in x, y, z order."""
    per_axis = {"x": x, "y": z, "z": y}
    return [per_axis[a] for a in "xyz" if a in mask]
