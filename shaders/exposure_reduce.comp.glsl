#version 460
#extension GL_GOOGLE_include_directive : require
// Exposure, second dispatch (one workgroup): combines exposure.comp's per-block partials into the
// log-average luminance and the lit range, finds the 1 % and 99 % quantiles in the luminance
// histogram (then clears it for the next frame), picks the key (tonemap.key_mode), adapts the
// luminance over time (tonemap.adaptation) and writes the exposure scale key / Y_a * 2^ev (auto)
// or 2^ev (manual).
#include "gpu_types.h"
#include "color.h"

layout(local_size_x = 256) in;

layout(set = 0, binding = 0, std430) readonly buffer Partials { vec4 partials[]; };
layout(set = 0, binding = 1, std430) buffer Stats { LuminanceStats stats; };
layout(set = 0, binding = 2, std430) buffer Histogram { uint histogram[LUMINANCE_HISTOGRAM_BINS]; };

shared uint cumulative[LUMINANCE_HISTOGRAM_BINS];
shared uint lowBin;
shared uint highBin;

layout(push_constant) uniform Push { TonemapParams params; };

#include "include/luminance_reduce.glsl"

void main() {
    uint id = gl_LocalInvocationID.x;
    uint blocks = (params.width * params.height + EXPOSURE_BLOCK_PIXELS - 1u) / EXPOSURE_BLOCK_PIXELS;
    vec4 sums = vec4(0.0, 0.0, 1e30, 0.0);
    for (uint b = id; b < blocks; b += 256u) sums = combineLuminance(sums, partials[b]);
    vec4 total = reduceLuminance(id, sums);

    // Inclusive prefix sum of the histogram (Hillis-Steele), then the bins holding ranks 1 % and 99 %.
    cumulative[id] = histogram[id];
    histogram[id] = 0u;
    if (id == 0u) {
        lowBin = LUMINANCE_HISTOGRAM_BINS - 1u;
        highBin = LUMINANCE_HISTOGRAM_BINS - 1u;
    }
    barrier();
    for (uint offset = 1u; offset < LUMINANCE_HISTOGRAM_BINS; offset <<= 1u) {
        uint add = id >= offset ? cumulative[id - offset] : 0u;
        barrier();
        cumulative[id] += add;
        barrier();
    }
    float count = float(cumulative[LUMINANCE_HISTOGRAM_BINS - 1u]);
    float lowRank = floor(0.01 * count), highRank = count - 1.0 - floor(0.01 * count);
    float below = id > 0u ? float(cumulative[id - 1u]) : 0.0;
    float upTo = float(cumulative[id]);
    if (below <= lowRank && lowRank < upTo) lowBin = id;
    if (below <= highRank && highRank < upTo) highBin = id;
    barrier();

    if (id == 0u) {
        bool lit = total.y > 0.0;
        float logAverage = lit ? exp(total.x / total.y) : 1.0;
        stats.logAverage = logAverage;
        stats.minLum = lit ? total.z : 0.0;
        stats.maxLum = total.w;
        // Bin centres, kept inside the true range (the extreme bins are wider than the data).
        stats.trimmedMinLum = lit ? clamp(luminanceHistogramBinCentre(lowBin), total.z, total.w) : 0.0;
        stats.trimmedMaxLum = lit ? clamp(luminanceHistogramBinCentre(highBin), total.z, total.w) : 0.0;
        float key = exposureKeyFor(params.keyMode, params.key, logAverage, stats.trimmedMinLum, stats.trimmedMaxLum);
        float adapted = params.adaptation != 0u
                            ? adaptLuminance(stats.adaptedLuminance, logAverage, params.adaptationStep, params.rodTime, params.coneTime)
                            : logAverage;
        stats.key = key;
        stats.adaptedLuminance = adapted;
        stats.exposureScale = exposureScaleFromStats(params.exposureMode, params.exposureEv, key, adapted);
    }
}
