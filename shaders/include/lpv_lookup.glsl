// Radiance of the cascaded LPV at a surface point (Kaplanyan and Dachsbacher 2010; docs/LPV.md), shared by the LPV
// resolve and the SSDO gather. The including shader declares, before including this file,
//   LpvResolveParams lpvParams;                        (the cascades and the blend settings)
//   uniform usamplerBuffer lpvLookupGrid[LPV_MAX_CASCADES];  (each cascade's LpvVolume::lookupGrid:
//                                                             [slot][cell] two texels of half SH)
//
// lpvRadianceAt returns, per colour channel, the 2-band SH of the radiance I(w) / s^2 of the
// light travelling in direction w, trilinear in each cascade (clamped to the outermost cell
// centres like the CPU reference's sampleTrilinear), looked up sampleOffsetCells cells along the
// normal, and blended across cascades: a point takes the innermost cascade that holds it; within
// blendBand cells of that cascade's border it blends linearly into the next one out, so no seam
// shows where the cell size doubles. The outermost cascade fades to zero over the same band
// (unless it holds the whole scene): past it the LPV knows nothing, and a fade shows less than a
// cut. Irradiance is then E(n) = dot(radiance, clampedCosine(-n)); both uses are linear in the SH,
// so blending the radiance is blending the irradiance. lpvParams.intensity is applied.
// With self-exclusion (lpvParams.bins > 1) the light of the bin of the point's own normal is left
// out: surfaces that face the same way cannot light each other (lpv_constants.h). The lookup
// grids hold that already (slot b = all bins but b, lpv_lookup_grid.comp).
#ifndef LPV_LOOKUP_GLSL
#define LPV_LOOKUP_GLSL

#include "lpv_constants.h"
#include "lpv_types.h"

// One texel of cascade `cascade`'s lookup grid. Array elements are indexed with constants: a
// dynamically indexed array of texel buffers needs a feature lavapipe lacks
// (shaderUniformTexelBufferArrayDynamicIndexing); the switch is uniform across the dispatch.
uvec4 lpvLookupTexel(int cascade, int index) {
    switch (cascade) {
        case 0: return texelFetch(lpvLookupGrid[0], index);
        case 1: return texelFetch(lpvLookupGrid[1], index);
        case 2: return texelFetch(lpvLookupGrid[2], index);
        case 3: return texelFetch(lpvLookupGrid[3], index);
        case 4: return texelFetch(lpvLookupGrid[4], index);
        default: return texelFetch(lpvLookupGrid[5], index);
    }
}
#if LPV_MAX_CASCADES != 6
#error "lpvLookupTexel has one case per cascade"
#endif

vec4 lpvUnpackHalves(uint xy, uint zw) { return vec4(unpackHalf2x16(xy), unpackHalf2x16(zw)); }

// slot: 0 without bins, else the receiver's normal bin b (the grid of all bins but b).
void lpvCascadeIntensity(int cascade, int slot, vec3 u, out vec4 intensity[3]) {
    int n = lpvParams.gridSize;
    int slotBase = slot * n * n * n * 2;
    vec3 t = clamp(u - 0.5, vec3(0.0), vec3(float(n - 1)));
    ivec3 i0 = min(ivec3(floor(t)), ivec3(n - 2));
    vec3 f = t - vec3(i0);
    intensity = vec4[3](vec4(0.0), vec4(0.0), vec4(0.0));
    for (int corner = 0; corner < 8; ++corner) {
        ivec3 offset = ivec3(corner & 1, (corner >> 1) & 1, (corner >> 2) & 1);
        vec3 w3 = mix(1.0 - f, f, vec3(offset));
        float weight = w3.x * w3.y * w3.z;
        ivec3 cell = i0 + offset;
        int base = slotBase + (cell.x + n * (cell.y + n * cell.z)) * 2;
        uvec4 channels01 = lpvLookupTexel(cascade, base);
        uvec2 channel2 = lpvLookupTexel(cascade, base + 1).xy;
        intensity[0] += weight * lpvUnpackHalves(channels01.x, channels01.y);
        intensity[1] += weight * lpvUnpackHalves(channels01.z, channels01.w);
        intensity[2] += weight * lpvUnpackHalves(channel2.x, channel2.y);
    }
}

void lpvRadianceAt(vec3 position, vec3 normal, out vec4 radiance[3]) {
    radiance = vec4[3](vec4(0.0), vec4(0.0), vec4(0.0));
    float remaining = 1.0;
    float n = float(lpvParams.gridSize);
    for (int i = 0; i < lpvParams.cascadeCount && remaining > 0.0; ++i) {
        LpvCascadeParams cascade = lpvParams.cascades[i];
        vec3 u = (position + normal * (lpvParams.sampleOffsetCells * cascade.cellSize) - cascade.origin) / cascade.cellSize;
        // Trilinear filtering is exact between the outermost cell centres, [0.5, n - 0.5].
        vec3 inside = min(u - 0.5, n - 0.5 - u);
        float margin = min(inside.x, min(inside.y, inside.z));
        // An outermost cascade that holds the whole scene serves every point in its box, the
        // outer half cell included (the lookup clamps to the edge cells there).
        bool keep = i == lpvParams.cascadeCount - 1 && lpvParams.fadeOutermost == 0u;
        if (margin < (keep ? -0.5 : 0.0)) continue;
        float weight = keep || lpvParams.blendBand <= 0.0 ? 1.0 : clamp(margin / lpvParams.blendBand, 0.0, 1.0);
        vec4 intensity[3];
        // Self-exclusion: not the light of surfaces facing the way this one does.
        lpvCascadeIntensity(i, lpvParams.bins > 1u ? lpvNormalBin(normal) : 0, u, intensity);
        float scale = remaining * weight * lpvParams.intensity / (cascade.cellSize * cascade.cellSize);
        for (int c = 0; c < 3; ++c) radiance[c] += scale * intensity[c];
        remaining *= 1.0 - weight;
    }
}

#endif
