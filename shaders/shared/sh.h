// Real orthonormal spherical harmonics, shared verbatim by C++ (glm) and GLSL 4.60.
//
// Basis order and signs (the only convention used anywhere in the project):
//   index 0: Y00  = 0.282095
//   index 1: Y1-1 = 0.488603 y     index 2: Y10 = 0.488603 z     index 3: Y11 = 0.488603 x
//   index 4: Y2-2 = 1.092548 xy    index 5: Y2-1 = 1.092548 yz   index 6: Y20 = 0.315392 (3z^2 - 1)
//   index 7: Y21  = 1.092548 xz    index 8: Y22  = 0.546274 (x^2 - y^2)
// 2-band functions are a vec4 (indices 0..3 in x, y, z, w); 3-band functions are the struct SH9
// (one colour) or SH9Color (RGB). SH9Color is a value type, not a buffer layout: a vec3 array has a
// 16-byte stride in std140/std430, so upload SH9Color as vec4s.
//
// Written in the common subset: no references, no out/inout parameters, no double literals in
// vector arithmetic (glm would reject mixed float/double), every function returns by value.
// In GLSL include it with GL_GOOGLE_include_directive.
#ifndef LPV_SH_H
#define LPV_SH_H

#include "gpu_types.h"

#ifdef __cplusplus
namespace gpu {
#endif

struct SH9 {
    float c[9];
};

struct SH9Color {
    vec3 c[9];
};

const float SH_PI = 3.14159265358979f;

// Basis normalisation constants (full precision; papers usually round them to 6 digits).
const float SH_Y00 = 0.282094791774f;    // 1 / (2 sqrt(pi))
const float SH_Y1 = 0.488602511903f;     // sqrt(3 / (4 pi))
const float SH_Y2_CROSS = 1.09254843059f; // sqrt(15 / (4 pi)), for xy, yz, xz
const float SH_Y20 = 0.315391565253f;    // sqrt(5 / (16 pi))
const float SH_Y22 = 0.546274215296f;    // sqrt(15 / (16 pi))

// Zonal coefficients of the clamped cosine max(0, cos theta) about +axis.
const float SH_COSINE_Z0 = 0.886226925453f;  // sqrt(pi) / 2
const float SH_COSINE_Z1 = 1.02332670795f;   // sqrt(pi / 3)
const float SH_COSINE_Z2 = 0.495415912201f;  // sqrt(5 pi) / 8

// Zonal rotation factors sqrt(4 pi / (2l + 1)).
const float SH_ROTATE_L0 = 3.54490770181f;
const float SH_ROTATE_L1 = 2.04665341589f;
const float SH_ROTATE_L2 = 1.58533091904f;

// Ramamoorthi-Hanrahan irradiance factors A_l.
const float SH_IRRADIANCE_A0 = 3.14159265359f;  // pi
const float SH_IRRADIANCE_A1 = 2.09439510239f;  // 2 pi / 3
const float SH_IRRADIANCE_A2 = 0.785398163397f; // pi / 4

// Their closed-form constants, derived from A_l and the basis constants rather than copied
// (the paper's rounded values are 0.429043, 0.511664, 0.743125, 0.886227, 0.247708):
// c1 = A2 Y22, c2 = A1 Y1 / 2, c3 = 3 A2 Y20, c4 = A0 Y00, c5 = A2 Y20.
const float SH_RH_C1 = 0.429042765405f;
const float SH_RH_C2 = 0.511663353973f;
const float SH_RH_C3 = 0.743123868301f;
const float SH_RH_C4 = 0.886226925453f;
const float SH_RH_C5 = 0.247707956100f;

// ---- basis evaluation (w must be unit length)

LPV_INLINE vec4 shBasis2(vec3 w) {
    return vec4(SH_Y00, SH_Y1 * w.y, SH_Y1 * w.z, SH_Y1 * w.x);
}

LPV_INLINE SH9 shBasis3(vec3 w) {
    SH9 r;
    r.c[0] = SH_Y00;
    r.c[1] = SH_Y1 * w.y;
    r.c[2] = SH_Y1 * w.z;
    r.c[3] = SH_Y1 * w.x;
    r.c[4] = SH_Y2_CROSS * w.x * w.y;
    r.c[5] = SH_Y2_CROSS * w.y * w.z;
    r.c[6] = SH_Y20 * (3.0f * w.z * w.z - 1.0f);
    r.c[7] = SH_Y2_CROSS * w.x * w.z;
    r.c[8] = SH_Y22 * (w.x * w.x - w.y * w.y);
    return r;
}

LPV_INLINE float shEvaluate2(vec4 coefficients, vec3 w) {
    return dot(coefficients, shBasis2(w));
}

LPV_INLINE float shEvaluate3(SH9 coefficients, vec3 w) {
    SH9 y = shBasis3(w);
    float sum = 0.0f;
    for (int i = 0; i < 9; ++i) {
        sum += coefficients.c[i] * y.c[i];
    }
    return sum;
}

LPV_INLINE vec3 shEvaluate3(SH9Color coefficients, vec3 w) {
    SH9 y = shBasis3(w);
    vec3 sum = vec3(0.0f);
    for (int i = 0; i < 9; ++i) {
        sum += coefficients.c[i] * y.c[i];
    }
    return sum;
}

// ---- zonal lobes rotated to a direction: c_lm = sqrt(4 pi / (2l + 1)) z_l Y_lm(n)

LPV_INLINE vec4 shRotateZonal2(vec3 zonal, vec3 n) {
    vec4 y = shBasis2(n);
    return vec4(SH_ROTATE_L0 * zonal.x * y.x, SH_ROTATE_L1 * zonal.y * y.y,
                SH_ROTATE_L1 * zonal.y * y.z, SH_ROTATE_L1 * zonal.y * y.w);
}

LPV_INLINE SH9 shRotateZonal3(vec3 zonal, vec3 n) {
    SH9 y = shBasis3(n);
    SH9 r;
    r.c[0] = SH_ROTATE_L0 * zonal.x * y.c[0];
    for (int i = 1; i < 4; ++i) {
        r.c[i] = SH_ROTATE_L1 * zonal.y * y.c[i];
    }
    for (int i = 4; i < 9; ++i) {
        r.c[i] = SH_ROTATE_L2 * zonal.z * y.c[i];
    }
    return r;
}

// Clamped cosine max(0, n.w) facing n.
LPV_INLINE vec4 shClampedCosine2(vec3 n) {
    return shRotateZonal2(vec3(SH_COSINE_Z0, SH_COSINE_Z1, SH_COSINE_Z2), n);
}

LPV_INLINE SH9 shClampedCosine3(vec3 n) {
    return shRotateZonal3(vec3(SH_COSINE_Z0, SH_COSINE_Z1, SH_COSINE_Z2), n);
}

// Cone-limited clamped cosine: max(0, cos theta) inside the cone cos theta >= cosAperture, zero
// outside. Returns (z0, z1, z2); at cosAperture = 0 these are the plain clamped-cosine values.
// Apertures wider than 90 degrees give the plain clamped cosine too (the clamp cuts first), hence
// the max: the closed form itself would integrate the negative cosine beyond 90 degrees.
LPV_INLINE vec3 shConeCosineZonal(float cosAperture) {
    float c = max(cosAperture, 0.0f);
    float c2 = c * c;
    return vec3(SH_COSINE_Z0 * (1.0f - c2), SH_COSINE_Z1 * (1.0f - c2 * c),
                SH_COSINE_Z2 * (1.0f + 2.0f * c2 - 3.0f * c2 * c2));
}

LPV_INLINE vec4 shConeCosine2(vec3 n, float cosAperture) {
    return shRotateZonal2(shConeCosineZonal(cosAperture), n);
}

LPV_INLINE SH9 shConeCosine3(vec3 n, float cosAperture) {
    return shRotateZonal3(shConeCosineZonal(cosAperture), n);
}

// ---- irradiance

// Irradiance E(n) = integral of L(w) max(0, n.w) for 2-band radiance L(w), w pointing from the
// surface towards where the light comes from. Equals sum_l A_l L_lm Y_lm(n) for l <= 1, and is
// exact for a 2-band L (orthonormality: the cosine's higher bands meet zero coefficients).
LPV_INLINE float shIrradiance2(vec4 radiance, vec3 n) {
    return dot(radiance, shClampedCosine2(n));
}

// LPV irradiance from radiant intensity I(w), w the direction the light travels (Kaplanyan and Dachsbacher 2010; docs/LPV.md):
// E(n) = (1 / s^2) integral I(w) max(0, -n.w). Light reaching a surface with normal n travels
// towards -n, hence the clamped cosine faces -n.
LPV_INLINE float shIrradianceFromIntensity2(vec4 intensity, vec3 n, float cellSize) {
    return dot(intensity, shClampedCosine2(-n)) / (cellSize * cellSize);
}

// 9-coefficient irradiance, A_l form: E(n) = sum_l A_l sum_m L_lm Y_lm(n).
LPV_INLINE float shIrradiance3(SH9 radiance, vec3 n) {
    SH9 y = shBasis3(n);
    float e = SH_IRRADIANCE_A0 * radiance.c[0] * y.c[0];
    for (int i = 1; i < 4; ++i) {
        e += SH_IRRADIANCE_A1 * radiance.c[i] * y.c[i];
    }
    for (int i = 4; i < 9; ++i) {
        e += SH_IRRADIANCE_A2 * radiance.c[i] * y.c[i];
    }
    return e;
}

LPV_INLINE vec3 shIrradiance3(SH9Color radiance, vec3 n) {
    SH9 y = shBasis3(n);
    vec3 e = SH_IRRADIANCE_A0 * radiance.c[0] * y.c[0];
    for (int i = 1; i < 4; ++i) {
        e += SH_IRRADIANCE_A1 * radiance.c[i] * y.c[i];
    }
    for (int i = 4; i < 9; ++i) {
        e += SH_IRRADIANCE_A2 * radiance.c[i] * y.c[i];
    }
    return e;
}

// 9-coefficient irradiance, Ramamoorthi-Hanrahan closed form (their equation 13). The same value
// as shIrradiance3 up to rounding; kept because shaders commonly use this form.
LPV_INLINE float shIrradiance3ClosedForm(SH9 L, vec3 n) {
    float x = n.x;
    float y = n.y;
    float z = n.z;
    return SH_RH_C1 * L.c[8] * (x * x - y * y) + SH_RH_C3 * L.c[6] * z * z + SH_RH_C4 * L.c[0] -
           SH_RH_C5 * L.c[6] + 2.0f * SH_RH_C1 * (L.c[4] * x * y + L.c[7] * x * z + L.c[5] * y * z) +
           2.0f * SH_RH_C2 * (L.c[3] * x + L.c[1] * y + L.c[2] * z);
}

LPV_INLINE vec3 shIrradiance3ClosedForm(SH9Color L, vec3 n) {
    float x = n.x;
    float y = n.y;
    float z = n.z;
    return SH_RH_C1 * (x * x - y * y) * L.c[8] + SH_RH_C3 * z * z * L.c[6] + SH_RH_C4 * L.c[0] -
           SH_RH_C5 * L.c[6] + 2.0f * SH_RH_C1 * (x * y * L.c[4] + x * z * L.c[7] + y * z * L.c[5]) +
           2.0f * SH_RH_C2 * (x * L.c[3] + y * L.c[1] + z * L.c[2]);
}

// ---- irradiance through a cone (bent cones; Klehm et al. 2011; docs/SSDO.md)
// E = integral over the cone cos(angle to axis) >= cosAperture of L(w) (axis . w): the plain
// irradiance at cosAperture <= 0, less as the cone narrows. Looking the light up through the bent
// cone (axis = bent normal, cosAperture = 1 - visibility) replaces the plain normal's lookup.

LPV_INLINE vec3 shConeIrradiance3(SH9Color radiance, vec3 axis, float cosAperture) {
    SH9 lobe = shConeCosine3(axis, cosAperture);
    vec3 e = vec3(0.0f);
    for (int i = 0; i < 9; ++i) {
        e += radiance.c[i] * lobe.c[i];
    }
    return e;
}

// 2-band radiance (one colour channel), exact for a 2-band L.
LPV_INLINE float shConeIrradiance2(vec4 radiance, vec3 axis, float cosAperture) {
    return dot(radiance, shConeCosine2(axis, cosAperture));
}

// LPV cell: 2-band radiant intensity I(w), w the direction the light travels (as
// shIrradianceFromIntensity2): E = (1 / s^2) integral over the cone about the axis of
// I(-w') (axis . w'), so the cone lobe faces -axis.
LPV_INLINE float shConeIrradianceFromIntensity2(vec4 intensity, vec3 axis, float cosAperture, float cellSize) {
    return dot(intensity, shConeCosine2(-axis, cosAperture)) / (cellSize * cellSize);
}

#ifdef __cplusplus
}  // namespace gpu
#endif

#endif
