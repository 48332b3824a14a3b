#version 460
#extension GL_GOOGLE_include_directive : require
// Brute-force VPL gather (Dachsbacher and Stamminger 2005, "Reflective shadow maps"; docs/VPL_GATHER.md):
// per pixel, the irradiance from every VPL of every RSM, with no visibility term,
//   E(x) = sum_j Phi_j max(0, n_j . d) max(0, -n_x . d) / (pi r^2 + A_j),   d = (x - y_j) / r,
// where A_j is the VPL's surfel area. pi r^2 + A_j instead of pi r^2 makes each VPL the disk of
// area A_j it stands for (on its axis the form factor of a disk is A / (pi r^2 + A)), so a pixel
// next to a VPL gets a bounded value instead of a 1 / r^2 spike. Written as E / pi to the indirect
// light buffer (the compose pass multiplies by the albedo), like the LPV resolve.
//
// The VPLs are split over dispatches of at most VPL_GATHER_VPLS_PER_DISPATCH (lavapipe's loop
// limit), each adding to the image.
//
// It is the exact one-bounce transport of the LPV's own VPLs: what it gets wrong is what the RSMs
// leave out (surfaces no light sees, light that a surface the RSM does see would block); what the
// LPV gets wrong on top of it is injection, propagation and lookup.
#include "gpu_types.h"
#include "lpv_types.h"
#include "include/screen_position.glsl"

layout(local_size_x = 8, local_size_y = 8) in;

layout(set = 0, binding = 0) uniform sampler2D gbufferDepth;
layout(set = 0, binding = 1) uniform sampler2D gbufferNormalSpecPower;
// The camera as a uniform block, the VPLs and surfels as texels (LpvVpl, LpvSurfel: three vec4
// each): lavapipe loads storage buffers lane by lane (docs/BENCHMARKS.md).
layout(set = 0, binding = 2, std140) uniform CameraView { ViewUniforms camera; };
layout(set = 0, binding = 3) uniform samplerBuffer vpls;     // position, normal, flux
layout(set = 0, binding = 4) uniform samplerBuffer surfels;  // position + area, ...
layout(set = 0, binding = 5, rgba16f) uniform image2D indirectLight;

layout(push_constant) uniform Push { VplGatherParams params; };

const float PI = 3.14159265358979;

void main() {
    ivec2 pixel = ivec2(gl_GlobalInvocationID.xy);
    bool inside = pixel.x < int(params.width) && pixel.y < int(params.height);
    vec3 position = vec3(0.0), normal = vec3(0.0);
    bool surface = false;
    if (inside) {
        float depth = texelFetch(gbufferDepth, pixel, 0).r;
        surface = depth < 1.0;
        ViewUniforms view = camera;
        position = worldPositionAt(view.worldFromClip, vec2(pixel) + 0.5, view.viewport.xy, depth);
        normal = normalize(texelFetch(gbufferNormalSpecPower, pixel, 0).xyz);
    }

    vec3 irradiance = vec3(0.0);
    if (surface) {
        for (uint j = params.firstVpl; j < params.firstVpl + params.vplCount; ++j) {
            vec4 positionArea = vec4(texelFetch(vpls, int(3 * j)).xyz, texelFetch(surfels, int(3 * j)).w);
            if (positionArea.w <= 0.0) continue;  // an empty RSM texel
            vec3 toReceiver = position - positionArea.xyz;
            float distanceSquared = dot(toReceiver, toReceiver);
            // |d| cos at both ends, over |d|^2 (pi |d|^2 + A): the cosines without normalising d.
            float emit = max(dot(texelFetch(vpls, int(3 * j + 1)).xyz, toReceiver), 0.0);
            float receive = max(-dot(normal, toReceiver), 0.0);
            float weight = emit * receive / (max(distanceSquared, 1e-12) * (PI * distanceSquared + positionArea.w));
            irradiance += texelFetch(vpls, int(3 * j + 2)).xyz * weight;
        }
    }
    if (!inside) return;
    // Later dispatches (VPL_GATHER_VPLS_PER_DISPATCH) add to the first one's sum: one RGBA16F
    // rounding, about 5e-4 relative, per dispatch.
    vec3 sum = surface ? irradiance / PI : vec3(0.0);
    if (params.accumulate != 0u) sum += imageLoad(indirectLight, pixel).rgb;
    imageStore(indirectLight, pixel, vec4(sum, 0.0));
}
