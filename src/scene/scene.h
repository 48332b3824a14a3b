// Scene data as the renderer consumes it: flat, contiguous arrays (data-oriented, as in Schneider 2013, appendix A).
// Filled by the glTF loader (gltf_loader.h); everything is in world units (metres, +Y up, right-handed).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "../../shaders/shared/gpu_types.h"

namespace lpv {

struct Aabb {
    glm::vec3 min{1e30f};
    glm::vec3 max{-1e30f};
    void extend(const glm::vec3& p) {
        min = glm::min(min, p);
        max = glm::max(max, p);
    }
    void extend(const Aabb& b) {
        min = glm::min(min, b.min);
        max = glm::max(max, b.max);
    }
    bool valid() const { return min.x <= max.x && min.y <= max.y && min.z <= max.z; }
    glm::vec3 center() const { return 0.5f * (min + max); }
    glm::vec3 extent() const { return max - min; }
};

struct BoundingSphere {
    glm::vec3 center{0.0f};
    float radius = 0.0f;
};

enum class AlphaMode : uint32_t { Opaque = 0, Mask = 1 };  // BLEND is loaded as Mask (with a warning)

struct Material {
    std::string name;
    glm::vec4 baseColorFactor{1.0f};  // linear
    float metallic = 1.0f;            // glTF defaults
    float roughness = 1.0f;
    AlphaMode alphaMode = AlphaMode::Opaque;
    float alphaCutoff = 0.5f;
    bool doubleSided = false;
    int baseColorTexture = -1;  // index into Scene::textures, or -1
    int normalTexture = -1;     // index into Scene::textures, or -1
    float normalScale = 1.0f;
};

enum class WrapMode : uint32_t { Repeat, ClampToEdge, MirroredRepeat };

// A decoded texture, RGBA8. One entry per (glTF texture, colour space) actually used.
struct Texture {
    std::string name;  // image uri or name, for messages
    uint32_t width = 0;
    uint32_t height = 0;
    bool srgb = false;  // true for base colour (decode sRGB on sampling), false for normal maps
    WrapMode wrapS = WrapMode::Repeat;
    WrapMode wrapT = WrapMode::Repeat;
    bool nearestMag = false;  // glTF magFilter NEAREST
    std::vector<uint8_t> rgba;  // width * height * 4
};

// How a draw's indices are read. Points and lines (glTF POINTS, LINES, LINE_LOOP and
// LINE_STRIP, as point and line lists) are drawn one pixel wide into the G-buffer and compose
// only: lit with their material where they have normals, their base colour unlit where they do
// not, and kept out of the shadow maps, the RSMs and the LPV's geometry volume (they are not
// surfaces).
enum class Topology : uint32_t { Triangles, Lines, Points };

// One draw: a triangle (or line, or point) list range of Scene::indices, placed by one node
// transform.
struct Draw {
    uint32_t firstIndex = 0;
    uint32_t indexCount = 0;
    int32_t vertexOffset = 0;  // added to each index (indices are local to the primitive)
    uint32_t transformIndex = 0;  // into Scene::worldFromObject
    uint32_t materialIndex = 0;   // into Scene::materials (a default material is appended when needed)
    Topology topology = Topology::Triangles;
};

enum class LightType : uint32_t { Directional = 0, Spot = 1, Point = 2 };

// KHR_lights_punctual light placed in world space. Intensity is kept in the glTF unit
// (candela for spot/point, lux for directional) and read radiometrically by the renderer.
struct Light {
    std::string name;
    LightType type = LightType::Point;
    glm::vec3 color{1.0f};
    float intensity = 1.0f;
    float range = 0.0f;  // 0 = unbounded
    float innerConeAngle = 0.0f;
    float outerConeAngle = 0.7853981634f;  // pi/4 (glTF default)
    glm::vec3 position{0.0f};
    glm::vec3 direction{0.0f, 0.0f, -1.0f};  // the direction the light shines, world space, unit
};

struct Camera {
    std::string name;
    glm::mat4 worldFromView{1.0f};  // the view looks down its local -Z, +Y up (glTF)
    float yfov = 0.8f;              // radians, vertical
    float aspectRatio = 0.0f;       // 0 = use the image's aspect
    float znear = 0.05f;
    float zfar = 0.0f;  // 0 = infinite in glTF; the renderer picks a far plane from the bounds

    glm::vec3 eye() const { return glm::vec3(worldFromView[3]); }
    glm::vec3 viewDirection() const { return -glm::normalize(glm::vec3(worldFromView[2])); }
};

struct LoadStats {
    double loadSeconds = 0.0;
    uint64_t triangleCount = 0;
    uint32_t drawCount = 0;
    uint32_t textureCount = 0;
    uint32_t materialCount = 0;
    uint32_t nodeCount = 0;
};

struct Scene {
    std::string sourcePath;
    std::vector<gpu::Vertex> vertices;
    std::vector<uint32_t> indices;
    std::vector<Draw> draws;
    std::vector<glm::mat4> worldFromObject;   // one per placed mesh node
    std::vector<BoundingSphere> drawBounds;   // world-space bounding sphere per draw
    std::vector<Aabb> drawAabbs;              // world-space box per draw
    std::vector<Material> materials;
    std::vector<Texture> textures;
    std::vector<Camera> cameras;
    std::vector<Light> lights;
    Aabb bounds;  // world-space bounds of all geometry
    LoadStats stats;
    std::vector<std::string> warnings;  // already printed once by the loader
};

}  // namespace lpv
