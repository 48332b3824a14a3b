#version 460
#extension GL_GOOGLE_include_directive : require
// Bloom, one level down: each target texel is the mean of the 2x2 source texels it covers (the
// last row or column repeats where the source is odd). The first level reads the HDR image
// through the bright pass (per texel, before the mean: the threshold is not linear).
#include "gpu_types.h"
#include "color.h"

layout(local_size_x = 8, local_size_y = 8) in;

layout(set = 0, binding = 0) uniform sampler2D source;
layout(set = 0, binding = 1, rgba16f) writeonly uniform image2D target;
layout(set = 0, binding = 2, std140) uniform Stats { LuminanceStats stats; };

layout(push_constant) uniform Push { BloomParams params; };

void main() {
    ivec2 p = ivec2(gl_GlobalInvocationID.xy);
    if (p.x >= int(params.targetWidth) || p.y >= int(params.targetHeight)) return;
    ivec2 last = ivec2(params.sourceWidth, params.sourceHeight) - 1;
    vec3 sum = vec3(0.0);
    for (int dy = 0; dy < 2; ++dy) {
        for (int dx = 0; dx < 2; ++dx) {
            vec3 c = texelFetch(source, min(2 * p + ivec2(dx, dy), last), 0).rgb;
            if (params.brightPass != 0u) c = bloomBrightPass(c, stats.exposureScale, params.threshold);
            sum += c;
        }
    }
    imageStore(target, p, vec4(0.25 * sum, 1.0));
}
