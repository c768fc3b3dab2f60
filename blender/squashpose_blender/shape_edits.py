"""What is done to a sculpt's delta before it is stored: mirrored across the
object's X = 0 plane or symmetrised from +X onto −X (as Pose Shape Keys' mirrored
copies), then multiplied by a vertex group's weights (a sculpt acting on a
region only). Object space, Blender axes; the mirror partner of a vertex is the
vertex at its mirrored rest position."""
import mathutils
import numpy as np

FLIP_X = np.array([-1.0, 1.0, 1.0])


def mirror_partners(mesh):
    """Index of each vertex's partner across X = 0 (rest positions), or ValueError naming one without."""
    co = np.empty(len(mesh.vertices) * 3, dtype=np.float64)
    mesh.vertices.foreach_get("co", co)
    co = co.reshape(-1, 3)
    tolerance = 1e-4 * max(float(np.linalg.norm(np.ptp(co, axis=0))), 1e-12)
    tree = mathutils.kdtree.KDTree(len(co))
    for i, p in enumerate(co):
        tree.insert(p, i)
    tree.balance()
    partners = np.empty(len(co), dtype=np.int64)
    for i, p in enumerate(co):
        q, j, distance = tree.find(p * FLIP_X)
        if distance > tolerance:
            raise ValueError(f"{mesh.name}: vertex {i} has no mirror partner across X = 0 "
                             f"(nearest {distance:.3g} away); the mesh is not symmetric")
        partners[i] = j
    return partners, co[:, 0], tolerance


def mirrored(mesh, delta, mode):
    if mode == "NONE":
        return delta
    partners, x, tolerance = mirror_partners(mesh)
    flipped = delta[partners] * FLIP_X
    if mode == "MIRROR_X":
        return flipped
    out = delta.copy()  # SYMMETRISE: −X takes the +X side's mirror, the plane keeps no X motion
    negative, middle = x < -tolerance, np.abs(x) <= tolerance
    out[negative] = flipped[negative]
    out[middle, 0] = 0.0
    return out


def group_weights(obj, name):
    group = obj.vertex_groups.get(name)
    if group is None:
        raise ValueError(f"{obj.name}: no vertex group \"{name}\" to mask the sculpt with")
    weights = np.zeros(len(obj.data.vertices))
    for v in obj.data.vertices:
        for g in v.groups:
            if g.group == group.index:
                weights[v.index] = g.weight
    return weights


def shaped(obj, inst, delta):
    """The delta as stored: mirrored per inst.mirror, masked by inst.vertex_group."""
    delta = mirrored(obj.data, delta, inst.mirror)
    if inst.vertex_group:
        delta = delta * group_weights(obj, inst.vertex_group)[:, None]
    return delta
