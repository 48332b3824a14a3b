#include "passes/ssdo_pass.h"

#include <algorithm>
#include <cstring>

#include "core/resource_sync.h"
#include "core/vk_check.h"
#include "core/vk_context.h"
#include "core/vk_pipeline.h"
#include "lpv_types.h"

// The std140 layout ssdo.comp.glsl assumes: ViewUniforms (224), 9 vec4, two 16-byte groups.
static_assert(sizeof(gpu::SsdoUniforms) == 224 + 9 * 16 + 48 + SSDO_PATTERN_COUNT * SSDO_MAX_SAMPLES * 16);
static_assert(offsetof(gpu::SsdoUniforms, radius) == 224 + 9 * 16);

namespace lpv {

namespace {

constexpr uint32_t kGroupSize = 8;  // local_size_x/y of ssdo.comp

enum Binding : uint32_t {
    kParams = 0,
    kDepth = 1,
    kNormal = 2,
    kLight = 3,
    kAlbedo = 4,
    kFirstOutput = 5,
    kLpvParams = 5 + kSsdoOutputCount,
    kLpvLookupGrids = 6 + kSsdoOutputCount,
};

}  // namespace

gpu::SsdoUniforms ssdoUniformsFor(const gpu::ViewUniforms& view, const SsdoSettings& settings, uint32_t factor) {
    gpu::SsdoUniforms u{};
    u.view = view;
    for (int i = 0; i < 9; ++i) u.ambientSh[i] = glm::vec4(settings.ambient.c[i], 0.0f);
    u.radius = settings.radius;
    u.bounceStrength = settings.bounceStrength;
    u.ambientIntensity = settings.ambientIntensity;
    u.sampleCount = std::clamp(settings.sampleCount, 1u, SSDO_MAX_SAMPLES);
    u.mode = settings.mode;
    u.flags = (settings.bentCone ? SSDO_FLAG_BENT_CONE : 0u) | (settings.gatherLpv ? SSDO_FLAG_LPV_GATHER : 0u);
    u.factor = factor;
    u.hbaoDirections = std::clamp(settings.hbaoDirections, 2u, HBAO_MAX_DIRECTIONS);
    u.hbaoSteps = std::clamp(settings.hbaoSteps, 2u, HBAO_MAX_STEPS);
    u.hbaoSinBias = std::sin(glm::radians(settings.hbaoAngleBiasDeg));
    for (uint32_t p = 0; p < SSDO_PATTERN_COUNT; ++p)
        for (uint32_t k = 0; k < u.sampleCount; ++k) u.samples[p * SSDO_MAX_SAMPLES + k] = gpu::ssdoSample(p, k, u.sampleCount);
    return u;
}

void SsdoPass::create(VulkanContext& ctx, uint32_t maxBindings) {
    const VkShaderStageFlags comp = VK_SHADER_STAGE_COMPUTE_BIT;
    std::vector<BindingDesc> bindings = {{kParams, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, comp},
                                         {kDepth, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, comp},
                                         {kNormal, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, comp},
                                         {kLight, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, comp},
                                         {kAlbedo, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, comp}};
    for (uint32_t i = 0; i < kSsdoOutputCount; ++i)
        bindings.push_back({kFirstOutput + i, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, comp});
    bindings.push_back({kLpvParams, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, comp});
    bindings.push_back({kLpvLookupGrids, VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER, comp, LPV_MAX_CASCADES});
    // Stands in for the parameters (a uniform block) and the lookup grids (RGBA32UI texels).
    placeholder = createBuffer(ctx, sizeof(gpu::LpvResolveParams),
                               VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT | VK_BUFFER_USAGE_UNIFORM_TEXEL_BUFFER_BIT, false);
    createTexelView(ctx, placeholder, VK_FORMAT_R32G32B32A32_UINT, 16);
    program = createComputeProgram(ctx, "ssdo.comp", bindings, 0);
    pool = createDescriptorPoolFor(ctx, bindings, maxBindings);
    sampler = createClampSampler(ctx, false);
}

SsdoPass::Bindings SsdoPass::bind(VulkanContext& ctx, const SsdoSources& sources,
                                  const std::array<Image, kSsdoOutputCount>& outputs) const {
    Bindings b;
    b.set = allocateSet(ctx, pool, program.setLayout);
    b.uniforms = createBuffer(ctx, sizeof(gpu::SsdoUniforms), VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT, true);
    writeBufferDescriptor(ctx, b.set, kParams, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, b.uniforms.buffer);
    const VkDescriptorType sampled = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
    const VkImageLayout readOnly = VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL;
    writeImageDescriptor(ctx, b.set, kDepth, sampled, sources.depth->view, sampler, uses::sampled(*sources.depth).layout);
    writeImageDescriptor(ctx, b.set, kNormal, sampled, sources.normal->view, sampler, readOnly);
    writeImageDescriptor(ctx, b.set, kLight, sampled, sources.light->view, sampler, readOnly);
    writeImageDescriptor(ctx, b.set, kAlbedo, sampled, sources.albedo->view, sampler, readOnly);
    b.io.images = {{sources.depth, uses::sampled(*sources.depth)},
                   {sources.normal, uses::kSampled},
                   {sources.light, uses::kSampled},
                   {sources.albedo, uses::kSampled}};
    for (uint32_t i = 0; i < kSsdoOutputCount; ++i) {
        writeImageDescriptor(ctx, b.set, kFirstOutput + i, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, outputs[i].view,
                             VK_NULL_HANDLE, VK_IMAGE_LAYOUT_GENERAL);
        b.outputs[i] = &outputs[i];
        b.io.images.push_back({&outputs[i], uses::kStorageImageWrite});
    }
    bindLpv(ctx, b, nullptr, {});
    return b;
}

void SsdoPass::bindLpv(VulkanContext& ctx, Bindings& b, const Buffer* resolveParams,
                       const std::vector<const Buffer*>& lookupGrids) const {
    writeBufferDescriptor(ctx, b.set, kLpvParams, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER,
                          resolveParams ? resolveParams->buffer : placeholder.buffer);
    // Slots past the last cascade repeat it; the shader never reads past cascadeCount.
    std::vector<VkBufferView> cascades;
    b.io.buffers.clear();
    for (const Buffer* buffer : lookupGrids) {
        cascades.push_back(buffer->texelView);
        b.io.buffers.push_back({buffer, uses::kTexelRead});
    }
    if (cascades.empty()) cascades.push_back(placeholder.texelView);
    writeTexelBufferArrayDescriptor(ctx, b.set, kLpvLookupGrids, cascades, LPV_MAX_CASCADES);
}

void SsdoPass::record(const PassRecorder& rec, const Bindings& b, const gpu::SsdoUniforms& uniforms) const {
    std::memcpy(b.uniforms.mapped, &uniforms, sizeof(uniforms));
    rec.use(b.io);
    const VkExtent3D extent = b.outputs[0]->extent;
    dispatchCompute2D(rec.cmd(), program, b.set, extent.width, extent.height, kGroupSize);
}

void SsdoPass::destroyBindings(VulkanContext& ctx, Bindings& b) const {
    destroyBuffer(ctx, b.uniforms);
    b = {};  // the set is freed with the pool
}

void SsdoPass::destroy(VulkanContext& ctx) {
    destroyBuffer(ctx, placeholder);
    vkDestroySampler(ctx.device, sampler, nullptr);
    destroyComputeProgram(ctx, program);
    vkDestroyDescriptorPool(ctx.device, pool, nullptr);
    *this = {};
}

}  // namespace lpv
