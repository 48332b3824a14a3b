#version 460
#extension GL_GOOGLE_include_directive : require
// Exposure: log-average luminance Y_avg = exp(mean(log(delta + Y))) over the pixels that show
// lit geometry. The empty background and unlit pixels (Y below delta: common with direct light
// only, before any GI) are left out, or they would drag the average to black and blow out
// everything that is lit. Then the exposure scale
// key / Y_avg * 2^ev (auto) or 2^ev (manual). One workgroup: the image is small next to the
// cost of a second dispatch on a CPU rasteriser.
#include "gpu_types.h"
#include "color.h"

layout(local_size_x = 256) in;

layout(set = 0, binding = 0) uniform sampler2D hdrRadiance;
layout(set = 0, binding = 1) uniform sampler2D sceneDepth;
layout(set = 0, binding = 2, std430) writeonly buffer Stats { LuminanceStats stats; };

layout(push_constant) uniform Push { TonemapParams params; };

shared float sharedLogSum[256];
shared float sharedCount[256];
shared float sharedMin[256];
shared float sharedMax[256];

void main() {
    uint id = gl_LocalInvocationID.x;
    uint pixelCount = params.width * params.height;
    float logSum = 0.0, count = 0.0, minLum = 1e30, maxLum = 0.0;
    for (uint i = id; i < pixelCount; i += 256u) {
        ivec2 p = ivec2(i % params.width, i / params.width);
        if (texelFetch(sceneDepth, p, 0).r >= 1.0) continue;
        float y = luminance(texelFetch(hdrRadiance, p, 0).rgb);
        if (y < LOG_AVERAGE_DELTA) continue;
        logSum += log(LOG_AVERAGE_DELTA + y);
        count += 1.0;
        minLum = min(minLum, y);
        maxLum = max(maxLum, y);
    }
    sharedLogSum[id] = logSum;
    sharedCount[id] = count;
    sharedMin[id] = minLum;
    sharedMax[id] = maxLum;
    barrier();
    for (uint stride = 128u; stride > 0u; stride >>= 1u) {
        if (id < stride) {
            sharedLogSum[id] += sharedLogSum[id + stride];
            sharedCount[id] += sharedCount[id + stride];
            sharedMin[id] = min(sharedMin[id], sharedMin[id + stride]);
            sharedMax[id] = max(sharedMax[id], sharedMax[id + stride]);
        }
        barrier();
    }
    if (id == 0u) {
        float logAverage = sharedCount[0] > 0.0 ? exp(sharedLogSum[0] / sharedCount[0]) : 1.0;
        stats.logAverage = logAverage;
        stats.minLum = sharedCount[0] > 0.0 ? sharedMin[0] : 0.0;
        stats.maxLum = sharedMax[0];
        stats.exposureScale = exposureScaleFromStats(params.exposureMode, params.exposureEv, params.key, logAverage);
    }
}
