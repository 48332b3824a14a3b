#version 460
#extension GL_GOOGLE_include_directive : require
// Tone mapping and display encode into the 8-bit output image, or a debug view of a buffer.
#include "gpu_types.h"
#include "color.h"

layout(local_size_x = 8, local_size_y = 8) in;

layout(set = 0, binding = 0) uniform sampler2D hdrRadiance;
layout(set = 0, binding = 1) uniform sampler2D sceneDepth;
layout(set = 0, binding = 2) uniform sampler2D gbufferNormal;
layout(set = 0, binding = 3) uniform sampler2D gbufferAlbedo;
layout(set = 0, binding = 4) uniform sampler2D diffuseLight;
layout(set = 0, binding = 5) uniform sampler2D specularLight;
// A uniform block: lavapipe loads it once for all SIMD lanes (docs/BENCHMARKS.md).
layout(set = 0, binding = 6, std140) uniform Stats { LuminanceStats stats; };
layout(set = 0, binding = 7, rgba8) uniform writeonly image2D displayImage;
layout(set = 0, binding = 8) uniform sampler2D indirectLight;

layout(set = 0, binding = 9) uniform sampler2D bloom;  // the bloom chain's first level (bilinear)
layout(set = 0, binding = 10) uniform samplerBuffer filmCurve;  // Duiker's table over the log axis

layout(push_constant) uniform Push { TonemapParams params; };

// The operator is compiled in (one pipeline per operator, made when first used): with the id
// only known at run time, lavapipe ran every operator's code for each pixel and the pass took
// 1.8x as long. params.op is the same id, for the CPU side.
layout(constant_id = 0) const uint TONEMAP_OPERATOR = TONEMAP_FILMIC_HEJL;

// The film curve at a log-axis position, interpolated as lpv::sampleFilmCurve does on the CPU.
float filmCurveAt(float position) {
    uint count = uint(textureSize(filmCurve));
    uint below = filmCurveEntryBelow(position, count);
    return filmCurveInterpolate(texelFetch(filmCurve, int(below)).r, texelFetch(filmCurve, int(below + 1u)).r,
                                filmCurveWeightAbove(position, count));
}

void main() {
    ivec2 p = ivec2(gl_GlobalInvocationID.xy);
    if (p.x >= int(params.width) || p.y >= int(params.height)) return;
    vec3 display;
    uint view = params.debugView;
    if (view == DEBUG_VIEW_ALBEDO) {
        display = srgbEncode(texelFetch(gbufferAlbedo, p, 0).rgb);
    } else if (view == DEBUG_VIEW_NORMAL) {
        display = texelFetch(gbufferNormal, p, 0).xyz * 0.5 + 0.5;
    } else if (view == DEBUG_VIEW_DEPTH) {
        float d = texelFetch(sceneDepth, p, 0).r;
        float n = params.nearPlane, f = params.farPlane;
        float linear = n * f / (f - d * (f - n));  // view distance along the axis
        display = vec3(d >= 1.0 ? 1.0 : log(linear / n) / log(f / n));
    } else {
        vec3 hdr = view == DEBUG_VIEW_DIFFUSE_LIGHT    ? texelFetch(diffuseLight, p, 0).rgb
                   : view == DEBUG_VIEW_SPECULAR_LIGHT ? texelFetch(specularLight, p, 0).rgb
                   : view == DEBUG_VIEW_INDIRECT_LIGHT ? texelFetch(indirectLight, p, 0).rgb
                                                       : texelFetch(hdrRadiance, p, 0).rgb;
        if (view == DEBUG_VIEW_FINAL && params.bloomLevels > 0u) {
            vec2 uv = (vec2(p) + 0.5) / vec2(params.width, params.height);
            hdr += params.bloomIntensity / float(params.bloomLevels) * textureLod(bloom, uv, 0.0).rgb;
        }
        if (TONEMAP_OPERATOR == TONEMAP_DUIKER) {
            vec3 scaled = max(hdr, vec3(0.0)) * stats.exposureScale;
            display = vec3(filmCurveAt(duikerLogCode(scaled.r)), filmCurveAt(duikerLogCode(scaled.g)),
                           filmCurveAt(duikerLogCode(scaled.b)));
        } else {
            ToneCurve curve = toneCurveFromParams(params, stats);
            curve.op = TONEMAP_OPERATOR;
            display = tonemapWithCurve(hdr, stats.exposureScale, curve);
        }
    }
    imageStore(displayImage, p, vec4(clamp(display, 0.0, 1.0), 1.0));
}
