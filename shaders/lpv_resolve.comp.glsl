#version 460
#extension GL_GOOGLE_include_directive : require
// LPV resolve (TECHNIQUES section 4): per pixel, the irradiance of the accumulated LPV at the
// surface point moved sampleOffsetCells cells along its normal, trilinear,
//   E(n) = (1 / s^2) integral I(w) max(0, -n.w),
// divided by pi and written to the indirect light buffer, which the compose pass multiplies by
// the albedo (Lambertian radiance albedo / pi * E) and adds to the direct light.
// Cascades, innermost first: a point takes the innermost cascade that holds it; within blendBand
// cells of that cascade's border it blends linearly into the next one out, so no seam shows where
// the cell size doubles. The outermost cascade fades to zero over the same band (unless it holds
// the whole scene): past it the LPV knows nothing, and a fade shows less than a cut. Negative 2-band irradiance (ringing behind
// strong lobes) is clamped to 0.
// With params.bentCone the irradiance is looked up through the SSDO bent cone instead of the
// normal's hemisphere (shConeIrradianceFromIntensity2, TECHNIQUES section 5); the lookup point
// still moves along the normal.
#include "gpu_types.h"
#include "lpv_types.h"
#include "sh.h"

layout(local_size_x = 8, local_size_y = 8) in;

layout(set = 0, binding = 0) uniform sampler2D gbufferDepth;
layout(set = 0, binding = 1) uniform sampler2D gbufferNormalSpecPower;
layout(set = 0, binding = 2, std430) readonly buffer Views { ViewUniforms views[]; };
layout(set = 0, binding = 3, std430) readonly buffer Resolve { LpvResolveParams params; };
// Per cascade the accumulated SH, [cell][channel] vec4 (lpv_volume.h).
layout(set = 0, binding = 4, std430) readonly buffer Accumulated { vec4 sh[]; } accumulated[LPV_MAX_CASCADES];
layout(set = 0, binding = 5, rgba16f) uniform writeonly image2D indirectLight;
// Bent normal xyz, cos(aperture) w (read only when params.bentCone is 1).
layout(set = 0, binding = 6) uniform sampler2D bentConeTexture;

// Trilinear sample of one cascade at continuous cell coordinates u (cell centres at i + 0.5),
// clamped to the outermost cell centres like the CPU reference's sampleTrilinear; then the
// irradiance of each channel.
vec3 cascadeIrradiance(int cascade, vec3 u, vec3 normal, vec4 cone, float cellSize) {
    int n = params.gridSize;
    vec3 t = clamp(u - 0.5, vec3(0.0), vec3(float(n - 1)));
    ivec3 i0 = min(ivec3(floor(t)), ivec3(n - 2));
    vec3 f = t - vec3(i0);
    vec4 intensity[3] = vec4[3](vec4(0.0), vec4(0.0), vec4(0.0));
    for (int corner = 0; corner < 8; ++corner) {
        ivec3 offset = ivec3(corner & 1, (corner >> 1) & 1, (corner >> 2) & 1);
        vec3 w3 = mix(1.0 - f, f, vec3(offset));
        float weight = w3.x * w3.y * w3.z;
        ivec3 cell = i0 + offset;
        int base = (cell.x + n * (cell.y + n * cell.z)) * 3;
        for (int c = 0; c < 3; ++c) intensity[c] += weight * accumulated[cascade].sh[base + c];
    }
    vec3 irradiance;
    for (int c = 0; c < 3; ++c)
        irradiance[c] = params.bentCone != 0u ? shConeIrradianceFromIntensity2(intensity[c], cone.xyz, cone.w, cellSize)
                                              : shIrradianceFromIntensity2(intensity[c], normal, cellSize);
    return irradiance;
}

void main() {
    ivec2 pixel = ivec2(gl_GlobalInvocationID.xy);
    if (pixel.x >= int(params.width) || pixel.y >= int(params.height)) return;
    float depth = texelFetch(gbufferDepth, pixel, 0).r;
    if (depth >= 1.0) {
        imageStore(indirectLight, pixel, vec4(0.0));
        return;
    }
    ViewUniforms view = views[0];
    vec2 ndc = (vec2(pixel) + 0.5) * view.viewport.zw * 2.0 - 1.0;
    vec4 world = view.worldFromClip * vec4(ndc, depth, 1.0);
    vec3 position = world.xyz / world.w;
    vec3 normal = normalize(texelFetch(gbufferNormalSpecPower, pixel, 0).xyz);
    vec4 cone = params.bentCone != 0u ? texelFetch(bentConeTexture, pixel, 0) : vec4(normal, 0.0);

    vec3 irradiance = vec3(0.0);
    float remaining = 1.0;
    float n = float(params.gridSize);
    for (int i = 0; i < params.cascadeCount && remaining > 0.0; ++i) {
        LpvCascadeParams cascade = params.cascades[i];
        vec3 u = (position + normal * (params.sampleOffsetCells * cascade.cellSize) - cascade.origin) / cascade.cellSize;
        // Trilinear filtering is exact between the outermost cell centres, [0.5, n - 0.5].
        vec3 inside = min(u - 0.5, n - 0.5 - u);
        float margin = min(inside.x, min(inside.y, inside.z));
        // An outermost cascade that holds the whole scene serves every point in its box, the
        // outer half cell included (the lookup clamps to the edge cells there).
        bool keep = i == params.cascadeCount - 1 && params.fadeOutermost == 0u;
        if (margin < (keep ? -0.5 : 0.0)) continue;
        float weight = keep || params.blendBand <= 0.0 ? 1.0 : clamp(margin / params.blendBand, 0.0, 1.0);
        irradiance += remaining * weight * cascadeIrradiance(i, u, normal, cone, cascade.cellSize);
        remaining *= 1.0 - weight;
    }
    irradiance = max(irradiance, vec3(0.0)) * params.intensity;
    imageStore(indirectLight, pixel, vec4(irradiance / SH_PI, 0.0));
}
