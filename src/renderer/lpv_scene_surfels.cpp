#include "renderer/lpv_scene_surfels.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "material_mapping.h"
#include "scene/world_triangles.h"

namespace lpv {

namespace {

// splitmix64: a well-mixed 64-bit hash, so that the sampling thresholds and each triangle's
// sequence rotation look random but are the same on every run.
uint64_t mix64(uint64_t x) {
    x += 0x9E3779B97F4A7C15ull;
    x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
    x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
    return x ^ (x >> 31);
}

float unitFloat(uint64_t bits) { return float(bits >> 40) * (1.0f / 16777216.0f); }

float triangleArea(const WorldTriangle& t) {
    return 0.5f * glm::length(glm::cross(t.position[1] - t.position[0], t.position[2] - t.position[0]));
}

// Calls f(triangle, area) for every triangle of positive, finite area.
template <typename F>
void forEachSurfaceTriangle(const Scene& scene, F&& f) {
    forEachWorldTriangle(scene, [&](const WorldTriangle& t) {
        const float area = triangleArea(t);
        if (std::isfinite(area) && area > 0.0f) f(t, area);
    });
}

// Surfels per triangle by jittered systematic sampling along the triangle order: surfel k goes to
// the triangle in which the running sum of expected counts (area / a) passes k + u_k, u_k a
// deterministic uniform number. The total is the expected count to within one; a triangle
// smaller than a surfel gets one with probability area / a, and neighbouring small triangles of a
// mesh (stored near each other) share their surfels instead of drawing independent coins; the
// jitter keeps a regular mesh from putting every surfel at the same place in its rows.
class SurfelQuota {
public:
    explicit SurfelQuota(double surfelArea) : surfelArea_(surfelArea) {}
    uint32_t next(float area) {
        running_ += double(area) / surfelArea_;
        uint32_t n = 0;
        while (running_ > threshold_) {
            ++n;
            ++k_;
            threshold_ = double(k_) + double(unitFloat(mix64(k_)));
        }
        return n;
    }

private:
    double surfelArea_;
    double running_ = 0.0;
    uint64_t k_ = 0;
    double threshold_ = double(unitFloat(mix64(0)));
};

double sceneTriangleArea(const Scene& scene) {
    double area = 0.0;
    forEachSurfaceTriangle(scene, [&](const WorldTriangle&, float a) { area += a; });
    return area;
}

uint64_t countSurfels(const Scene& scene, double surfelArea) {
    uint64_t count = 0;
    SurfelQuota quota(surfelArea);
    forEachSurfaceTriangle(scene, [&](const WorldTriangle&, float area) { count += quota.next(area); });
    return count;
}

// The surfel area that keeps the count within the budget: the wanted one, or the scene's area
// over the budget, shrunk by the measured overshoot of the per-triangle coins until it fits.
double surfelAreaFor(const Scene& scene, float spacing, uint32_t maxSurfels, uint64_t* count) {
    const double area = sceneTriangleArea(scene);
    double surfelArea = std::max(double(spacing) * spacing, area / std::max(maxSurfels, 1u));
    *count = countSurfels(scene, surfelArea);
    for (int attempt = 0; attempt < 8 && *count > maxSurfels; ++attempt) {
        surfelArea *= 1.01 * double(*count) / double(maxSurfels);
        *count = countSurfels(scene, surfelArea);
    }
    return surfelArea;
}

float wrap(float t, WrapMode mode) {
    switch (mode) {
        case WrapMode::ClampToEdge: return std::clamp(t, 0.0f, 1.0f);
        case WrapMode::MirroredRepeat: {
            float period = t - 2.0f * std::floor(0.5f * t);  // [0, 2)
            return period > 1.0f ? 2.0f - period : period;
        }
        case WrapMode::Repeat: break;
    }
    return t - std::floor(t);
}

float srgbToLinear(float c) { return c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f); }

// The texel nearest uv, linear RGBA (the base colour texture is sRGB-encoded).
glm::vec4 sampleNearest(const Texture& texture, glm::vec2 uv) {
    if (texture.width == 0 || texture.height == 0 || texture.rgba.size() < size_t(texture.width) * texture.height * 4)
        return glm::vec4(1.0f);
    uint32_t x = std::min(uint32_t(wrap(uv.x, texture.wrapS) * float(texture.width)), texture.width - 1);
    uint32_t y = std::min(uint32_t(wrap(uv.y, texture.wrapT) * float(texture.height)), texture.height - 1);
    const uint8_t* p = &texture.rgba[(size_t(y) * texture.width + x) * 4];
    glm::vec4 c(p[0] / 255.0f, p[1] / 255.0f, p[2] / 255.0f, p[3] / 255.0f);
    if (texture.srgb) c = glm::vec4(srgbToLinear(c.r), srgbToLinear(c.g), srgbToLinear(c.b), c.a);
    return c;
}

gpu::MaterialParams mappingParams(const Material& m) {
    gpu::MaterialParams p{};
    p.baseColorFactor = m.baseColorFactor;
    p.metallic = m.metallic;
    p.roughness = m.roughness;
    return p;
}

}  // namespace

uint64_t sceneSurfelCountBound(const Scene& scene, float spacing, uint32_t maxSurfels) {
    uint64_t count = 0;
    surfelAreaFor(scene, spacing, maxSurfels, &count);
    return std::min<uint64_t>(count, maxSurfels);
}

SceneSurfels sampleSceneSurfels(const Scene& scene, float spacing, uint32_t maxSurfels) {
    SceneSurfels out;
    uint64_t count = 0;
    const double surfelArea = surfelAreaFor(scene, spacing, maxSurfels, &count);
    out.spacing = float(std::sqrt(surfelArea));
    out.surfels.reserve(size_t(std::min<uint64_t>(count, maxSurfels)));
    const Material fallback{};
    SurfelQuota quota(surfelArea);
    forEachSurfaceTriangle(scene, [&](const WorldTriangle& t, float area) {
        out.sceneArea += area;
        const uint32_t n = quota.next(area);
        out.unmaskedCount += n;
        if (n == 0) return;
        const Material& material = t.materialIndex < scene.materials.size() ? scene.materials[t.materialIndex] : fallback;
        const gpu::MaterialParams params = mappingParams(material);
        const Texture* texture = material.baseColorTexture >= 0 && size_t(material.baseColorTexture) < scene.textures.size()
                                     ? &scene.textures[size_t(material.baseColorTexture)]
                                     : nullptr;
        const glm::vec3 normal = glm::normalize(glm::cross(t.position[1] - t.position[0], t.position[2] - t.position[0]));
        // The R2 sequence (a Kronecker sequence of the plastic number), rotated per triangle.
        const uint64_t rotation = mix64(t.index ^ 0x5851F42D4C957F2Dull);
        const glm::vec2 start(unitFloat(rotation), unitFloat(mix64(rotation)));
        for (uint32_t s = 0; s < n && out.surfels.size() < maxSurfels; ++s) {
            glm::vec2 r = glm::fract(start + float(s) * glm::vec2(0.7548776662f, 0.5698402910f));
            // Uniform by area: barycentrics (1 - sqrt(r1), sqrt(r1) (1 - r2), sqrt(r1) r2).
            float root = std::sqrt(r.x);
            glm::vec3 bary(1.0f - root, root * (1.0f - r.y), root * r.y);
            glm::vec3 position = bary.x * t.position[0] + bary.y * t.position[1] + bary.z * t.position[2];
            glm::vec4 base = material.baseColorFactor;
            if (texture) base *= sampleNearest(*texture, bary.x * t.uv[0] + bary.y * t.uv[1] + bary.z * t.uv[2]);
            if (material.alphaMode == AlphaMode::Mask && base.a < material.alphaCutoff) continue;  // a cut-out
            glm::vec3 albedo = gpu::diffuseAlbedo(params, glm::vec3(base));
            out.surfels.push_back(gpu::LpvSurfel{.position = position,
                                                 .area = float(surfelArea),
                                                 .normal = normal,
                                                 .source = LPV_SURFEL_FROM_SCENE,
                                                 .albedo = albedo,
                                                 .pad0 = 0.0f});
            out.sampledArea += surfelArea;
        }
    });
    return out;
}

}  // namespace lpv
