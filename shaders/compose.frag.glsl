#version 460
#extension GL_GOOGLE_include_directive : require
#define FRAGMENT_SHADER
// Material pass of deferred lighting (the second geometry pass): reads the accumulated light
// buffers at this pixel and applies the material:
//   radiance = albedo * (diffuse light + indirect light) + specular colour * specular light,
// and writes the indirect part, albedo * indirect light, on its own (the indirect AOV).
#include "include/scene_bindings.glsl"
#include "include/material.glsl"

layout(set = 2, binding = 0) uniform sampler2D diffuseLight;
layout(set = 2, binding = 1) uniform sampler2D specularLight;
layout(set = 2, binding = 2) uniform sampler2D indirectLight;

layout(location = 0) in vec3 inWorldPosition;
layout(location = 1) in vec3 inNormal;
layout(location = 2) in vec2 inUv;
layout(location = 3) in vec4 inTangent;
layout(location = 4) flat in MaterialParams material;  // geometry.vert

layout(location = 0) out vec4 outRadiance;
layout(location = 1) out vec4 outIndirectRadiance;

void main() {
    vec4 baseColor = baseColorOrDiscard(material, inUv);
    ivec2 pixel = ivec2(gl_FragCoord.xy);
    vec3 diffuse = texelFetch(diffuseLight, pixel, 0).rgb;
    vec3 specular = texelFetch(specularLight, pixel, 0).rgb;
    vec3 indirect = texelFetch(indirectLight, pixel, 0).rgb;
    vec3 albedo = diffuseAlbedo(material, baseColor.rgb);
    vec3 indirectRadiance = albedo * indirect;
    outRadiance = vec4(albedo * diffuse + indirectRadiance + specularColor(material, baseColor.rgb) * specular, 1.0);
    outIndirectRadiance = vec4(indirectRadiance, 1.0);
}
