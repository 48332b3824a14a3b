#version 460
#extension GL_GOOGLE_include_directive : require
#define FRAGMENT_SHADER
// Alpha-masked casters cut their shadows too (alphaMode MASK honoured in every pass).
#include "include/scene_bindings.glsl"

layout(location = 0) in vec2 inUv;

void main() { baseColorOrDiscard(loadMaterial(draw.materialIndex), inUv); }
