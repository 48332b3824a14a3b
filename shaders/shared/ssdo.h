// Screen-space directional occlusion: the sample sequence and the constants that the CPU
// reference (src/ssdo/ssdo_reference) and the compute shader (shaders/ssdo.comp.glsl) share, so
// that both use the same numbers. Written in the common subset of C++ (glm) and GLSL 4.60, like
// sh.h. docs/SSDO.md gives the formulas.
//
// Samples come in azimuthal pairs: sample k < M = ceil(N / 2) and sample k + M share j = k and
// cos(theta) and lie half a turn apart, so that an unoccluded hemisphere's directions sum to a
// multiple of the normal exactly (for even N): a flat plane's bent normal is the normal.
// For pair index j of M, interleave pattern p (0..15, p = (x & 3) + 4 (y & 3) of the pixel):
//   u1 = fract((j + 0.5) / M + p a1)        stratified in cos(theta)
//   u2 = fract(radicalInverse2(j) + p a2)    van der Corput in azimuth (+ 1/2 for the partner)
//   u3 = fract(k / phi + p a3)               golden-ratio sequence in distance (per sample)
// (a1, a2, a3) = (1/g, 1/g^2, 1/g^3), g = 1.2207440846 the root of x^4 = x + 1 (Roberts' R3
// sequence): a Cranley-Patterson shift per pattern, so that each pattern is a stratified set on
// its own and the 16 patterns of a 4x4 block fill the gaps between each other's samples.
//   direction (tangent frame, +z = normal) = (sin t cos f, sin t sin f, cos t), cos t = u1,
//   f = 2 pi u2: uniform in solid angle over the hemisphere (pdf 1 / (2 pi)), which the
//   2 pi / N weights and the cone aperture cos(alpha) = 1 - V assume;
//   distance = r_max mix(SSDO_MIN_DISTANCE, 1, u3).
#ifndef LPV_SSDO_H
#define LPV_SSDO_H

#include "gpu_types.h"

#ifdef __cplusplus
namespace gpu {
using glm::cos;
using glm::fract;
using glm::mix;
using glm::normalize;
using glm::sin;
using glm::sqrt;
#endif

#define SSDO_PATTERN_COUNT 16u
#define SSDO_MAX_SAMPLES 64u

// Modes (SsdoUniforms.mode).
#define SSDO_MODE_AO 0u    // ambient occlusion: direct term = V * E_ambient(n); no bounce
#define SSDO_MODE_SSDO 1u  // directional occlusion: unblocked samples gather the ambient, blocked ones bounce
#define SSDO_MODE_HBAO 2u  // horizon-based AO: V from the horizons along screen directions, then as ao

// Flags (SsdoUniforms.flags).
#define SSDO_FLAG_LPV_GATHER 2u  // unblocked samples also gather the LPV's radiance from their direction
#define SSDO_FLAG_BENT_CONE 1u  // direct term = ambient irradiance through the bent cone (replaces the above)

const float SSDO_PI = 3.14159265358979f;
const float SSDO_R3_A1 = 0.819172513396f;  // 1 / phi3
const float SSDO_R3_A2 = 0.671043606703f;  // 1 / phi3^2
const float SSDO_R3_A3 = 0.549700477901f;  // 1 / phi3^3
const float SSDO_GOLDEN = 0.618033988750f;      // 1 / phi

// Shortest sample distance, as a fraction of r_max (samples at the centre test nothing).
const float SSDO_MIN_DISTANCE = 0.1f;
// A sample is blocked when it lies behind the plane of the surface it projects onto by more than
// SSDO_PLANE_BIAS r_max (float noise in reconstructed positions) and less than SSDO_RANGE r_max
// (a surface that far in front is not a nearby occluder: no dark halos around silhouettes).
const float SSDO_PLANE_BIAS = 0.005f;
const float SSDO_RANGE = 2.0f;
// The bounce's distance d is clamped to at least r_max / sqrt(2): then A_s / d^2 <= 2 pi / N, a
// blocker never sends more than a surface filling that sample's whole solid angle would.
const float SSDO_BOUNCE_MIN_DISTANCE = 0.707106781187f;

LPV_INLINE uint ssdoPattern(int x, int y) {
    return uint(x & 3) + 4u * uint(y & 3);
}

// Base-2 radical inverse (bit reversal) in [0, 1), written without GLSL's bitfieldReverse.
LPV_INLINE float ssdoRadicalInverse2(uint bits) {
    bits = (bits << 16u) | (bits >> 16u);
    bits = ((bits & 0x55555555u) << 1u) | ((bits & 0xAAAAAAAAu) >> 1u);
    bits = ((bits & 0x33333333u) << 2u) | ((bits & 0xCCCCCCCCu) >> 2u);
    bits = ((bits & 0x0F0F0F0Fu) << 4u) | ((bits & 0xF0F0F0F0u) >> 4u);
    bits = ((bits & 0x00FF00FFu) << 8u) | ((bits & 0xFF00FF00u) >> 8u);
    return float(bits >> 8u) * 5.9604644775390625e-8f;  // 24 bits: exact in float
}

// Sample k of `count` for `pattern`: xyz the unit direction in the tangent frame (z = normal),
// w the distance as a fraction of r_max.
LPV_INLINE vec4 ssdoSample(uint pattern, uint k, uint count) {
    uint pairs = (count + 1u) / 2u;
    uint j = k < pairs ? k : k - pairs;
    float turn = k < pairs ? 0.0f : 0.5f;
    float p = float(pattern);
    float u1 = fract((float(j) + 0.5f) / float(pairs) + p * SSDO_R3_A1);
    float u2 = fract(ssdoRadicalInverse2(j) + p * SSDO_R3_A2) + turn;
    float u3 = fract(float(k) * SSDO_GOLDEN + p * SSDO_R3_A3);
    float cosTheta = u1;
    float sinTheta = sqrt(max(0.0f, 1.0f - cosTheta * cosTheta));
    float phi = 2.0f * SSDO_PI * u2;
    return vec4(sinTheta * cos(phi), sinTheta * sin(phi), cosTheta, mix(SSDO_MIN_DISTANCE, 1.0f, u3));
}

// ---- HBAO (Bavoil and Sainz 2008, "Image-Space Horizon-Based Ambient Occlusion") -------------
// Per pixel, D screen-space directions; along each, S pixels out to the projected radius. The
// horizon is tracked as sin(elevation above the surface's tangent plane), h_0 = the angle bias;
// each sample Q that rises above it adds W(|Q - P|) (sin h_new - sin h_old), W(r) = 1 - r^2/R^2,
// and becomes the horizon. V = 1 - (sum over directions) / D: with W = 1 this is the fraction
// of the hemisphere's solid angle above the horizon, the quantity SSAO estimates too.
#define HBAO_MAX_DIRECTIONS 16u
#define HBAO_MAX_STEPS 32u

// Direction d of `count` in screen space (pixels, +y down), rotated per interleave pattern.
LPV_INLINE vec2 hbaoDirection(uint pattern, uint d, uint count) {
    float angle = 2.0f * SSDO_PI * (float(d) + fract(float(pattern) * SSDO_R3_A1)) / float(count);
    return vec2(cos(angle), sin(angle));
}

// Distance in pixels of step s (1..steps) along a direction: from one pixel out, evenly to the
// projected radius, shifted per pattern.
LPV_INLINE float hbaoStepDistance(uint pattern, uint s, uint steps, float radiusPixels) {
    float stride = max(radiusPixels - 1.0f, 0.0f) / float(steps);
    return 1.0f + (float(s) - 1.0f + fract(float(pattern) * SSDO_R3_A2)) * stride;
}

LPV_INLINE float hbaoFalloff(float distanceSquared, float radius) {
    return max(0.0f, 1.0f - distanceSquared / (radius * radius));
}

// Tangent frame direction to world, about the unit normal n (Duff et al. 2017, branchless
// orthonormal basis: continuous everywhere but across n.z = 0's sign change).
LPV_INLINE vec3 ssdoTangentToWorld(vec3 local, vec3 n) {
    float s = n.z >= 0.0f ? 1.0f : -1.0f;
    float a = -1.0f / (s + n.z);
    float b = n.x * n.y * a;
    vec3 t = vec3(1.0f + s * n.x * n.x * a, s * b, -s * n.x);
    vec3 bt = vec3(b, s + n.y * n.y * a, -n.y);
    return local.x * t + local.y * bt + local.z * n;
}

#ifdef __cplusplus
}  // namespace gpu
#endif

#endif
