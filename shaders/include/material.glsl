// Mapping of glTF pbrMetallicRoughness onto the light pre-pass model (docs/CONVENTIONS.md); the
// albedo and specular colour rules are in shared/material_mapping.h (the CPU uses them too):
//   diffuse albedo  = baseColor * (1 - metallic)                      (Lambert, albedo/pi)
//   specular colour = mix(0.04, baseColor, metallic) * mix(1 - roughness, 1, metallic)
//                     (the dielectric part fades out as it gets fully rough; metals keep it)
//   specular power  = 2 / alpha^2 - 2 with alpha = roughness^2          (Blinn-Phong, normalised)
// so metallic 0 with roughness 1 is purely Lambertian, matching a diffuse path-traced reference.
// At roughness 1 the power is 0 and the normalised lobe exactly 1/pi: the specular part of a
// fully rough material is Lambertian, and it is counted as diffuse albedo (specular colour 0).
// The direct light is the same either way; what changes is that every pass that reads the
// albedo (the RSM's flux, the G-buffer, the indirect and ambient light) sees it. So a fully
// rough metal, the glTF default material, is a diffuse surface of its base colour throughout,
// as it is in the path-traced reference, instead of bouncing and receiving no indirect light.
#ifndef MATERIAL_GLSL
#define MATERIAL_GLSL

#include "material_mapping.h"  // fullyRough, specularLobeColor, diffuseAlbedo, specularColor

const float MAX_SPECULAR_POWER = 8192.0;

float specularPower(float roughness) {
    float alpha = max(roughness * roughness, 1e-3);
    return min(2.0 / (alpha * alpha) - 2.0, MAX_SPECULAR_POWER);
}

// Geometric normal, flipped towards the viewer on back faces, perturbed by the normal map.
vec3 shadingNormal(MaterialParams material, vec3 normal, vec4 tangent, vec2 uv, bool frontFacing) {
    vec3 n = normalize(normal);
    if (!frontFacing) n = -n;
    if (material.hasNormalTexture != 0u && dot(tangent.xyz, tangent.xyz) > 0.0) {
        vec3 t = normalize(tangent.xyz - n * dot(n, tangent.xyz));
        vec3 b = cross(n, t) * (tangent.w < 0.0 ? -1.0 : 1.0);
        vec3 texel = texture(normalTexture, uv).xyz * 2.0 - 1.0;
        texel.xy *= material.normalScale;
        n = normalize(mat3(t, b, n) * texel);
    }
    return n;
}

#endif
