// The scene's triangles in world space, one call per triangle: what the CPU-side scene analyses
// (the enclosure rays, the LPV's scene surfels) walk. Points and lines are skipped: they are
// not surfaces.
#pragma once

#include <array>
#include <cstdint>

#include "scene/scene.h"

namespace lpv {

struct WorldTriangle {
    std::array<glm::vec3, 3> position;  // world
    std::array<glm::vec2, 3> uv;        // TEXCOORD_0
    uint32_t materialIndex = 0;         // into Scene::materials
    uint64_t index = 0;                 // running number over the scene's triangles
};

// Calls f(const WorldTriangle&) for every triangle of every triangle draw, in draw order.
template <typename F>
void forEachWorldTriangle(const Scene& scene, F&& f) {
    uint64_t index = 0;
    for (const Draw& draw : scene.draws) {
        if (draw.topology != Topology::Triangles) continue;
        const glm::mat4& worldFromObject = scene.worldFromObject[draw.transformIndex];
        for (uint32_t i = 0; i + 2 < draw.indexCount; i += 3) {
            WorldTriangle t;
            t.materialIndex = draw.materialIndex;
            t.index = index++;
            for (uint32_t k = 0; k < 3; ++k) {
                const gpu::Vertex& v = scene.vertices[size_t(draw.vertexOffset) + scene.indices[draw.firstIndex + i + k]];
                t.position[k] = glm::vec3(worldFromObject * glm::vec4(v.position, 1.0f));
                t.uv[k] = glm::vec2(v.u, v.v);
            }
            f(t);
        }
    }
}

}  // namespace lpv
