// Fast approximate anti-aliasing on the display image, shared by C++ (the CPU reference,
// lpv::fxaaImage) and GLSL (shaders/fxaa.comp.glsl). After Lottes 2009, "FXAA" (NVIDIA white
// paper), in its quality form, written out with whole-texel fetches only so that both sides do
// the same arithmetic (a hardware bilinear sample's weights differ between devices):
//   1. luma contrast of the pixel and its four neighbours; below the threshold the pixel stays;
//   2. the edge's orientation from second differences over the 3x3 block, and its side: the
//      neighbour across the edge with the larger luma step;
//   3. a walk along the edge line (the mean of the two rows it separates) both ways, up to
//      FXAA_SEARCH_STEPS pixels, until the luma leaves the edge's by a quarter of its step;
//   4. the pixel blends towards its neighbour across the edge by 1/2 - (distance to the nearer
//      end) / (edge length) when that end bends away from this pixel's side, or by the sub-pixel
//      amount (how far the pixel's luma is from its 3x3 neighbourhood's), whichever is larger.
// Luma is that of the display-encoded colour (Rec. 601 weights), as the paper's.
//
// Includers define how a texel is read: GLSL, a function `vec3 fxaaFetch(ivec2 p)` before the
// #include (it clamps to the image); C++ passes an FxaaSource.
#ifndef LPV_FXAA_H
#define LPV_FXAA_H

#include "gpu_types.h"

#define FXAA_SEARCH_STEPS 12

#ifdef __cplusplus
#include <algorithm>
namespace gpu {
using ivec2 = glm::ivec2;
// An RGBA float image, row 0 first, read with clamp-to-edge.
struct FxaaSource {
    const float* rgba;
    int width;
    int height;
};
inline vec3 fxaaFetch(const FxaaSource& source, ivec2 p) {
    const int x = std::clamp(p.x, 0, source.width - 1), y = std::clamp(p.y, 0, source.height - 1);
    const float* texel = source.rgba + (size_t(y) * size_t(source.width) + size_t(x)) * 4;
    return vec3(texel[0], texel[1], texel[2]);
}
#define FXAA_SOURCE_PARAM const FxaaSource &source,
#define FXAA_SOURCE source,
#define FXAA_FETCH(p) fxaaFetch(source, p)
#else
#define FXAA_SOURCE_PARAM
#define FXAA_SOURCE
#define FXAA_FETCH(p) fxaaFetch(p)
#endif

LPV_INLINE float fxaaLuma(vec3 display) {
    return dot(display, vec3(0.299f, 0.587f, 0.114f));
}

LPV_INLINE float fxaaLumaAt(FXAA_SOURCE_PARAM ivec2 p) {
    return fxaaLuma(FXAA_FETCH(p));
}

// The luma of the edge line at `t` pixels along it: the mean of the pixel and its neighbour
// across.
LPV_INLINE float fxaaEdgeLuma(FXAA_SOURCE_PARAM ivec2 p, ivec2 along, ivec2 across, int t) {
    ivec2 q = p + along * t;
    return 0.5f * (fxaaLumaAt(FXAA_SOURCE q) + fxaaLumaAt(FXAA_SOURCE q + across));
}

// The pixel's anti-aliased colour. edgeThreshold: the smallest contrast, relative to the
// brightest luma around, that counts as an edge (0.166 in the paper's defaults);
// edgeThresholdMin: absolute floor for dark regions (0.0833); subpixel: how much sub-pixel
// aliasing is removed (0.75).
LPV_INLINE vec3 fxaaPixel(FXAA_SOURCE_PARAM ivec2 p, float edgeThreshold, float edgeThresholdMin, float subpixel) {
    vec3 centre = FXAA_FETCH(p);
    float m = fxaaLuma(centre);
    float n = fxaaLumaAt(FXAA_SOURCE p + ivec2(0, -1));
    float s = fxaaLumaAt(FXAA_SOURCE p + ivec2(0, 1));
    float e = fxaaLumaAt(FXAA_SOURCE p + ivec2(1, 0));
    float w = fxaaLumaAt(FXAA_SOURCE p + ivec2(-1, 0));
    float highest = max(max(max(n, s), max(e, w)), m);
    float lowest = min(min(min(n, s), min(e, w)), m);
    float range = highest - lowest;
    if (range < max(edgeThresholdMin, highest * edgeThreshold)) {
        return centre;
    }
    float nw = fxaaLumaAt(FXAA_SOURCE p + ivec2(-1, -1));
    float ne = fxaaLumaAt(FXAA_SOURCE p + ivec2(1, -1));
    float sw = fxaaLumaAt(FXAA_SOURCE p + ivec2(-1, 1));
    float se = fxaaLumaAt(FXAA_SOURCE p + ivec2(1, 1));

    // Sub-pixel amount: smoothstep of the pixel's distance from its neighbourhood's mean, squared.
    float neighbourhood = (2.0f * (n + s + e + w) + nw + ne + sw + se) / 12.0f;
    float contrast = clamp(abs(neighbourhood - m) / range, 0.0f, 1.0f);
    float eased = (3.0f - 2.0f * contrast) * contrast * contrast;
    float subpixelBlend = eased * eased * subpixel;

    // A horizontal edge (running along x) changes luma down the columns.
    float changeDown = abs(nw - 2.0f * w + sw) + 2.0f * abs(n - 2.0f * m + s) + abs(ne - 2.0f * e + se);
    float changeAcross = abs(nw - 2.0f * n + ne) + 2.0f * abs(w - 2.0f * m + e) + abs(sw - 2.0f * s + se);
    bool horizontal = changeDown >= changeAcross;
    ivec2 along = horizontal ? ivec2(1, 0) : ivec2(0, 1);
    float before = horizontal ? n : w;  // the neighbour at -across
    float after = horizontal ? s : e;   // at +across
    bool towardsBefore = abs(before - m) >= abs(after - m);
    ivec2 across = horizontal ? ivec2(0, towardsBefore ? -1 : 1) : ivec2(towardsBefore ? -1 : 1, 0);
    float lumaStep = towardsBefore ? abs(before - m) : abs(after - m);
    float edgeLuma = 0.5f * (m + (towardsBefore ? before : after));
    float tolerance = 0.25f * lumaStep;

    // Walk both ways; an end not found within the steps lies at FXAA_SEARCH_STEPS.
    int distanceBack = FXAA_SEARCH_STEPS;
    int distanceForward = FXAA_SEARCH_STEPS;
    float endBack = 0.0f;
    float endForward = 0.0f;
    for (int t = 1; t <= FXAA_SEARCH_STEPS; ++t) {
        float delta = fxaaEdgeLuma(FXAA_SOURCE p, along, across, -t) - edgeLuma;
        endBack = delta;
        if (abs(delta) >= tolerance) {
            distanceBack = t;
            break;
        }
    }
    for (int t = 1; t <= FXAA_SEARCH_STEPS; ++t) {
        float delta = fxaaEdgeLuma(FXAA_SOURCE p, along, across, t) - edgeLuma;
        endForward = delta;
        if (abs(delta) >= tolerance) {
            distanceForward = t;
            break;
        }
    }
    bool backIsNearer = distanceBack < distanceForward;
    float nearest = float(backIsNearer ? distanceBack : distanceForward);
    float endDelta = backIsNearer ? endBack : endForward;
    float edgeLength = float(distanceBack + distanceForward);
    // Only the end that bends away from this pixel's side of the edge pulls it across.
    bool bendsAway = (m - edgeLuma < 0.0f) != (endDelta < 0.0f);
    float edgeBlend = bendsAway ? 0.5f - nearest / edgeLength : 0.0f;

    float blend = max(edgeBlend, subpixelBlend);
    vec3 other = FXAA_FETCH(p + across);
    return centre + (other - centre) * blend;
}

#ifdef __cplusplus
}  // namespace gpu
#undef FXAA_SOURCE_PARAM
#undef FXAA_SOURCE
#undef FXAA_FETCH
#endif

#endif
