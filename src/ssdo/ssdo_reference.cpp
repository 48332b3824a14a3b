#include "ssdo/ssdo_reference.h"

#include <algorithm>
#include <cmath>

#include "scene/camera.h"

namespace lpv {

namespace {

constexpr float kPi = 3.14159265358979f;

glm::vec3 ambientRadiance(const SsdoSettings& settings, glm::vec3 w) {
    return glm::max(gpu::shEvaluate3(settings.ambient, w), glm::vec3(0.0f)) * settings.ambientIntensity;
}

// Continuous pixel coordinates of a world point in a width x height grid (the convention of
// reconstructWorldPosition: pixel (x, y) covers [x, x + 1) x [y, y + 1)).
glm::vec2 pixelOf(const gpu::ViewUniforms& view, glm::vec3 world, glm::vec2 size) {
    glm::vec4 clip = view.clipFromWorld * glm::vec4(world, 1.0f);
    return (glm::vec2(clip) / clip.w * 0.5f + 0.5f) * size;
}

// HBAO's visibility at pixel (x, y) with surface point P and normal n (ssdo.h states the estimate).
float hbaoVisibility(const SsdoBuffers& buffers, const gpu::ViewUniforms& view, const SsdoSettings& settings, int x, int y,
                     uint32_t pattern, glm::vec3 position, glm::vec3 normal) {
    const glm::vec2 size(float(buffers.width), float(buffers.height));
    const glm::vec3 cameraUp(view.viewFromWorld[0][1], view.viewFromWorld[1][1], view.viewFromWorld[2][1]);
    const float radius = settings.radius;
    const float radiusPixels = glm::length(pixelOf(view, position + radius * cameraUp, size) - pixelOf(view, position, size));
    const uint32_t directions = std::clamp(settings.hbaoDirections, 2u, HBAO_MAX_DIRECTIONS);
    const uint32_t steps = std::clamp(settings.hbaoSteps, 2u, HBAO_MAX_STEPS);
    const float sinBias = std::sin(glm::radians(settings.hbaoAngleBiasDeg));
    const glm::vec2 centre = glm::vec2(float(x), float(y)) + 0.5f;
    float occlusion = 0.0f;
    for (uint32_t d = 0; d < directions; ++d) {
        const glm::vec2 direction = gpu::hbaoDirection(pattern, d, directions);
        float horizon = sinBias;
        for (uint32_t s = 1; s <= steps; ++s) {
            const glm::vec2 at = centre + direction * gpu::hbaoStepDistance(pattern, s, steps, radiusPixels);
            const int qx = int(std::floor(at.x)), qy = int(std::floor(at.y));
            if (qx < 0 || qy < 0 || qx >= int(buffers.width) || qy >= int(buffers.height)) break;
            const float depth = buffers.depth[buffers.index(qx, qy)];
            if (depth >= 1.0f) continue;
            const glm::vec3 toSample =
                reconstructWorldPosition(view, buffers.width, buffers.height, qx, qy, depth) - position;
            const float distanceSquared = glm::dot(toSample, toSample);
            if (distanceSquared >= radius * radius || distanceSquared <= 0.0f) continue;
            const float sinElevation = glm::dot(toSample, normal) / std::sqrt(distanceSquared);
            if (sinElevation > horizon) {
                occlusion += gpu::hbaoFalloff(distanceSquared, radius) * (sinElevation - horizon);
                horizon = sinElevation;
            }
        }
    }
    return std::clamp(1.0f - occlusion / float(directions), 0.0f, 1.0f);
}

}  // namespace

gpu::ViewUniforms viewUniformsFor(const PinholeCamera& camera, uint32_t width, uint32_t height) {
    gpu::ViewUniforms view{};
    glm::mat4 clipFromView = clipFromViewPerspective(camera.yfov, camera.aspect, camera.znear, camera.zfar);
    view.clipFromWorld = clipFromView * camera.viewFromWorld;
    view.viewFromWorld = camera.viewFromWorld;
    view.worldFromClip = glm::inverse(view.clipFromWorld);
    view.cameraPosition = glm::vec4(glm::vec3(glm::inverse(camera.viewFromWorld)[3]), 1.0f);
    view.viewport = glm::vec4(float(width), float(height), 1.0f / float(width), 1.0f / float(height));
    return view;
}

glm::vec3 reconstructWorldPosition(const gpu::ViewUniforms& view, uint32_t width, uint32_t height, int x, int y,
                                   float depth) {
    glm::vec2 ndc((float(x) + 0.5f) / float(width) * 2.0f - 1.0f, (float(y) + 0.5f) / float(height) * 2.0f - 1.0f);
    glm::vec4 world = view.worldFromClip * glm::vec4(ndc, depth, 1.0f);
    return glm::vec3(world) / world.w;
}

SsdoPixel ssdoReferencePixel(const SsdoBuffers& buffers, const gpu::ViewUniforms& view, const SsdoSettings& settings,
                             int x, int y, uint32_t pattern) {
    SsdoPixel result;
    const float depth = buffers.depth[buffers.index(x, y)];
    if (depth >= 1.0f) return result;

    const uint32_t count = std::clamp(settings.sampleCount, 1u, SSDO_MAX_SAMPLES);
    const float radius = settings.radius;
    const glm::vec3 position = reconstructWorldPosition(view, buffers.width, buffers.height, x, y, depth);
    const glm::vec3 normal = glm::normalize(buffers.normal[buffers.index(x, y)]);
    const float sampleArea = kPi * radius * radius / float(count);  // A_s
    const float minDistance = gpu::SSDO_BOUNCE_MIN_DISTANCE * radius;
    if (settings.mode == SSDO_MODE_HBAO) {  // visibility from horizons; the rest as in ao mode
        result.visibility = hbaoVisibility(buffers, view, settings, x, y, pattern, position, normal);
        result.cosAperture = 1.0f - result.visibility;
        result.bentNormal = normal;
        const glm::vec3 irradiance = gpu::shIrradiance3(settings.ambient, normal) * settings.ambientIntensity;
        result.direct = result.visibility * glm::max(irradiance, glm::vec3(0.0f)) / kPi;
        result.gi = result.direct;
        return result;
    }

    uint32_t unblocked = 0;
    glm::vec3 bentSum(0.0f), direct(0.0f), bounce(0.0f);
    for (uint32_t k = 0; k < count; ++k) {
        glm::vec4 s = gpu::ssdoSample(pattern, k, count);
        glm::vec3 w = gpu::ssdoTangentToWorld(glm::vec3(s), normal);
        glm::vec3 samplePoint = position + (radius * s.w) * w;

        bool blocked = false;
        glm::vec3 blockerPosition(0.0f), blockerNormal(0.0f);
        int qx = 0, qy = 0;
        glm::vec4 clip = view.clipFromWorld * glm::vec4(samplePoint, 1.0f);
        if (clip.w > 1e-6f) {
            glm::vec2 uv = glm::vec2(clip) / clip.w * 0.5f + 0.5f;
            qx = int(std::floor(uv.x * float(buffers.width)));
            qy = int(std::floor(uv.y * float(buffers.height)));
            if (qx >= 0 && qy >= 0 && qx < int(buffers.width) && qy < int(buffers.height)) {
                float blockerDepth = buffers.depth[buffers.index(qx, qy)];
                if (blockerDepth < 1.0f) {
                    blockerPosition =
                        reconstructWorldPosition(view, buffers.width, buffers.height, qx, qy, blockerDepth);
                    blockerNormal = glm::normalize(buffers.normal[buffers.index(qx, qy)]);
                    float height = glm::dot(samplePoint - blockerPosition, blockerNormal);
                    blocked = height < -gpu::SSDO_PLANE_BIAS * radius && height > -gpu::SSDO_RANGE * radius;
                }
            }
        }

        if (!blocked) {
            ++unblocked;
            bentSum += w;
            if (settings.mode == SSDO_MODE_SSDO) direct += ambientRadiance(settings, w) * s.z;  // s.z = n.w
        } else if (settings.mode == SSDO_MODE_SSDO) {
            glm::vec3 toBlocker = blockerPosition - position;
            float distance = glm::length(toBlocker);
            glm::vec3 dir = distance > 0.0f ? toBlocker / distance : normal;
            float cosReceiver = std::max(0.0f, glm::dot(normal, dir));
            float cosSender = std::max(0.0f, -glm::dot(blockerNormal, dir));
            float d = std::max(distance, minDistance);
            glm::vec3 radiance = buffers.light[buffers.index(qx, qy)] * buffers.albedo[buffers.index(qx, qy)];
            bounce += radiance * (sampleArea * cosSender * cosReceiver / (kPi * d * d));
        }
    }

    result.visibility = float(unblocked) / float(count);
    result.cosAperture = 1.0f - result.visibility;
    result.bentNormal = unblocked > 0 && glm::dot(bentSum, bentSum) > 0.0f ? glm::normalize(bentSum) : normal;
    if (settings.bentCone) {
        gpu::SH9Color scaled = settings.ambient;
        for (glm::vec3& c : scaled.c) c *= settings.ambientIntensity;
        result.direct = glm::max(gpu::shConeIrradiance3(scaled, result.bentNormal, result.cosAperture), glm::vec3(0.0f)) / kPi;
    } else if (settings.mode == SSDO_MODE_SSDO) {
        result.direct = direct * (2.0f / float(count));  // (1 / pi) * 2 pi / N
    } else {
        glm::vec3 irradiance = gpu::shIrradiance3(settings.ambient, normal) * settings.ambientIntensity;
        result.direct = result.visibility * glm::max(irradiance, glm::vec3(0.0f)) / kPi;
    }
    result.bounce = bounce;
    result.gi = result.direct + settings.bounceStrength * result.bounce;
    return result;
}

std::vector<SsdoPixel> ssdoReference(const SsdoBuffers& buffers, const gpu::ViewUniforms& view,
                                     const SsdoSettings& settings) {
    std::vector<SsdoPixel> pixels(size_t(buffers.width) * buffers.height);
    for (uint32_t y = 0; y < buffers.height; ++y)
        for (uint32_t x = 0; x < buffers.width; ++x)
            pixels[buffers.index(int(x), int(y))] =
                ssdoReferencePixel(buffers, view, settings, int(x), int(y), gpu::ssdoPattern(int(x), int(y)));
    return pixels;
}

}  // namespace lpv
