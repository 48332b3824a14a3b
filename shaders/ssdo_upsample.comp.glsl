#version 460
#extension GL_GOOGLE_include_directive : require
// Depth- and normal-aware upsampling of up to four low-resolution SSDO outputs to the full
// resolution, with one set of weights: the four low-resolution texels around each full-resolution
// pixel, bilinear weights times geometryWeight (ssdo_filter.glsl) against the full-resolution
// pixel's own depth and normal. When no neighbour lies on the pixel's surface (all weights zero: a
// thin feature lost by the farthest-depth downsample), the neighbour closest to the pixel's
// tangent plane is taken. Background pixels take the low-resolution texel that covers them.
#include "gpu_types.h"
#include "include/ssdo_filter.glsl"

layout(local_size_x = 8, local_size_y = 8) in;

layout(set = 0, binding = 0) uniform sampler2D depthTexture;      // full resolution
layout(set = 0, binding = 1) uniform sampler2D normalTexture;     // full resolution
layout(set = 0, binding = 2) uniform sampler2D lowDepthTexture;   // farthest depth per block
layout(set = 0, binding = 3) uniform sampler2D lowNormalTexture;
layout(set = 0, binding = 4) uniform sampler2D sources[4];        // low resolution
layout(set = 0, binding = 5, rgba16f) uniform writeonly image2D destinations[4];

layout(push_constant) uniform Push { SsdoFilterParams filterParams; };

void main() {
    ivec2 size = textureSize(depthTexture, 0);
    ivec2 lowSize = textureSize(lowDepthTexture, 0);
    ivec2 pixel = ivec2(gl_GlobalInvocationID.xy);
    if (pixel.x >= size.x || pixel.y >= size.y) return;
    uint count = filterParams.imageCount;
    float factor = float(filterParams.factor);
    float depth = texelFetch(depthTexture, pixel, 0).r;
    if (depth >= 1.0) {
        ivec2 cover = min(pixel / int(filterParams.factor), lowSize - 1);
        SSDO_FOR_EACH_IMAGE(count, imageStore(destinations[k], pixel, texelFetch(sources[k], cover, 0)))
        return;
    }
    // Positions in full-resolution pixel units, so both grids reconstruct in the same frame: a low
    // texel's position is that of the full-resolution pixel the downsample chose for it.
    vec2 sizeF = vec2(size);
    vec3 position = worldPositionAt(filterParams.worldFromClip, vec2(pixel) + 0.5, sizeF, depth);
    vec3 normal = normalize(texelFetch(normalTexture, pixel, 0).xyz);
    vec2 lowCoord = (vec2(pixel) + 0.5) / factor - 0.5;
    ivec2 base = ivec2(floor(lowCoord));
    vec2 t = lowCoord - vec2(base);
    ivec2 taps[4];
    float weights[4];
    float weightSum = 0.0;
    float closest = 1e30;
    int closestTap = 0;
    for (int n = 0; n < 4; ++n) {
        ivec2 offset = ivec2(n & 1, n >> 1);
        ivec2 q = clamp(base + offset, ivec2(0), lowSize - 1);
        taps[n] = q;
        weights[n] = 0.0;
        float qDepth = texelFetch(lowDepthTexture, q, 0).r;
        if (qDepth >= 1.0) continue;
        vec4 qNormalTexel = texelFetch(lowNormalTexture, q, 0);
        vec3 qPosition = worldPositionAt(filterParams.worldFromClip,
                                             ssdoPixelCentre(q, filterParams.factor, qNormalTexel.w), sizeF, qDepth);
        vec3 qNormal = normalize(qNormalTexel.xyz);
        float bilinear = (offset.x == 1 ? t.x : 1.0 - t.x) * (offset.y == 1 ? t.y : 1.0 - t.y);
        weights[n] = bilinear * geometryWeight(filterParams, position, normal, qPosition, qNormal, qDepth);
        weightSum += weights[n];
        float planeDistance = abs(dot(qPosition - position, normal));
        if (planeDistance < closest) {
            closest = planeDistance;
            closestTap = n;
        }
    }
    if (weightSum <= 1e-4) {
        for (int n = 0; n < 4; ++n) weights[n] = n == closestTap ? 1.0 : 0.0;
        weightSum = 1.0;
    }
    SSDO_FOR_EACH_IMAGE(count, {
        vec4 sum = vec4(0.0);
        for (int n = 0; n < 4; ++n) sum += weights[n] * texelFetch(sources[k], taps[n], 0);
        imageStore(destinations[k], pixel, sum / weightSum);
    })
}
