#include "passes/ssdo_temporal_pass.h"

#include <cassert>
#include <cstring>

#include "core/resource_sync.h"
#include "core/vk_check.h"
#include "core/vk_context.h"
#include "core/vk_pipeline.h"
#include "ssdo/ssdo_targets.h"

static_assert(sizeof(gpu::SsdoTemporalUniforms) == 3 * 64 + 2 * 16);

namespace lpv {

namespace {
constexpr uint32_t kGroupSize = 8;
constexpr VkImageUsageFlags kUsage =
    VK_IMAGE_USAGE_STORAGE_BIT | VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
}  // namespace

uint64_t SsdoTemporalPass::memoryBytes() const {
    uint64_t bytes = 0;
    for (uint32_t p = 0; p < 2; ++p) {
        bytes += depth[p].memoryBytes;
        for (const Image& image : accumulated[p]) bytes += image.memoryBytes;
    }
    return bytes;
}

void SsdoTemporalPass::create(VulkanContext& ctx, uint32_t width, uint32_t height, uint32_t images) {
    assert(images >= 1 && images <= kMaxImages);
    imageCount = images;
    const VkShaderStageFlags comp = VK_SHADER_STAGE_COMPUTE_BIT;
    const VkDescriptorType sampled = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
    const VkDescriptorType storage = VK_DESCRIPTOR_TYPE_STORAGE_IMAGE;
    const std::vector<BindingDesc> bindings = {{0, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, comp},
                                               {1, sampled, comp},
                                               {2, sampled, comp},
                                               {3, sampled, comp},
                                               {4, sampled, comp, kMaxImages},
                                               {5, sampled, comp, kMaxImages},
                                               {6, storage, comp, kMaxImages},
                                               {7, storage, comp}};
    program = createComputeProgram(ctx, "ssdo_temporal.comp", bindings, 0);
    pool = createDescriptorPoolFor(ctx, bindings, 2);
    sampler = createClampSampler(ctx, false);
    for (uint32_t p = 0; p < 2; ++p) {
        for (uint32_t i = 0; i < images; ++i)
            accumulated[p].push_back(
                createImage(ctx, {.format = kSsdoFormat, .extent = {width, height, 1}, .usage = kUsage}));
        depth[p] = createImage(ctx, {.format = kSsdoDepthFormat, .extent = {width, height, 1}, .usage = kUsage});
        uniforms[p] = createBuffer(ctx, sizeof(gpu::SsdoTemporalUniforms), VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT, true);
        sets[p] = allocateSet(ctx, pool, program.setLayout);
    }
}

void SsdoTemporalPass::bind(VulkanContext& ctx, const Image& depthImage, const Image& normal,
                            const std::vector<const Image*>& sources) {
    assert(sources.size() == imageCount);
    const VkDescriptorType sampled = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
    const VkImageLayout readOnly = VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL;
    for (uint32_t p = 0; p < 2; ++p) {
        VkDescriptorSet set = sets[p];
        std::vector<const Image*> written, read;
        for (uint32_t i = 0; i < imageCount; ++i) {
            written.push_back(&accumulated[p][i]);
            read.push_back(&accumulated[1 - p][i]);
        }
        writeBufferDescriptor(ctx, set, 0, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, uniforms[p].buffer);
        writeImageDescriptor(ctx, set, 1, sampled, depthImage.view, sampler, uses::sampled(depthImage).layout);
        writeImageDescriptor(ctx, set, 2, sampled, normal.view, sampler, readOnly);
        writeImageDescriptor(ctx, set, 3, sampled, depth[1 - p].view, sampler, readOnly);
        // sources -> written (bindings 4 and 6), then the history array (binding 5) on its own.
        writeImageArrays(ctx, set, 4, 6, sampler, sources, written, kMaxImages);
        std::vector<VkDescriptorImageInfo> history(kMaxImages);
        for (uint32_t i = 0; i < kMaxImages; ++i) history[i] = {sampler, read[i < read.size() ? i : 0]->view, readOnly};
        VkWriteDescriptorSet write{.sType = VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET,
                                   .dstSet = set,
                                   .dstBinding = 5,
                                   .descriptorCount = kMaxImages,
                                   .descriptorType = sampled,
                                   .pImageInfo = history.data()};
        vkUpdateDescriptorSets(ctx.device, 1, &write, 0, nullptr);
        writeImageDescriptor(ctx, set, 7, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, depth[p].view, VK_NULL_HANDLE,
                             VK_IMAGE_LAYOUT_GENERAL);
        // The history is sampled even before it is valid (the shader then ignores it).
        io[p].images = {{&depthImage, uses::sampled(depthImage)},
                        {&normal, uses::kSampled},
                        {&depth[1 - p], uses::kSampled},
                        {&depth[p], uses::kStorageImageWrite}};
        for (uint32_t i = 0; i < imageCount; ++i) {
            io[p].images.push_back({sources[i], uses::kSampled});
            io[p].images.push_back({read[i], uses::kSampled});
            io[p].images.push_back({written[i], uses::kStorageImageWrite});
        }
    }
}

void SsdoTemporalPass::record(const PassRecorder& rec, const gpu::ViewUniforms& view,
                              const gpu::ViewUniforms& previousView, float blend, float planeTolerance) {
    gpu::SsdoTemporalUniforms u{};
    u.worldFromClip = view.worldFromClip;
    u.previousClipFromWorld = previousView.clipFromWorld;
    u.previousWorldFromClip = previousView.worldFromClip;
    u.cameraPosition = view.cameraPosition;
    u.blend = blend;
    u.planeTolerance = planeTolerance;
    u.imageCount = imageCount;
    u.historyValid = historyValid ? 1u : 0u;
    std::memcpy(uniforms[current].mapped, &u, sizeof(u));

    rec.use(io[current]);
    const VkExtent3D e = depth[current].extent;
    dispatchCompute2D(rec.cmd(), program, sets[current], e.width, e.height, kGroupSize);
    current = 1 - current;
    historyValid = true;
}

void SsdoTemporalPass::destroy(VulkanContext& ctx) {
    for (uint32_t p = 0; p < 2; ++p) {
        for (Image& image : accumulated[p]) destroyImage(ctx, image);
        destroyImage(ctx, depth[p]);
        destroyBuffer(ctx, uniforms[p]);
    }
    vkDestroySampler(ctx.device, sampler, nullptr);
    destroyComputeProgram(ctx, program);
    vkDestroyDescriptorPool(ctx.device, pool, nullptr);
    *this = {};
}

}  // namespace lpv
