// Colour pipeline formulas shared by C++ and GLSL: sRGB transfer, luminance, exposure and the
// tone-mapping operators. Written in the common subset of both languages so that the CPU tests
// exercise exactly the code the GPU runs:
//   - every function is prefixed with LPV_INLINE (C++: inline; GLSL: nothing),
//   - float literals carry the 'f' suffix (C++ needs it to avoid double promotion in glm
//     templates, GLSL 4.60 accepts it),
//   - no swizzle assignment, no inout/out parameters, no implicit int -> float conversions,
//     no overloads, no identifiers that GLSL reserves (sample, filter, input, output, ...).
// GLSL users: #extension GL_GOOGLE_include_directive and #include "color.h".
//
// Conventions (docs: the pipeline is exposure -> operator -> display encode):
//   - tonemap() receives linear HDR radiance and an exposure scale, multiplies first, then
//     applies the operator, then sRGB-encodes unless the operator has its own display curve
//     (filmic Hejl-Burgess-Dawson does: tonemapIncludesDisplayEncode()).
//   - Luminance-based operators (Reinhard, Reinhard extended, exponential) map the scaled
//     luminance Y_s to Y_d and recombine colour as C_out = Y_d * (C / Y_s)^s.
//   - Per-channel operators (linear, Hejl, Uncharted 2) ignore the saturation parameter.
//   - Uncharted 2 uses Hable's published exposure bias of 2 (so middle grey lands near the other
//     operators' grey); the white point is in the biased units, as in his shader: an exposure-
//     scaled channel value of whitePoint / 2 maps to exactly 1.
//   - The exponential operator is 1 - exp(-Y_s). With exposure scale 1 / Y_avg this is the
//     textbook 1 - exp(-Y / Y_avg); auto exposure gives key / Y_avg, so the key still applies.
#ifndef LPV_COLOR_H
#define LPV_COLOR_H

#include "gpu_types.h"

#ifdef __cplusplus
namespace gpu {
#endif

// Added to luminance before taking its logarithm, so that black pixels do not send the
// log-average to zero (Reinhard et al. 2002: Y_avg = exp(mean(log(delta + Y)))).
const float LOG_AVERAGE_DELTA = 1e-4f;

// Reinhard's photographic middle grey, the base of his automatic key estimate.
const float REINHARD_BASE_KEY = 0.18f;

// Hable's Uncharted 2 curve parameters (shoulder, linear, toe) and his exposure bias.
const float HABLE_A = 0.15f;
const float HABLE_B = 0.50f;
const float HABLE_C = 0.10f;
const float HABLE_D = 0.20f;
const float HABLE_E = 0.02f;
const float HABLE_F = 0.30f;
const float HABLE_EXPOSURE_BIAS = 2.0f;

// Rec. 709 / sRGB primaries; the weights sum to 1 so that grey keeps its value.
LPV_INLINE float luminance(vec3 rgb) {
    return 0.2126f * rgb.x + 0.7152f * rgb.y + 0.0722f * rgb.z;
}

// Exact piecewise sRGB transfer functions (IEC 61966-2-1). The encode threshold 0.0031308 is
// the decode threshold 0.04045 divided by the linear slope 12.92.
LPV_INLINE float srgbEncodeChannel(float linearValue) {
    float v = max(linearValue, 0.0f);
    return v <= 0.0031308f ? 12.92f * v : 1.055f * pow(v, 1.0f / 2.4f) - 0.055f;
}

LPV_INLINE float srgbDecodeChannel(float encodedValue) {
    float v = max(encodedValue, 0.0f);
    return v <= 0.04045f ? v / 12.92f : pow((v + 0.055f) / 1.055f, 2.4f);
}

LPV_INLINE vec3 srgbEncode(vec3 linearRgb) {
    return vec3(srgbEncodeChannel(linearRgb.x), srgbEncodeChannel(linearRgb.y),
                srgbEncodeChannel(linearRgb.z));
}

LPV_INLINE vec3 srgbDecode(vec3 encodedRgb) {
    return vec3(srgbDecodeChannel(encodedRgb.x), srgbDecodeChannel(encodedRgb.y),
                srgbDecodeChannel(encodedRgb.z));
}

// ---- exposure ---------------------------------------------------------------------------

// Manual exposure: each EV doubles the radiance.
LPV_INLINE float manualExposureScale(float ev) {
    return exp2(ev);
}

// Reinhard's key-based scale: maps the log-average luminance to the key (Y_s = a Y / Y_avg).
LPV_INLINE float keyExposureScale(float key, float logAverage) {
    return key / max(logAverage, LOG_AVERAGE_DELTA);
}

// Reinhard's automatic key a = 0.18 * 4^f, f = (2 log2 Y_avg - log2 Y_min - log2 Y_max) /
// (log2 Y_max - log2 Y_min), from trimmed min/max. A flat image (Y_max = Y_min) gets f = 0.
LPV_INLINE float reinhardAutoKey(float logAverage, float minLum, float maxLum) {
    float logMin = log2(max(minLum, LOG_AVERAGE_DELTA));
    float logMax = log2(max(maxLum, LOG_AVERAGE_DELTA));
    float logAvg = log2(max(logAverage, LOG_AVERAGE_DELTA));
    float range = logMax - logMin;
    float f = range > 1e-6f ? (2.0f * logAvg - logMin - logMax) / range : 0.0f;
    return REINHARD_BASE_KEY * pow(4.0f, f);
}

// Krawczyk et al.'s automatic key a = 1.03 - 2 / (2 + log10(Y_avg + 1)).
LPV_INLINE float krawczykAutoKey(float logAverage) {
    float log10Value = log(logAverage + 1.0f) / log(10.0f);
    return 1.03f - 2.0f / (2.0f + log10Value);
}

// The multiplier applied to radiance before the operator. Manual: 2^EV. Auto: key / Y_avg,
// with the EV added on top as exposure compensation.
LPV_INLINE float exposureScaleFromStats(uint exposureMode, float ev, float key, float logAverage) {
    float compensation = manualExposureScale(ev);
    if (exposureMode == EXPOSURE_MANUAL) {
        return compensation;
    }
    return keyExposureScale(key, logAverage) * compensation;
}

// ---- operators --------------------------------------------------------------------------

// Carries display luminance yd back to colour keeping hue: C_out = Y_d * (C / Y)^s.
// s = 1 keeps the colour ratios, s = 0 gives grey. The tiny floor keeps pow() defined for
// zero channels (GLSL leaves pow(0, 0) undefined).
LPV_INLINE vec3 recombineColor(vec3 rgb, float y, float yd, float saturation) {
    if (y <= 0.0f) {
        return vec3(0.0f);
    }
    vec3 ratio = max(rgb / y, vec3(1e-20f));
    return yd * pow(ratio, vec3(saturation));
}

LPV_INLINE float reinhardCurve(float y) {
    return y / (1.0f + y);
}

// Reinhard with white point: Y (1 + Y / W^2) / (1 + Y); W maps to exactly 1.
LPV_INLINE float reinhardExtendedCurve(float y, float whitePoint) {
    return y * (1.0f + y / (whitePoint * whitePoint)) / (1.0f + y);
}

LPV_INLINE float exponentialCurve(float y) {
    return 1.0f - exp(-y);
}

// Hejl and Burgess-Dawson's filmic fit. Its output already contains the display gamma.
LPV_INLINE float hejlChannel(float c) {
    float x = max(0.0f, c - 0.004f);
    return (x * (6.2f * x + 0.5f)) / (x * (6.2f * x + 1.7f) + 0.06f);
}

LPV_INLINE float hableCurve(float x) {
    return (x * (HABLE_A * x + HABLE_C * HABLE_B) + HABLE_D * HABLE_E) /
               (x * (HABLE_A * x + HABLE_B) + HABLE_D * HABLE_F) -
           HABLE_E / HABLE_F;
}

LPV_INLINE float uncharted2Channel(float c, float whitePoint) {
    return hableCurve(HABLE_EXPOSURE_BIAS * max(c, 0.0f)) / hableCurve(whitePoint);
}

// True where the operator's curve produces display-encoded values, so the pipeline must not
// sRGB-encode them a second time.
LPV_INLINE bool tonemapIncludesDisplayEncode(uint op) {
    return op == TONEMAP_FILMIC_HEJL;
}

// Linear, exposure-scaled radiance -> linear display value in [0, 1] (or display-encoded for
// operators with their own curve).
LPV_INLINE vec3 applyTonemapOperator(vec3 scaled, uint op, float whitePoint, float saturation) {
    if (op == TONEMAP_FILMIC_HEJL) {
        return vec3(hejlChannel(scaled.x), hejlChannel(scaled.y), hejlChannel(scaled.z));
    }
    if (op == TONEMAP_UNCHARTED2) {
        return vec3(uncharted2Channel(scaled.x, whitePoint), uncharted2Channel(scaled.y, whitePoint),
                    uncharted2Channel(scaled.z, whitePoint));
    }
    float y = luminance(scaled);
    if (op == TONEMAP_REINHARD) {
        return recombineColor(scaled, y, reinhardCurve(y), saturation);
    }
    if (op == TONEMAP_REINHARD_EXTENDED) {
        return recombineColor(scaled, y, reinhardExtendedCurve(y, whitePoint), saturation);
    }
    if (op == TONEMAP_EXPONENTIAL) {
        return recombineColor(scaled, y, exponentialCurve(y), saturation);
    }
    return scaled;  // TONEMAP_LINEAR (and unknown ids): clamped below
}

// The one entry point: linear HDR RGB -> display-encoded RGB in [0, 1].
LPV_INLINE vec3 tonemap(vec3 hdrRgb, uint op, float exposureScale, float whitePoint, float saturation) {
    vec3 mapped = applyTonemapOperator(max(hdrRgb, vec3(0.0f)) * exposureScale, op, whitePoint, saturation);
    vec3 display = clamp(mapped, 0.0f, 1.0f);
    if (tonemapIncludesDisplayEncode(op)) {
        return display;
    }
    return srgbEncode(display);
}

#ifdef __cplusplus
}  // namespace gpu
#endif

#endif
