#version 460
#extension GL_GOOGLE_include_directive : require
// Temporal accumulation of up to four full-resolution SSDO results (off by default): each pixel's
// world position is reprojected into last frame's image; the history there is kept when it shows
// the same surface (disocclusion test: last frame's surface point lies within
// planeTolerance * viewDistance of this pixel's tangent plane), and blended as
//     out = mix(history, current, blend)   (an exponential moving average over ~1/blend frames),
// else the pixel restarts from the current value. Trades noise for lag (docs/SSDO.md,
// Schneider 2013, section 6.2.2). This frame's depth is copied into the history depth for the next frame.
#include "gpu_types.h"
#include "include/ssdo_filter.glsl"

layout(local_size_x = 8, local_size_y = 8) in;

layout(set = 0, binding = 0, std140) uniform Params { SsdoTemporalUniforms params; };
layout(set = 0, binding = 1) uniform sampler2D depthTexture;         // this frame, z/w
layout(set = 0, binding = 2) uniform sampler2D normalTexture;        // this frame, world normal
layout(set = 0, binding = 3) uniform sampler2D historyDepthTexture;  // last frame, z/w (R32F)
layout(set = 0, binding = 4) uniform sampler2D sources[4];           // this frame's results
layout(set = 0, binding = 5) uniform sampler2D history[4];           // last frame's accumulation
layout(set = 0, binding = 6, rgba16f) uniform writeonly image2D destinations[4];
layout(set = 0, binding = 7, r32f) uniform writeonly image2D destinationDepth;

void main() {
    ivec2 size = textureSize(depthTexture, 0);
    ivec2 pixel = ivec2(gl_GlobalInvocationID.xy);
    if (pixel.x >= size.x || pixel.y >= size.y) return;
    uint count = params.imageCount;
    vec2 sizeF = vec2(size);
    float depth = texelFetch(depthTexture, pixel, 0).r;
    imageStore(destinationDepth, pixel, vec4(depth));

    bool valid = params.historyValid != 0u && depth < 1.0;
    ivec2 q = pixel;
    if (valid) {
        vec3 position = worldPositionAt(params.worldFromClip, vec2(pixel) + 0.5, sizeF, depth);
        vec4 previousClip = params.previousClipFromWorld * vec4(position, 1.0);
        valid = previousClip.w > 1e-6;
        if (valid) {
            q = ivec2(floor((previousClip.xy / previousClip.w * 0.5 + 0.5) * sizeF));
            valid = all(greaterThanEqual(q, ivec2(0))) && all(lessThan(q, size));
        }
        if (valid) {
            float previousDepth = texelFetch(historyDepthTexture, q, 0).r;
            vec3 normal = normalize(texelFetch(normalTexture, pixel, 0).xyz);
            vec3 previousPosition = worldPositionAt(params.previousWorldFromClip, vec2(q) + 0.5, sizeF, previousDepth);
            float tolerance = params.planeTolerance * distance(position, params.cameraPosition.xyz);
            valid = previousDepth < 1.0 && abs(dot(previousPosition - position, normal)) < tolerance;
        }
    }
    if (valid) {
        SSDO_FOR_EACH_IMAGE(count, imageStore(destinations[k], pixel,
                                              mix(texelFetch(history[k], q, 0), texelFetch(sources[k], pixel, 0), params.blend)))
    } else {
        SSDO_FOR_EACH_IMAGE(count, imageStore(destinations[k], pixel, texelFetch(sources[k], pixel, 0)))
    }
}
