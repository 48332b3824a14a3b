// Geometry fix-ups applied by the glTF loader to one primitive: primitive-mode conversion to
// triangle lists, normals when the file has none, tangents when a normal map needs them.
#pragma once

#include <cstdint>
#include <vector>

#include "scene/scene.h"

namespace lpv {

// glTF primitive modes that produce triangles.
enum class TriangleMode { List, Strip, Fan };

// Converts `indices` (in the given mode) to a triangle list, appended to `out`. Follows the
// glTF 2.0 spec's vertex order, which keeps the winding of every triangle:
//   strip: triangle i = (v[i], v[i + 1 + i % 2], v[i + 2 - i % 2])
//   fan:   triangle i = (v[i + 1], v[i + 2], v[0])
// A trailing incomplete triangle of a list is dropped.
void appendTriangleList(TriangleMode mode, const std::vector<uint32_t>& indices, std::vector<uint32_t>& out);

// glTF primitive modes that produce lines.
enum class LineMode { List, Strip, Loop };

// Converts `indices` (in the given mode) to a line list, appended to `out`: a strip joins each
// vertex to the next, a loop also the last to the first (when it has at least 2 vertices). A
// trailing unpaired vertex of a list is dropped.
void appendLineList(LineMode mode, const std::vector<uint32_t>& indices, std::vector<uint32_t>& out);

// Flat normals, as the glTF spec asks of clients when NORMAL is missing: every triangle gets
// its own three vertices (copied from `vertices`), all with the face normal; `indices`
// becomes 0, 1, 2, ... A degenerate triangle gets the normal (0, 0, 1).
void unweldWithFlatNormals(std::vector<gpu::Vertex>& vertices, std::vector<uint32_t>& indices);

// Per-vertex tangents from the UV derivatives of the triangles around each vertex (the
// accumulation step of MikkTSpace without its vertex splitting): the tangent points along +u,
// is made orthogonal to the normal, and w = +1 or -1 such that
// bitangent = cross(normal, tangent.xyz) * w points along +v (the glTF convention).
// Vertices whose triangles have degenerate UVs get an arbitrary tangent perpendicular to the
// normal with w = 1.
void computeTangents(std::vector<gpu::Vertex>& vertices, const std::vector<uint32_t>& indices);

}  // namespace lpv
