#version 460
#extension GL_GOOGLE_include_directive : require
// Screen-space ambient / directional occlusion (or HBAO's horizons), bent normal and bent cone, one invocation per
// pixel of the (possibly downsampled) G-buffer. The same estimate as the CPU reference
// src/ssdo/ssdo_reference.cpp (its header states the formulas; docs/SSDO.md derives them), with
// the samples of shaders/shared/ssdo.h (tabulated in the uniforms). Outputs (all RGBA16F, written for every pixel):
//   gi:       rgb = direct + bounceStrength * bounce (E / pi, added to the diffuse light buffer),
//             a = visibility V
//   direct:   rgb = the gathered term E_d / pi (SH ambient; with SSDO_FLAG_LPV_GATHER also the
//             LPV's radiance from each unblocked direction), a = V
//   bounce:   rgb = the one-bounce term E_b / pi (before bounceStrength), a = 1
//   bentCone: xyz = bent normal (world, unit), w = cos(aperture) = 1 - V
// Background pixels (depth 1) get zero light, V = 1, bent normal 0, cos(aperture) 0.
#include "gpu_types.h"
#include "sh.h"
#include "ssdo.h"
#include "include/ssdo_filter.glsl"
#include "lpv_types.h"

layout(local_size_x = 8, local_size_y = 8) in;

layout(set = 0, binding = 0, std140) uniform Params { SsdoUniforms params; };
layout(set = 0, binding = 1) uniform sampler2D depthTexture;   // z/w in [0, 1]
layout(set = 0, binding = 2) uniform sampler2D normalTexture;  // world normal xyz
layout(set = 0, binding = 3) uniform sampler2D lightTexture;   // direct diffuse light E / pi
layout(set = 0, binding = 4) uniform sampler2D albedoTexture;  // linear diffuse albedo
layout(set = 0, binding = 5, rgba16f) uniform writeonly image2D giImage;
layout(set = 0, binding = 6, rgba16f) uniform writeonly image2D directImage;
layout(set = 0, binding = 7, rgba16f) uniform writeonly image2D bounceImage;
layout(set = 0, binding = 8, rgba16f) uniform writeonly image2D bentConeImage;
// The LPV (read with SSDO_FLAG_LPV_GATHER; otherwise bound to placeholders).
layout(set = 0, binding = 9, std140) uniform LpvResolve { LpvResolveParams lpvParams; };
layout(set = 0, binding = 10) uniform usamplerBuffer lpvLookupGrid[LPV_MAX_CASCADES];
#include "include/lpv_lookup.glsl"

// World position of G-buffer texel `pixel` (at the SSDO resolution) with the given depth and
// normal.w (the downsample's pixel choice; ignored at full resolution).
vec3 worldPosition(ivec2 pixel, vec2 fullSize, float depth, float encodedOffset) {
    vec2 centre = ssdoPixelCentre(pixel, params.factor, encodedOffset);
    return worldPositionAt(params.view.worldFromClip, centre, fullSize, depth);
}

SH9Color ambientSh() {
    SH9Color sh;
    for (int i = 0; i < 9; ++i) sh.c[i] = params.ambientSh[i].rgb * params.ambientIntensity;
    return sh;
}

// HBAO's visibility (shaders/shared/ssdo.h; the CPU reference's hbaoVisibility), marching in
// this pass's pixel grid (of `size`; positions through worldPosition at any factor).
float hbaoVisibility(ivec2 pixel, ivec2 size, vec2 fullSize, vec3 position, vec3 normal, uint pattern) {
    vec2 sizeF = vec2(size);
    vec3 cameraUp = vec3(params.view.viewFromWorld[0][1], params.view.viewFromWorld[1][1], params.view.viewFromWorld[2][1]);
    float radius = params.radius;
    vec4 clipCentre = params.view.clipFromWorld * vec4(position, 1.0);
    vec4 clipUp = params.view.clipFromWorld * vec4(position + radius * cameraUp, 1.0);
    vec2 pixelCentre = (clipCentre.xy / clipCentre.w * 0.5 + 0.5) * sizeF;
    float radiusPixels = length((clipUp.xy / clipUp.w * 0.5 + 0.5) * sizeF - pixelCentre);
    uint directions = clamp(params.hbaoDirections, 2u, HBAO_MAX_DIRECTIONS);
    uint steps = clamp(params.hbaoSteps, 2u, HBAO_MAX_STEPS);
    vec2 centre = vec2(pixel) + 0.5;
    float occlusion = 0.0;
    for (uint d = 0u; d < directions; ++d) {
        vec2 direction = hbaoDirection(pattern, d, directions);
        float horizon = params.hbaoSinBias;
        for (uint s = 1u; s <= steps; ++s) {
            vec2 at = centre + direction * hbaoStepDistance(pattern, s, steps, radiusPixels);
            ivec2 q = ivec2(floor(at));
            if (any(lessThan(q, ivec2(0))) || any(greaterThanEqual(q, size))) break;
            float sampleDepth = texelFetch(depthTexture, q, 0).r;
            if (sampleDepth >= 1.0) continue;
            vec3 toSample = worldPosition(q, fullSize, sampleDepth, texelFetch(normalTexture, q, 0).w) - position;
            float distanceSquared = dot(toSample, toSample);
            if (distanceSquared >= radius * radius || distanceSquared <= 0.0) continue;
            float sinElevation = dot(toSample, normal) / sqrt(distanceSquared);
            if (sinElevation > horizon) {
                occlusion += hbaoFalloff(distanceSquared, radius) * (sinElevation - horizon);
                horizon = sinElevation;
            }
        }
    }
    return clamp(1.0 - occlusion / float(directions), 0.0, 1.0);
}

void main() {
    ivec2 size = textureSize(depthTexture, 0);
    ivec2 pixel = ivec2(gl_GlobalInvocationID.xy);
    if (pixel.x >= size.x || pixel.y >= size.y) return;

    float depth = texelFetch(depthTexture, pixel, 0).r;
    if (depth >= 1.0) {
        imageStore(giImage, pixel, vec4(0.0, 0.0, 0.0, 1.0));
        imageStore(directImage, pixel, vec4(0.0, 0.0, 0.0, 1.0));
        imageStore(bounceImage, pixel, vec4(0.0, 0.0, 0.0, 1.0));
        imageStore(bentConeImage, pixel, vec4(0.0));
        return;
    }

    vec2 sizeF = vec2(size);
    vec2 fullSize = params.factor > 1u ? params.view.viewport.xy : sizeF;
    uint count = clamp(params.sampleCount, 1u, SSDO_MAX_SAMPLES);
    float radius = params.radius;
    vec4 normalTexel = texelFetch(normalTexture, pixel, 0);
    vec3 position = worldPosition(pixel, fullSize, depth, normalTexel.w);
    vec3 normal = normalize(normalTexel.xyz);
    float sampleArea = SSDO_PI * radius * radius / float(count);
    float minDistance = SSDO_BOUNCE_MIN_DISTANCE * radius;
    uint pattern = ssdoPattern(pixel.x, pixel.y);
    bool ssdo = params.mode == SSDO_MODE_SSDO;
    SH9Color sh = ambientSh();
    if (params.mode == SSDO_MODE_HBAO) {  // visibility from horizons; the rest as in ao mode
        float v = hbaoVisibility(pixel, size, fullSize, position, normal, pattern);
        vec3 directTerm = v * max(shIrradiance3(sh, normal), vec3(0.0)) / SSDO_PI;
        imageStore(giImage, pixel, vec4(directTerm, v));
        imageStore(directImage, pixel, vec4(directTerm, v));
        imageStore(bounceImage, pixel, vec4(0.0, 0.0, 0.0, 1.0));
        imageStore(bentConeImage, pixel, vec4(normal, 1.0 - v));
        return;
    }
    // The LPV's radiance at this point, once; each unblocked sample evaluates it towards itself.
    bool gatherLpv = ssdo && (params.flags & SSDO_FLAG_LPV_GATHER) != 0u;
    vec4 lpvRadiance[3] = vec4[3](vec4(0.0), vec4(0.0), vec4(0.0));
    if (gatherLpv) lpvRadianceAt(position, normal, lpvRadiance);

    uint unblocked = 0u;
    vec3 bentSum = vec3(0.0);
    vec3 direct = vec3(0.0);
    vec3 bounce = vec3(0.0);
    for (uint k = 0u; k < count; ++k) {
        vec4 s = params.samples[pattern * SSDO_MAX_SAMPLES + k];  // = ssdoSample(pattern, k, count)
        vec3 w = ssdoTangentToWorld(s.xyz, normal);
        vec3 samplePoint = position + (radius * s.w) * w;

        bool blocked = false;
        vec3 blockerPosition = vec3(0.0);
        vec3 blockerNormal = vec3(0.0);
        ivec2 q = ivec2(0);
        vec4 clip = params.view.clipFromWorld * vec4(samplePoint, 1.0);
        if (clip.w > 1e-6) {
            vec2 uv = clip.xy / clip.w * 0.5 + 0.5;
            q = ivec2(floor(uv * sizeF));
            if (all(greaterThanEqual(q, ivec2(0))) && all(lessThan(q, size))) {
                float blockerDepth = texelFetch(depthTexture, q, 0).r;
                if (blockerDepth < 1.0) {
                    vec4 blockerNormalTexel = texelFetch(normalTexture, q, 0);
                    blockerPosition = worldPosition(q, fullSize, blockerDepth, blockerNormalTexel.w);
                    blockerNormal = normalize(blockerNormalTexel.xyz);
                    float height = dot(samplePoint - blockerPosition, blockerNormal);
                    blocked = height < -SSDO_PLANE_BIAS * radius && height > -SSDO_RANGE * radius;
                }
            }
        }

        if (!blocked) {
            ++unblocked;
            bentSum += w;
            if (ssdo) direct += max(shEvaluate3(sh, w), vec3(0.0)) * s.z;  // s.z = n.w
            // Light arriving from w travels towards -w.
            if (gatherLpv) {
                for (int c = 0; c < 3; ++c) direct[c] += max(shEvaluate2(lpvRadiance[c], -w), 0.0) * s.z;
            }
        } else if (ssdo) {
            vec3 toBlocker = blockerPosition - position;
            float distanceToBlocker = length(toBlocker);
            vec3 dir = distanceToBlocker > 0.0 ? toBlocker / distanceToBlocker : normal;
            float cosReceiver = max(0.0, dot(normal, dir));
            float cosSender = max(0.0, -dot(blockerNormal, dir));
            float d = max(distanceToBlocker, minDistance);
            vec3 radiance = texelFetch(lightTexture, q, 0).rgb * texelFetch(albedoTexture, q, 0).rgb;
            bounce += radiance * (sampleArea * cosSender * cosReceiver / (SSDO_PI * d * d));
        }
    }

    float visibility = float(unblocked) / float(count);
    float cosAperture = 1.0 - visibility;
    vec3 bentNormal = unblocked > 0u && dot(bentSum, bentSum) > 0.0 ? normalize(bentSum) : normal;
    vec3 directTerm;
    if ((params.flags & SSDO_FLAG_BENT_CONE) != 0u) {
        directTerm = max(shConeIrradiance3(sh, bentNormal, cosAperture), vec3(0.0)) / SSDO_PI;
    } else if (ssdo) {
        directTerm = direct * (2.0 / float(count));
    } else {
        directTerm = visibility * max(shIrradiance3(sh, normal), vec3(0.0)) / SSDO_PI;
    }
    vec3 gi = directTerm + params.bounceStrength * bounce;
    imageStore(giImage, pixel, vec4(gi, visibility));
    imageStore(directImage, pixel, vec4(directTerm, visibility));
    imageStore(bounceImage, pixel, vec4(bounce, 1.0));
    imageStore(bentConeImage, pixel, vec4(bentNormal, cosAperture));
}
