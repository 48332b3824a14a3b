// The glTF pbrMetallicRoughness inputs mapped onto the light pre-pass model's diffuse albedo and
// specular colour (docs/CONVENTIONS.md), shared verbatim by the shaders (include/material.glsl)
// and the CPU (the LPV's scene surfels, src/scene/scene_surfels.cpp), in the common subset of C++
// (glm) and GLSL 4.60:
//   diffuse albedo  = baseColor * (1 - metallic)
//   specular colour = mix(0.04, baseColor, metallic) * mix(1 - roughness, 1, metallic)
// At roughness 1 the normalised Blinn-Phong lobe is exactly 1/pi, so a fully rough material's
// specular part is Lambertian and counted as diffuse albedo (specular colour 0).
#ifndef MATERIAL_MAPPING_H
#define MATERIAL_MAPPING_H

#include "gpu_types.h"

#ifdef __cplusplus
namespace gpu {
using glm::mix;
#endif

LPV_INLINE bool fullyRough(MaterialParams material) { return material.roughness >= 1.0f; }

LPV_INLINE vec3 specularLobeColor(MaterialParams material, vec3 baseColor) {
    float weight = mix(1.0f - material.roughness, 1.0f, material.metallic);
    return mix(vec3(0.04f), baseColor, material.metallic) * weight;
}

LPV_INLINE vec3 diffuseAlbedo(MaterialParams material, vec3 baseColor) {
    vec3 lambert = baseColor * (1.0f - material.metallic);
    return fullyRough(material) ? lambert + specularLobeColor(material, baseColor) : lambert;
}

LPV_INLINE vec3 specularColor(MaterialParams material, vec3 baseColor) {
    return fullyRough(material) ? vec3(0.0f) : specularLobeColor(material, baseColor);
}

#ifdef __cplusplus
}  // namespace gpu
#endif

#endif
