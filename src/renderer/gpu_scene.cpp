#include "renderer/gpu_scene.h"

#include <algorithm>

#include "core/vk_check.h"
#include "core/vk_context.h"
#include "core/vk_pipeline.h"
#include "renderer/memory_plan.h"

namespace lpv {

namespace {

VkSamplerAddressMode addressMode(WrapMode mode) {
    switch (mode) {
        case WrapMode::ClampToEdge: return VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
        case WrapMode::MirroredRepeat: return VK_SAMPLER_ADDRESS_MODE_MIRRORED_REPEAT;
        default: return VK_SAMPLER_ADDRESS_MODE_REPEAT;
    }
}

VkSampler createTextureSampler(VulkanContext& ctx, WrapMode s, WrapMode t, bool nearestMag, float anisotropy) {
    bool anisotropic = anisotropy > 1.0f;
    VkSamplerCreateInfo info{.sType = VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO,
                             .magFilter = nearestMag ? VK_FILTER_NEAREST : VK_FILTER_LINEAR,
                             .minFilter = VK_FILTER_LINEAR,
                             .mipmapMode = VK_SAMPLER_MIPMAP_MODE_LINEAR,
                             .addressModeU = addressMode(s),
                             .addressModeV = addressMode(t),
                             .addressModeW = VK_SAMPLER_ADDRESS_MODE_REPEAT,
                             .anisotropyEnable = anisotropic,
                             .maxAnisotropy = std::min(anisotropy, ctx.properties.limits.maxSamplerAnisotropy),
                             .minLod = 0.0f,
                             .maxLod = VK_LOD_CLAMP_NONE};
    VkSampler sampler;
    VK_CHECK(vkCreateSampler(ctx.device, &info, nullptr, &sampler));
    return sampler;
}

ImageDesc textureDesc(uint32_t width, uint32_t height, bool srgb, const std::string& name) {
    return ImageDesc{.format = srgb ? VK_FORMAT_R8G8B8A8_SRGB : VK_FORMAT_R8G8B8A8_UNORM,
                     .extent = {width, height, 1},
                     .usage = VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT,
                     .mipLevels = mipCountFor(width, height),
                     .name = name};
}

std::string textureName(const Scene& scene, const Texture& texture) { return scene.sourcePath + ": texture " + texture.name; }

Image createTexture(VulkanContext& ctx, const uint8_t* rgba, uint32_t width, uint32_t height, bool srgb,
                    const std::string& name) {
    Image image = createImage(ctx, textureDesc(width, height, srgb, name));
    uploadTextureWithMips(ctx, image, rgba, width, height);
    return image;
}

gpu::MaterialParams materialParams(const Material& m) {
    return gpu::MaterialParams{.baseColorFactor = m.baseColorFactor,
                               .metallic = m.metallic,
                               .roughness = m.roughness,
                               .alphaCutoff = m.alphaCutoff,
                               .alphaMode = m.alphaMode == AlphaMode::Mask ? ALPHA_MASK : ALPHA_OPAQUE,
                               .hasBaseColorTexture = m.baseColorTexture >= 0 ? 1u : 0u,
                               .hasNormalTexture = m.normalTexture >= 0 ? 1u : 0u,
                               .normalScale = m.normalScale,
                               .pad0 = 0};
}

}  // namespace

void planSceneMemory(const Scene& scene, MemoryPlan& plan) {
    plan.addBuffer(scene.sourcePath + ": " + std::to_string(scene.vertices.size()) + " vertices",
                   scene.vertices.size() * sizeof(gpu::Vertex));
    plan.addBuffer(scene.sourcePath + ": " + std::to_string(scene.indices.size()) + " indices",
                   scene.indices.size() * sizeof(uint32_t));
    std::vector<ImageDesc> textures;
    for (const Texture& t : scene.textures) textures.push_back(textureDesc(t.width, t.height, t.srgb, textureName(scene, t)));
    if (!textures.empty()) plan.addImages(std::to_string(textures.size()) + " textures of " + scene.sourcePath, textures);
}

GpuScene uploadScene(VulkanContext& ctx, const Scene& scene, VkDescriptorPool pool, uint32_t maxViews, float anisotropy) {
    GpuScene g;
    // The geometry passes read these through texel views (scene_bindings.glsl); the VPL gather
    // and the LPV's G-buffer surfels do not read them.
    const VkBufferUsageFlags texels = VK_BUFFER_USAGE_UNIFORM_TEXEL_BUFFER_BIT;
    const VkFormat vec4s = VK_FORMAT_R32G32B32A32_SFLOAT;
    g.vertices = createDeviceBufferWithData(ctx, scene.vertices.data(), scene.vertices.size() * sizeof(gpu::Vertex), texels);
    createTexelView(ctx, g.vertices, vec4s, 16);
    g.indices = createDeviceBufferWithData(ctx, scene.indices.data(), scene.indices.size() * sizeof(uint32_t),
                                           VK_BUFFER_USAGE_INDEX_BUFFER_BIT);
    std::vector<gpu::ObjectTransform> transforms;
    for (const glm::mat4& m : scene.worldFromObject) transforms.push_back({m, glm::transpose(glm::inverse(m))});
    if (transforms.empty()) transforms.push_back({glm::mat4(1.0f), glm::mat4(1.0f)});
    g.transforms = createDeviceBufferWithData(ctx, transforms.data(), transforms.size() * sizeof(gpu::ObjectTransform), texels);
    createTexelView(ctx, g.transforms, vec4s, 16);
    std::vector<gpu::MaterialParams> params;
    for (const Material& m : scene.materials) params.push_back(materialParams(m));
    if (params.empty()) params.push_back(materialParams(Material{}));
    g.materials = createDeviceBufferWithData(ctx, params.data(), params.size() * sizeof(gpu::MaterialParams), texels);
    createTexelView(ctx, g.materials, VK_FORMAT_R32G32B32A32_UINT, 16);  // floats and uints: bit-cast in GLSL
    g.maxViews = maxViews;
    // Compute passes that need only the camera read views[0] as a uniform block.
    // (The LPV's VPL extraction reads it as a storage buffer.)
    g.views = createBuffer(ctx, maxViews * sizeof(gpu::ViewUniforms),
                           VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT | texels, true);
    createTexelView(ctx, g.views, vec4s, 16);

    for (const Texture& t : scene.textures) {
        g.textures.push_back(createTexture(ctx, t.rgba.data(), t.width, t.height, t.srgb, textureName(scene, t)));
        g.textureBytes += g.textures.back().memoryBytes;
    }
    const uint8_t white[4] = {255, 255, 255, 255};
    const uint8_t flatNormal[4] = {128, 128, 255, 255};
    g.whiteTexture = createTexture(ctx, white, 1, 1, false, "the white texture");
    g.flatNormalTexture = createTexture(ctx, flatNormal, 1, 1, false, "the flat normal texture");

    const VkShaderStageFlags geometryStages = VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT;
    const VkDescriptorType texelType = VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER;
    g.sceneSetLayout = createSetLayout(ctx, {{0, texelType, geometryStages},
                                             {1, texelType, geometryStages},
                                             {2, texelType, geometryStages},
                                             {3, texelType, geometryStages}});
    g.materialSetLayout = createSetLayout(ctx, {{0, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_SHADER_STAGE_FRAGMENT_BIT},
                                                {1, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_SHADER_STAGE_FRAGMENT_BIT}});
    g.sceneSet = allocateSet(ctx, pool, g.sceneSetLayout);
    writeTexelBufferDescriptor(ctx, g.sceneSet, 0, g.views.texelView);
    writeTexelBufferDescriptor(ctx, g.sceneSet, 1, g.vertices.texelView);
    writeTexelBufferDescriptor(ctx, g.sceneSet, 2, g.transforms.texelView);
    writeTexelBufferDescriptor(ctx, g.sceneSet, 3, g.materials.texelView);

    auto samplerFor = [&](int textureIndex) {
        WrapMode s = WrapMode::Repeat, t = WrapMode::Repeat;
        bool nearest = false;
        if (textureIndex >= 0) {
            const Texture& tex = scene.textures[size_t(textureIndex)];
            s = tex.wrapS;
            t = tex.wrapT;
            nearest = tex.nearestMag;
        }
        auto key = std::make_tuple(s, t, nearest);
        auto it = g.samplers.find(key);
        if (it == g.samplers.end()) it = g.samplers.emplace(key, createTextureSampler(ctx, s, t, nearest, anisotropy)).first;
        return it->second;
    };
    std::vector<Material> materials = scene.materials;
    if (materials.empty()) materials.push_back(Material{});
    for (const Material& m : materials) {
        VkDescriptorSet set = allocateSet(ctx, pool, g.materialSetLayout);
        const Image& base = m.baseColorTexture >= 0 ? g.textures[size_t(m.baseColorTexture)] : g.whiteTexture;
        const Image& normal = m.normalTexture >= 0 ? g.textures[size_t(m.normalTexture)] : g.flatNormalTexture;
        writeImageDescriptor(ctx, set, 0, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, base.view, samplerFor(m.baseColorTexture),
                             VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
        writeImageDescriptor(ctx, set, 1, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, normal.view, samplerFor(m.normalTexture),
                             VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
        g.materialSets.push_back(set);
        g.materialMasked.push_back(m.alphaMode == AlphaMode::Mask);
        g.materialDoubleSided.push_back(m.doubleSided);
    }
    return g;
}

void destroyGpuScene(VulkanContext& ctx, GpuScene& g) {
    destroyBuffer(ctx, g.vertices);
    destroyBuffer(ctx, g.indices);
    destroyBuffer(ctx, g.transforms);
    destroyBuffer(ctx, g.materials);
    destroyBuffer(ctx, g.views);
    for (Image& image : g.textures) destroyImage(ctx, image);
    destroyImage(ctx, g.whiteTexture);
    destroyImage(ctx, g.flatNormalTexture);
    for (auto& [key, sampler] : g.samplers) vkDestroySampler(ctx.device, sampler, nullptr);
    vkDestroyDescriptorSetLayout(ctx.device, g.sceneSetLayout, nullptr);
    vkDestroyDescriptorSetLayout(ctx.device, g.materialSetLayout, nullptr);
    g = {};
}

}  // namespace lpv
