#include "passes/ssdo_downsample_pass.h"

#include <cassert>

#include "core/resource_sync.h"
#include "core/vk_check.h"
#include "core/vk_context.h"
#include "core/vk_pipeline.h"

namespace lpv {

namespace {
constexpr uint32_t kGroupSize = 8;
}

void SsdoDownsamplePass::create(VulkanContext& ctx, uint32_t maxBindings) {
    const VkShaderStageFlags comp = VK_SHADER_STAGE_COMPUTE_BIT;
    const VkDescriptorType sampled = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
    const VkDescriptorType storage = VK_DESCRIPTOR_TYPE_STORAGE_IMAGE;
    const std::vector<BindingDesc> bindings = {{0, sampled, comp}, {1, sampled, comp}, {2, sampled, comp}, {3, sampled, comp},
                                               {4, storage, comp}, {5, storage, comp}, {6, storage, comp}, {7, storage, comp}};
    program = createComputeProgram(ctx, "ssdo_downsample.comp", bindings, sizeof(gpu::SsdoFilterParams));
    pool = createDescriptorPoolFor(ctx, bindings, maxBindings);
    sampler = createClampSampler(ctx, false);
}

SsdoDownsamplePass::Job SsdoDownsamplePass::bind(VulkanContext& ctx, const SsdoSources& sources, const SsdoTargets& t) const {
    assert(t.factor > 1);
    Job job;
    VkDescriptorSet set = job.set = allocateSet(ctx, pool, program.setLayout);
    const VkDescriptorType sampled = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
    const VkImageLayout readOnly = VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL;
    writeImageDescriptor(ctx, set, 0, sampled, sources.depth->view, sampler, uses::sampled(*sources.depth).layout);
    writeImageDescriptor(ctx, set, 1, sampled, sources.normal->view, sampler, readOnly);
    writeImageDescriptor(ctx, set, 2, sampled, sources.light->view, sampler, readOnly);
    writeImageDescriptor(ctx, set, 3, sampled, sources.albedo->view, sampler, readOnly);
    job.io.images = {{sources.depth, uses::sampled(*sources.depth)},
                     {sources.normal, uses::kSampled},
                     {sources.light, uses::kSampled},
                     {sources.albedo, uses::kSampled}};
    const Image* outputs[4] = {&t.depth, &t.normal, &t.light, &t.albedo};
    for (uint32_t i = 0; i < 4; ++i) {
        writeImageDescriptor(ctx, set, 4 + i, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, outputs[i]->view, VK_NULL_HANDLE,
                             VK_IMAGE_LAYOUT_GENERAL);
        job.io.images.push_back({outputs[i], uses::kStorageImageWrite});
    }
    return job;
}

void SsdoDownsamplePass::record(const PassRecorder& rec, const Job& job, const SsdoTargets& t) const {
    rec.use(job.io);
    gpu::SsdoFilterParams params{};
    params.factor = t.factor;
    dispatchCompute2D(rec.cmd(), program, job.set, t.lowWidth, t.lowHeight, kGroupSize, &params, sizeof(params));
}

void SsdoDownsamplePass::destroy(VulkanContext& ctx) {
    vkDestroySampler(ctx.device, sampler, nullptr);
    destroyComputeProgram(ctx, program);
    vkDestroyDescriptorPool(ctx.device, pool, nullptr);
    *this = {};
}

}  // namespace lpv
