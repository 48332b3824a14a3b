// Blocking potential of the LPV geometry volume, shared verbatim by the GPU passes and the CPU
// reference (src/lpv/lpv_reference.cpp), written in the common subset of C++ (glm) and GLSL 4.60.
// Derivation in docs/LPV_CALIBRATION.md ("Oriented blocking").
//
// A surfel of area a in a cell of face area s^2 blocks the fraction B(w) = min(1, k |n.w|),
// k = a / s^2, of the light crossing the cell in direction w (Kaplanyan and Dachsbacher 2010). B is
// even in w, so its spherical-harmonic expansion has no odd bands: up to band 2 it is
//   B(w) ~ c0 + c2 P2(n.w),  P2(t) = (3 t^2 - 1) / 2,
// with the Legendre coefficients c_l = (2l + 1) / 2 * integral_{-1}^{1} min(1, k |t|) P_l(t) dt:
//   k <= 1:  c0 = k / 2,            c2 = 5 k / 8
//   k >  1:  c0 = 1 - 1 / (2 k),    c2 = 5 / (4 k) - 5 / (8 k^3).
// On unit vectors 1 = w.w, so bands 0 and 2 together are a quadratic form B(w) = w^T Q w with
//   Q = (c0 - c2 / 2) I + (3 c2 / 2) n n^T
// (for k <= 1: k (3/16 I + 15/16 n n^T): 1.125 k across the surfel, 0.1875 k along it). Sums of
// surfels add their Q (lpvClampBlocking bounds the sum). Q is stored as its diagonal (xx, yy, zz) and off-diagonal (xy, yz, xz).
//
// ISOTROPIC blocking (lpv.oriented_blocking = false) keeps band 0 only, Q = c0 I: a surfel blocks
// the same fraction in every direction, light grazing along a wall as much as light crossing it.
// ORIENTED blocking keeps band 2 as well: a wall blocks the light that crosses it and lets the
// light along it pass.
#ifndef LPV_BLOCKING_H
#define LPV_BLOCKING_H

#include "gpu_types.h"

#ifdef __cplusplus
namespace gpu {
#endif

// The geometry volume's cell value, also its std430 layout on the GPU (two vec4, w unused).
struct LpvBlocking {
    vec4 diagonal;     // Qxx, Qyy, Qzz, 0
    vec4 offDiagonal;  // Qxy, Qyz, Qxz, 0
};

LPV_INLINE LpvBlocking lpvBlockingZero() {
    LpvBlocking b;
    b.diagonal = vec4(0.0f);
    b.offDiagonal = vec4(0.0f);
    return b;
}

LPV_INLINE LpvBlocking lpvBlockingAdd(LpvBlocking a, LpvBlocking b) {
    LpvBlocking r;
    r.diagonal = a.diagonal + b.diagonal;
    r.offDiagonal = a.offDiagonal + b.offDiagonal;
    return r;
}

LPV_INLINE LpvBlocking lpvBlockingScale(LpvBlocking a, float s) {
    LpvBlocking r;
    r.diagonal = a.diagonal * s;
    r.offDiagonal = a.offDiagonal * s;
    return r;
}

// B(w) = w^T Q w for a unit w.
LPV_INLINE float lpvBlockingAt(LpvBlocking b, vec3 w) {
    vec3 d = vec3(b.diagonal.x, b.diagonal.y, b.diagonal.z);
    return d.x * w.x * w.x + d.y * w.y * w.y + d.z * w.z * w.z +
           2.0f * (b.offDiagonal.x * w.x * w.y + b.offDiagonal.y * w.y * w.z + b.offDiagonal.z * w.x * w.z);
}

// The sphere average of B: trace(Q) / 3 (band 0).
LPV_INLINE float lpvBlockingMean(LpvBlocking b) {
    return (b.diagonal.x + b.diagonal.y + b.diagonal.z) / 3.0f;
}

// Q of one surfel with k = area / cell area and unit normal n.
LPV_INLINE LpvBlocking lpvSurfelBlocking(float k, vec3 n, bool oriented) {
    float c0 = k <= 1.0f ? 0.5f * k : 1.0f - 0.5f / k;
    float c2 = k <= 1.0f ? 0.625f * k : 1.25f / k - 0.625f / (k * k * k);
    LpvBlocking b;
    if (!oriented) {
        b.diagonal = vec4(c0, c0, c0, 0.0f);
        b.offDiagonal = vec4(0.0f);
        return b;
    }
    float isotropic = c0 - 0.5f * c2;
    float along = 1.5f * c2;
    b.diagonal = vec4(isotropic + along * n.x * n.x, isotropic + along * n.y * n.y, isotropic + along * n.z * n.z, 0.0f);
    b.offDiagonal = vec4(along * n.x * n.y, along * n.y * n.z, along * n.x * n.z, 0.0f);
    return b;
}

// Scales Q so that the cell's mean blocking (band 0) is at most 1, as a cell of isotropic
// blockers saturates at 1. B may still exceed 1 in some directions (a thick wall blocks more than
// all the light crossing it); whoever evaluates B clamps it to [0, 1] there, which keeps such a
// wall opaque to every direction that crosses it. Sums of surfels are positive semi-definite, so
// B >= 0 holds already.
LPV_INLINE LpvBlocking lpvClampBlocking(LpvBlocking b) {
    float mean = lpvBlockingMean(b);
    if (!(mean > 0.0f)) {
        return lpvBlockingZero();
    }
    return mean > 1.0f ? lpvBlockingScale(b, 1.0f / mean) : b;
}

#ifdef __cplusplus
}  // namespace gpu
#endif

#endif
