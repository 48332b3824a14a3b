#version 460
#extension GL_GOOGLE_include_directive : require
// Bloom, one level up: adds the coarser level, bilinearly filtered at this texel's centre, to
// this level (in place). After the last dispatch the first level holds the sum of every level.
#include "gpu_types.h"

layout(local_size_x = 8, local_size_y = 8) in;

layout(set = 0, binding = 0) uniform sampler2D coarser;
layout(set = 0, binding = 1, rgba16f) uniform image2D target;

layout(push_constant) uniform Push { BloomParams params; };

void main() {
    ivec2 p = ivec2(gl_GlobalInvocationID.xy);
    if (p.x >= int(params.targetWidth) || p.y >= int(params.targetHeight)) return;
    vec2 uv = (vec2(p) + 0.5) / vec2(params.targetWidth, params.targetHeight);
    vec3 sum = imageLoad(target, p).rgb + textureLod(coarser, uv, 0.0).rgb;
    imageStore(target, p, vec4(sum, 1.0));
}
