#version 460
#extension GL_GOOGLE_include_directive : require
// Depth- and normal-aware blur of one SSDO output (any RGBA16F image at the SSDO resolution).
// A 5x5 footprint with axis weights (1/2, 1, 1, 1, 1/2): every one of the 16 interleave patterns
// of a 4x4 block gets the same total weight, so the blur removes the interleaving pattern on a
// flat surface; each tap is also weighted by geometryWeight (ssdo_filter.glsl). Background pixels
// are copied unchanged.
#include "gpu_types.h"
#include "include/ssdo_filter.glsl"

layout(local_size_x = 8, local_size_y = 8) in;

layout(set = 0, binding = 0) uniform sampler2D depthTexture;
layout(set = 0, binding = 1) uniform sampler2D normalTexture;
layout(set = 0, binding = 2) uniform sampler2D sourceTexture;
layout(set = 0, binding = 3, rgba16f) uniform writeonly image2D destination;

layout(push_constant) uniform Push { SsdoFilterParams filterParams; };

void main() {
    ivec2 size = textureSize(depthTexture, 0);
    ivec2 pixel = ivec2(gl_GlobalInvocationID.xy);
    if (pixel.x >= size.x || pixel.y >= size.y) return;
    vec4 centre = texelFetch(sourceTexture, pixel, 0);
    float depth = texelFetch(depthTexture, pixel, 0).r;
    if (depth >= 1.0) {
        imageStore(destination, pixel, centre);
        return;
    }
    vec2 sizeF = vec2(size);
    vec3 position = filterWorldPosition(filterParams.worldFromClip, vec2(pixel) + 0.5, sizeF, depth);
    vec3 normal = normalize(texelFetch(normalTexture, pixel, 0).xyz);
    const float axisWeights[5] = float[5](0.5, 1.0, 1.0, 1.0, 0.5);
    vec4 sum = vec4(0.0);
    float weightSum = 0.0;
    for (int dy = -2; dy <= 2; ++dy) {
        for (int dx = -2; dx <= 2; ++dx) {
            ivec2 q = pixel + ivec2(dx, dy);
            if (any(lessThan(q, ivec2(0))) || any(greaterThanEqual(q, size))) continue;
            float qDepth = texelFetch(depthTexture, q, 0).r;
            vec3 qPosition = filterWorldPosition(filterParams.worldFromClip, vec2(q) + 0.5, sizeF, qDepth);
            vec3 qNormal = normalize(texelFetch(normalTexture, q, 0).xyz);
            float w = axisWeights[dx + 2] * axisWeights[dy + 2] *
                      geometryWeight(filterParams, position, normal, qPosition, qNormal, qDepth);
            sum += w * texelFetch(sourceTexture, q, 0);
            weightSum += w;
        }
    }
    // The centre tap always has weight 1/1 * plane 1 * facing 1, so weightSum >= 1 here.
    imageStore(destination, pixel, sum / weightSum);
}
