#version 460
#extension GL_GOOGLE_include_directive : require
// Exposure, second dispatch (one workgroup): combines exposure.comp's per-block partials into the
// log-average luminance, the lit range and the exposure scale key / Y_avg * 2^ev (auto) or 2^ev
// (manual).
#include "gpu_types.h"
#include "color.h"

layout(local_size_x = 256) in;

layout(set = 0, binding = 0, std430) readonly buffer Partials { vec4 partials[]; };
layout(set = 0, binding = 1, std430) writeonly buffer Stats { LuminanceStats stats; };

layout(push_constant) uniform Push { TonemapParams params; };

#include "include/luminance_reduce.glsl"

void main() {
    uint id = gl_LocalInvocationID.x;
    uint blocks = (params.width * params.height + EXPOSURE_BLOCK_PIXELS - 1u) / EXPOSURE_BLOCK_PIXELS;
    vec4 sums = vec4(0.0, 0.0, 1e30, 0.0);
    for (uint b = id; b < blocks; b += 256u) sums = combineLuminance(sums, partials[b]);
    vec4 total = reduceLuminance(id, sums);
    if (id == 0u) {
        float logAverage = total.y > 0.0 ? exp(total.x / total.y) : 1.0;
        stats.logAverage = logAverage;
        stats.minLum = total.y > 0.0 ? total.z : 0.0;
        stats.maxLum = total.w;
        stats.exposureScale = exposureScaleFromStats(params.exposureMode, params.exposureEv, params.key, logAverage);
    }
}
