#version 460
#extension GL_GOOGLE_include_directive : require
// Downsampling of the G-buffer for half- and quarter-resolution SSDO: each low-resolution texel
// takes the pixel of its factor x factor block with the FARTHEST depth (as Schneider 2013 recommends:
// the background behind an edge is kept, so occluders do not grow), and that same pixel's normal,
// direct light and albedo, so the four values always describe one surface point; normal.w holds
// that pixel's index in the block (ssdo_filter.glsl ssdoPixelCentre) so that later passes
// reconstruct its position exactly.
#include "gpu_types.h"

layout(local_size_x = 8, local_size_y = 8) in;

layout(set = 0, binding = 0) uniform sampler2D depthTexture;
layout(set = 0, binding = 1) uniform sampler2D normalTexture;
layout(set = 0, binding = 2) uniform sampler2D lightTexture;
layout(set = 0, binding = 3) uniform sampler2D albedoTexture;
layout(set = 0, binding = 4, r32f) uniform writeonly image2D lowDepth;
layout(set = 0, binding = 5, rgba16f) uniform writeonly image2D lowNormal;
layout(set = 0, binding = 6, rgba16f) uniform writeonly image2D lowLight;
layout(set = 0, binding = 7, rgba16f) uniform writeonly image2D lowAlbedo;

layout(push_constant) uniform Push { SsdoFilterParams filterParams; };

void main() {
    ivec2 size = textureSize(depthTexture, 0);
    ivec2 lowSize = imageSize(lowDepth);
    ivec2 pixel = ivec2(gl_GlobalInvocationID.xy);
    if (pixel.x >= lowSize.x || pixel.y >= lowSize.y) return;
    int factor = int(filterParams.factor);
    ivec2 origin = pixel * factor;
    ivec2 farthest = min(origin, size - 1);
    int farthestOffset = 0;
    float farthestDepth = -1.0;
    for (int j = 0; j < factor; ++j) {
        for (int i = 0; i < factor; ++i) {
            ivec2 q = min(origin + ivec2(i, j), size - 1);
            float d = texelFetch(depthTexture, q, 0).r;
            if (d > farthestDepth) {
                farthestDepth = d;
                farthest = q;
                farthestOffset = (q.x - origin.x) + factor * (q.y - origin.y);
            }
        }
    }
    imageStore(lowDepth, pixel, vec4(farthestDepth));
    // normal.w (the specular power, unused by SSDO) carries which pixel of the block was taken.
    imageStore(lowNormal, pixel, vec4(texelFetch(normalTexture, farthest, 0).xyz, float(farthestOffset)));
    imageStore(lowLight, pixel, texelFetch(lightTexture, farthest, 0));
    imageStore(lowAlbedo, pixel, texelFetch(albedoTexture, farthest, 0));
}
