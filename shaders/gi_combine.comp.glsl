#version 460
#extension GL_GOOGLE_include_directive : require
// GI combine: writes the indirect light buffer (irradiance / pi, which compose multiplies by the
// albedo) from the parts the selected gi.method uses (docs/SSDO.md, "Composition order"):
//   G = [E_ambient(n) / pi] + [E_lpv / pi] * [V] + [SSAO/SSDO gi]
// The occlusion V multiplies only the GI (the direct light stays in the diffuse light buffer);
// the SSAO/SSDO gi image already holds its occluded ambient and its bounce. Background pixels
// get zero. Alpha carries V (1 without occlusion) to compose, which scales the environment's
// specular reflection by it.
#include "gpu_types.h"
#include "sh.h"

layout(local_size_x = 8, local_size_y = 8) in;

layout(set = 0, binding = 0, std140) uniform Params { GiCombineParams params; };
layout(set = 0, binding = 1) uniform sampler2D gbufferDepth;
layout(set = 0, binding = 2) uniform sampler2D gbufferNormal;
layout(set = 0, binding = 3) uniform sampler2D lpvLight;        // the LPV resolve's E / pi (GENERAL)
layout(set = 0, binding = 4) uniform sampler2D screenSpaceGi;   // rgb GI light, a visibility V
layout(set = 0, binding = 5, rgba16f) uniform writeonly image2D indirectLight;

void main() {
    ivec2 pixel = ivec2(gl_GlobalInvocationID.xy);
    if (pixel.x >= int(params.width) || pixel.y >= int(params.height)) return;
    if (texelFetch(gbufferDepth, pixel, 0).r >= 1.0) {
        imageStore(indirectLight, pixel, vec4(0.0));
        return;
    }
    vec3 light = vec3(0.0);
    if ((params.flags & GI_COMBINE_AMBIENT) != 0u) {
        SH9Color sh;
        for (int i = 0; i < 9; ++i) sh.c[i] = params.ambientSh[i].rgb;
        vec3 normal = normalize(texelFetch(gbufferNormal, pixel, 0).xyz);
        light += max(shIrradiance3(sh, normal), vec3(0.0)) / SH_PI;
    }
    vec4 gi = (params.flags & (GI_COMBINE_SCREEN_SPACE | GI_COMBINE_LPV_OCCLUDED)) != 0u
                  ? texelFetch(screenSpaceGi, pixel, 0)
                  : vec4(0.0, 0.0, 0.0, 1.0);
    if ((params.flags & GI_COMBINE_LPV) != 0u) {
        vec3 lpv = texelFetch(lpvLight, pixel, 0).rgb;
        light += (params.flags & GI_COMBINE_LPV_OCCLUDED) != 0u ? gi.a * lpv : lpv;
    }
    if ((params.flags & GI_COMBINE_SCREEN_SPACE) != 0u) light += gi.rgb;
    imageStore(indirectLight, pixel, vec4(light, gi.a));  // a: the visibility, for compose's specular
}
