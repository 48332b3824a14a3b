#version 460
#extension GL_GOOGLE_include_directive : require
// Material pass of deferred lighting, full screen: reads the G-buffer's material (diffuse albedo,
// specular colour and roughness) and the accumulated light buffers at this pixel:
//   radiance = albedo * (diffuse light + indirect light) + specular colour * specular light,
// and writes the indirect part, albedo * indirect light, on its own (the indirect AOV).
// With an environment map (ENVIRONMENT_SPECULAR) both also get its specular reflection,
// split-sum image-based lighting (docs/ENVIRONMENT_REFLECTIONS.md):
//   specular colour * prefiltered(reflect(-v, n), roughness) * E(n.v, roughness) * intensity * V
// counted as indirect light like the SH ambient; V, the screen-space visibility the GI combine
// leaves in the indirect buffer's alpha, stands in for specular occlusion.
// The G-buffer pass evaluated the material (textures, alpha test, normal map) once; this pass
// replaced a second geometry pass that sampled the base colour again (docs/BENCHMARKS.md).
#include "gpu_types.h"
#include "include/screen_position.glsl"

layout(set = 0, binding = 0) uniform sampler2D diffuseLight;
layout(set = 0, binding = 1) uniform sampler2D specularLight;
layout(set = 0, binding = 2) uniform sampler2D indirectLight;
// Mip k: the map convolved with the GGX lobe of roughness k / environmentMaxLod (lat-long, u
// repeats, v clamps; the CPU builds it, lpv/specular_environment.h).
layout(set = 0, binding = 3) uniform sampler2D prefilteredEnvironment;
// GGX directional albedo without Fresnel: x = n.v (texel centres at (i + 0.5) / size), y = roughness.
layout(set = 0, binding = 4) uniform sampler2D specularAlbedoTable;
layout(set = 0, binding = 5, std140) uniform ComposeUniforms { ComposeParams compose; };
layout(set = 0, binding = 6, std140) uniform CameraView { ViewUniforms camera; };
layout(set = 0, binding = 7) uniform sampler2D gbufferDepth;
layout(set = 0, binding = 8) uniform sampler2D gbufferNormalSpecPower;
layout(set = 0, binding = 9) uniform sampler2D gbufferAlbedo;
layout(set = 0, binding = 10) uniform sampler2D gbufferSpecularRoughness;

// The environment's reflection is compiled in or out (one pipeline each, chosen by
// COMPOSE_ENVIRONMENT_SPECULAR in compose.flags), not branched on the uniform: with that branch
// around the lookups llvmpipe's resident memory grew by 0.57 MB every frame (measured; not with
// either variant compiled alone).
layout(constant_id = 0) const uint ENVIRONMENT_SPECULAR = 0u;

layout(location = 0) out vec4 outRadiance;
layout(location = 1) out vec4 outIndirectRadiance;

const float PI = 3.14159265358979;

// lpv/sh_environment.h's mapping: u = atan(x, z) / 2 pi from +Z towards +X, v = acos(y) / pi.
vec2 latLongFromDirection(vec3 d) {
    float u = atan(d.x, d.z) / (2.0 * PI);
    return vec2(u < 0.0 ? u + 1.0 : u, acos(clamp(d.y, -1.0, 1.0)) / PI);
}

vec3 environmentSpecular(vec3 n, vec3 worldPosition, float roughness) {
    vec3 v = normalize(camera.cameraPosition.xyz - worldPosition);
    float cosView = clamp(dot(n, v), 1e-4, 1.0);
    vec3 prefiltered = textureLod(prefilteredEnvironment, latLongFromDirection(reflect(-v, n)),
                                  roughness * compose.environmentMaxLod).rgb;
    float size = compose.albedoTableSize;
    float albedo = texture(specularAlbedoTable, vec2(cosView, (roughness * (size - 1.0) + 0.5) / size)).r;
    return prefiltered * (albedo * compose.environmentIntensity);
}

void main() {
    ivec2 pixel = ivec2(gl_FragCoord.xy);
    float depth = texelFetch(gbufferDepth, pixel, 0).r;
    if (depth >= 1.0) discard;  // background: the cleared value stays
    vec4 albedo = texelFetch(gbufferAlbedo, pixel, 0);
    if (abs(albedo.a - GBUFFER_UNLIT) < 0.1) {
        // A point or line without normals: its base colour, unlit (the Khronos sample viewer's
        // reading), counted as direct light.
        outRadiance = vec4(albedo.rgb, 1.0);
        outIndirectRadiance = vec4(0.0, 0.0, 0.0, 1.0);
        return;
    }
    vec3 diffuse = texelFetch(diffuseLight, pixel, 0).rgb;
    vec3 specular = texelFetch(specularLight, pixel, 0).rgb;
    vec4 indirect = texelFetch(indirectLight, pixel, 0);
    vec4 specularRoughness = texelFetch(gbufferSpecularRoughness, pixel, 0);
    vec3 indirectRadiance = albedo.rgb * indirect.rgb;
    if (ENVIRONMENT_SPECULAR != 0u) {
        vec3 n = normalize(texelFetch(gbufferNormalSpecPower, pixel, 0).xyz);
        vec3 worldPosition = worldPositionAt(camera.worldFromClip, vec2(pixel) + 0.5, camera.viewport.xy, depth);
        indirectRadiance += specularRoughness.rgb * environmentSpecular(n, worldPosition, specularRoughness.a) * indirect.a;
    }
    outRadiance = vec4(albedo.rgb * diffuse + indirectRadiance + specularRoughness.rgb * specular, 1.0);
    outIndirectRadiance = vec4(indirectRadiance, 1.0);
}
