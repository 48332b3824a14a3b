#version 460
// The lookup grid of one LPV volume (src/passes/lpv_lookup_grid_pass.h): what the resolve and the
// SSDO gather read, [slot][cell] two RGBA32UI texels of half-precision SH (lpv_volume.h):
// - without bins, slot 0 = the accumulated light;
// - with self-exclusion bins, slot b = the light of every bin but b, accumulated[0] -
//   accumulated[1 + b] (subtracted in float, then rounded), so that a receiver of normal bin b
//   reads one grid instead of subtracting its bin at every trilinear corner.
layout(local_size_x = 64) in;

layout(set = 0, binding = 0) uniform samplerBuffer accumulated;  // [slot][cell][channel] texels
layout(set = 0, binding = 1, std430) writeonly buffer LookupGrid { uvec4 lookupGrid[]; };  // [slot][cell][2]

layout(push_constant) uniform Params {
    uint cells;
    uint bins;  // 1, or LPV_NORMAL_BINS
} params;

uvec2 packHalves(vec4 v) { return uvec2(packHalf2x16(v.xy), packHalf2x16(v.zw)); }

void main() {
    uint i = gl_GlobalInvocationID.x;
    if (i >= params.cells * params.bins) return;
    uint slot = i / params.cells;
    uint cell = i - slot * params.cells;
    vec4 value[3];
    for (int c = 0; c < 3; ++c) {
        value[c] = texelFetch(accumulated, int(cell * 3u) + c);
        if (params.bins > 1u) value[c] -= texelFetch(accumulated, int(((1u + slot) * params.cells + cell) * 3u) + c);
    }
    lookupGrid[i * 2u] = uvec4(packHalves(value[0]), packHalves(value[1]));
    lookupGrid[i * 2u + 1u] = uvec4(packHalves(value[2]), 0u, 0u);
}
