// Bindings shared by every geometry pass (shadow, G-buffer, compose).
// set 0: scene-wide buffers; set 1: one material's textures.
#ifndef SCENE_BINDINGS_GLSL
#define SCENE_BINDINGS_GLSL

#include "gpu_types.h"

layout(set = 0, binding = 0, std430) readonly buffer Views { ViewUniforms views[]; };
layout(set = 0, binding = 1, std430) readonly buffer Vertices { Vertex vertices[]; };
layout(set = 0, binding = 2, std430) readonly buffer Transforms { ObjectTransform transforms[]; };
layout(set = 0, binding = 3, std430) readonly buffer Materials { MaterialParams materials[]; };

layout(set = 1, binding = 0) uniform sampler2D baseColorTexture;
layout(set = 1, binding = 1) uniform sampler2D normalTexture;

layout(push_constant) uniform DrawConstants { DrawPushConstants draw; };

#ifdef FRAGMENT_SHADER
// Base colour with alpha; discards masked-out fragments (alphaMode MASK) in every pass.
vec4 baseColorOrDiscard(MaterialParams material, vec2 uv) {
    vec4 color = material.baseColorFactor;
    if (material.hasBaseColorTexture != 0u) color *= texture(baseColorTexture, uv);
    if (material.alphaMode == ALPHA_MASK && color.a < material.alphaCutoff) discard;
    return color;
}
#endif

#endif
