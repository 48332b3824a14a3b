#version 460
#extension GL_GOOGLE_include_directive : require
// Film grain, after the tone map: each display pixel plus its uniform offset grainOffset() (same
// for the three channels), clamped, in place.
#include "gpu_types.h"
#include "color.h"

layout(local_size_x = 8, local_size_y = 8) in;

layout(set = 0, binding = 0, rgba8) uniform image2D displayImage;

layout(push_constant) uniform Push { FilmGrainParams params; };

void main() {
    uvec2 p = gl_GlobalInvocationID.xy;
    if (p.x >= params.width || p.y >= params.height) return;
    vec4 display = imageLoad(displayImage, ivec2(p));
    vec3 grained = applyFilmGrain(display.rgb, grainOffset(p.x, p.y, params.seed, params.strength));
    imageStore(displayImage, ivec2(p), vec4(grained, display.a));
}
