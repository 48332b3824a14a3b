#version 460
#extension GL_GOOGLE_include_directive : require
// Radiance hints (Papaioannou 2011; docs/RADIANCE_HINTS.md): one invocation per cell of one
// cascade gathers the light of every VPL at the cell centre (shared/radiance_hints.h: the disk-
// regularised radiance W_j Y(d), optionally attenuated through the geometry volume) and writes
// s^2 times its 2-band SH per channel into the accumulated buffer, the grid the LPV resolve reads:
// slot 0 the sum and, with self-exclusion, slot 1 + b the light of VPL normal bin b alone
// ([slot][cell][channel], lpv_volume.h).
// No propagation: every probe sees every VPL, so light reaches as far as the grid does in one pass.
// The VPLs go through shared memory in tiles of one workgroup's size; one dispatch gathers at most
// rhVplsPerDispatch of them and adds to what the previous ones wrote (lavapipe's loop limit,
// shared/radiance_hints.h).
#include "gpu_types.h"
#include "lpv_types.h"
#include "lpv_blocking.h"
#include "radiance_hints.h"

layout(local_size_x = RADIANCE_HINTS_GROUP) in;

// Inputs as texels (LpvVpl, LpvSurfel: three vec4 each; LpvBlocking two): lavapipe loads storage
// buffers lane by lane (docs/BENCHMARKS.md).
layout(set = 0, binding = 0) uniform samplerBuffer vpls;      // position, normal, flux
layout(set = 0, binding = 1) uniform samplerBuffer surfels;   // position + area, ...
layout(set = 0, binding = 2) uniform samplerBuffer geometry;  // [cell] diagonal, offDiagonal (lpv_blocking.h)
layout(set = 0, binding = 3, std430) buffer Accumulated { vec4 sh[]; };  // [slot][cell][channel]

layout(push_constant) uniform Push { RadianceHintsParams params; };

shared vec4 tilePositionArea[RADIANCE_HINTS_GROUP];
shared vec3 tileNormal[RADIANCE_HINTS_GROUP];
shared vec3 tileFlux[RADIANCE_HINTS_GROUP];
shared int tileBin[RADIANCE_HINTS_GROUP];

// The same samples as radianceHintsTransmittance (src/lpv/radiance_hints_reference.cpp).
float transmittance(vec3 vplPosition, vec3 probe) {
    int n = params.gridSize;
    vec3 toProbe = probe - vplPosition;
    float distanceCells = length(toProbe) / params.cellSize;
    if (distanceCells <= 0.0) return 1.0;
    vec3 direction = toProbe / (distanceCells * params.cellSize);
    float result = 1.0;
    for (int k = 0; k < rhOcclusionSampleCount(distanceCells); ++k) {
        float t = rhOcclusionSampleCells(k);
        vec3 u = (vplPosition + direction * (t * params.cellSize) - params.origin) / params.cellSize;
        ivec3 cell = ivec3(floor(u - 0.5));
        if (any(lessThan(cell, ivec3(0))) || any(greaterThanEqual(cell, ivec3(n)))) continue;
        int index = cell.x + n * (cell.y + n * cell.z);
        LpvBlocking b;
        b.diagonal = texelFetch(geometry, 2 * index);
        b.offDiagonal = texelFetch(geometry, 2 * index + 1);
        result *= 1.0 - clamp(lpvBlockingAt(b, direction), 0.0, 1.0);
    }
    return result;
}

void main() {
    int n = params.gridSize;
    int cellCount = n * n * n;
    int index = int(gl_GlobalInvocationID.x);
    bool inside = index < cellCount;
    ivec3 cell = ivec3(index % n, (index / n) % n, index / (n * n));
    vec3 probe = params.origin + (vec3(cell) + 0.5) * params.cellSize;

    vec4 sum[LPV_NORMAL_BINS][3];
    for (int b = 0; b < LPV_NORMAL_BINS; ++b) sum[b] = vec4[3](vec4(0.0), vec4(0.0), vec4(0.0));
    for (uint first = 0; first < params.vplCount; first += RADIANCE_HINTS_GROUP) {
        uint j = params.firstVpl + first + gl_LocalInvocationID.x;
        bool valid = first + gl_LocalInvocationID.x < params.vplCount;
        vec3 normal = valid ? texelFetch(vpls, int(3 * j + 1)).xyz : vec3(0.0);
        tilePositionArea[gl_LocalInvocationID.x] =
            valid ? vec4(texelFetch(vpls, int(3 * j)).xyz, texelFetch(surfels, int(3 * j)).w) : vec4(0.0);
        tileNormal[gl_LocalInvocationID.x] = valid ? normal : vec3(0.0);
        tileFlux[gl_LocalInvocationID.x] = valid ? texelFetch(vpls, int(3 * j + 2)).xyz : vec3(0.0);
        tileBin[gl_LocalInvocationID.x] = valid && params.bins > 1u ? lpvNormalBin(normal) : 0;
        barrier();
        uint count = min(uint(RADIANCE_HINTS_GROUP), params.vplCount - first);
        if (inside) {
            for (uint i = 0; i < count; ++i) {
                vec4 positionArea = tilePositionArea[i];
                if (positionArea.w <= 0.0) continue;  // an empty RSM texel
                vec4 radiance = rhVplRadiance(probe, positionArea.xyz, tileNormal[i], positionArea.w);
                if (radiance == vec4(0.0)) continue;
                if (params.occlusion != 0u) radiance *= transmittance(positionArea.xyz, probe);
                vec3 flux = tileFlux[i];
                int b = tileBin[i];
                sum[b][0] += flux.r * radiance;
                sum[b][1] += flux.g * radiance;
                sum[b][2] += flux.b * radiance;
            }
        }
        barrier();
    }
    if (!inside) return;
    float cellArea = params.cellSize * params.cellSize;
    for (int c = 0; c < 3; ++c) {
        vec4 total = vec4(0.0);
        for (int b = 0; b < int(params.bins); ++b) {
            total += sum[b][c];
            if (params.bins > 1u) {
                int slot = ((1 + b) * cellCount + index) * 3 + c;
                sh[slot] = sum[b][c] * cellArea + (params.accumulate != 0u ? sh[slot] : vec4(0.0));
            }
        }
        sh[index * 3 + c] = total * cellArea + (params.accumulate != 0u ? sh[index * 3 + c] : vec4(0.0));
    }
}
