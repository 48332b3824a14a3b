#include "renderer/environment_lighting.h"

#include <glm/gtc/packing.hpp>

#include "core/input_error.h"
#include "core/repository_path.h"
#include "core/vk_check.h"
#include "core/vk_context.h"
#include "lpv/sh_environment.h"
#include "lpv/specular_environment.h"

namespace lpv {

namespace {

VkSampler createEnvironmentSampler(VulkanContext& ctx, VkSamplerAddressMode u, float maxLod) {
    VkSamplerCreateInfo info{.sType = VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO,
                             .magFilter = VK_FILTER_LINEAR,
                             .minFilter = VK_FILTER_LINEAR,
                             .mipmapMode = VK_SAMPLER_MIPMAP_MODE_LINEAR,
                             .addressModeU = u,
                             .addressModeV = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE,
                             .addressModeW = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE,
                             .maxLod = maxLod};
    VkSampler sampler;
    VK_CHECK(vkCreateSampler(ctx.device, &info, nullptr, &sampler));
    return sampler;
}

std::vector<uint8_t> halfTexels(const float* values, size_t count) {
    std::vector<uint8_t> bytes(count * sizeof(uint16_t));
    auto* out = reinterpret_cast<uint16_t*>(bytes.data());
    for (size_t i = 0; i < count; ++i) out[i] = glm::packHalf1x16(values[i]);
    return bytes;
}

Image uploadHalfImage(VulkanContext& ctx, VkFormat format, uint32_t width, uint32_t height,
                      const std::vector<std::vector<uint8_t>>& mips, const char* name) {
    Image image = createImage(ctx, ImageDesc{.format = format,
                                             .extent = {width, height, 1},
                                             .usage = VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT,
                                             .mipLevels = uint32_t(mips.size()),
                                             .name = name});
    uploadImageMips(ctx, image, mips);
    return image;
}

}  // namespace

void EnvironmentLighting::create(VulkanContext& ctx, const Config& config) {
    const bool used = parseGiMethod(config.giMethod).ambient && config.ambientEnabled;
    reflections = used && config.ambientReflections;
    std::vector<std::vector<uint8_t>> environmentMips, tableMips;
    uint32_t width = 1, height = 1, tableSize = 1;
    if (used) {
        const std::string path = resolveRepositoryPath(config.ambientEnvironment);
        try {
            FloatRgbImage map = readEnvironmentMap(path, config.ambientEnvironmentEncoding, config.ambientEnvironmentRange);
            LatLongImage image{map.width, map.height, map.rgb};
            radianceSh = projectLatLong(image, path);  // also rejects non-finite texels
            if (reflections) {
                PrefilteredEnvironment env = prefilterEnvironment(map);
                width = env.width;
                height = env.height;
                for (const std::vector<glm::vec3>& level : env.levels) {
                    std::vector<float> rgba;
                    rgba.reserve(level.size() * 4);
                    for (const glm::vec3& texel : level) rgba.insert(rgba.end(), {texel.r, texel.g, texel.b, 1.0f});
                    environmentMips.push_back(halfTexels(rgba.data(), rgba.size()));
                }
                // The same for every map: computed once per process, not per resize or rebuild.
                static const std::vector<float> table = specularAlbedoTable(kSpecularAlbedoTableSize);
                tableSize = kSpecularAlbedoTableSize;
                tableMips.push_back(halfTexels(table.data(), table.size()));
            }
        } catch (const InputError& e) {
            throw InputError("ambient.environment: " + e.text);
        }
    }
    if (!reflections) {
        const float zero[4] = {0.0f, 0.0f, 0.0f, 0.0f};
        environmentMips = {halfTexels(zero, 4)};
        tableMips = {halfTexels(zero, 1)};
    }
    prefiltered = uploadHalfImage(ctx, VK_FORMAT_R16G16B16A16_SFLOAT, width, height, environmentMips,
                                  "the prefiltered environment map");
    specularAlbedo = uploadHalfImage(ctx, VK_FORMAT_R16_SFLOAT, tableSize, tableSize, tableMips, "the specular albedo table");
    prefilteredSampler = createEnvironmentSampler(ctx, VK_SAMPLER_ADDRESS_MODE_REPEAT, float(prefiltered.mipLevels - 1));
    tableSampler = createEnvironmentSampler(ctx, VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE, 0.0f);
}

void EnvironmentLighting::destroy(VulkanContext& ctx) {
    destroyImage(ctx, prefiltered);
    destroyImage(ctx, specularAlbedo);
    if (prefilteredSampler) vkDestroySampler(ctx.device, prefilteredSampler, nullptr);
    if (tableSampler) vkDestroySampler(ctx.device, tableSampler, nullptr);
    *this = {};  // destroying twice (a failed rebuild's clean-up) is harmless
}

gpu::ComposeParams EnvironmentLighting::composeParams(const Config& config) const {
    return gpu::ComposeParams{.flags = reflections ? COMPOSE_ENVIRONMENT_SPECULAR : 0u,
                              .environmentIntensity = config.ambientIntensity,
                              .environmentMaxLod = float(prefiltered.mipLevels - 1),
                              .albedoTableSize = float(specularAlbedo.extent.width)};
}

uint64_t EnvironmentLighting::memoryBytes() const {
    return prefiltered.memoryBytes + specularAlbedo.memoryBytes;
}

}  // namespace lpv
