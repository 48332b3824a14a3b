// Helpers of the depth- and normal-aware SSDO filters (ssdo_blur.comp, ssdo_upsample.comp): the
// weight of a neighbour by its distance from the centre's
// tangent plane and by its normal (docs/SSDO.md). Weights are exactly zero across a crease or a
// depth edge, so light does not bleed between surfaces.
#ifndef SSDO_FILTER_GLSL
#define SSDO_FILTER_GLSL

#include "gpu_types.h"
#include "screen_position.glsl"

// Centre, in full-resolution pixels, of the pixel a G-buffer texel stands for. At full resolution
// (factor 1) the texel itself; on the downsampled G-buffer the pixel of its factor x factor block
// that ssdo_downsample.comp chose (the farthest one), whose index i + factor * j the downsample
// stores in normal.w: positions are then reconstructed exactly on the surface, not at the block
// centre with another pixel's depth (which would leave them off slanted surfaces and self-occlude).
vec2 ssdoPixelCentre(ivec2 texel, uint factor, float encodedOffset) {
    if (factor <= 1u) return vec2(texel) + 0.5;
    int offset = int(encodedOffset + 0.5);
    int f = int(factor);
    return vec2(texel * f + ivec2(offset % f, offset / f)) + 0.5;
}

// max(0, 1 - |n.(p' - p)| / sigma) * max(0, n.n')^(2^k); zero for background neighbours. The
// power by repeated squaring: pow() is an exp2/log2 pair, costly on a CPU rasteriser.
float geometryWeight(SsdoFilterParams f, vec3 position, vec3 normal, vec3 otherPosition, vec3 otherNormal,
                     float otherDepth) {
    if (otherDepth >= 1.0) return 0.0;
    float plane = max(0.0, 1.0 - abs(dot(otherPosition - position, normal)) / f.planeSigma);
    float facing = max(0.0, dot(normal, otherNormal));
    for (uint i = 0u; i < f.normalSquarings; ++i) facing *= facing;
    return plane * facing;
}

// Up to four images filtered with one set of weights: the sources and destinations are arrays
// indexed by constants only (no dynamic-indexing feature needed); imageCount says how many are
// real (the unused slots are bound to the first image and neither read nor written).
#define SSDO_FOR_EACH_IMAGE(count, STATEMENT) \
    { const int k = 0; STATEMENT; } \
    if (count > 1u) { const int k = 1; STATEMENT; } \
    if (count > 2u) { const int k = 2; STATEMENT; } \
    if (count > 3u) { const int k = 3; STATEMENT; }

#endif
