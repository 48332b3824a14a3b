#version 460
#extension GL_GOOGLE_include_directive : require
// FXAA on the display image: each pixel from the copy of the frame (shaders/shared/fxaa.h).
#include "gpu_types.h"

layout(local_size_x = 8, local_size_y = 8) in;

layout(set = 0, binding = 0) uniform sampler2D sourceImage;  // the frame before anti-aliasing
layout(set = 0, binding = 1, rgba8) uniform writeonly image2D displayImage;

layout(push_constant) uniform Push { FxaaParams params; };

vec3 fxaaFetch(ivec2 p) {
    return texelFetch(sourceImage, clamp(p, ivec2(0), ivec2(params.width, params.height) - 1), 0).rgb;
}

#include "fxaa.h"

void main() {
    ivec2 p = ivec2(gl_GlobalInvocationID.xy);
    if (p.x >= int(params.width) || p.y >= int(params.height)) return;
    vec3 antialiased = fxaaPixel(p, params.edgeThreshold, params.edgeThresholdMin, params.subpixel);
    imageStore(displayImage, p, vec4(antialiased, 1.0));
}
