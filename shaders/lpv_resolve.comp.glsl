#version 460
#extension GL_GOOGLE_include_directive : require
// LPV resolve (Kaplanyan and Dachsbacher 2010; docs/LPV.md): per pixel, the irradiance of the cascaded LPV at the
// surface point (include/lpv_lookup.glsl: trilinear, moved along the normal, blended across
// cascades),
//   E(n) = (1 / s^2) integral I(w) max(0, -n.w),
// clamped at 0 (2-band ringing behind strong lobes), divided by pi and written to the indirect
// light buffer, which the compose pass multiplies by the albedo (Lambertian radiance
// albedo / pi * E). With lpvParams.bentCone the irradiance is looked up through the SSDO bent cone
// instead of the normal's hemisphere (shConeIrradianceFromIntensity2 with a unit cell, the
// radiance being already divided by s^2; docs/SSDO.md); the lookup point still moves
// along the normal. With lpvParams.factor > 1 it runs on the G-buffer ssdo_downsample.comp made
// (each texel the pixel of its block that the downsample chose, include/ssdo_filter.glsl), and
// ssdo_upsample.comp brings the result to full resolution.
#include "gpu_types.h"
#include "lpv_types.h"
#include "sh.h"

layout(local_size_x = 8, local_size_y = 8) in;

layout(set = 0, binding = 0) uniform sampler2D gbufferDepth;
layout(set = 0, binding = 1) uniform sampler2D gbufferNormalSpecPower;
// Uniform blocks, not storage buffers: lavapipe loads a uniform once for all SIMD lanes, where a
// storage-buffer load loops over the lanes (docs/BENCHMARKS.md).
layout(set = 0, binding = 2, std140) uniform CameraView { ViewUniforms camera; };
layout(set = 0, binding = 3, std140) uniform Resolve { LpvResolveParams lpvParams; };
// Per cascade its lookup grid (LpvVolume::lookupGrid): half-precision SH as RGBA32UI texels.
layout(set = 0, binding = 4) uniform usamplerBuffer lpvLookupGrid[LPV_MAX_CASCADES];
layout(set = 0, binding = 5, rgba16f) uniform writeonly image2D indirectLight;
// Bent normal xyz, cos(aperture) w (read only when lpvParams.bentCone is 1).
layout(set = 0, binding = 6) uniform sampler2D bentConeTexture;

#include "include/lpv_lookup.glsl"
#include "include/screen_position.glsl"
#include "include/ssdo_filter.glsl"

void main() {
    ivec2 pixel = ivec2(gl_GlobalInvocationID.xy);
    if (pixel.x >= int(lpvParams.width) || pixel.y >= int(lpvParams.height)) return;
    float depth = texelFetch(gbufferDepth, pixel, 0).r;
    if (depth >= 1.0) {
        imageStore(indirectLight, pixel, vec4(0.0));
        return;
    }
    ViewUniforms view = camera;
    vec4 normalTexel = texelFetch(gbufferNormalSpecPower, pixel, 0);
    // Full resolution: the texel's centre; downsampled: the chosen pixel's (its offset in w).
    vec2 centre = ssdoPixelCentre(pixel, lpvParams.factor, normalTexel.w);
    vec3 position = worldPositionAt(view.worldFromClip, centre, view.viewport.xy, depth);
    vec3 normal = normalize(normalTexel.xyz);
    vec4 cone = lpvParams.bentCone != 0u ? texelFetch(bentConeTexture, pixel, 0) : vec4(normal, 0.0);

    vec4 radiance[3];
    lpvRadianceAt(position, normal, radiance);
    vec3 irradiance;
    for (int c = 0; c < 3; ++c)
        irradiance[c] = lpvParams.bentCone != 0u ? shConeIrradianceFromIntensity2(radiance[c], cone.xyz, cone.w, 1.0)
                                                 : shIrradianceFromIntensity2(radiance[c], normal, 1.0);
    irradiance = max(irradiance, vec3(0.0));
    imageStore(indirectLight, pixel, vec4(irradiance / SH_PI, 0.0));
}
