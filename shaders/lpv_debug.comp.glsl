#version 460
#extension GL_GOOGLE_include_directive : require
// LPV debug views, drawn over the tone-mapped output (docs/LPV.md):
//   rsm_flux, rsm_normal, rsm_position: RSM layer 0 (the first spot or directional light),
//     letterboxed; flux shown as radiosity flux / area through x / (1 + x), normals as n/2 + 1/2,
//     positions normalised to the scene bounds.
//   lpv_slice: one z slice of one cascade's accumulated SH, one coefficient, colour channels as
//     R, G, B on a signed log scale: 0.5 is zero, 0.5 +- 0.5 log10(1 + 1e4 |v|) / 6.
//   geometry_slice: the same slice of the geometry volume: mean blocking as brightness, tinted by
//     the reflected albedo where multiple bounces have one.
#include "gpu_types.h"
#include "lpv_types.h"
#include "lpv_blocking.h"
#include "color.h"

layout(local_size_x = 8, local_size_y = 8) in;

layout(set = 0, binding = 0) uniform sampler2DArray rsmPositionArea;
layout(set = 0, binding = 1) uniform sampler2DArray rsmNormal;
layout(set = 0, binding = 2) uniform sampler2DArray rsmFlux;
layout(set = 0, binding = 3, std430) readonly buffer Accumulated { vec4 accumulated[]; };  // [cell][channel]
layout(set = 0, binding = 4, std430) readonly buffer Geometry { LpvBlocking geometry[]; };
layout(set = 0, binding = 5, std430) readonly buffer Reflectance { vec4 reflectance[]; };
layout(set = 0, binding = 6, rgba8) uniform writeonly image2D displayImage;

layout(push_constant) uniform Push { LpvDebugParams params; };

float signedLog(float v) { return 0.5 + 0.5 * sign(v) * clamp(log(1.0 + 1e4 * abs(v)) / log(10.0) / 6.0, 0.0, 1.0); }

void main() {
    ivec2 p = ivec2(gl_GlobalInvocationID.xy);
    if (p.x >= int(params.width) || p.y >= int(params.height)) return;
    // A square panel of the output's height, centred; black around it.
    int side = int(params.height);
    int left = (int(params.width) - side) / 2;
    vec2 uv = (vec2(p.x - left, p.y) + 0.5) / float(side);
    vec3 display = vec3(0.0);
    if (all(greaterThanEqual(uv, vec2(0.0))) && all(lessThan(uv, vec2(1.0)))) {
        if (params.view == DEBUG_VIEW_RSM_FLUX || params.view == DEBUG_VIEW_RSM_NORMAL || params.view == DEBUG_VIEW_RSM_POSITION) {
            vec3 at = vec3(uv, 0.0);
            vec4 positionArea = texture(rsmPositionArea, at);
            if (positionArea.w > 0.0) {
                if (params.view == DEBUG_VIEW_RSM_FLUX) {
                    vec3 radiosity = texture(rsmFlux, at).rgb / positionArea.w;
                    display = srgbEncode(radiosity / (1.0 + radiosity));
                } else if (params.view == DEBUG_VIEW_RSM_NORMAL) {
                    display = texture(rsmNormal, at).xyz * 0.5 + 0.5;
                } else {
                    display = (positionArea.xyz - params.boundsMin) / max(params.boundsMax - params.boundsMin, vec3(1e-6));
                }
            }
        } else {
            int n = params.gridSize;
            // Row 0 at the top shows the largest y.
            ivec3 cell = ivec3(int(uv.x * float(n)), n - 1 - int(uv.y * float(n)), params.slice);
            int index = cell.x + n * (cell.y + n * cell.z);
            if (params.view == DEBUG_VIEW_LPV_SLICE) {
                int k = int(params.coefficient);
                display = vec3(signedLog(accumulated[index * 3 + 0][k]), signedLog(accumulated[index * 3 + 1][k]),
                               signedLog(accumulated[index * 3 + 2][k]));
            } else {
                vec4 diagonal = geometry[index].diagonal;
                float blocking = (diagonal.x + diagonal.y + diagonal.z) / 3.0;  // lpvBlockingMean
                vec3 tint = blocking > 0.0 && any(greaterThan(reflectance[index].rgb, vec3(0.0))) ? reflectance[index].rgb / blocking : vec3(1.0);
                display = srgbEncode(vec3(blocking) * tint);
            }
        }
    }
    imageStore(displayImage, p, vec4(display, 1.0));
}
