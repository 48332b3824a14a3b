// The environment map's light, loaded once per configuration for every consumer: its SH9
// radiance (the diffuse ambient the GI methods add, lpv/sh_environment.h) and, with
// ambient.reflections, its GGX-prefiltered mip chain and the specular albedo table that compose
// reads for the specular reflection (lpv/specular_environment.h, docs/ENVIRONMENT_REFLECTIONS.md).
// Present only when gi.method uses the ambient light and ambient.enabled is on; otherwise the
// SH is zero and compose gets 1x1 placeholders with its flag off.
#pragma once

#include "config/config.h"
#include "core/vk_resources.h"
#include "sh.h"

namespace lpv {

class VulkanContext;

struct EnvironmentLighting {
    gpu::SH9Color radianceSh{};    // zero without an environment
    bool reflections = false;      // whether the images below hold the map (else placeholders)
    Image prefiltered;             // RGBA16F lat-long, mip k = roughness k / (mips - 1)
    Image specularAlbedo;          // R16F, kSpecularAlbedoTableSize^2
    VkSampler prefilteredSampler = VK_NULL_HANDLE;  // trilinear, u repeats, v clamps
    VkSampler tableSampler = VK_NULL_HANDLE;        // bilinear, clamped

    // Reads ambient.environment when the config uses it (InputError "ambient.environment: ..."
    // naming the file when it is missing or malformed), projects it and prefilters it.
    void create(VulkanContext& ctx, const Config& config);
    void destroy(VulkanContext& ctx);
    // The compose pass's uniforms for this config (ambient.intensity is a frame key).
    gpu::ComposeParams composeParams(const Config& config) const;
    uint64_t memoryBytes() const;
};

}  // namespace lpv
