#version 460
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_shader_atomic_float : require
// LPV injection (TECHNIQUES section 4), exactly as the CPU reference (src/lpv/lpv_reference.cpp)
// does it, in three dispatches chosen by params.mode:
//   LPV_INJECT_VPLS:      one invocation per VPL. The VPL moves normalOffsetCells cells along its
//                         normal; its intensity lobe flux / pi * clampedCosine(normal) is added to
//                         the cell it lands in, in the propagation[0] buffer (cleared before), with
//                         float atomics (VPLs outside are dropped). The pass then copies that
//                         buffer to the accumulation (step 0).
//   LPV_INJECT_SURFELS:   one invocation per surfel: its blocking SH (and albedo * area, area) is
//                         added to the geometry cell containing it (the half-cell offset grid),
//                         in the sum of the surfel's source (RSM or G-buffer).
//   LPV_RESOLVE_GEOMETRY: one invocation per cell: of the two sources' sums the one that blocks
//                         more, clamped to [0, 1] in every direction, goes to the geometry buffer;
//                         its mean albedo times its mean blocking (the fraction of arriving light
//                         the cell reflects) to the reflectance buffer.
// Zero-flux VPLs and zero-area surfels (empty RSM texels, background pixels) are skipped.
// Why atomics and not a gather: a gather needs the VPLs binned by cell first (a sort or a counting
// pass), while point injection is one dispatch. The order of the additions varies, so a cell hit
// by several VPLs matches the reference to float rounding.
#include "sh.h"
#include "lpv_types.h"

layout(local_size_x = 64) in;

layout(set = 0, binding = 0, std430) readonly buffer Vpls { LpvVpl vpls[]; };
layout(set = 0, binding = 1, std430) readonly buffer Surfels { LpvSurfel surfels[]; };
layout(set = 0, binding = 2, std430) buffer Injected { float injected[]; };       // propagation[0]: [cell][channel][4]
layout(set = 0, binding = 3, std430) buffer GeometrySum { float geometrySum[]; };  // [source][cell][8]
layout(set = 0, binding = 4, std430) writeonly buffer Geometry { vec4 geometry[]; };        // [cell]
layout(set = 0, binding = 5, std430) writeonly buffer Reflectance { vec4 reflectance[]; };  // [cell]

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
    for (int c = 0; c < 3; ++c) {
        int base = (linearIndex(cell) * 3 + c) * 4;
        vec4 add = lobe * vpl.flux[c];
        for (int i = 0; i < 4; ++i) atomicAdd(injected[base + i], add[i]);
    }
}

// B(w) = min(1, k |n.w|), k = area / cell area, is even in w: its 2-band projection is the constant
// sphere average k / 2 (k <= 1) or 1 - 1 / (2k), whatever the normal (see lpv_reference.h).
void injectSurfel(LpvSurfel surfel) {
    precise vec3 cellCoords = (surfel.position - params.origin) / params.cellSize - 0.5;
    ivec3 cell = ivec3(floor(cellCoords));
    if (!insideGrid(cell) || !(surfel.area > 0.0)) return;
    float k = surfel.area / (params.cellSize * params.cellSize);
    float mean = k <= 1.0 ? 0.5 * k : 1.0 - 0.5 / k;
    int cellCount = params.gridSize * params.gridSize * params.gridSize;
    int base = ((int(surfel.source) * cellCount) + linearIndex(cell)) * LPV_GEOMETRY_SUM_FLOATS;
    // Band 1 is zero, so only c00 is added; the sum keeps 4 coefficients for anisotropic blockers.
    atomicAdd(geometrySum[base], mean / SH_Y00);
    for (int c = 0; c < 3; ++c) atomicAdd(geometrySum[base + 4 + c], surfel.albedo[c] * surfel.area);
    atomicAdd(geometrySum[base + 7], surfel.area);
}

// The reference's clampBlockingSh: shorten band 1 until min over w reaches 0, then scale so the
// maximum is at most 1.
vec4 clampBlocking(vec4 blocking) {
    float mean = SH_Y00 * blocking.x;
    if (!(mean > 0.0)) return vec4(0.0);
    vec3 band1 = blocking.yzw;
    float swing = SH_Y1 * length(band1);
    if (swing > mean) {
        band1 *= mean / swing;
        swing = mean;
    }
    float scale = mean + swing > 1.0 ? 1.0 / (mean + swing) : 1.0;
    return vec4(blocking.x, band1) * scale;
}

void main() {
    int index = int(gl_GlobalInvocationID.x);
    int cellCount = params.gridSize * params.gridSize * params.gridSize;
    if (params.mode == LPV_INJECT_VPLS) {
        if (index < int(params.itemCount)) injectVpl(vpls[index]);
    } else if (params.mode == LPV_INJECT_SURFELS) {
        if (index < int(params.itemCount)) injectSurfel(surfels[index]);
    } else if (params.mode == LPV_RESOLVE_GEOMETRY) {
        if (index >= cellCount) return;
        vec4 blocking = vec4(0.0);
        vec3 albedo = vec3(0.0);
        for (int source = 0; source < LPV_SURFEL_SOURCES; ++source) {
            int base = (source * cellCount + index) * LPV_GEOMETRY_SUM_FLOATS;
            vec4 sourceBlocking = vec4(geometrySum[base], geometrySum[base + 1], geometrySum[base + 2], geometrySum[base + 3]);
            if (sourceBlocking.x > blocking.x) {
                blocking = sourceBlocking;
                float area = geometrySum[base + 7];
                albedo = area > 0.0 ? vec3(geometrySum[base + 4], geometrySum[base + 5], geometrySum[base + 6]) / area : vec3(0.0);
            }
        }
        blocking = clampBlocking(blocking);
        geometry[index] = blocking;
        reflectance[index] = vec4(albedo * (SH_Y00 * blocking.x), 0.0);
    }
}
