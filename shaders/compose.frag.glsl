#version 460
#extension GL_GOOGLE_include_directive : require
#define FRAGMENT_SHADER
// Material pass of deferred lighting (the second geometry pass): reads the accumulated light
// buffers at this pixel and applies the material: albedo * diffuse light + specular colour * specular light.
#include "include/scene_bindings.glsl"
#include "include/material.glsl"

layout(set = 2, binding = 0) uniform sampler2D diffuseLight;
layout(set = 2, binding = 1) uniform sampler2D specularLight;

layout(location = 0) in vec3 inWorldPosition;
layout(location = 1) in vec3 inNormal;
layout(location = 2) in vec2 inUv;
layout(location = 3) in vec4 inTangent;

layout(location = 0) out vec4 outRadiance;

void main() {
    MaterialParams material = materials[draw.materialIndex];
    vec4 baseColor = baseColorOrDiscard(material, inUv);
    ivec2 pixel = ivec2(gl_FragCoord.xy);
    vec3 diffuse = texelFetch(diffuseLight, pixel, 0).rgb;
    vec3 specular = texelFetch(specularLight, pixel, 0).rgb;
    vec3 radiance = diffuseAlbedo(material, baseColor.rgb) * diffuse + specularColor(material, baseColor.rgb) * specular;
    outRadiance = vec4(radiance, 1.0);
}
