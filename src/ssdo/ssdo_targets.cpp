#include "ssdo/ssdo_targets.h"

#include "core/vk_context.h"

#include <stdexcept>

namespace lpv {

namespace {

// TRANSFER_DST: the frame copies the temporal accumulation's output over the results.
constexpr VkImageUsageFlags kUsage = VK_IMAGE_USAGE_STORAGE_BIT | VK_IMAGE_USAGE_SAMPLED_BIT |
                                     VK_IMAGE_USAGE_TRANSFER_SRC_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT;

Image image2D(VulkanContext& ctx, VkFormat format, uint32_t width, uint32_t height) {
    return createImage(ctx, {.format = format, .extent = {width, height, 1}, .usage = kUsage});
}

// The sizes, and with factor > 1 the downsampled G-buffer.
SsdoTargets gbufferAt(VulkanContext& ctx, uint32_t width, uint32_t height, uint32_t factor) {
    SsdoTargets t;
    t.width = width;
    t.height = height;
    t.factor = factor;
    t.lowWidth = (width + factor - 1) / factor;
    t.lowHeight = (height + factor - 1) / factor;
    if (factor > 1) {
        t.depth = image2D(ctx, kSsdoDepthFormat, t.lowWidth, t.lowHeight);
        t.normal = image2D(ctx, kSsdoFormat, t.lowWidth, t.lowHeight);
        t.light = image2D(ctx, kSsdoFormat, t.lowWidth, t.lowHeight);
        t.albedo = image2D(ctx, kSsdoFormat, t.lowWidth, t.lowHeight);
    }
    return t;
}

}  // namespace

SsdoTargets createSsdoTargets(VulkanContext& ctx, uint32_t width, uint32_t height, uint32_t factor, bool blur) {
    if (factor != 1 && factor != 2 && factor != 4) throw std::invalid_argument("SSDO resolution factor must be 1, 2 or 4");
    SsdoTargets t = gbufferAt(ctx, width, height, factor);
    t.blur = blur;
    for (uint32_t i = 0; i < kSsdoOutputCount; ++i) {
        t.raw[i] = image2D(ctx, kSsdoFormat, t.lowWidth, t.lowHeight);
        if (blur) {
            t.scratch[i] = image2D(ctx, kSsdoFormat, t.lowWidth, t.lowHeight);
            t.blurred[i] = image2D(ctx, kSsdoFormat, t.lowWidth, t.lowHeight);
        }
        if (factor > 1) t.full[i] = image2D(ctx, kSsdoFormat, width, height);
    }
    return t;
}

SsdoTargets createDownsampledGbuffer(VulkanContext& ctx, uint32_t width, uint32_t height, uint32_t factor) {
    if (factor != 2 && factor != 4) throw std::invalid_argument("a downsampled G-buffer needs factor 2 or 4");
    SsdoTargets t = gbufferAt(ctx, width, height, factor);
    t.blur = false;
    return t;
}

void destroySsdoTargets(VulkanContext& ctx, SsdoTargets& t) {
    for (Image* image : {&t.depth, &t.normal, &t.light, &t.albedo})
        if (image->image) destroyImage(ctx, *image);
    for (uint32_t i = 0; i < kSsdoOutputCount; ++i)
        for (Image* image : {&t.raw[i], &t.scratch[i], &t.blurred[i], &t.full[i]})
            if (image->image) destroyImage(ctx, *image);
    t = {};
}

uint64_t ssdoTargetBytes(const SsdoTargets& t) {
    uint64_t bytes = t.depth.memoryBytes + t.normal.memoryBytes + t.light.memoryBytes + t.albedo.memoryBytes;
    for (uint32_t i = 0; i < kSsdoOutputCount; ++i)
        bytes += t.raw[i].memoryBytes + t.scratch[i].memoryBytes + t.blurred[i].memoryBytes + t.full[i].memoryBytes;
    return bytes;
}

uint64_t plannedSsdoTargetBytes(uint32_t width, uint32_t height, uint32_t factor, bool blur, bool gbufferOnly) {
    const uint64_t low = uint64_t((width + factor - 1) / factor) * ((height + factor - 1) / factor);
    const uint64_t full = uint64_t(width) * height;
    const uint64_t texel = formatTexelBytes(kSsdoFormat);
    uint64_t bytes = factor > 1 ? low * (formatTexelBytes(kSsdoDepthFormat) + 3 * texel) : 0;  // the G-buffer
    if (!gbufferOnly) bytes += kSsdoOutputCount * ((blur ? 3 : 1) * low * texel + (factor > 1 ? full * texel : 0));
    return bytes;
}

void writeImageArrays(VulkanContext& ctx, VkDescriptorSet set, uint32_t sourceBinding, uint32_t destinationBinding,
                      VkSampler sampler, const std::vector<const Image*>& sources,
                      const std::vector<const Image*>& destinations, uint32_t slots) {
    std::vector<VkDescriptorImageInfo> sampled(slots), storage(slots);
    for (uint32_t i = 0; i < slots; ++i) {
        size_t used = i < sources.size() ? i : 0;
        sampled[i] = {sampler, sources[used]->view, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
        storage[i] = {VK_NULL_HANDLE, destinations[used]->view, VK_IMAGE_LAYOUT_GENERAL};
    }
    VkWriteDescriptorSet writes[2] = {{.sType = VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET,
                                       .dstSet = set,
                                       .dstBinding = sourceBinding,
                                       .descriptorCount = slots,
                                       .descriptorType = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER,
                                       .pImageInfo = sampled.data()},
                                      {.sType = VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET,
                                       .dstSet = set,
                                       .dstBinding = destinationBinding,
                                       .descriptorCount = slots,
                                       .descriptorType = VK_DESCRIPTOR_TYPE_STORAGE_IMAGE,
                                       .pImageInfo = storage.data()}};
    vkUpdateDescriptorSets(ctx.device, 2, writes, 0, nullptr);
}

}  // namespace lpv
