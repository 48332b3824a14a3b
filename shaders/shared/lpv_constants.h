// Light propagation constants shared verbatim by the GPU propagation shader and the CPU
// reference (src/lpv/lpv_reference.cpp), written in the common subset of C++ (glm) and GLSL 4.60.
//
// Geometry of one gather (unit cells): a receiving cell at p takes light from its neighbour at
// p - LPV_DIRECTIONS[d], so LPV_DIRECTIONS[d] is the direction the light travels. Seen from the
// neighbour's centre, the receiving cell shows 5 faces that do not touch the neighbour:
//   face 0, the far face: centre at distance 1.5 along the direction, solid angle 0.4006696846 sr;
//   faces 1..4, the side faces: centre at 1 along the direction plus 0.5 along a perpendicular
//   axis, solid angle 0.4234313544 sr each. Far + 4 sides = 2 pi / 3 (the near face's solid angle
//   from the neighbour's centre; every ray through it leaves through one of the other 5 faces).
// For each direction d and face f (table index d * 5 + f):
//   LPV_FACE_EVAL_DIRECTIONS: unit direction from the neighbour's centre to the face centre, where
//                             the neighbour's intensity is evaluated;
//   LPV_FACE_NORMALS:         outward normal of that face of the receiving cell, the axis of the
//                             clamped-cosine lobe the received flux is re-emitted with.
// Side faces are listed in the order of LPV_DIRECTIONS, skipping the two along the direction.
#ifndef LPV_CONSTANTS_H
#define LPV_CONSTANTS_H

#include "gpu_types.h"
#include "sh.h"

#ifdef __cplusplus
namespace gpu {
#endif

const float LPV_FAR_FACE_SOLID_ANGLE = 0.4006696846f;   // 4 asin(1/10)
const float LPV_SIDE_FACE_SOLID_ANGLE = 0.4234313544f;  // (2 pi / 3 - far) / 4

const int LPV_DIRECTION_COUNT = 6;
const int LPV_FACES_PER_DIRECTION = 5;

const ivec3 LPV_DIRECTIONS[6] = {
    ivec3(1, 0, 0), ivec3(-1, 0, 0), ivec3(0, 1, 0), ivec3(0, -1, 0), ivec3(0, 0, 1), ivec3(0, 0, -1),
};

// normalize(direction + 0.5 * sideAxis) = A * direction + L * sideAxis.
const float LPV_SIDE_AXIAL = 0.894427191f;   // 1 / sqrt(1.25)
const float LPV_SIDE_LATERAL = 0.4472135955f; // 0.5 / sqrt(1.25)

const vec3 LPV_FACE_EVAL_DIRECTIONS[30] = {
    // +X: far, then sides +Y, -Y, +Z, -Z
    vec3(1.0f, 0.0f, 0.0f),
    vec3(LPV_SIDE_AXIAL, LPV_SIDE_LATERAL, 0.0f), vec3(LPV_SIDE_AXIAL, -LPV_SIDE_LATERAL, 0.0f),
    vec3(LPV_SIDE_AXIAL, 0.0f, LPV_SIDE_LATERAL), vec3(LPV_SIDE_AXIAL, 0.0f, -LPV_SIDE_LATERAL),
    // -X
    vec3(-1.0f, 0.0f, 0.0f),
    vec3(-LPV_SIDE_AXIAL, LPV_SIDE_LATERAL, 0.0f), vec3(-LPV_SIDE_AXIAL, -LPV_SIDE_LATERAL, 0.0f),
    vec3(-LPV_SIDE_AXIAL, 0.0f, LPV_SIDE_LATERAL), vec3(-LPV_SIDE_AXIAL, 0.0f, -LPV_SIDE_LATERAL),
    // +Y: far, then sides +X, -X, +Z, -Z
    vec3(0.0f, 1.0f, 0.0f),
    vec3(LPV_SIDE_LATERAL, LPV_SIDE_AXIAL, 0.0f), vec3(-LPV_SIDE_LATERAL, LPV_SIDE_AXIAL, 0.0f),
    vec3(0.0f, LPV_SIDE_AXIAL, LPV_SIDE_LATERAL), vec3(0.0f, LPV_SIDE_AXIAL, -LPV_SIDE_LATERAL),
    // -Y
    vec3(0.0f, -1.0f, 0.0f),
    vec3(LPV_SIDE_LATERAL, -LPV_SIDE_AXIAL, 0.0f), vec3(-LPV_SIDE_LATERAL, -LPV_SIDE_AXIAL, 0.0f),
    vec3(0.0f, -LPV_SIDE_AXIAL, LPV_SIDE_LATERAL), vec3(0.0f, -LPV_SIDE_AXIAL, -LPV_SIDE_LATERAL),
    // +Z: far, then sides +X, -X, +Y, -Y
    vec3(0.0f, 0.0f, 1.0f),
    vec3(LPV_SIDE_LATERAL, 0.0f, LPV_SIDE_AXIAL), vec3(-LPV_SIDE_LATERAL, 0.0f, LPV_SIDE_AXIAL),
    vec3(0.0f, LPV_SIDE_LATERAL, LPV_SIDE_AXIAL), vec3(0.0f, -LPV_SIDE_LATERAL, LPV_SIDE_AXIAL),
    // -Z
    vec3(0.0f, 0.0f, -1.0f),
    vec3(LPV_SIDE_LATERAL, 0.0f, -LPV_SIDE_AXIAL), vec3(-LPV_SIDE_LATERAL, 0.0f, -LPV_SIDE_AXIAL),
    vec3(0.0f, LPV_SIDE_LATERAL, -LPV_SIDE_AXIAL), vec3(0.0f, -LPV_SIDE_LATERAL, -LPV_SIDE_AXIAL),
};

const vec3 LPV_FACE_NORMALS[30] = {
    // +X
    vec3(1.0f, 0.0f, 0.0f),
    vec3(0.0f, 1.0f, 0.0f), vec3(0.0f, -1.0f, 0.0f), vec3(0.0f, 0.0f, 1.0f), vec3(0.0f, 0.0f, -1.0f),
    // -X
    vec3(-1.0f, 0.0f, 0.0f),
    vec3(0.0f, 1.0f, 0.0f), vec3(0.0f, -1.0f, 0.0f), vec3(0.0f, 0.0f, 1.0f), vec3(0.0f, 0.0f, -1.0f),
    // +Y
    vec3(0.0f, 1.0f, 0.0f),
    vec3(1.0f, 0.0f, 0.0f), vec3(-1.0f, 0.0f, 0.0f), vec3(0.0f, 0.0f, 1.0f), vec3(0.0f, 0.0f, -1.0f),
    // -Y
    vec3(0.0f, -1.0f, 0.0f),
    vec3(1.0f, 0.0f, 0.0f), vec3(-1.0f, 0.0f, 0.0f), vec3(0.0f, 0.0f, 1.0f), vec3(0.0f, 0.0f, -1.0f),
    // +Z
    vec3(0.0f, 0.0f, 1.0f),
    vec3(1.0f, 0.0f, 0.0f), vec3(-1.0f, 0.0f, 0.0f), vec3(0.0f, 1.0f, 0.0f), vec3(0.0f, -1.0f, 0.0f),
    // -Z
    vec3(0.0f, 0.0f, -1.0f),
    vec3(1.0f, 0.0f, 0.0f), vec3(-1.0f, 0.0f, 0.0f), vec3(0.0f, 1.0f, 0.0f), vec3(0.0f, -1.0f, 0.0f),
};

LPV_INLINE float lpvFaceSolidAngle(int face) {
    return face == 0 ? LPV_FAR_FACE_SOLID_ANGLE : LPV_SIDE_FACE_SOLID_ANGLE;
}

// Propagation kernels (lpv.propagation, docs/LPV_CALIBRATION.md): how the flux Phi_f that crosses a
// face of the receiving cell is re-emitted from the receiving cell's centre.
//   CLASSIC (Kaplanyan 2009): Phi_f / pi * clampedCos(n_f) about the face normal n_f, as if the
//     face were a diffuse emitter. Uniform-field gains: band 0 exactly 1, band 1 0.36864318 per
//     step, so direction decays like a random walk: a lit plane lights itself (the field above it
//     turns isotropic and half of it comes back down) and light reaches only ~sqrt(steps) cells.
//   DIRECTIONAL: Phi_f * Y(w_f), the 2-band projection of a ray that keeps the direction w_f it
//     crossed the face with. Uniform-field gains: 1 for band 0 and band 1 (sum over the 30 faces of
//     omega_f (e.w_f)^2 is 4 pi / 3 exactly), so a uniform 2-band field is a fixed point, as it is
//     of free-space transport; the step stays flux-conserving and stable (spectral radius 1).
const int LPV_PROPAGATION_CLASSIC = 0;
const int LPV_PROPAGATION_DIRECTIONAL = 1;

// Re-emission coefficients in the form both kernels share, returned as a vec4 r: a face flux Phi adds
//   band 0:                 r.x * Phi
//   band 1, along the axis: r.y * Phi (far face), r.z * Phi (side face)
//   band 1, along the side: r.w * Phi (side face).
// Classic: the coefficients of clampedCos(n) / pi (sh.h's rotation of the zonal cosine).
// Directional: Y(w_f), with w_f = A e_axis + L e_side for a side face.
LPV_INLINE vec4 lpvReemitCoefficients(int kernel) {
    if (kernel == LPV_PROPAGATION_DIRECTIONAL) {
        return vec4(SH_Y00, SH_Y1, SH_Y1 * LPV_SIDE_AXIAL, SH_Y1 * LPV_SIDE_LATERAL);
    }
    float band0 = SH_ROTATE_L0 * SH_COSINE_Z0 * SH_Y00 / SH_PI;
    float band1 = SH_ROTATE_L1 * SH_COSINE_Z1 * SH_Y1 / SH_PI;
    return vec4(band0, band1, 0.0f, band1);
}

// Self-exclusion (lpv.self_exclusion, docs/LPV_CALIBRATION.md): the VPLs are injected into
// LPV_NORMAL_BINS light volumes by their normal's dominant axis and sign, in the order of
// LPV_DIRECTIONS, and a receiver reads the sum of all bins minus its own normal's bin. Two
// surfaces with the same normal cannot light each other (light leaving one has d.n > 0, light
// reaching the other's front has d.n < 0), so this removes exactly the light a surface sends out
// from what it receives, which a 2-band volume cannot tell apart from light arriving at it.
// Ties go to the lower axis, so the CPU and the GPU agree on every normal.
#define LPV_NORMAL_BINS 6

LPV_INLINE int lpvNormalBin(vec3 n) {
    vec3 a = abs(n);
    int axis = (a.x >= a.y && a.x >= a.z) ? 0 : (a.y >= a.z ? 1 : 2);
    return 2 * axis + (n[axis] < 0.0f ? 1 : 0);
}

// The lobe a face flux of 1 is re-emitted with (table index face = d * 5 + f).
LPV_INLINE vec4 lpvReemitLobe(int kernel, int face) {
    if (kernel == LPV_PROPAGATION_DIRECTIONAL) {
        return shBasis2(LPV_FACE_EVAL_DIRECTIONS[face]);
    }
    return shClampedCosine2(LPV_FACE_NORMALS[face]) / SH_PI;
}

#ifdef __cplusplus
}  // namespace gpu
#endif

#endif
