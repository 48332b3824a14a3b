// World position of a screen point from its clip-space depth (D32, Vulkan's [0, 1]): shared by
// every pass that reads the camera's depth buffer (LPV resolve, VPL gather and extraction, SSDO).
// pixelCentre in pixels of an image of `size` pixels (a texel's centre is its index + 0.5).
#ifndef SCREEN_POSITION_GLSL
#define SCREEN_POSITION_GLSL

vec3 worldPositionAt(mat4 worldFromClip, vec2 pixelCentre, vec2 size, float depth) {
    vec2 ndc = pixelCentre / size * 2.0 - 1.0;
    vec4 world = worldFromClip * vec4(ndc, depth, 1.0);
    return world.xyz / world.w;
}

#endif
