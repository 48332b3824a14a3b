#version 460
#extension GL_GOOGLE_include_directive : require
// Exposure, first of two dispatches: log-average luminance Y_avg = exp(mean(log(delta + Y))) over
// the pixels that show lit geometry. The empty background and unlit pixels (Y below delta: common
// with direct light only, before any GI) are left out, or they would drag the average to black and
// blow out everything that is lit. Workgroup g sums pixels [g, g + 1) * EXPOSURE_BLOCK_PIXELS into
// partials[g] = (sum of log(delta + Y), count, min Y, max Y) and adds its pixels to the luminance
// histogram (a workgroup histogram in shared memory first, so the global one sees one atomic add
// per bin and workgroup); exposure_reduce.comp combines them into the stats and the exposure scale. Two levels keep every loop short at any render size
// (lavapipe ends an invocation's loops after 65535 iterations in all; gpu_types.h).
#include "gpu_types.h"
#include "color.h"

layout(local_size_x = 256) in;

layout(set = 0, binding = 0) uniform sampler2D hdrRadiance;
layout(set = 0, binding = 1) uniform sampler2D sceneDepth;
layout(set = 0, binding = 2, std430) writeonly buffer Partials { vec4 partials[]; };
layout(set = 0, binding = 3, std430) buffer Histogram { uint histogram[LUMINANCE_HISTOGRAM_BINS]; };

shared uint localHistogram[LUMINANCE_HISTOGRAM_BINS];

layout(push_constant) uniform Push { TonemapParams params; };

#include "include/luminance_reduce.glsl"

void main() {
    uint id = gl_LocalInvocationID.x;
    localHistogram[id] = 0u;  // 256 invocations, 256 bins
    barrier();
    uint pixelCount = params.width * params.height;
    uint first = gl_WorkGroupID.x * EXPOSURE_BLOCK_PIXELS;
    uint last = min(first + EXPOSURE_BLOCK_PIXELS, pixelCount);
    float logSum = 0.0, count = 0.0, minLum = 1e30, maxLum = 0.0;
    for (uint i = first + id; i < last; i += 256u) {
        ivec2 p = ivec2(i % params.width, i / params.width);
        if (texelFetch(sceneDepth, p, 0).r >= 1.0) continue;
        float y = luminance(texelFetch(hdrRadiance, p, 0).rgb);
        if (y < LOG_AVERAGE_DELTA) continue;
        logSum += log(LOG_AVERAGE_DELTA + y);
        count += 1.0;
        minLum = min(minLum, y);
        maxLum = max(maxLum, y);
        atomicAdd(localHistogram[luminanceHistogramBin(y)], 1u);
    }
    barrier();
    if (localHistogram[id] != 0u) atomicAdd(histogram[id], localHistogram[id]);
    vec4 total = reduceLuminance(id, vec4(logSum, count, minLum, maxLum));
    if (id == 0u) partials[gl_WorkGroupID.x] = total;
}
