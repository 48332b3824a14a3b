#include "passes/bloom_pass.h"

#include <algorithm>
#include <string>

#include "core/resource_sync.h"
#include "core/vk_context.h"
#include "core/vk_pipeline.h"

namespace lpv {

std::vector<ImageDesc> bloomLevelDescs(uint32_t width, uint32_t height, uint32_t levelCount) {
    const VkImageUsageFlags usage = VK_IMAGE_USAGE_STORAGE_BIT | VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT |
                                    VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
    std::vector<ImageDesc> descs;
    for (uint32_t i = 0; i < std::max(levelCount, 1u); ++i) {
        width = levelCount == 0 ? 1 : std::max(1u, (width + 1) / 2);
        height = levelCount == 0 ? 1 : std::max(1u, (height + 1) / 2);
        descs.push_back(ImageDesc{.format = VK_FORMAT_R16G16B16A16_SFLOAT,
                                  .extent = {width, height, 1},
                                  .usage = usage,
                                  .name = "bloom level " + std::to_string(i) + " (bloom.levels)"});
    }
    return descs;
}

void BloomPass::create(VulkanContext& ctx, const RenderTargets& t, const Buffer& stats, uint32_t levelCount) {
    const VkShaderStageFlags comp = VK_SHADER_STAGE_COMPUTE_BIT;
    const VkDescriptorType sampled = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
    const VkDescriptorType storage = VK_DESCRIPTOR_TYPE_STORAGE_IMAGE;
    for (const ImageDesc& desc : bloomLevelDescs(t.width, t.height, levelCount)) levels.push_back(createImage(ctx, desc));
    linearSampler = createClampSampler(ctx, false, VK_FILTER_LINEAR);
    if (levelCount == 0) return;

    const std::vector<BindingDesc> downBindings = {{0, sampled, comp}, {1, storage, comp}, {2, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, comp}};
    const std::vector<BindingDesc> upBindings = {{0, sampled, comp}, {1, storage, comp}};
    downsampleProgram = createComputeProgram(ctx, "bloom_downsample.comp", downBindings, sizeof(gpu::BloomParams));
    upsampleProgram = createComputeProgram(ctx, "bloom_upsample.comp", upBindings, sizeof(gpu::BloomParams));
    // One pool for both kinds: levelCount downsample sets and levelCount - 1 upsample sets.
    std::vector<BindingDesc> all = downBindings;
    all.insert(all.end(), upBindings.begin(), upBindings.end());
    pool = createDescriptorPoolFor(ctx, all, levelCount);
    for (uint32_t i = 0; i < levelCount; ++i) {
        VkDescriptorSet set = allocateSet(ctx, pool, downsampleProgram.setLayout);
        if (i == 0) {
            writeImageDescriptor(ctx, set, 0, sampled, t.hdr.view, t.pointSampler, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
        } else {
            writeImageDescriptor(ctx, set, 0, sampled, levels[i - 1].view, t.pointSampler, VK_IMAGE_LAYOUT_GENERAL);
        }
        writeImageDescriptor(ctx, set, 1, storage, levels[i].view, VK_NULL_HANDLE, VK_IMAGE_LAYOUT_GENERAL);
        writeBufferDescriptor(ctx, set, 2, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, stats.buffer);
        downsampleSets.push_back(set);
    }
    for (uint32_t i = 0; i + 1 < levelCount; ++i) {
        VkDescriptorSet set = allocateSet(ctx, pool, upsampleProgram.setLayout);
        writeImageDescriptor(ctx, set, 0, sampled, levels[i + 1].view, linearSampler, VK_IMAGE_LAYOUT_GENERAL);
        writeImageDescriptor(ctx, set, 1, storage, levels[i].view, VK_NULL_HANDLE, VK_IMAGE_LAYOUT_GENERAL);
        upsampleSets.push_back(set);
    }
}

void BloomPass::record(const PassRecorder& rec, const FrameData& frame, const Buffer& stats, float threshold) const {
    if (!enabled()) return;
    const RenderTargets& t = *frame.targets;
    auto params = [](const Image& source, const Image& target, float threshold, bool brightPass) {
        return gpu::BloomParams{.sourceWidth = source.extent.width,
                                .sourceHeight = source.extent.height,
                                .targetWidth = target.extent.width,
                                .targetHeight = target.extent.height,
                                .threshold = threshold,
                                .brightPass = brightPass ? 1u : 0u,
                                .pad0 = 0,
                                .pad1 = 0};
    };
    for (size_t i = 0; i < levels.size(); ++i) {
        const Image& source = i == 0 ? t.hdr : levels[i - 1];
        rec.use({{&source, i == 0 ? uses::kSampled : uses::kSampledGeneral}, {&levels[i], uses::kStorageImageWrite}},
                {{&stats, uses::kUniformRead}});
        const gpu::BloomParams p = params(source, levels[i], threshold, i == 0);
        dispatchCompute2D(rec.cmd(), downsampleProgram, downsampleSets[i], levels[i].extent.width, levels[i].extent.height, 8, &p,
                          sizeof(p));
    }
    for (size_t i = levels.size() - 1; i-- > 0;) {
        rec.use({{&levels[i + 1], uses::kSampledGeneral}, {&levels[i], uses::kStorageImageReadWrite}});
        const gpu::BloomParams p = params(levels[i + 1], levels[i], threshold, false);
        dispatchCompute2D(rec.cmd(), upsampleProgram, upsampleSets[i], levels[i].extent.width, levels[i].extent.height, 8, &p,
                          sizeof(p));
    }
}

void BloomPass::destroy(VulkanContext& ctx) {
    if (enabled()) {
        destroyComputeProgram(ctx, downsampleProgram);
        destroyComputeProgram(ctx, upsampleProgram);
        vkDestroyDescriptorPool(ctx.device, pool, nullptr);
    }
    for (Image& level : levels) destroyImage(ctx, level);
    if (linearSampler != VK_NULL_HANDLE) vkDestroySampler(ctx.device, linearSampler, nullptr);
    *this = {};
}

}  // namespace lpv
