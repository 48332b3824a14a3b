// Helpers of the depth- and normal-aware SSDO filters (ssdo_blur.comp, ssdo_upsample.comp): world
// positions from clip depth, and the weight of a neighbour by its distance from the centre's
// tangent plane and by its normal (docs/SSDO.md). Weights are exactly zero across a crease or a
// depth edge, so light does not bleed between surfaces.
#ifndef SSDO_FILTER_GLSL
#define SSDO_FILTER_GLSL

#include "gpu_types.h"

vec3 filterWorldPosition(mat4 worldFromClip, vec2 pixelCentre, vec2 size, float depth) {
    vec2 ndc = pixelCentre / size * 2.0 - 1.0;
    vec4 world = worldFromClip * vec4(ndc, depth, 1.0);
    return world.xyz / world.w;
}

// max(0, 1 - |n.(p' - p)| / sigma) * max(0, n.n')^power; zero for background neighbours.
float geometryWeight(SsdoFilterParams f, vec3 position, vec3 normal, vec3 otherPosition, vec3 otherNormal,
                     float otherDepth) {
    if (otherDepth >= 1.0) return 0.0;
    float plane = max(0.0, 1.0 - abs(dot(otherPosition - position, normal)) / f.planeSigma);
    float facing = pow(max(0.0, dot(normal, otherNormal)), f.normalPower);
    return plane * facing;
}

#endif
