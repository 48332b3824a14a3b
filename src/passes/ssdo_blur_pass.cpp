#include "passes/ssdo_blur_pass.h"

#include <cassert>

#include "core/resource_sync.h"
#include "core/vk_check.h"
#include "core/vk_context.h"
#include "core/vk_pipeline.h"
#include "ssdo/ssdo_targets.h"

static_assert(sizeof(gpu::SsdoFilterParams) == 96);  // push constants, within the 128-byte minimum

namespace lpv {

namespace {
constexpr uint32_t kGroupSize = 8;
}

gpu::SsdoFilterParams ssdoFilterParamsFor(const gpu::ViewUniforms& view, float radius, uint32_t factor) {
    gpu::SsdoFilterParams p{};
    p.worldFromClip = view.worldFromClip;
    p.planeSigma = 0.25f * radius;
    p.normalSquarings = 3;
    p.factor = factor;
    p.fullWidth = view.viewport.x;
    p.fullHeight = view.viewport.y;
    return p;
}

void SsdoBlurPass::create(VulkanContext& ctx, uint32_t maxJobs) {
    const VkShaderStageFlags comp = VK_SHADER_STAGE_COMPUTE_BIT;
    const VkDescriptorType sampled = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
    const std::vector<BindingDesc> bindings = {{0, sampled, comp}, {1, sampled, comp}, {2, sampled, comp, kMaxImages},
                                               {3, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, comp, kMaxImages}};
    program = createComputeProgram(ctx, "ssdo_blur.comp", bindings, sizeof(gpu::SsdoFilterParams));
    pool = createDescriptorPoolFor(ctx, bindings, 2 * maxJobs);
    sampler = createClampSampler(ctx, false);
}

SsdoBlurPass::Job SsdoBlurPass::bind(VulkanContext& ctx, const Image& depth, const Image& normal,
                                     const std::vector<const Image*>& sources, const std::vector<const Image*>& scratch,
                                     const std::vector<const Image*>& destinations) const {
    assert(!sources.empty() && sources.size() <= kMaxImages);
    assert(sources.size() == destinations.size() && sources.size() == scratch.size());
    Job job{allocateSet(ctx, pool, program.setLayout), allocateSet(ctx, pool, program.setLayout), scratch, destinations};
    const VkDescriptorType sampled = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
    for (VkDescriptorSet set : {job.horizontal, job.vertical}) {
        writeImageDescriptor(ctx, set, 0, sampled, depth.view, sampler, uses::sampled(depth).layout);
        writeImageDescriptor(ctx, set, 1, sampled, normal.view, sampler, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
    }
    writeImageArrays(ctx, job.horizontal, 2, 3, sampler, sources, scratch, kMaxImages);
    writeImageArrays(ctx, job.vertical, 2, 3, sampler, scratch, destinations, kMaxImages);
    for (PassIo* io : {&job.horizontalIo, &job.verticalIo})
        io->images = {{&depth, uses::sampled(depth)}, {&normal, uses::kSampled}};
    for (size_t i = 0; i < sources.size(); ++i) {
        job.horizontalIo.images.push_back({sources[i], uses::kSampled});
        job.horizontalIo.images.push_back({scratch[i], uses::kStorageImageWrite});
        job.verticalIo.images.push_back({scratch[i], uses::kSampled});
        job.verticalIo.images.push_back({destinations[i], uses::kStorageImageWrite});
    }
    return job;
}

void SsdoBlurPass::record(const PassRecorder& rec, const Job& job, const gpu::SsdoFilterParams& params) const {
    gpu::SsdoFilterParams p = params;
    p.imageCount = uint32_t(job.destinations.size());
    const VkExtent3D e = job.destinations[0]->extent;
    for (uint32_t direction = 0; direction < 2; ++direction) {
        rec.use(direction == 0 ? job.horizontalIo : job.verticalIo);
        p.direction = direction;
        dispatchCompute2D(rec.cmd(), program, direction == 0 ? job.horizontal : job.vertical, e.width, e.height, kGroupSize,
                          &p, sizeof(p));
    }
}

void SsdoBlurPass::destroy(VulkanContext& ctx) {
    vkDestroySampler(ctx.device, sampler, nullptr);
    destroyComputeProgram(ctx, program);
    vkDestroyDescriptorPool(ctx.device, pool, nullptr);
    *this = {};
}

}  // namespace lpv
