#include "renderer/light_setup.h"

#include <algorithm>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

#include "scene/camera.h"

namespace lpv {

namespace {

glm::vec3 upVectorFor(const glm::vec3& direction) {
    return std::abs(direction.y) > 0.99f ? glm::vec3(0.0f, 0.0f, 1.0f) : glm::vec3(0.0f, 1.0f, 0.0f);
}

float farthestCornerDistance(const Aabb& b, const glm::vec3& p) {
    glm::vec3 d = glm::max(glm::abs(b.min - p), glm::abs(b.max - p));
    return glm::length(d);
}

// A directional light's orthographic view over the scene's bounding sphere. The light-space
// origin is snapped to whole texels, so the map (shadow or RSM) stays put if the bounds move slightly.
struct DirectionalView {
    glm::mat4 viewFromWorld, clipFromView;
    glm::vec3 eye;
    float texel;  // world size of one texel
};

DirectionalView directionalView(const Aabb& bounds, const glm::vec3& dir, uint32_t resolution, bool snap = true) {
    const glm::vec3 center = bounds.center();
    const float radius = std::max(0.5f * glm::length(bounds.extent()), 1e-3f);
    glm::vec3 eye = center - dir * radius * 2.0f;
    glm::mat4 viewFromWorld = glm::lookAt(eye, center, upVectorFor(dir));
    float texel = 2.0f * radius / float(resolution);
    glm::vec4 origin = viewFromWorld * glm::vec4(0.0f, 0.0f, 0.0f, 1.0f);
    glm::vec2 shift = snap ? glm::vec2(origin) - glm::floor(glm::vec2(origin) / texel) * texel : glm::vec2(0.0f);
    viewFromWorld = glm::translate(glm::mat4(1.0f), glm::vec3(-shift, 0.0f)) * viewFromWorld;
    glm::mat4 clipFromView = clipFromViewOrthographic(-radius, radius, -radius, radius, radius * 0.5f, radius * 3.5f);
    return {viewFromWorld, clipFromView, eye, texel};
}

// A spot light's perspective view: the outer cone plus a margin, far plane at the farthest corner.
struct SpotView {
    glm::mat4 viewFromWorld, clipFromView;
    float fov;
};

SpotView spotView(const Light& light, const Aabb& bounds, const glm::vec3& eye) {
    glm::vec3 dir = glm::normalize(light.direction);
    float farPlane = std::max(farthestCornerDistance(bounds, eye), 1e-2f);
    float nearPlane = std::max(farPlane * 1e-3f, 1e-3f);
    float fov = std::min(2.0f * light.outerConeAngle + 0.02f, glm::radians(170.0f));
    return {glm::lookAt(eye, eye + dir, upVectorFor(dir)), clipFromViewPerspective(fov, 1.0f, nearPlane, farPlane), fov};
}

}  // namespace

float spotRsmSnapStep(const Light& light, const Aabb& bounds, uint32_t resolution) {
    // The reference distance is half the scene's diagonal, not the light's own distance: the grid
    // must not move with the light.
    float tanHalf = std::tan(0.5f * spotView(light, bounds, light.position).fov);
    float reference = std::max(0.5f * glm::length(bounds.extent()), 1e-2f);
    return 2.0f * tanHalf * reference / float(resolution);
}

uint32_t countRsmLayers(const Scene& scene) {
    uint32_t layers = 0;
    for (const Light& l : scene.lights) layers += l.type == LightType::Point ? 0 : 1;
    return layers;
}

RsmSetup buildRsmSetup(const Scene& scene, uint32_t resolution, uint32_t firstViewIndex, bool snap) {
    RsmSetup setup;
    for (uint32_t i = 0; i < scene.lights.size(); ++i) {
        const Light& light = scene.lights[i];
        if (light.type == LightType::Point) continue;
        gpu::RsmLayerParams layer{.lightIndex = i, .texelMeasure = 0.0f, .resolution = resolution, .pad0 = 0};
        glm::mat4 viewFromWorld, clipFromView;
        glm::vec3 eye;
        if (light.type == LightType::Directional) {
            DirectionalView v = directionalView(scene.bounds, glm::normalize(light.direction), resolution, snap);
            viewFromWorld = v.viewFromWorld;
            clipFromView = v.clipFromView;
            eye = v.eye;
            layer.texelMeasure = v.texel * v.texel;
        } else {
            // The RSM eye is snapped to a light-aligned grid whose step is about one RSM texel's
            // footprint in the scene: moving the light within a grid cell leaves the VPL set
            // unchanged (docs/LPV.md, "RSM stability"). The direct light keeps the exact position; rsm.frag
            // computes the VPLs' flux from the snapped one.
            SpotView exact = spotView(light, scene.bounds, light.position);
            float tanHalf = std::tan(0.5f * exact.fov);
            float step = spotRsmSnapStep(light, scene.bounds, resolution);
            glm::mat3 lightFromWorld(exact.viewFromWorld);
            glm::vec3 inLight = lightFromWorld * light.position;
            eye = snap ? glm::transpose(lightFromWorld) * (glm::floor(inLight / step) * step) : light.position;
            SpotView snapped = spotView(light, scene.bounds, eye);
            viewFromWorld = snapped.viewFromWorld;
            clipFromView = snapped.clipFromView;
            layer.texelMeasure = tanHalf;
        }
        setup.rsmViews.push_back({firstViewIndex + uint32_t(setup.views.size()), i, uint32_t(setup.layers.size()), {}});
        setup.views.push_back(makeViewUniforms(viewFromWorld, clipFromView, eye, resolution, resolution));
        setup.layers.push_back(layer);
    }
    return setup;
}

gpu::ViewUniforms makeViewUniforms(const glm::mat4& viewFromWorld, const glm::mat4& clipFromView, const glm::vec3& eye,
                                   uint32_t width, uint32_t height) {
    glm::mat4 clipFromWorld = clipFromView * viewFromWorld;
    return gpu::ViewUniforms{.clipFromWorld = clipFromWorld,
                             .viewFromWorld = viewFromWorld,
                             .worldFromClip = glm::inverse(clipFromWorld),
                             .cameraPosition = glm::vec4(eye, 1.0f),
                             .viewport = glm::vec4(float(width), float(height), 1.0f / float(width), 1.0f / float(height))};
}

void countShadowMaps(const Scene& scene, uint32_t& shadowLayers, uint32_t& pointLights) {
    shadowLayers = pointLights = 0;
    for (const Light& l : scene.lights) (l.type == LightType::Point ? pointLights : shadowLayers)++;
}

LightSetup buildLightSetup(const Scene& scene, const Config& config, uint32_t firstViewIndex) {
    LightSetup setup;
    const Aabb& bounds = scene.bounds;
    const float res = float(config.shadowResolution);
    for (uint32_t i = 0; i < scene.lights.size(); ++i) {
        const Light& light = scene.lights[i];
        gpu::LightParams p{};
        p.positionRange = glm::vec4(light.position, light.range);
        p.directionType = glm::vec4(glm::normalize(light.direction), float(uint32_t(light.type)));
        p.colorIntensity = glm::vec4(light.color * light.intensity, 0.0f);
        float cosOuter = std::cos(light.outerConeAngle), cosInner = std::cos(light.innerConeAngle);
        p.spotShadow.x = cosOuter;
        p.spotShadow.y = 1.0f / std::max(cosInner - cosOuter, 1e-4f);
        p.shadowParams.y = float(config.shadowPcfRadius);
        glm::vec3 dir = glm::normalize(light.direction);

        if (light.type == LightType::Directional) {
            DirectionalView v = directionalView(bounds, dir, config.shadowResolution);
            const glm::mat4& viewFromWorld = v.viewFromWorld;
            const glm::mat4& clipFromView = v.clipFromView;
            const float texel = v.texel;
            p.shadowClipFromWorld = clipFromView * viewFromWorld;
            p.shadowParams.x = config.shadowNormalOffset * texel;
            p.spotShadow.z = float(setup.shadowLayers);
            p.spotShadow.w = config.shadowDepthBias;
            setup.views.push_back({firstViewIndex + uint32_t(setup.shadowViews.size()), i, false, setup.shadowLayers, {}});
            setup.shadowViews.push_back(
                makeViewUniforms(viewFromWorld, clipFromView, v.eye, config.shadowResolution, config.shadowResolution));
            setup.shadowLayers++;
        } else if (light.type == LightType::Spot) {
            SpotView v = spotView(light, bounds, light.position);
            const glm::mat4& viewFromWorld = v.viewFromWorld;
            const glm::mat4& clipFromView = v.clipFromView;
            const float fov = v.fov;
            p.shadowClipFromWorld = clipFromView * viewFromWorld;
            // Perspective texels grow with distance: the shader multiplies this by the distance.
            p.shadowParams.x = config.shadowNormalOffset * 2.0f * std::tan(0.5f * fov) / res;
            p.spotShadow.z = float(setup.shadowLayers);
            p.spotShadow.w = config.shadowDepthBias * 0.01f;
            setup.views.push_back({firstViewIndex + uint32_t(setup.shadowViews.size()), i, false, setup.shadowLayers, {}});
            setup.shadowViews.push_back(makeViewUniforms(viewFromWorld, clipFromView, light.position,
                                                         config.shadowResolution, config.shadowResolution));
            setup.shadowLayers++;
        } else {
            // Cube faces in the Vulkan cube-map convention (+X, -X, +Y, -Y, +Z, -Z), rendered
            // without the Y flip so that sampling with the world direction finds the right texel.
            static const glm::vec3 forward[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
            static const glm::vec3 up[6] = {{0, -1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}, {0, -1, 0}, {0, -1, 0}};
            float farPlane = std::max(farthestCornerDistance(bounds, light.position), 1e-2f);
            float nearPlane = std::max(farPlane * 1e-3f, 1e-3f);
            glm::mat4 clipFromView = glm::perspectiveRH_ZO(glm::radians(90.0f), 1.0f, nearPlane, farPlane);
            float cubeRes = float(config.pointShadowResolution);
            p.shadowParams.x = config.shadowNormalOffset * 2.0f / cubeRes;
            p.shadowParams.z = nearPlane;
            p.shadowParams.w = farPlane;
            p.spotShadow.z = float(setup.pointLights);
            p.spotShadow.w = config.shadowDepthBias * 0.01f;
            for (uint32_t face = 0; face < 6; ++face) {
                glm::mat4 viewFromWorld = glm::lookAt(light.position, light.position + forward[face], up[face]);
                setup.views.push_back({firstViewIndex + uint32_t(setup.shadowViews.size()), i, true,
                                       setup.pointLights * 6 + face, {}});
                setup.shadowViews.push_back(makeViewUniforms(viewFromWorld, clipFromView, light.position,
                                                             config.pointShadowResolution, config.pointShadowResolution));
            }
            setup.pointLights++;
        }
        setup.lights.push_back(p);
    }
    return setup;
}

VkRect2D lightScissor(const Light& light, const Aabb& sceneBounds, const glm::mat4& clipFromWorld, uint32_t width,
                      uint32_t height) {
    VkRect2D full{{0, 0}, {width, height}};
    if (light.type == LightType::Directional) return full;
    Aabb box = sceneBounds;
    if (light.range > 0.0f) {
        box.min = glm::max(box.min, light.position - glm::vec3(light.range));
        box.max = glm::min(box.max, light.position + glm::vec3(light.range));
        if (!box.valid()) return VkRect2D{{0, 0}, {0, 0}};
    }
    glm::vec2 lo(1e30f), hi(-1e30f);
    for (int corner = 0; corner < 8; ++corner) {
        glm::vec3 p((corner & 1) ? box.max.x : box.min.x, (corner & 2) ? box.max.y : box.min.y,
                    (corner & 4) ? box.max.z : box.min.z);
        glm::vec4 clip = clipFromWorld * glm::vec4(p, 1.0f);
        if (clip.w <= 1e-4f) return full;  // the box crosses the camera plane
        glm::vec2 ndc = glm::vec2(clip) / clip.w;
        lo = glm::min(lo, ndc);
        hi = glm::max(hi, ndc);
    }
    lo = glm::clamp((lo * 0.5f + 0.5f) * glm::vec2(width, height), glm::vec2(0.0f), glm::vec2(width, height));
    hi = glm::clamp((hi * 0.5f + 0.5f) * glm::vec2(width, height), glm::vec2(0.0f), glm::vec2(width, height));
    int32_t x0 = int32_t(std::floor(lo.x)), y0 = int32_t(std::floor(lo.y));
    int32_t x1 = int32_t(std::ceil(hi.x)), y1 = int32_t(std::ceil(hi.y));
    return VkRect2D{{x0, y0}, {uint32_t(std::max(0, x1 - x0)), uint32_t(std::max(0, y1 - y0))}};
}

}  // namespace lpv
