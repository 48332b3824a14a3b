"""Binary little-endian PLY writer for triangle meshes (what Mitsuba's 'ply' shape reads)."""

import numpy as np


def write_ply(path, positions, triangles, normals=None, uvs=None):
    columns = [("x", positions[:, 0]), ("y", positions[:, 1]), ("z", positions[:, 2])]
    if normals is not None:
        columns += [("nx", normals[:, 0]), ("ny", normals[:, 1]), ("nz", normals[:, 2])]
    if uvs is not None:
        columns += [("u", uvs[:, 0]), ("v", uvs[:, 1])]
    vertex = np.empty(len(positions), dtype=[(name, "<f4") for name, _ in columns])
    for name, values in columns:
        vertex[name] = values
    face = np.empty(len(triangles), dtype=[("n", "u1"), ("i", "<i4", (3,))])
    face["n"] = 3
    face["i"] = triangles
    header = ["ply", "format binary_little_endian 1.0", f"element vertex {len(positions)}"]
    header += [f"property float {name}" for name, _ in columns]
    header += [f"element face {len(triangles)}", "property list uchar int vertex_indices", "end_header"]
    with open(path, "wb") as f:
        f.write(("\n".join(header) + "\n").encode("ascii"))
        f.write(vertex.tobytes())
        f.write(face.tobytes())
