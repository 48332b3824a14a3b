#version 460
#extension GL_GOOGLE_include_directive : require
// SSAO/SSDO debug views, over the tone-mapped output: the visibility V (ao) as grey, or the bent
// normal (bent_normal) as xyz * 0.5 + 0.5. Not display-encoded: the values are shown as they are.
#include "gpu_types.h"

layout(local_size_x = 8, local_size_y = 8) in;

layout(set = 0, binding = 0) uniform sampler2D screenSpaceGi;  // a = visibility V
layout(set = 0, binding = 1) uniform sampler2D bentCone;       // xyz bent normal, w cos(aperture)
layout(set = 0, binding = 2) uniform sampler2D gbufferDepth;
layout(set = 0, binding = 3, rgba8) uniform writeonly image2D displayImage;

layout(push_constant) uniform Push { uvec4 params; };  // x view (DEBUG_VIEW_*), y width, z height

void main() {
    ivec2 p = ivec2(gl_GlobalInvocationID.xy);
    if (p.x >= int(params.y) || p.y >= int(params.z)) return;
    vec3 display = vec3(0.0);
    if (texelFetch(gbufferDepth, p, 0).r < 1.0) {
        display = params.x == DEBUG_VIEW_AO ? vec3(texelFetch(screenSpaceGi, p, 0).a)
                                            : texelFetch(bentCone, p, 0).xyz * 0.5 + 0.5;
    }
    imageStore(displayImage, p, vec4(clamp(display, 0.0, 1.0), 1.0));
}
