#include "scene/mesh_geometry.h"

#include <cmath>

namespace lpv {

namespace {

glm::vec3 anyPerpendicular(const glm::vec3& n) {
    // Cross with the axis least aligned with n, which is never parallel to it.
    const glm::vec3 axis = std::fabs(n.x) < 0.9f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0);
    return glm::normalize(glm::cross(axis, n));
}

}  // namespace

void appendTriangleList(TriangleMode mode, const std::vector<uint32_t>& indices, std::vector<uint32_t>& out) {
    const size_t n = indices.size();
    switch (mode) {
        case TriangleMode::List:
            out.insert(out.end(), indices.begin(), indices.begin() + ptrdiff_t(n - n % 3));
            break;
        case TriangleMode::Strip:
            for (size_t i = 0; i + 2 < n; ++i) {
                out.push_back(indices[i]);
                out.push_back(indices[i + 1 + i % 2]);
                out.push_back(indices[i + 2 - i % 2]);
            }
            break;
        case TriangleMode::Fan:
            for (size_t i = 0; i + 2 < n; ++i) {
                out.push_back(indices[i + 1]);
                out.push_back(indices[i + 2]);
                out.push_back(indices[0]);
            }
            break;
    }
}

void appendLineList(LineMode mode, const std::vector<uint32_t>& indices, std::vector<uint32_t>& out) {
    const size_t n = indices.size();
    if (mode == LineMode::List) {
        out.insert(out.end(), indices.begin(), indices.begin() + ptrdiff_t(n - n % 2));
        return;
    }
    for (size_t i = 0; i + 1 < n; ++i) out.insert(out.end(), {indices[i], indices[i + 1]});
    if (mode == LineMode::Loop && n >= 2) out.insert(out.end(), {indices[n - 1], indices[0]});
}

void unweldWithFlatNormals(std::vector<gpu::Vertex>& vertices, std::vector<uint32_t>& indices) {
    std::vector<gpu::Vertex> flat;
    flat.reserve(indices.size());
    for (size_t t = 0; t + 2 < indices.size(); t += 3) {
        const gpu::Vertex& a = vertices[indices[t]];
        const gpu::Vertex& b = vertices[indices[t + 1]];
        const gpu::Vertex& c = vertices[indices[t + 2]];
        const glm::vec3 cross = glm::cross(b.position - a.position, c.position - a.position);
        const float length = glm::length(cross);
        const glm::vec3 normal = length > 0.0f && std::isfinite(length) ? cross / length : glm::vec3(0, 0, 1);
        for (const gpu::Vertex* v : {&a, &b, &c}) {
            flat.push_back(*v);
            flat.back().normal = normal;
        }
    }
    vertices.swap(flat);
    indices.resize(vertices.size());
    for (size_t i = 0; i < indices.size(); ++i) indices[i] = uint32_t(i);
}

void computeTangents(std::vector<gpu::Vertex>& vertices, const std::vector<uint32_t>& indices) {
    std::vector<glm::vec3> tangentSum(vertices.size(), glm::vec3(0.0f));
    std::vector<glm::vec3> bitangentSum(vertices.size(), glm::vec3(0.0f));
    for (size_t t = 0; t + 2 < indices.size(); t += 3) {
        const uint32_t i0 = indices[t], i1 = indices[t + 1], i2 = indices[t + 2];
        const gpu::Vertex& a = vertices[i0];
        const gpu::Vertex& b = vertices[i1];
        const gpu::Vertex& c = vertices[i2];
        const glm::vec3 e1 = b.position - a.position;
        const glm::vec3 e2 = c.position - a.position;
        const float du1 = b.u - a.u, dv1 = b.v - a.v;
        const float du2 = c.u - a.u, dv2 = c.v - a.v;
        const float det = du1 * dv2 - du2 * dv1;
        if (std::fabs(det) < 1e-20f) continue;
        // Solve e1 = du1 T + dv1 B, e2 = du2 T + dv2 B. Not dividing by det keeps each triangle's
        // weight proportional to its area in 3-D, up to the sign of det, which we restore.
        const float sign = det > 0.0f ? 1.0f : -1.0f;
        const glm::vec3 tangent = (e1 * dv2 - e2 * dv1) * sign;
        const glm::vec3 bitangent = (e2 * du1 - e1 * du2) * sign;
        for (uint32_t i : {i0, i1, i2}) {
            tangentSum[i] += tangent;
            bitangentSum[i] += bitangent;
        }
    }
    for (size_t i = 0; i < vertices.size(); ++i) {
        gpu::Vertex& v = vertices[i];
        const glm::vec3 n = v.normal;
        glm::vec3 t = tangentSum[i] - n * glm::dot(n, tangentSum[i]);  // Gram-Schmidt
        const float length = glm::length(t);
        if (!(length > 1e-12f) || !std::isfinite(length)) {
            v.tangent = glm::vec4(anyPerpendicular(n), 1.0f);
            continue;
        }
        t /= length;
        const float w = glm::dot(glm::cross(n, t), bitangentSum[i]) < 0.0f ? -1.0f : 1.0f;
        v.tangent = glm::vec4(t, w);
    }
}

}  // namespace lpv
