#version 460
#extension GL_GOOGLE_include_directive : require
// Turns the frame's surfaces into the LPV's injection records (Dachsbacher and Stamminger 2005; Kaplanyan and Dachsbacher 2010):
//   LPV_EXTRACT_RSM:     one invocation per texel of one RSM layer: a VPL (position, normal,
//                        reflected flux) and an RSM surfel (position, area, albedo). Empty texels
//                        give a zero-flux VPL and a zero-area surfel, which injection skips.
//   LPV_EXTRACT_GBUFFER: one invocation per stride x stride block of camera pixels: a G-buffer
//                        surfel at the block's centre pixel, standing for the whole block.
// Records are written at fixed indices (texel order), so the VPL set is a pure function of the
// RSM: the stability tests compare it bit for bit.
#include "gpu_types.h"
#include "lpv_types.h"
#include "include/screen_position.glsl"

layout(local_size_x = 8, local_size_y = 8) in;

layout(set = 0, binding = 0) uniform sampler2DArray rsmPositionArea;
layout(set = 0, binding = 1) uniform sampler2DArray rsmNormal;
layout(set = 0, binding = 2) uniform sampler2DArray rsmFlux;
layout(set = 0, binding = 3) uniform sampler2DArray rsmAlbedo;
layout(set = 0, binding = 4) uniform sampler2D gbufferDepth;
layout(set = 0, binding = 5) uniform sampler2D gbufferNormalSpecPower;
layout(set = 0, binding = 6) uniform sampler2D gbufferAlbedo;
layout(set = 0, binding = 7, std430) readonly buffer Views { ViewUniforms views[]; };
layout(set = 0, binding = 8, std430) writeonly buffer Vpls { LpvVpl vpls[]; };
layout(set = 0, binding = 9, std430) writeonly buffer Surfels { LpvSurfel surfels[]; };

layout(push_constant) uniform Push { LpvExtractParams params; };

const float MIN_SURFEL_COSINE = 0.2;  // as in rsm.frag

void extractRsmTexel(ivec2 texel, uint index) {
    ivec3 at = ivec3(texel, int(params.layer));
    vec4 positionArea = texelFetch(rsmPositionArea, at, 0);
    bool covered = positionArea.w > 0.0;
    vec3 position = covered ? positionArea.xyz : vec3(0.0);
    vec3 normal = covered ? texelFetch(rsmNormal, at, 0).xyz : vec3(0.0);
    vec3 flux = covered ? texelFetch(rsmFlux, at, 0).rgb : vec3(0.0);
    vec3 albedo = covered ? texelFetch(rsmAlbedo, at, 0).rgb : vec3(0.0);
    vpls[index] = LpvVpl(position, 0.0, normal, 0.0, flux, 0.0);
    surfels[index] = LpvSurfel(position, covered ? positionArea.w : 0.0, normal, LPV_SURFEL_FROM_RSM, albedo, 0.0);
}

void extractGbufferBlock(ivec2 block, uint index) {
    ivec2 size = textureSize(gbufferDepth, 0);
    ivec2 pixel = min(block * int(params.stride) + int(params.stride) / 2, size - 1);
    float depth = texelFetch(gbufferDepth, pixel, 0).r;
    ViewUniforms view = views[0];
    // Background, or a point or line (albedo alpha 0): no surface for the geometry volume.
    if (depth >= 1.0 || texelFetch(gbufferAlbedo, pixel, 0).a < 0.5) {
        surfels[index] = LpvSurfel(vec3(0.0), 0.0, vec3(0.0), LPV_SURFEL_FROM_GBUFFER, vec3(0.0), 0.0);
        return;
    }
    vec3 position = worldPositionAt(view.worldFromClip, vec2(pixel) + 0.5, view.viewport.xy, depth);
    vec3 normal = normalize(texelFetch(gbufferNormalSpecPower, pixel, 0).xyz);
    vec3 toEye = view.cameraPosition.xyz - position;
    float distanceToEye = length(toEye);
    // A pixel at distance d spans d * 2 tan(yfov/2) / height on a surface facing the camera.
    float side = distanceToEye * params.texelMeasure * float(params.stride);
    float facing = max(abs(dot(normal, toEye / max(distanceToEye, 1e-6))), MIN_SURFEL_COSINE);
    vec3 albedo = texelFetch(gbufferAlbedo, pixel, 0).rgb;
    surfels[index] = LpvSurfel(position, side * side / facing, normal, LPV_SURFEL_FROM_GBUFFER, albedo, 0.0);
}

void main() {
    ivec2 id = ivec2(gl_GlobalInvocationID.xy);
    if (id.x >= int(params.width) || id.y >= int(params.height)) return;
    uint index = params.firstRecord + uint(id.y) * params.width + uint(id.x);
    if (params.mode == LPV_EXTRACT_RSM) {
        extractRsmTexel(id, index);
    } else {
        extractGbufferBlock(id, index);
    }
}
