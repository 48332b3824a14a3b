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
//   - Per-channel operators (linear, Hejl, Uncharted 2, Reinhard-Devlin) ignore the saturation
//     parameter.
//   - Uncharted 2 uses Hable's published exposure bias of 2 (so middle grey lands near the other
//     operators' grey); the white point is in the biased units, as in his shader: an exposure-
//     scaled channel value of whitePoint / 2 maps to exactly 1.
//   - The exponential operator is 1 - exp(-Y_s). With exposure scale 1 / Y_avg this is the
//     textbook 1 - exp(-Y / Y_avg); auto exposure gives key / Y_avg, so the key still applies.
//   - The logarithmic operators need the frame's largest lit luminance, exposure-scaled (the
//     exposure statistics' maximum: one very bright pixel sets it, as in the papers): logarithmic maps
//     Y_s to log10(1 + Y_s) / log10(1 + Y_max); Drago et al. 2003's adaptive logarithmic mapping
//     to (L_dmax / 100) / log10(1 + Y_max) * ln(1 + Y_s) / ln(2 + 8 (Y_s / Y_max)^(ln b / ln 0.5)),
//     with bias b and display maximum L_dmax (100 cd/m^2 maps Y_max to exactly 1). Both are
//     luminance-based and recombine colour like Reinhard.
//   - Reinhard-Devlin's photoreceptor model works per channel (saturation does not apply), with
//     the frame's exposure-scaled log-average, minimum and maximum luminance (photoreceptorOperator).
//   - Uncharted 2's six curve parameters and exposure bias are keys (defaults: Hable's published
//     values).
//   - Display encoding: the exact sRGB curve, or pow(1/2.2) (tonemap.encoding); Hejl's curve has
//     its own and ignores it.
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

// The luminance histogram's bin of a luminance (clamped into the range) and a bin's centre.
LPV_INLINE uint luminanceHistogramBin(float y) {
    float position = (log2(max(y, 1e-30f)) - LUMINANCE_HISTOGRAM_MIN_LOG2) * LUMINANCE_HISTOGRAM_BINS_PER_STOP;
    return uint(clamp(position, 0.0f, float(LUMINANCE_HISTOGRAM_BINS) - 1.0f));
}

LPV_INLINE float luminanceHistogramBinCentre(uint bin) {
    return exp2(LUMINANCE_HISTOGRAM_MIN_LOG2 + (float(bin) + 0.5f) / LUMINANCE_HISTOGRAM_BINS_PER_STOP);
}

// The key of auto exposure, from the frame's log-average and trimmed range (tonemap.key_mode).
LPV_INLINE float exposureKeyFor(uint keyMode, float fixedKey, float logAverage, float trimmedMin, float trimmedMax) {
    if (keyMode == EXPOSURE_KEY_REINHARD) {
        return reinhardAutoKey(logAverage, trimmedMin, trimmedMax);
    }
    if (keyMode == EXPOSURE_KEY_KRAWCZYK) {
        return krawczykAutoKey(logAverage);
    }
    return fixedKey;
}

// Temporal adaptation (Krawczyk, Myszkowski and Seidel 2005, "Perceptual Effects in Real-time
// Tone Mapping"): the adapted luminance moves toward the frame's, Y_a += (Y - Y_a)(1 - e^(-T/tau)),
// with tau blended between the rods' and the cones' time constants by the rods' sensitivity
// sigma = 0.04 / (0.04 + Y_a) (dark: rods, slow; bright: cones, fast). A step of 0 starts adapted.
LPV_INLINE float adaptLuminance(float adapted, float target, float step, float rodTime, float coneTime) {
    if (step <= 0.0f || !(adapted > 0.0f)) {
        return target;
    }
    float rods = 0.04f / (0.04f + adapted);
    float tau = rods * rodTime + (1.0f - rods) * coneTime;
    return adapted + (target - adapted) * (1.0f - exp(-step / tau));
}

// Bloom's bright pass: the part of a pixel's radiance whose exposure-scaled luminance exceeds
// the threshold, C (Y_s - T) / Y_s, so colour is kept and the pass is continuous at T.
LPV_INLINE vec3 bloomBrightPass(vec3 radiance, float exposureScale, float threshold) {
    float y = luminance(max(radiance, vec3(0.0f))) * exposureScale;
    if (y <= threshold) {
        return vec3(0.0f);
    }
    return max(radiance, vec3(0.0f)) * ((y - threshold) / y);
}

// Film grain: an integer hash of the pixel and the frame's seed (the "lowbias32" mixer of
// Wellons' hash prospector), turned into a uniform offset in [-strength, strength) that is added
// to every channel of the display value (monochrome grain), then clamped.
LPV_INLINE uint grainHash(uint x, uint y, uint seed) {
    uint h = x * 1973u + y * 9277u + seed * 26699u;
    h ^= h >> 16u;
    h *= 0x7feb352du;
    h ^= h >> 15u;
    h *= 0x846ca68bu;
    h ^= h >> 16u;
    return h;
}

LPV_INLINE float grainOffset(uint x, uint y, uint seed, float strength) {
    float unit = float(grainHash(x, y, seed) >> 8u) * (1.0f / 16777216.0f);  // 24 bits: exact in float
    return strength * (2.0f * unit - 1.0f);
}

LPV_INLINE vec3 applyFilmGrain(vec3 display, float offset) {
    return clamp(display + vec3(offset), 0.0f, 1.0f);
}

// ---- colour grading: 3-D lookup tables and levels (after the tone map, display-encoded) ----

// Where a display colour falls in a table of `size` entries per axis over [domainMin, domainMax]:
// the continuous entry coordinate, clamped to the table (0 .. size - 1 per axis).
LPV_INLINE vec3 gradingLutCoordinate(vec3 display, vec3 domainMin, vec3 domainMax, uint size) {
    vec3 unit = clamp((display - domainMin) / max(domainMax - domainMin, vec3(1e-6f)), 0.0f, 1.0f);
    return unit * float(size - 1u);
}
// The corner entry below a coordinate (each axis at most size - 2, so the corner above exists).
LPV_INLINE vec3 gradingLutCorner(vec3 coordinate, uint size) {
    return min(floor(coordinate), vec3(float(size - 2u)));
}
// Entry (x, y, z) of a table stored red-fastest, as .cube files list them.
LPV_INLINE uint gradingLutIndex(uint x, uint y, uint z, uint size) {
    return x + size * (y + size * z);
}
// Trilinear mix of the eight corner values c_xyz with weights w (the fraction above the corner).
// Exact for any affine colour transform baked into the table, whatever its size.
LPV_INLINE vec3 gradingTrilinear(vec3 c000, vec3 c100, vec3 c010, vec3 c110, vec3 c001, vec3 c101, vec3 c011,
                                 vec3 c111, vec3 w) {
    vec3 c00 = c000 + (c100 - c000) * w.x;
    vec3 c10 = c010 + (c110 - c010) * w.x;
    vec3 c01 = c001 + (c101 - c001) * w.x;
    vec3 c11 = c011 + (c111 - c011) * w.x;
    vec3 c0 = c00 + (c10 - c00) * w.y;
    vec3 c1 = c01 + (c11 - c01) * w.y;
    return c0 + (c1 - c0) * w.z;
}

// Levels, as in image editors: input range [inBlack, inWhite] stretched to [0, 1], midtone gamma
// (x^(1/gamma): above 1 brightens), then output range [outBlack, outWhite].
LPV_INLINE float levelsChannel(float value, float inBlack, float inWhite, float gamma, float outBlack, float outWhite) {
    float stretched = clamp((value - inBlack) / max(inWhite - inBlack, 1e-6f), 0.0f, 1.0f);
    // Black stays black for any gamma: a floor under pow() would lift it to floor^(1/gamma).
    float midtones = stretched > 0.0f ? pow(stretched, 1.0f / gamma) : 0.0f;
    return outBlack + (outWhite - outBlack) * midtones;
}
LPV_INLINE vec3 applyLevels(vec3 display, float inBlack, float inWhite, float gamma, float outBlack, float outWhite) {
    return vec3(levelsChannel(display.x, inBlack, inWhite, gamma, outBlack, outWhite),
                levelsChannel(display.y, inBlack, inWhite, gamma, outBlack, outWhite),
                levelsChannel(display.z, inBlack, inWhite, gamma, outBlack, outWhite));
}

// The pass's per-pixel formula after its lookups: table A's colour blended towards table B's
// (without a table B, pass A's again), clamped, then levels, clamped.
LPV_INLINE vec3 finishGrade(vec3 fromA, vec3 fromB, float blend, float inBlack, float inWhite, float gamma, float outBlack,
                            float outWhite) {
    vec3 graded = clamp(fromA + (fromB - fromA) * blend, 0.0f, 1.0f);
    return clamp(applyLevels(graded, inBlack, inWhite, gamma, outBlack, outWhite), 0.0f, 1.0f);
}

// ---- operators --------------------------------------------------------------------------

// Everything an operator needs besides the pixel: its id and parameters, and the frame's
// luminance statistics, exposure-scaled (logarithmic, Drago, Reinhard-Devlin).
struct ToneCurve {
    uint op;
    uint encoding;  // DISPLAY_ENCODING_*
    float whitePoint;
    float saturation;
    float maxLuminance;      // the frame's largest lit luminance, exposure-scaled
    float minLuminance;      // its smallest lit luminance, exposure-scaled
    float averageLuminance;  // its log-average luminance, exposure-scaled
    float dragoBias;
    float displayMax;
    float receptorIntensity;        // Reinhard-Devlin f' (f = exp(-f'))
    float receptorContrast;         // m; 0 = from the statistics
    float receptorLightAdaptation;  // a: 1 = per pixel, 0 = the frame's average
    float receptorColorAdaptation;  // c: 1 = per channel, 0 = from luminance
    float hableA;  // Hable's shoulder strength
    float hableB;  // linear strength
    float hableC;  // linear angle
    float hableD;  // toe strength
    float hableE;  // toe numerator
    float hableF;  // toe denominator
    float hableExposureBias;
};

// A curve with the given operator and every other parameter at its default.
LPV_INLINE ToneCurve makeToneCurve(uint op, float whitePoint, float saturation) {
    ToneCurve c;
    c.op = op;
    c.encoding = DISPLAY_ENCODING_SRGB;
    c.whitePoint = whitePoint;
    c.saturation = saturation;
    c.maxLuminance = 1.0f;
    c.minLuminance = 1.0f;
    c.averageLuminance = 1.0f;
    c.dragoBias = 0.85f;
    c.displayMax = 100.0f;
    c.receptorIntensity = 0.0f;
    c.receptorContrast = 0.0f;
    c.receptorLightAdaptation = 1.0f;
    c.receptorColorAdaptation = 0.0f;
    c.hableA = HABLE_A;
    c.hableB = HABLE_B;
    c.hableC = HABLE_C;
    c.hableD = HABLE_D;
    c.hableE = HABLE_E;
    c.hableF = HABLE_F;
    c.hableExposureBias = HABLE_EXPOSURE_BIAS;
    return c;
}

// The curve the tone-mapping pass applies: the frame's parameters and its exposure statistics.
LPV_INLINE ToneCurve toneCurveFromParams(TonemapParams params, LuminanceStats stats) {
    ToneCurve c = makeToneCurve(params.op, params.whitePoint, params.saturation);
    c.encoding = params.encoding;
    c.maxLuminance = stats.maxLum * stats.exposureScale;
    c.minLuminance = stats.minLum * stats.exposureScale;
    c.averageLuminance = stats.logAverage * stats.exposureScale;
    c.dragoBias = params.dragoBias;
    c.displayMax = params.displayMax;
    c.receptorIntensity = params.receptorIntensity;
    c.receptorContrast = params.receptorContrast;
    c.receptorLightAdaptation = params.receptorLightAdaptation;
    c.receptorColorAdaptation = params.receptorColorAdaptation;
    c.hableA = params.hableA;
    c.hableB = params.hableB;
    c.hableC = params.hableC;
    c.hableD = params.hableD;
    c.hableE = params.hableE;
    c.hableF = params.hableF;
    c.hableExposureBias = params.hableExposureBias;
    return c;
}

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

// Hable's curve (x (A x + C B) + D E) / (x (A x + B) + D F) - E / F, over one denominator:
// x (A x (F - E) + B (C F - E)) / (F (x (A x + B) + D F)). Exactly 0 at black (the two-term form
// cancels to float noise there) and positive for x > 0 when E < C F (validateConfig checks).
LPV_INLINE float hableCurve(float x, ToneCurve k) {
    float numerator = x * (k.hableA * x * (k.hableF - k.hableE) + k.hableB * (k.hableC * k.hableF - k.hableE));
    return numerator / (k.hableF * (x * (k.hableA * x + k.hableB) + k.hableD * k.hableF));
}

LPV_INLINE float uncharted2Channel(float c, ToneCurve k) {
    return hableCurve(k.hableExposureBias * max(c, 0.0f), k) / hableCurve(k.whitePoint, k);
}

// log10(1 + Y_s) / log10(1 + Y_max).
LPV_INLINE float logarithmicCurve(float y, float maxLuminance) {
    return log(1.0f + y) / log(1.0f + max(maxLuminance, 1e-6f));
}

// Drago et al. 2003, "Adaptive Logarithmic Mapping For Displaying High Contrast Scenes", eq. 4:
// the logarithm's base moves from 2 (dark pixels) to 10 (the brightest) with the bias b.
LPV_INLINE float dragoCurve(float y, float maxLuminance, float bias, float displayMax) {
    float yMax = max(maxLuminance, 1e-6f);
    float baseExponent = log(bias) / log(0.5f);
    float scale = displayMax * 0.01f / (log(1.0f + yMax) / log(10.0f));
    // The floor keeps pow() defined at black with bias 1 (exponent 0; GLSL leaves pow(0, 0) undefined).
    return scale * log(1.0f + y) / log(2.0f + 8.0f * pow(max(y / yMax, 1e-20f), baseExponent));
}

// Reinhard and Devlin 2005, "Dynamic Range Reduction Inspired by Photoreceptor Physiology":
// contrast m = 0.3 + 0.7 k^1.4 from the key k = (log Y_max - log Y_avg) / (log Y_max - log Y_min).
LPV_INLINE float photoreceptorAutoContrast(float averageLuminance, float minLuminance, float maxLuminance) {
    float logMax = log(max(maxLuminance, 1e-6f));
    float logMin = log(max(minLuminance, 1e-6f));
    float logAvg = log(max(averageLuminance, 1e-6f));
    float range = logMax - logMin;
    float k = range > 1e-6f ? clamp((logMax - logAvg) / range, 0.0f, 1.0f) : 0.5f;
    return 0.3f + 0.7f * pow(k, 1.4f);
}

// V = I / (I + (f I_a)^m) for one channel of intensity I adapted to I_a.
LPV_INLINE float photoreceptorResponse(float intensity, float adaptation, float f, float m) {
    return intensity / (intensity + pow(f * max(adaptation, 1e-6f), m));
}

// The adaptation level of one channel: I_a = a (c I + (1 - c) Y) + (1 - a) Y_avg. The frame's
// average stands in for every channel's average (grey world: the statistics hold luminance only).
LPV_INLINE float photoreceptorAdaptation(float channel, float y, ToneCurve k) {
    float local = k.receptorColorAdaptation * channel + (1.0f - k.receptorColorAdaptation) * y;
    return k.receptorLightAdaptation * local + (1.0f - k.receptorLightAdaptation) * k.averageLuminance;
}

// Per channel, then stretched so that a grey pixel at the frame's smallest and largest luminance
// map to 0 and 1 (the paper normalises by the image's extremes; the grey pixels stand in for them).
LPV_INLINE vec3 photoreceptorOperator(vec3 scaled, ToneCurve k) {
    float y = luminance(scaled);
    float f = exp(-k.receptorIntensity);
    float m = k.receptorContrast > 0.0f ? k.receptorContrast
                                        : photoreceptorAutoContrast(k.averageLuminance, k.minLuminance, k.maxLuminance);
    vec3 v = vec3(photoreceptorResponse(scaled.x, photoreceptorAdaptation(scaled.x, y, k), f, m),
                  photoreceptorResponse(scaled.y, photoreceptorAdaptation(scaled.y, y, k), f, m),
                  photoreceptorResponse(scaled.z, photoreceptorAdaptation(scaled.z, y, k), f, m));
    float lo = photoreceptorResponse(k.minLuminance, photoreceptorAdaptation(k.minLuminance, k.minLuminance, k), f, m);
    float hi = photoreceptorResponse(k.maxLuminance, photoreceptorAdaptation(k.maxLuminance, k.maxLuminance, k), f, m);
    if (hi - lo < 1e-6f) {
        return v;
    }
    return (v - vec3(lo)) / (hi - lo);
}

// Duiker 2003 (the film curve of "The Matrix Reloaded", in Schneider 2013, section 5.4): each
// channel goes to a Cineon-style log code, 0.002 density per code value, a 0.45 negative gamma and
// 18 % grey at code 444 of 1023, and the code indexes a 1-D table of the print's display values.
// 0.45 / 0.002 = 225 codes per decade: codes 0..1023 span 0.18/0.4 * 10^(-444/225 .. 579/225),
// linear 0.0048 .. 168 after the exposure scale; below and above, the table's ends hold.
#define DUIKER_CODES_PER_DECADE 225.0f
#define DUIKER_GREY_CODE 444.0f
#define DUIKER_MAX_CODE 1023.0f
#define DUIKER_LINEAR_SCALE 0.45f  // 0.18 / 0.4: linear value at the grey code
// The table the tone map uses without tonemap.film_curve (color.cpp builtinFilmCurve).
#define FILM_CURVE_BUILTIN_SIZE 256u

// Exposure-scaled linear value -> position on the log axis, 0..1 (clamped).
LPV_INLINE float duikerLogCode(float c) {
    float code = log(max(c, 1e-20f) / DUIKER_LINEAR_SCALE) / log(10.0f) * DUIKER_CODES_PER_DECADE + DUIKER_GREY_CODE;
    return clamp(code / DUIKER_MAX_CODE, 0.0f, 1.0f);
}

// The inverse on 0..1: the linear value a log-axis position stands for.
LPV_INLINE float duikerLinearFromLogCode(float position) {
    return DUIKER_LINEAR_SCALE * pow(10.0f, (position * DUIKER_MAX_CODE - DUIKER_GREY_CODE) / DUIKER_CODES_PER_DECADE);
}

// Where a log-axis position falls in a table of `count` entries spread evenly over 0..1, entry i
// at i / (count - 1) (the thesis' texture lookup with half-texel padding): the entry below and the
// weight of the one above. count >= 2.
LPV_INLINE uint filmCurveEntryBelow(float position, uint count) {
    return min(uint(position * float(count - 1u)), count - 2u);
}
LPV_INLINE float filmCurveWeightAbove(float position, uint count) {
    return position * float(count - 1u) - float(filmCurveEntryBelow(position, count));
}
LPV_INLINE float filmCurveInterpolate(float below, float above, float weightAbove) {
    return below + (above - below) * weightAbove;
}

// True where the operator's curve produces display-encoded values, so the pipeline must not
// sRGB-encode them a second time (Hejl's fit and Duiker's table hold the display gamma).
LPV_INLINE bool tonemapIncludesDisplayEncode(uint op) {
    return op == TONEMAP_FILMIC_HEJL || op == TONEMAP_DUIKER;
}

LPV_INLINE vec3 displayEncode(vec3 linearRgb, uint encoding) {
    if (encoding == DISPLAY_ENCODING_GAMMA22) {
        return pow(max(linearRgb, vec3(0.0f)), vec3(1.0f / 2.2f));
    }
    return srgbEncode(linearRgb);
}

// Linear, exposure-scaled radiance -> linear display value in [0, 1] (or display-encoded for
// operators with their own curve).
LPV_INLINE vec3 applyToneCurve(vec3 scaled, ToneCurve curve) {
    uint op = curve.op;
    float whitePoint = curve.whitePoint;
    float saturation = curve.saturation;
    if (op == TONEMAP_FILMIC_HEJL) {
        return vec3(hejlChannel(scaled.x), hejlChannel(scaled.y), hejlChannel(scaled.z));
    }
    if (op == TONEMAP_UNCHARTED2) {
        return vec3(uncharted2Channel(scaled.x, curve), uncharted2Channel(scaled.y, curve),
                    uncharted2Channel(scaled.z, curve));
    }
    if (op == TONEMAP_REINHARD_DEVLIN) {
        return photoreceptorOperator(scaled, curve);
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
    if (op == TONEMAP_LOGARITHMIC) {
        return recombineColor(scaled, y, logarithmicCurve(y, curve.maxLuminance), saturation);
    }
    if (op == TONEMAP_DRAGO) {
        return recombineColor(scaled, y, dragoCurve(y, curve.maxLuminance, curve.dragoBias, curve.displayMax), saturation);
    }
    // TONEMAP_LINEAR, and unknown ids: clamped below. TONEMAP_DUIKER reads its table, which this
    // header cannot hold: the tone map shader and lpv::tonemapPixel (CPU) apply it instead.
    return scaled;
}

LPV_INLINE vec3 applyTonemapOperator(vec3 scaled, uint op, float whitePoint, float saturation) {
    return applyToneCurve(scaled, makeToneCurve(op, whitePoint, saturation));
}

// The entry point: linear HDR RGB -> display-encoded RGB in [0, 1].
LPV_INLINE vec3 tonemapWithCurve(vec3 hdrRgb, float exposureScale, ToneCurve curve) {
    vec3 mapped = applyToneCurve(max(hdrRgb, vec3(0.0f)) * exposureScale, curve);
    vec3 display = clamp(mapped, 0.0f, 1.0f);
    if (tonemapIncludesDisplayEncode(curve.op)) {
        return display;
    }
    return displayEncode(display, curve.encoding);
}

// The operators that need no frame statistics, with the default encoding.
LPV_INLINE vec3 tonemap(vec3 hdrRgb, uint op, float exposureScale, float whitePoint, float saturation) {
    return tonemapWithCurve(hdrRgb, exposureScale, makeToneCurve(op, whitePoint, saturation));
}

#ifdef __cplusplus
}  // namespace gpu
#endif

#endif
