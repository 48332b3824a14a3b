// Specular image-based lighting from the lat-long environment map (the one ambient.environment
// names, mapped as in lpv/sh_environment.h), in Karis' split-sum form (Karis 2013, "Real Shading
// in Unreal Engine 4"; derivation in docs/ENVIRONMENT_REFLECTIONS.md):
//
//   L_spec(v) = integral L(l) f(l, v) (n.l) dl
//            ~ [prefiltered L around r = reflect(-v, n) at roughness] * [specular albedo E(n.v, roughness)]
//
// f is the GGX microfacet BRDF (alpha = roughness^2, separable Smith masking) without its Fresnel
// factor: the material's specular colour (shaders/include/material.glsl) multiplies the result,
// as it multiplies the punctual lights' specular. The first factor is a mip chain: level k holds
// the map convolved with the GGX lobe of roughness k / (levels - 1) under the n = v = r
// assumption, at half the previous level's resolution (a wider lobe needs fewer texels). The
// second is a table of the BRDF's directional albedo with F = 1 (1 for a mirror).
#pragma once

#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "io/image_io.h"

namespace lpv {

// The map convolved per roughness: level k is (width >> k) x (height >> k) linear RGB texels,
// row 0 at the top, for roughness k / (levels.size() - 1).
struct PrefilteredEnvironment {
    uint32_t width = 0, height = 0;  // level 0
    std::vector<std::vector<glm::vec3>> levels;
};

struct PrefilterSettings {
    uint32_t levels = 6;             // roughness 0, 0.2, ..., 1
    uint32_t minBaseWidth = 64;      // a smaller map is resampled up to this (levels need texels)
    uint32_t maxBaseWidth = 512;     // a larger one is filtered down (a mirror at 1 texel per 0.7 degree)
    uint32_t samples = 128;          // GGX samples per texel at roughness 0.2, doubling per level
};

// Level 0: the map resampled to a power-of-two width in [minBaseWidth, maxBaseWidth] (a map
// already that size is copied exactly). Level k >= 1: per texel, `samples` GGX-distributed
// half-vectors around its direction (a Hammersley set), each reflected direction weighted by
// n.l and read from a box-filtered pyramid of level 0 at the level that matches the sample's
// solid angle (filtered importance sampling, Colbert and Krivanek 2007). A constant map stays
// exactly constant. `map` must be 2:1 with finite texels (readEnvironmentMap checks both).
PrefilteredEnvironment prefilterEnvironment(const FloatRgbImage& map, const PrefilterSettings& settings = {});

// Bilinear read of one level at a direction (u wraps, v clamps), and the trilinear read between
// levels at a roughness in [0, 1], as the GPU's textureLod reads the uploaded chain.
glm::vec3 sampleLevel(const PrefilteredEnvironment& env, uint32_t level, glm::vec3 direction);
glm::vec3 samplePrefiltered(const PrefilteredEnvironment& env, glm::vec3 direction, float roughness);

// Directional albedo of the Fresnel-free GGX BRDF: integral of f(l, v) (n.l) dl for a view at
// n.v = cosView, by `samples` importance samples. 1 at roughness 0; below 1 for rough surfaces
// (the masking loses what single scattering does not return).
float ggxSpecularAlbedo(float cosView, float roughness, uint32_t samples = 1024);

// The albedo table the GPU reads: size x size floats, row j = roughness j / (size - 1), column
// i = n.v at (i + 0.5) / size. specularAlbedoLookup reads it bilinearly, as the shader does.
constexpr uint32_t kSpecularAlbedoTableSize = 32;
std::vector<float> specularAlbedoTable(uint32_t size = kSpecularAlbedoTableSize);
float specularAlbedoLookup(const std::vector<float>& table, uint32_t size, float cosView, float roughness);

}  // namespace lpv
