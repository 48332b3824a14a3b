// Bindings shared by every geometry pass (shadow, RSM, G-buffer).
// set 0: scene-wide buffers; set 1: one material's textures.
#ifndef SCENE_BINDINGS_GLSL
#define SCENE_BINDINGS_GLSL

#include "gpu_types.h"

// The scene's buffers are read through texel views, not as storage buffers: on lavapipe a
// storage-buffer load is a loop over the SIMD lanes, a texel fetch is one vector access
// (docs/BENCHMARKS.md, "Storage-buffer loads on lavapipe"). Each struct is a run of texels.
layout(set = 0, binding = 0) uniform samplerBuffer viewTexels;       // ViewUniforms, 14 RGBA32F each
layout(set = 0, binding = 1) uniform samplerBuffer vertexTexels;     // Vertex, 3 RGBA32F each
layout(set = 0, binding = 2) uniform samplerBuffer transformTexels;  // ObjectTransform, 8 RGBA32F each
layout(set = 0, binding = 3) uniform usamplerBuffer materialTexels;  // MaterialParams, 3 RGBA32UI each

Vertex loadVertex(int index) {
    const vec4 a = texelFetch(vertexTexels, 3 * index);
    const vec4 b = texelFetch(vertexTexels, 3 * index + 1);
    Vertex v;
    v.position = a.xyz;
    v.u = a.w;
    v.normal = b.xyz;
    v.v = b.w;
    v.tangent = texelFetch(vertexTexels, 3 * index + 2);
    return v;
}

mat4 loadMat4(samplerBuffer texels, int first) {
    return mat4(texelFetch(texels, first), texelFetch(texels, first + 1), texelFetch(texels, first + 2),
                texelFetch(texels, first + 3));
}

mat4 loadWorldFromObject(uint transformIndex) { return loadMat4(transformTexels, 8 * int(transformIndex)); }
mat4 loadNormalFromObject(uint transformIndex) { return loadMat4(transformTexels, 8 * int(transformIndex) + 4); }
mat4 loadClipFromWorld(uint viewIndex) { return loadMat4(viewTexels, 14 * int(viewIndex)); }
vec3 loadCameraPosition(uint viewIndex) { return texelFetch(viewTexels, 14 * int(viewIndex) + 12).xyz; }

MaterialParams loadMaterial(uint materialIndex) {
    const int first = 3 * int(materialIndex);
    const uvec4 b = texelFetch(materialTexels, first + 1);
    const uvec4 c = texelFetch(materialTexels, first + 2);
    MaterialParams m;
    m.baseColorFactor = uintBitsToFloat(texelFetch(materialTexels, first));
    m.metallic = uintBitsToFloat(b.x);
    m.roughness = uintBitsToFloat(b.y);
    m.alphaCutoff = uintBitsToFloat(b.z);
    m.alphaMode = b.w;
    m.hasBaseColorTexture = c.x;
    m.hasNormalTexture = c.y;
    m.normalScale = uintBitsToFloat(c.z);
    m.pad0 = c.w;
    return m;
}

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
