#include "passes/ssdo_upsample_pass.h"

#include <cassert>

#include "core/resource_sync.h"
#include "core/vk_check.h"
#include "core/vk_context.h"
#include "core/vk_pipeline.h"
#include "ssdo/ssdo_targets.h"

namespace lpv {

namespace {
constexpr uint32_t kGroupSize = 8;
constexpr uint32_t kSampledInputs = 4;  // depth, normal, low depth, low normal; then the sources
}  // namespace

void SsdoUpsamplePass::create(VulkanContext& ctx, uint32_t maxJobs) {
    const VkShaderStageFlags comp = VK_SHADER_STAGE_COMPUTE_BIT;
    const VkDescriptorType sampled = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
    std::vector<BindingDesc> bindings;
    for (uint32_t i = 0; i < kSampledInputs; ++i) bindings.push_back({i, sampled, comp});
    bindings.push_back({kSampledInputs, sampled, comp, kMaxImages});
    bindings.push_back({kSampledInputs + 1, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, comp, kMaxImages});
    program = createComputeProgram(ctx, "ssdo_upsample.comp", bindings, sizeof(gpu::SsdoFilterParams));
    pool = createDescriptorPoolFor(ctx, bindings, maxJobs);
    sampler = createClampSampler(ctx, false);
}

SsdoUpsamplePass::Job SsdoUpsamplePass::bind(VulkanContext& ctx, const Image& depth, const Image& normal,
                                             const Image& lowDepth, const Image& lowNormal,
                                             const std::vector<const Image*>& sources,
                                             const std::vector<const Image*>& destinations) const {
    assert(!sources.empty() && sources.size() == destinations.size() && sources.size() <= kMaxImages);
    Job job{allocateSet(ctx, pool, program.setLayout), destinations};
    const VkDescriptorType sampled = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
    const VkImageLayout readOnly = VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL;
    writeImageDescriptor(ctx, job.set, 0, sampled, depth.view, sampler, uses::sampled(depth).layout);
    writeImageDescriptor(ctx, job.set, 1, sampled, normal.view, sampler, readOnly);
    writeImageDescriptor(ctx, job.set, 2, sampled, lowDepth.view, sampler, readOnly);
    writeImageDescriptor(ctx, job.set, 3, sampled, lowNormal.view, sampler, readOnly);
    writeImageArrays(ctx, job.set, kSampledInputs, kSampledInputs + 1, sampler, sources, destinations, kMaxImages);
    job.io.images = {{&depth, uses::sampled(depth)},
                     {&normal, uses::kSampled},
                     {&lowDepth, uses::kSampled},
                     {&lowNormal, uses::kSampled}};
    for (size_t i = 0; i < sources.size(); ++i) {
        job.io.images.push_back({sources[i], uses::kSampled});
        job.io.images.push_back({destinations[i], uses::kStorageImageWrite});
    }
    return job;
}

void SsdoUpsamplePass::record(const PassRecorder& rec, const Job& job, const gpu::SsdoFilterParams& params) const {
    gpu::SsdoFilterParams p = params;
    p.imageCount = uint32_t(job.destinations.size());
    rec.use(job.io);
    const VkExtent3D e = job.destinations[0]->extent;
    dispatchCompute2D(rec.cmd(), program, job.set, e.width, e.height, kGroupSize, &p, sizeof(p));
}

void SsdoUpsamplePass::destroy(VulkanContext& ctx) {
    vkDestroySampler(ctx.device, sampler, nullptr);
    destroyComputeProgram(ctx, program);
    vkDestroyDescriptorPool(ctx.device, pool, nullptr);
    *this = {};
}

}  // namespace lpv
