#version 460
// Self-exclusion lookup grids (src/passes/lpv_exclusion_pass.h): for each normal bin b, the
// accumulated light of every bin but b, exclusive[b] = accumulated[0] - accumulated[1 + b], so that
// a lookup reads one grid instead of subtracting its bin at every trilinear corner (half the
// loads of the resolve and the SSDO gather; the same float subtraction, so the same result).
layout(local_size_x = 64) in;

layout(set = 0, binding = 0) uniform samplerBuffer accumulated;  // [slot][cell][channel] texels
layout(set = 0, binding = 1, std430) writeonly buffer Exclusive { vec4 exclusive[]; };     // [bin][cell][channel]

layout(push_constant) uniform Params {
    uint valuesPerGrid;  // cells * 3
    uint bins;
} params;

void main() {
    uint i = gl_GlobalInvocationID.x;
    if (i >= params.valuesPerGrid * params.bins) return;
    uint bin = i / params.valuesPerGrid;
    uint value = i - bin * params.valuesPerGrid;
    exclusive[i] = texelFetch(accumulated, int(value)) - texelFetch(accumulated, int((1u + bin) * params.valuesPerGrid + value));
}
