#version 460
#extension GL_GOOGLE_include_directive : require
// Colour grading, after the tone map: each display pixel through table A, blended towards table B,
// then levels, clamped, in place (lpv::gradeColor is the CPU reference of the same formulas).
#include "gpu_types.h"
#include "color.h"

layout(local_size_x = 8, local_size_y = 8) in;

layout(set = 0, binding = 0, rgba8) uniform image2D displayImage;
layout(set = 0, binding = 1) uniform samplerBuffer lutA;  // red-fastest entries, RGBA32F
layout(set = 0, binding = 2) uniform samplerBuffer lutB;

layout(push_constant) uniform Push { ColorGradingParams params; };

vec3 entry(samplerBuffer lut, uint x, uint y, uint z, uint size) {
    return texelFetch(lut, int(gradingLutIndex(x, y, z, size))).rgb;
}

vec3 sampleLut(samplerBuffer lut, vec3 display, vec3 domainMin, vec3 domainMax, uint size) {
    vec3 coordinate = gradingLutCoordinate(display, domainMin, domainMax, size);
    vec3 corner = gradingLutCorner(coordinate, size);
    vec3 w = coordinate - corner;
    uint x = uint(corner.x), y = uint(corner.y), z = uint(corner.z);
    return gradingTrilinear(entry(lut, x, y, z, size), entry(lut, x + 1u, y, z, size), entry(lut, x, y + 1u, z, size),
                            entry(lut, x + 1u, y + 1u, z, size), entry(lut, x, y, z + 1u, size),
                            entry(lut, x + 1u, y, z + 1u, size), entry(lut, x, y + 1u, z + 1u, size),
                            entry(lut, x + 1u, y + 1u, z + 1u, size), w);
}

void main() {
    uvec2 p = gl_GlobalInvocationID.xy;
    if (p.x >= params.width || p.y >= params.height) return;
    vec4 display = imageLoad(displayImage, ivec2(p));
    vec3 fromA = sampleLut(lutA, display.rgb, params.domainMinA.xyz, params.domainMaxA.xyz, params.lutSizeA);
    vec3 fromB = params.lutSizeB != 0u
                     ? sampleLut(lutB, display.rgb, params.domainMinB.xyz, params.domainMaxB.xyz, params.lutSizeB)
                     : fromA;
    vec3 graded = finishGrade(fromA, fromB, params.blend, params.inBlack, params.inWhite, params.gamma, params.outBlack,
                              params.outWhite);
    imageStore(displayImage, ivec2(p), vec4(graded, display.a));
}
