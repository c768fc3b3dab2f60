"""Blender's edge and vertex creases as the cage's OpenSubdiv sharpness, and back.

Blender's Subdivision Surface gives OpenSubdiv the sharpness 10·c² for a crease
c in [0, 1] (BKE_subdiv_crease_to_sharpness_f, Blender 3.x), edges and
vertices alike, and OpenSubdiv treats 10 as infinitely sharp; so c = 1 is a
sharp edge or corner, and a sharpness s comes back as c = sqrt(min(s, 10) / 10)."""
import numpy as np

INFINITELY_SHARP = 10.0


def to_sharpness(crease):
    return INFINITELY_SHARP * np.asarray(crease, dtype=np.float64) ** 2


def to_crease(sharpness):
    return np.sqrt(np.clip(np.asarray(sharpness, dtype=np.float64), 0.0, INFINITELY_SHARP) / INFINITELY_SHARP)


def _layer_values(mesh, kind):
    """Crease per edge ("edge") or vertex ("vertex") as float32, or None when the mesh has none."""
    count = len(mesh.edges) if kind == "edge" else len(mesh.vertices)
    layers = getattr(mesh, f"{kind}_creases", None)  # Blender 3.4 .. 3.6
    if layers is not None:
        if not len(layers):
            return None
        values = np.empty(count, dtype=np.float32)
        layers[0].data.foreach_get("value", values)
        return values
    attr = mesh.attributes.get("crease_edge" if kind == "edge" else "crease_vert")  # Blender 4
    if attr is None:
        return None
    values = np.empty(count, dtype=np.float32)
    attr.data.foreach_get("value", values)
    return values


def read(mesh):
    """([(v0, v1, sharpness)], [(vertex, sharpness)]) of every creased edge and vertex."""
    creases, corners = [], []
    edge = _layer_values(mesh, "edge")
    if edge is not None and edge.any():
        pairs = np.empty(2 * len(mesh.edges), dtype=np.int32)
        mesh.edges.foreach_get("vertices", pairs)
        pairs = pairs.reshape(-1, 2)
        for e in np.flatnonzero(edge):
            creases.append((int(pairs[e, 0]), int(pairs[e, 1]), float(to_sharpness(edge[e]))))
    vertex = _layer_values(mesh, "vertex")
    if vertex is not None and vertex.any():
        corners = [(int(v), float(to_sharpness(vertex[v]))) for v in np.flatnonzero(vertex)]
    return creases, corners


def _write_values(mesh, edge_values, vertex_values):
    """Per-edge and per-vertex creases (either None) onto the mesh."""
    if hasattr(mesh, "edge_creases"):  # Blender 3.4 .. 3.6: crease layers, made through BMesh
        import bmesh
        bm = bmesh.new()
        bm.from_mesh(mesh)
        for elements, values in ((bm.edges, edge_values), (bm.verts, vertex_values)):
            if values is not None:
                layer = elements.layers.crease.verify()
                elements.ensure_lookup_table()
                for element, value in zip(elements, values):
                    element[layer] = float(value)
        bm.to_mesh(mesh)
        bm.free()
        return
    for name, domain, values in (("crease_edge", "EDGE", edge_values), ("crease_vert", "POINT", vertex_values)):
        if values is not None:
            attr = mesh.attributes.get(name) or mesh.attributes.new(name, "FLOAT", domain)
            attr.data.foreach_set("value", values)


def write(mesh, creases, corners):
    """The cage's creases onto the mesh's edges (found by their two vertices) and vertices."""
    edge_values = vertex_values = None
    if creases:
        pairs = np.empty(2 * len(mesh.edges), dtype=np.int32)
        mesh.edges.foreach_get("vertices", pairs)
        index = {tuple(sorted(p)): e for e, p in enumerate(pairs.reshape(-1, 2).tolist())}
        edge_values = np.zeros(len(mesh.edges), dtype=np.float32)
        for v0, v1, sharpness in creases:
            e = index.get(tuple(sorted((v0, v1))))
            if e is None:
                raise ValueError(f"crease {v0}-{v1}: the mesh has no edge between these vertices")
            edge_values[e] = to_crease(sharpness)
    if corners:
        vertex_values = np.zeros(len(mesh.vertices), dtype=np.float32)
        for v, sharpness in corners:
            vertex_values[v] = to_crease(sharpness)
    if edge_values is not None or vertex_values is not None:
        _write_values(mesh, edge_values, vertex_values)
