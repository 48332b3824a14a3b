#version 460
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_shader_atomic_int64 : require
#extension GL_EXT_shader_explicit_arithmetic_types_int64 : require
// LPV injection (Kaplanyan and Dachsbacher 2010; docs/LPV.md), exactly as the CPU reference (src/lpv/lpv_reference.cpp)
// does it, in four dispatches chosen by params.mode:
//   LPV_INJECT_VPLS:      one invocation per VPL. The VPL moves normalOffsetCells cells along its
//                         normal; its intensity lobe flux / pi * clampedCosine(normal) is added to
//                         the light sums of the cell it lands in (VPLs outside are dropped).
//   LPV_INJECT_SURFELS:   one invocation per surfel: its blocking tensor (lpv_blocking.h, oriented
//                         or isotropic as params.orientedBlocking says; and albedo * area, area,
//                         all over the cell area) is added to the geometry cell containing it (the
//                         half-cell offset grid), in the sums of the surfel's source.
//   LPV_RESOLVE_LIGHT:    one invocation per cell: the light sums go to propagation[0] (the first
//                         step's input) and to the accumulation (step 0).
// With self-exclusion (params.bins = LPV_NORMAL_BINS) each VPL goes to the light sums of its
// normal's bin (lpvNormalBin); the resolve writes every bin to propagation[0] and to its own
// accumulation slot 1 + bin, and their sum to slot 0.
//   LPV_RESOLVE_GEOMETRY: one invocation per cell: of the two sources' sums the one that blocks
//                         more on average, clamped (lpvClampBlocking), goes to the geometry buffer;
//                         its mean albedo times its mean blocking (the fraction of arriving light
//                         the cell reflects) to the reflectance buffer.
// Zero-flux VPLs and zero-area surfels (empty RSM texels, background pixels) are skipped.
// The sums are 64-bit fixed point added with integer atomics: unlike float atomics, the result
// does not depend on the order in which invocations add, so the same inputs give bit-identical
// volumes on every run (the stability tests rely on it). Each term is rounded once to the fixed
// point grid (params.lightFixedScale, LPV_GEOMETRY_FIXED_SCALE), far below float32 precision of
// the cell's total. A gather (binning VPLs by cell) would avoid atomics but needs a sort.
#include "sh.h"
#include "lpv_blocking.h"
#include "lpv_constants.h"
#include "lpv_types.h"

layout(local_size_x = 64) in;

layout(set = 0, binding = 0, std430) readonly buffer Vpls { LpvVpl vpls[]; };
layout(set = 0, binding = 1, std430) readonly buffer Surfels { LpvSurfel surfels[]; };
layout(set = 0, binding = 2, std430) buffer LightSum { int64_t lightSum[]; };        // [bin][cell][channel][4]
layout(set = 0, binding = 3, std430) buffer GeometrySum { int64_t geometrySum[]; };  // [source][cell][8]
layout(set = 0, binding = 4, std430) writeonly buffer Geometry { LpvBlocking geometry[]; };  // [cell]
layout(set = 0, binding = 5, std430) writeonly buffer Reflectance { vec4 reflectance[]; };  // [cell]
layout(set = 0, binding = 6, std430) writeonly buffer Injected { vec4 injected[]; };        // propagation[0]: [bin][cell][channel]
layout(set = 0, binding = 7, std430) writeonly buffer Accumulated { vec4 accumulated[]; };  // [slot][cell][channel]

int64_t toFixed(float value, float scale) { return int64_t(round(value * scale)); }
float fromFixed(int64_t value, float scale) { return float(value) / scale; }

layout(push_constant) uniform Push { LpvInjectParams params; };

bool insideGrid(ivec3 cell) {
    return all(greaterThanEqual(cell, ivec3(0))) && all(lessThan(cell, ivec3(params.gridSize)));
}

int linearIndex(ivec3 cell) {
    return cell.x + params.gridSize * (cell.y + params.gridSize * cell.z);
}

void injectVpl(LpvVpl vpl) {
    // precise: no fused multiply-add, so a VPL lands in the same cell as on the CPU.
    precise vec3 moved = vpl.position + vpl.normal * (params.normalOffsetCells * params.cellSize);
    precise vec3 cellCoords = (moved - params.origin) / params.cellSize;
    ivec3 cell = ivec3(floor(cellCoords));
    if (!insideGrid(cell) || all(equal(vpl.flux, vec3(0.0)))) return;
    vec4 lobe = shClampedCosine2(vpl.normal) / SH_PI;
    int cellCount = params.gridSize * params.gridSize * params.gridSize;
    int bin = params.bins > 1u ? lpvNormalBin(vpl.normal) : 0;
    for (int c = 0; c < 3; ++c) {
        int base = ((bin * cellCount + linearIndex(cell)) * 3 + c) * 4;
        vec4 add = lobe * vpl.flux[c];
        for (int i = 0; i < 4; ++i) atomicAdd(lightSum[base + i], toFixed(add[i], params.lightFixedScale));
    }
}

// B(w) = min(1, k |n.w|), k = area / cell area, to band 2 as a tensor (lpv_blocking.h).
void injectSurfel(LpvSurfel surfel) {
    precise vec3 cellCoords = (surfel.position - params.origin) / params.cellSize - 0.5;
    ivec3 cell = ivec3(floor(cellCoords));
    if (!insideGrid(cell) || !(surfel.area > 0.0)) return;
    float k = surfel.area / (params.cellSize * params.cellSize);
    LpvBlocking blocking = lpvSurfelBlocking(k, surfel.normal, params.orientedBlocking != 0u);
    int cellCount = params.gridSize * params.gridSize * params.gridSize;
    int base = ((int(surfel.source) * cellCount) + linearIndex(cell)) * LPV_GEOMETRY_SUM_VALUES;
    const float scale = float(LPV_GEOMETRY_FIXED_SCALE);
    for (int i = 0; i < 3; ++i) {
        atomicAdd(geometrySum[base + i], toFixed(blocking.diagonal[i], scale));
        atomicAdd(geometrySum[base + 3 + i], toFixed(blocking.offDiagonal[i], scale));
        atomicAdd(geometrySum[base + 6 + i], toFixed(surfel.albedo[i] * k, scale));
    }
    atomicAdd(geometrySum[base + 9], toFixed(k, scale));
}

void main() {
    int index = int(gl_GlobalInvocationID.x);
    int cellCount = params.gridSize * params.gridSize * params.gridSize;
    if (params.mode == LPV_INJECT_VPLS) {
        if (index < int(params.itemCount)) injectVpl(vpls[params.firstItem + uint(index)]);
    } else if (params.mode == LPV_INJECT_SURFELS) {
        if (index < int(params.itemCount)) injectSurfel(surfels[params.firstItem + uint(index)]);
    } else if (params.mode == LPV_RESOLVE_LIGHT) {
        if (index >= cellCount) return;
        int bins = int(params.bins);
        for (int c = 0; c < 3; ++c) {
            vec4 total = vec4(0.0);
            for (int bin = 0; bin < bins; ++bin) {
                int at = (bin * cellCount + index) * 3 + c;
                vec4 sh;
                for (int i = 0; i < 4; ++i) sh[i] = fromFixed(lightSum[at * 4 + i], params.lightFixedScale);
                injected[at] = sh;
                if (bins > 1) accumulated[((1 + bin) * cellCount + index) * 3 + c] = sh;
                total += sh;
            }
            accumulated[index * 3 + c] = total;
        }
    } else if (params.mode == LPV_RESOLVE_GEOMETRY) {
        if (index >= cellCount) return;
        const float scale = float(LPV_GEOMETRY_FIXED_SCALE);
        LpvBlocking blocking = lpvBlockingZero();
        vec3 albedo = vec3(0.0);
        for (int source = 0; source < LPV_SURFEL_SOURCES; ++source) {
            int base = (source * cellCount + index) * LPV_GEOMETRY_SUM_VALUES;
            LpvBlocking sourceBlocking;
            sourceBlocking.diagonal = vec4(0.0);
            sourceBlocking.offDiagonal = vec4(0.0);
            for (int i = 0; i < 3; ++i) {
                sourceBlocking.diagonal[i] = fromFixed(geometrySum[base + i], scale);
                sourceBlocking.offDiagonal[i] = fromFixed(geometrySum[base + 3 + i], scale);
            }
            if (lpvBlockingMean(sourceBlocking) > lpvBlockingMean(blocking)) {
                blocking = sourceBlocking;
                float area = fromFixed(geometrySum[base + 9], scale);
                vec3 albedoArea = vec3(fromFixed(geometrySum[base + 6], scale), fromFixed(geometrySum[base + 7], scale),
                                       fromFixed(geometrySum[base + 8], scale));
                albedo = area > 0.0 ? albedoArea / area : vec3(0.0);
            }
        }
        blocking = lpvClampBlocking(blocking);
        geometry[index].diagonal = blocking.diagonal;  // member by member: buffer and local structs differ in SPIR-V
        geometry[index].offDiagonal = blocking.offDiagonal;
        reflectance[index] = vec4(albedo * lpvBlockingMean(blocking), 0.0);
    }
}
