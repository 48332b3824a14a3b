#version 460
#extension GL_GOOGLE_include_directive : require
// Depth- and normal-aware blur of up to four SSDO outputs at once (RGBA16F images at the SSDO
// resolution), with one set of weights; one direction per dispatch (filterParams.direction), run
// horizontally then vertically. Five taps with weights (1/2, 1, 1, 1, 1/2): each of the four
// pattern columns (then rows) of the 4x4 interleave gets the same total weight, so the two passes
// together weight all 16 patterns equally and remove the interleaving on a flat surface, like a
// 5x5 footprint at 10 taps instead of 25. Each tap is also weighted by geometryWeight
// (ssdo_filter.glsl; applying it per direction is the usual separable approximation of the joint
// filter). Background pixels are copied unchanged.
#include "gpu_types.h"
#include "include/ssdo_filter.glsl"

layout(local_size_x = 8, local_size_y = 8) in;

layout(set = 0, binding = 0) uniform sampler2D depthTexture;
layout(set = 0, binding = 1) uniform sampler2D normalTexture;
layout(set = 0, binding = 2) uniform sampler2D sources[4];
layout(set = 0, binding = 3, rgba16f) uniform writeonly image2D destinations[4];

layout(push_constant) uniform Push { SsdoFilterParams filterParams; };

void main() {
    ivec2 size = textureSize(depthTexture, 0);
    ivec2 pixel = ivec2(gl_GlobalInvocationID.xy);
    if (pixel.x >= size.x || pixel.y >= size.y) return;
    uint count = filterParams.imageCount;
    float depth = texelFetch(depthTexture, pixel, 0).r;
    if (depth >= 1.0) {
        SSDO_FOR_EACH_IMAGE(count, imageStore(destinations[k], pixel, texelFetch(sources[k], pixel, 0)))
        return;
    }
    uint factor = filterParams.factor;
    vec2 fullSize = factor > 1u ? vec2(filterParams.fullWidth, filterParams.fullHeight) : vec2(size);
    vec4 normalTexel = texelFetch(normalTexture, pixel, 0);
    vec3 position = worldPositionAt(filterParams.worldFromClip, ssdoPixelCentre(pixel, factor, normalTexel.w),
                                        fullSize, depth);
    vec3 normal = normalize(normalTexel.xyz);
    const float axisWeights[5] = float[5](0.5, 1.0, 1.0, 1.0, 0.5);
    ivec2 step = filterParams.direction == 0u ? ivec2(1, 0) : ivec2(0, 1);
    vec4 sums[4] = vec4[4](vec4(0.0), vec4(0.0), vec4(0.0), vec4(0.0));
    float weightSum = 0.0;
    for (int t = -2; t <= 2; ++t) {
        ivec2 q = pixel + t * step;
        if (any(lessThan(q, ivec2(0))) || any(greaterThanEqual(q, size))) continue;
        float qDepth = texelFetch(depthTexture, q, 0).r;
        if (qDepth >= 1.0) continue;
        vec4 qNormalTexel = texelFetch(normalTexture, q, 0);
        vec3 qPosition = worldPositionAt(filterParams.worldFromClip, ssdoPixelCentre(q, factor, qNormalTexel.w),
                                             fullSize, qDepth);
        vec3 qNormal = normalize(qNormalTexel.xyz);
        float w = axisWeights[t + 2] * geometryWeight(filterParams, position, normal, qPosition, qNormal, qDepth);
        if (w <= 0.0) continue;
        SSDO_FOR_EACH_IMAGE(count, sums[k] += w * texelFetch(sources[k], q, 0))
        weightSum += w;
    }
    // The centre tap always has weight 1 (axis 1, plane 1, facing 1), so weightSum >= 1.
    SSDO_FOR_EACH_IMAGE(count, imageStore(destinations[k], pixel, sums[k] / weightSum))
}
