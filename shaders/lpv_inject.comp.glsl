#version 460
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_shader_atomic_float : require
// LPV injection (TECHNIQUES section 4), exactly as the CPU reference (src/lpv/lpv_reference.cpp)
// does it, in four dispatches chosen by params.mode:
//   LPV_INJECT_VPLS:      one invocation per VPL. The VPL moves normalOffsetCells cells along its
//                         normal; its intensity lobe flux / pi * clampedCosine(normal) is added to
//                         the cell it lands in with float atomics (VPLs outside are dropped).
//   LPV_INJECT_SURFELS:   one invocation per surfel: its blocking SH is added to the geometry cell
//                         containing it (the half-cell offset grid).
//   LPV_RESOLVE_LIGHT:    one invocation per cell: the summed lobes go to propagation[0] (the
//                         first step's input) and to the accumulation target (step 0).
//   LPV_RESOLVE_GEOMETRY: one invocation per cell: the summed blocking, clamped to [0, 1] in
//                         every direction, goes to the geometry image.
// Why atomics into a buffer and not a gather: a gather needs the VPLs binned by cell first (a sort
// or a counting pass), while point injection into a buffer is one dispatch; the buffer keeps the
// reference's layout [channel][cell][coefficient] so a failure can be compared directly. The order
// of the additions varies, so a cell hit by several VPLs matches the reference to float rounding.
#include "sh.h"
#include "lpv_types.h"

layout(local_size_x = 64) in;

layout(set = 0, binding = 0, std430) readonly buffer Vpls { LpvVpl vpls[]; };
layout(set = 0, binding = 1, std430) readonly buffer Surfels { LpvSurfel surfels[]; };
layout(set = 0, binding = 2, std430) buffer LightSum { float lightSum[]; };        // [channel][cell][4]
layout(set = 0, binding = 3, std430) buffer GeometrySum { float geometrySum[]; };  // [cell][4]
layout(set = 0, binding = 4) uniform writeonly image3D injected[3];     // propagation[0][channel]
layout(set = 0, binding = 5) uniform writeonly image3D accumulated[3];  // [channel]
layout(set = 0, binding = 6) uniform writeonly image3D geometry;

layout(push_constant) uniform Push { LpvInjectParams params; };

bool insideGrid(ivec3 cell) {
    return all(greaterThanEqual(cell, ivec3(0))) && all(lessThan(cell, ivec3(params.gridSize)));
}

int linearIndex(ivec3 cell) {
    return cell.x + params.gridSize * (cell.y + params.gridSize * cell.z);
}

ivec3 cellOfLinearIndex(int index) {
    int n = params.gridSize;
    return ivec3(index % n, (index / n) % n, index / (n * n));
}

void injectVpl(LpvVpl vpl) {
    // precise: no fused multiply-add, so a VPL lands in the same cell as on the CPU.
    precise vec3 moved = vpl.position + vpl.normal * (params.normalOffsetCells * params.cellSize);
    precise vec3 cellCoords = (moved - params.origin) / params.cellSize;
    ivec3 cell = ivec3(floor(cellCoords));
    if (!insideGrid(cell)) return;
    vec4 lobe = shClampedCosine2(vpl.normal) / SH_PI;
    int cellCount = params.gridSize * params.gridSize * params.gridSize;
    for (int c = 0; c < 3; ++c) {
        int base = (c * cellCount + linearIndex(cell)) * 4;
        vec4 add = lobe * vpl.flux[c];
        for (int i = 0; i < 4; ++i) atomicAdd(lightSum[base + i], add[i]);
    }
}

// B(w) = min(1, k |n.w|), k = area / cell area, is even in w: its 2-band projection is the constant
// sphere average k / 2 (k <= 1) or 1 - 1 / (2k), whatever the normal (see lpv_reference.h).
void injectSurfel(LpvSurfel surfel) {
    precise vec3 cellCoords = (surfel.position - params.origin) / params.cellSize - 0.5;
    ivec3 cell = ivec3(floor(cellCoords));
    if (!insideGrid(cell)) return;
    float k = surfel.area / (params.cellSize * params.cellSize);
    float mean = k <= 1.0 ? 0.5 * k : 1.0 - 0.5 / k;
    // Band 1 is zero, so only c00 is added; the buffer keeps 4 coefficients for anisotropic blockers.
    atomicAdd(geometrySum[linearIndex(cell) * 4], mean / SH_Y00);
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
    } else if (params.mode == LPV_RESOLVE_LIGHT) {
        if (index >= cellCount) return;
        ivec3 cell = cellOfLinearIndex(index);
        for (int c = 0; c < 3; ++c) {
            int base = (c * cellCount + index) * 4;
            vec4 sh = vec4(lightSum[base], lightSum[base + 1], lightSum[base + 2], lightSum[base + 3]);
            imageStore(injected[c], cell, sh);
            imageStore(accumulated[c], cell, sh);
        }
    } else if (params.mode == LPV_RESOLVE_GEOMETRY) {
        if (index >= cellCount) return;
        int base = index * 4;
        vec4 blocking = vec4(geometrySum[base], geometrySum[base + 1], geometrySum[base + 2], geometrySum[base + 3]);
        imageStore(geometry, cellOfLinearIndex(index), clampBlocking(blocking));
    }
}
