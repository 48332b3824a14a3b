#version 460
#extension GL_GOOGLE_include_directive : require
#define FRAGMENT_SHADER
// Material pass of deferred lighting (the second geometry pass): reads the accumulated light
// buffers at this pixel and applies the material:
//   radiance = albedo * (diffuse light + indirect light) + specular colour * specular light,
// and writes the indirect part, albedo * indirect light, on its own (the indirect AOV).
// With an environment map (COMPOSE_ENVIRONMENT_SPECULAR) both also get its specular reflection,
// split-sum image-based lighting (docs/ENVIRONMENT_REFLECTIONS.md):
//   specular colour * prefiltered(reflect(-v, n), roughness) * E(n.v, roughness) * intensity * V
// counted as indirect light like the SH ambient; V, the screen-space visibility the GI combine
// leaves in the indirect buffer's alpha, stands in for specular occlusion.
#include "include/scene_bindings.glsl"
#include "include/material.glsl"

layout(set = 2, binding = 0) uniform sampler2D diffuseLight;
layout(set = 2, binding = 1) uniform sampler2D specularLight;
layout(set = 2, binding = 2) uniform sampler2D indirectLight;
// Mip k: the map convolved with the GGX lobe of roughness k / environmentMaxLod (lat-long, u
// repeats, v clamps; the CPU builds it, lpv/specular_environment.h).
layout(set = 2, binding = 3) uniform sampler2D prefilteredEnvironment;
// GGX directional albedo without Fresnel: x = n.v (texel centres at (i + 0.5) / size), y = roughness.
layout(set = 2, binding = 4) uniform sampler2D specularAlbedoTable;
layout(set = 2, binding = 5, std140) uniform ComposeUniforms { ComposeParams compose; };

layout(location = 0) in vec3 inWorldPosition;
layout(location = 1) in vec3 inNormal;
layout(location = 2) in vec2 inUv;
layout(location = 3) in vec4 inTangent;
layout(location = 4) flat in MaterialParams material;  // geometry.vert

layout(location = 0) out vec4 outRadiance;
layout(location = 1) out vec4 outIndirectRadiance;

const float PI = 3.14159265358979;

// lpv/sh_environment.h's mapping: u = atan(x, z) / 2 pi from +Z towards +X, v = acos(y) / pi.
vec2 latLongFromDirection(vec3 d) {
    float u = atan(d.x, d.z) / (2.0 * PI);
    return vec2(u < 0.0 ? u + 1.0 : u, acos(clamp(d.y, -1.0, 1.0)) / PI);
}

vec3 environmentSpecular(MaterialParams material) {
    vec3 n = shadingNormal(material, inNormal, inTangent, inUv, gl_FrontFacing);
    vec3 v = normalize(loadCameraPosition(draw.viewIndex) - inWorldPosition);
    float cosView = clamp(dot(n, v), 1e-4, 1.0);
    float roughness = clamp(material.roughness, 0.0, 1.0);
    vec3 prefiltered = textureLod(prefilteredEnvironment, latLongFromDirection(reflect(-v, n)),
                                  roughness * compose.environmentMaxLod).rgb;
    float size = compose.albedoTableSize;
    float albedo = texture(specularAlbedoTable, vec2(cosView, (roughness * (size - 1.0) + 0.5) / size)).r;
    return prefiltered * (albedo * compose.environmentIntensity);
}

void main() {
    vec4 baseColor = baseColorOrDiscard(material, inUv);
    if (draw.passIndex == DRAW_PASS_POINTS_AND_LINES && dot(inNormal, inNormal) == 0.0) {
        // A point or line without normals: its base colour, unlit (the Khronos sample viewer's
        // reading), counted as direct light.
        outRadiance = vec4(baseColor.rgb, 1.0);
        outIndirectRadiance = vec4(0.0, 0.0, 0.0, 1.0);
        return;
    }
    ivec2 pixel = ivec2(gl_FragCoord.xy);
    vec3 diffuse = texelFetch(diffuseLight, pixel, 0).rgb;
    vec3 specular = texelFetch(specularLight, pixel, 0).rgb;
    vec4 indirect = texelFetch(indirectLight, pixel, 0);
    vec3 albedo = diffuseAlbedo(material, baseColor.rgb);
    vec3 specularTint = specularColor(material, baseColor.rgb);
    vec3 indirectRadiance = albedo * indirect.rgb;
    if ((compose.flags & COMPOSE_ENVIRONMENT_SPECULAR) != 0u)
        indirectRadiance += specularTint * environmentSpecular(material) * indirect.a;
    outRadiance = vec4(albedo * diffuse + indirectRadiance + specularTint * specular, 1.0);
    outIndirectRadiance = vec4(indirectRadiance, 1.0);
}
