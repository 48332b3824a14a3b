#include "core/vk_resources.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <string>

#include "core/input_error.h"
#include "core/vk_check.h"
#include "core/vk_context.h"

namespace lpv {

namespace {

std::atomic<uint64_t> liveAllocations{0};
std::atomic<uint64_t> liveLocalBytes{0};

bool outOfMemory(VkResult result) {
    return result == VK_ERROR_OUT_OF_DEVICE_MEMORY || result == VK_ERROR_OUT_OF_HOST_MEMORY;
}

// Memory for one resource: checked against the single-allocation limit and its heap, and a
// refusal for lack of memory reported as bad input (the resource is too large for this device).
VkDeviceMemory allocateFor(VulkanContext& ctx, const VkMemoryRequirements& req, VkMemoryPropertyFlags flags,
                           const std::string& name) {
    const uint32_t type = ctx.findMemoryType(req.memoryTypeBits, flags);
    const VkDeviceSize heap = ctx.memoryProperties.memoryHeaps[ctx.memoryProperties.memoryTypes[type].heapIndex].size;
    if (ctx.maxMemoryAllocationSize > 0 && req.size > ctx.maxMemoryAllocationSize)
        throw InputError(name + ": " + mebibytesText(req.size) + " in one allocation, over the device's limit of " +
                         mebibytesText(ctx.maxMemoryAllocationSize));
    if (req.size > heap)
        throw InputError(name + ": " + mebibytesText(req.size) + ", more than the device's memory heap of " + mebibytesText(heap));
    VkMemoryAllocateInfo alloc{.sType = VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO, .allocationSize = req.size, .memoryTypeIndex = type};
    VkDeviceMemory memory = VK_NULL_HANDLE;
    VkResult result = vkAllocateMemory(ctx.device, &alloc, nullptr, &memory);
    if (outOfMemory(result))
        throw InputError(name + ": out of memory allocating " + mebibytesText(req.size) + " (" + vkResultName(result) + ")");
    VK_CHECK(result);
    ++liveAllocations;
    return memory;
}

// Handles of destroyed resources are reused by the driver; these ids are not.
uint64_t nextResourceId() {
    static std::atomic<uint64_t> next{1};
    return next++;
}

}  // namespace

void checkImageLimits(const VulkanContext& ctx, const ImageDesc& desc) {
    const VkPhysicalDeviceLimits& limits = ctx.properties.limits;
    const bool cube = (desc.flags & VK_IMAGE_CREATE_CUBE_COMPATIBLE_BIT) != 0;
    const uint32_t largest = std::max({desc.extent.width, desc.extent.height, desc.extent.depth});
    const uint32_t allowed = desc.type == VK_IMAGE_TYPE_3D ? limits.maxImageDimension3D
                             : cube                       ? limits.maxImageDimensionCube
                                                          : limits.maxImageDimension2D;
    auto size = [&] {
        std::string text = std::to_string(desc.extent.width);
        text += 'x';
        text += std::to_string(desc.extent.height);
        if (desc.type == VK_IMAGE_TYPE_3D) {
            text += 'x';
            text += std::to_string(desc.extent.depth);
        }
        return text;
    };
    if (largest > allowed)
        throw InputError(desc.name + ": " + size() + ", over the device's limit of " + std::to_string(allowed) +
                         (cube ? " per cube face" : " per side"));
    if (desc.layers > limits.maxImageArrayLayers)
        throw InputError(desc.name + ": " + std::to_string(desc.layers) + " array layers, over the device's limit of " +
                         std::to_string(limits.maxImageArrayLayers));
}

Buffer createBuffer(VulkanContext& ctx, VkDeviceSize size, VkBufferUsageFlags usage, bool hostVisible,
                    const std::string& name) {
    Buffer result;
    result.size = size;
    result.id = nextResourceId();
    VkBufferCreateInfo info{.sType = VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO,
                            .size = std::max<VkDeviceSize>(size, 16),
                            .usage = usage,
                            .sharingMode = VK_SHARING_MODE_EXCLUSIVE};
    VkResult created = vkCreateBuffer(ctx.device, &info, nullptr, &result.buffer);
    if (outOfMemory(created)) throw InputError(name + ": out of memory creating " + mebibytesText(size));
    VK_CHECK(created);
    VkMemoryRequirements req;
    vkGetBufferMemoryRequirements(ctx.device, result.buffer, &req);
    VkMemoryPropertyFlags flags = hostVisible
                                      ? VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT
                                      : VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT;
    try {
        result.memory = allocateFor(ctx, req, flags, name);
    } catch (...) {
        vkDestroyBuffer(ctx.device, result.buffer, nullptr);
        throw;
    }
    VK_CHECK(vkBindBufferMemory(ctx.device, result.buffer, result.memory, 0));
    result.memoryBytes = req.size;
    result.deviceLocal = !hostVisible;
    if (result.deviceLocal) liveLocalBytes += req.size;
    if (hostVisible) VK_CHECK(vkMapMemory(ctx.device, result.memory, 0, VK_WHOLE_SIZE, 0, &result.mapped));
    return result;
}

uint64_t liveDeviceAllocations() { return liveAllocations.load(); }

uint64_t liveDeviceLocalBytes() { return liveLocalBytes.load(); }

std::string mebibytesText(uint64_t bytes) {
    char text[32];
    std::snprintf(text, sizeof text, "%.1f MiB", double(bytes) / (1024.0 * 1024.0));
    return text;
}

void createTexelView(VulkanContext& ctx, Buffer& buffer, VkFormat format, uint32_t texelBytes) {
    const VkDeviceSize texels = buffer.size / texelBytes;
    const uint32_t limit = ctx.properties.limits.maxTexelBufferElements;
    if (texels > limit)
        throw InputError("a texel view of " + std::to_string(texels) + " texels: over the device's limit of " +
                         std::to_string(limit) + " (maxTexelBufferElements)");
    VkBufferViewCreateInfo info{.sType = VK_STRUCTURE_TYPE_BUFFER_VIEW_CREATE_INFO,
                                .buffer = buffer.buffer,
                                .format = format,
                                .offset = 0,
                                .range = VK_WHOLE_SIZE};
    VK_CHECK(vkCreateBufferView(ctx.device, &info, nullptr, &buffer.texelView));
}

Buffer createVec4TexelBuffer(VulkanContext& ctx, VkDeviceSize size, VkBufferUsageFlags usage, const std::string& name) {
    Buffer buffer = createBuffer(ctx, size, usage | VK_BUFFER_USAGE_UNIFORM_TEXEL_BUFFER_BIT, false, name);
    createTexelView(ctx, buffer, VK_FORMAT_R32G32B32A32_SFLOAT, 16);
    return buffer;
}

void destroyBuffer(VulkanContext& ctx, Buffer& buffer) {
    if (buffer.texelView) vkDestroyBufferView(ctx.device, buffer.texelView, nullptr);
    if (buffer.buffer) vkDestroyBuffer(ctx.device, buffer.buffer, nullptr);
    if (buffer.memory) {
        vkFreeMemory(ctx.device, buffer.memory, nullptr);
        --liveAllocations;
        if (buffer.deviceLocal) liveLocalBytes -= buffer.memoryBytes;
    }
    buffer = {};
}

Buffer createDeviceBufferWithData(VulkanContext& ctx, const void* data, VkDeviceSize size, VkBufferUsageFlags usage) {
    Buffer staging = createBuffer(ctx, size, VK_BUFFER_USAGE_TRANSFER_SRC_BIT, true);
    std::memcpy(staging.mapped, data, size);
    Buffer result = createBuffer(ctx, size, usage | VK_BUFFER_USAGE_TRANSFER_DST_BIT, false);
    ctx.submitAndWait([&](VkCommandBuffer cmd) {
        VkBufferCopy region{.size = size};
        vkCmdCopyBuffer(cmd, staging.buffer, result.buffer, 1, &region);
    });
    destroyBuffer(ctx, staging);
    return result;
}

bool isDepthFormat(VkFormat format) {
    return format == VK_FORMAT_D32_SFLOAT || format == VK_FORMAT_D16_UNORM || format == VK_FORMAT_D24_UNORM_S8_UINT ||
           format == VK_FORMAT_D32_SFLOAT_S8_UINT;
}

VkImageView createImageView(VulkanContext& ctx, const Image& image, VkImageViewType type, uint32_t baseLayer,
                            uint32_t layerCount, uint32_t baseMip, uint32_t mipCount) {
    VkImageViewCreateInfo info{.sType = VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO,
                               .image = image.image,
                               .viewType = type,
                               .format = image.format,
                               .subresourceRange = {image.aspect, baseMip, mipCount, baseLayer, layerCount}};
    VkImageView view;
    VK_CHECK(vkCreateImageView(ctx.device, &info, nullptr, &view));
    return view;
}

Image createImage(VulkanContext& ctx, const ImageDesc& desc) {
    checkImageLimits(ctx, desc);
    Image result;
    result.id = nextResourceId();
    result.format = desc.format;
    result.extent = desc.extent;
    result.mipLevels = desc.mipLevels;
    result.layers = desc.layers;
    result.aspect = isDepthFormat(desc.format) ? VK_IMAGE_ASPECT_DEPTH_BIT : VK_IMAGE_ASPECT_COLOR_BIT;
    VkImageCreateInfo info{.sType = VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO,
                           .flags = desc.flags,
                           .imageType = desc.type,
                           .format = desc.format,
                           .extent = desc.extent,
                           .mipLevels = desc.mipLevels,
                           .arrayLayers = desc.layers,
                           .samples = VK_SAMPLE_COUNT_1_BIT,
                           .tiling = VK_IMAGE_TILING_OPTIMAL,
                           .usage = desc.usage,
                           .sharingMode = VK_SHARING_MODE_EXCLUSIVE,
                           .initialLayout = VK_IMAGE_LAYOUT_UNDEFINED};
    VkResult created = vkCreateImage(ctx.device, &info, nullptr, &result.image);
    if (outOfMemory(created)) throw InputError(desc.name + ": out of memory creating the image");
    VK_CHECK(created);
    VkMemoryRequirements req;
    vkGetImageMemoryRequirements(ctx.device, result.image, &req);
    try {
        result.memory = allocateFor(ctx, req, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT, desc.name);
    } catch (...) {
        vkDestroyImage(ctx.device, result.image, nullptr);
        throw;
    }
    VK_CHECK(vkBindImageMemory(ctx.device, result.image, result.memory, 0));
    result.memoryBytes = req.size;
    liveLocalBytes += req.size;
    result.view = createImageView(ctx, result, desc.viewType, 0, desc.layers, 0, desc.mipLevels);
    return result;
}

void destroyImage(VulkanContext& ctx, Image& image) {
    if (image.view) vkDestroyImageView(ctx.device, image.view, nullptr);
    if (image.image) vkDestroyImage(ctx.device, image.image, nullptr);
    if (image.memory) {
        vkFreeMemory(ctx.device, image.memory, nullptr);
        --liveAllocations;
        liveLocalBytes -= image.memoryBytes;
    }
    image = {};
}

namespace {
void subresourceBarrier(VkCommandBuffer cmd, VkImage image, const VkImageSubresourceRange& range, VkImageLayout oldLayout,
                        VkImageLayout newLayout, VkPipelineStageFlags2 srcStage, VkAccessFlags2 srcAccess,
                        VkPipelineStageFlags2 dstStage, VkAccessFlags2 dstAccess) {
    VkImageMemoryBarrier2 barrier{.sType = VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER_2,
                                  .srcStageMask = srcStage,
                                  .srcAccessMask = srcAccess,
                                  .dstStageMask = dstStage,
                                  .dstAccessMask = dstAccess,
                                  .oldLayout = oldLayout,
                                  .newLayout = newLayout,
                                  .srcQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED,
                                  .dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED,
                                  .image = image,
                                  .subresourceRange = range};
    VkDependencyInfo dep{.sType = VK_STRUCTURE_TYPE_DEPENDENCY_INFO, .imageMemoryBarrierCount = 1, .pImageMemoryBarriers = &barrier};
    vkCmdPipelineBarrier2(cmd, &dep);
}

void imageBarrier(VkCommandBuffer cmd, const Image& image, VkImageLayout oldLayout, VkImageLayout newLayout,
                  VkPipelineStageFlags2 srcStage, VkAccessFlags2 srcAccess, VkPipelineStageFlags2 dstStage,
                  VkAccessFlags2 dstAccess) {
    subresourceBarrier(cmd, image.image, {image.aspect, 0, image.mipLevels, 0, image.layers}, oldLayout, newLayout, srcStage,
                       srcAccess, dstStage, dstAccess);
}

void memoryBarrier(VkCommandBuffer cmd, VkPipelineStageFlags2 srcStage, VkAccessFlags2 srcAccess,
                   VkPipelineStageFlags2 dstStage, VkAccessFlags2 dstAccess) {
    VkMemoryBarrier2 barrier{.sType = VK_STRUCTURE_TYPE_MEMORY_BARRIER_2,
                             .srcStageMask = srcStage,
                             .srcAccessMask = srcAccess,
                             .dstStageMask = dstStage,
                             .dstAccessMask = dstAccess};
    VkDependencyInfo dep{.sType = VK_STRUCTURE_TYPE_DEPENDENCY_INFO, .memoryBarrierCount = 1, .pMemoryBarriers = &barrier};
    vkCmdPipelineBarrier2(cmd, &dep);
}

}  // namespace

void colorImageBarrier(VkCommandBuffer cmd, VkImage image, VkImageLayout oldLayout, VkImageLayout newLayout,
                       VkPipelineStageFlags2 srcStage, VkAccessFlags2 srcAccess, VkPipelineStageFlags2 dstStage,
                       VkAccessFlags2 dstAccess) {
    subresourceBarrier(cmd, image, {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1}, oldLayout, newLayout, srcStage, srcAccess, dstStage,
                       dstAccess);
}

void barrierBeforeTransfer(VkCommandBuffer cmd) {
    memoryBarrier(cmd, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, VK_ACCESS_2_MEMORY_WRITE_BIT, VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT,
                  VK_ACCESS_2_TRANSFER_READ_BIT | VK_ACCESS_2_TRANSFER_WRITE_BIT);
}

void barrierAfterTransfer(VkCommandBuffer cmd) {
    memoryBarrier(cmd, VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT,
                  VK_ACCESS_2_MEMORY_READ_BIT | VK_ACCESS_2_MEMORY_WRITE_BIT);
}

uint32_t mipCountFor(uint32_t width, uint32_t height) {
    return 1 + uint32_t(std::floor(std::log2(double(std::max(width, height)))));
}

uint64_t formatTexelBytes(VkFormat format) {
    switch (format) {
        case VK_FORMAT_R8G8B8A8_UNORM:
        case VK_FORMAT_R8G8B8A8_SRGB:
        case VK_FORMAT_B8G8R8A8_UNORM:
        case VK_FORMAT_B8G8R8A8_SRGB:
        case VK_FORMAT_R32_SFLOAT:
        case VK_FORMAT_D32_SFLOAT: return 4;
        case VK_FORMAT_R16_SFLOAT: return 2;
        case VK_FORMAT_R16G16B16A16_SFLOAT: return 8;
        case VK_FORMAT_R32G32B32A32_SFLOAT:
        case VK_FORMAT_R32G32B32A32_UINT: return 16;
        default: throw std::logic_error("formatTexelBytes: format " + std::to_string(int(format)) + " is not in the table");
    }
}

uint64_t imageDescBytes(const ImageDesc& desc) {
    uint64_t total = 0;
    uint64_t w = desc.extent.width, h = desc.extent.height, d = desc.extent.depth;
    for (uint32_t mip = 0; mip < desc.mipLevels; ++mip) {
        total += w * h * d;
        w = std::max<uint64_t>(w / 2, 1);
        h = std::max<uint64_t>(h / 2, 1);
        d = std::max<uint64_t>(d / 2, 1);
    }
    return total * desc.layers * formatTexelBytes(desc.format);
}

namespace {
void mipBarrier(VkCommandBuffer cmd, const Image& image, uint32_t mip, VkImageLayout oldLayout, VkImageLayout newLayout,
                VkPipelineStageFlags2 srcStage, VkAccessFlags2 srcAccess, VkPipelineStageFlags2 dstStage,
                VkAccessFlags2 dstAccess) {
    subresourceBarrier(cmd, image.image, {VK_IMAGE_ASPECT_COLOR_BIT, mip, 1, 0, 1}, oldLayout, newLayout, srcStage, srcAccess,
                       dstStage, dstAccess);
}
}  // namespace

void uploadTextureWithMips(VulkanContext& ctx, Image& image, const uint8_t* rgba, uint32_t width, uint32_t height) {
    VkDeviceSize size = VkDeviceSize(width) * height * 4;
    Buffer staging = createBuffer(ctx, size, VK_BUFFER_USAGE_TRANSFER_SRC_BIT, true);
    std::memcpy(staging.mapped, rgba, size);
    ctx.submitAndWait([&](VkCommandBuffer cmd) {
        imageBarrier(cmd, image, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_PIPELINE_STAGE_2_NONE, 0,
                     VK_PIPELINE_STAGE_2_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT);
        VkBufferImageCopy copy{.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1}, .imageExtent = {width, height, 1}};
        vkCmdCopyBufferToImage(cmd, staging.buffer, image.image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &copy);
        int32_t w = int32_t(width), h = int32_t(height);
        for (uint32_t mip = 1; mip < image.mipLevels; ++mip) {
            mipBarrier(cmd, image, mip - 1, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                       VK_PIPELINE_STAGE_2_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_2_TRANSFER_BIT,
                       VK_ACCESS_2_TRANSFER_READ_BIT);
            int32_t nw = std::max(1, w / 2), nh = std::max(1, h / 2);
            VkImageBlit blit{.srcSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, mip - 1, 0, 1},
                             .srcOffsets = {{0, 0, 0}, {w, h, 1}},
                             .dstSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, mip, 0, 1},
                             .dstOffsets = {{0, 0, 0}, {nw, nh, 1}}};
            vkCmdBlitImage(cmd, image.image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, image.image,
                           VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &blit, VK_FILTER_LINEAR);
            mipBarrier(cmd, image, mip - 1, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                       VK_PIPELINE_STAGE_2_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_READ_BIT,
                       VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT, VK_ACCESS_2_SHADER_SAMPLED_READ_BIT);
            w = nw;
            h = nh;
        }
        mipBarrier(cmd, image, image.mipLevels - 1, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                   VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, VK_PIPELINE_STAGE_2_TRANSFER_BIT,
                   VK_ACCESS_2_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
                   VK_ACCESS_2_SHADER_SAMPLED_READ_BIT);
    });
    destroyBuffer(ctx, staging);
}

void uploadImageMips(VulkanContext& ctx, Image& image, const std::vector<std::vector<uint8_t>>& mips) {
    VkDeviceSize total = 0;
    for (const std::vector<uint8_t>& mip : mips) total += mip.size();
    Buffer staging = createBuffer(ctx, total, VK_BUFFER_USAGE_TRANSFER_SRC_BIT, true);
    std::vector<VkBufferImageCopy> copies;
    VkDeviceSize offset = 0;
    for (uint32_t k = 0; k < mips.size(); ++k) {
        std::memcpy(static_cast<uint8_t*>(staging.mapped) + offset, mips[k].data(), mips[k].size());
        copies.push_back({.bufferOffset = offset,
                          .imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, k, 0, 1},
                          .imageExtent = {std::max(1u, image.extent.width >> k), std::max(1u, image.extent.height >> k), 1}});
        offset += mips[k].size();
    }
    ctx.submitAndWait([&](VkCommandBuffer cmd) {
        imageBarrier(cmd, image, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_PIPELINE_STAGE_2_NONE, 0,
                     VK_PIPELINE_STAGE_2_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT);
        vkCmdCopyBufferToImage(cmd, staging.buffer, image.image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, uint32_t(copies.size()),
                               copies.data());
        imageBarrier(cmd, image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                     VK_PIPELINE_STAGE_2_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
                     VK_ACCESS_2_SHADER_SAMPLED_READ_BIT);
    });
    destroyBuffer(ctx, staging);
}

std::vector<uint8_t> readbackImage(VulkanContext& ctx, const Image& image, uint32_t bytesPerTexel) {
    VkDeviceSize size = VkDeviceSize(image.extent.width) * image.extent.height * bytesPerTexel;
    Buffer staging = createBuffer(ctx, size, VK_BUFFER_USAGE_TRANSFER_DST_BIT, true);
    ctx.submitAndWait([&](VkCommandBuffer cmd) {
        VkBufferImageCopy copy{.imageSubresource = {image.aspect, 0, 0, 1},
                               .imageExtent = {image.extent.width, image.extent.height, 1}};
        vkCmdCopyImageToBuffer(cmd, image.image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, staging.buffer, 1, &copy);
    });
    std::vector<uint8_t> result(size);
    std::memcpy(result.data(), staging.mapped, size);
    destroyBuffer(ctx, staging);
    return result;
}

std::vector<uint8_t> readbackBuffer(VulkanContext& ctx, const Buffer& buffer) {
    Buffer staging = createBuffer(ctx, buffer.size, VK_BUFFER_USAGE_TRANSFER_DST_BIT, true);
    ctx.submitAndWait([&](VkCommandBuffer cmd) {
        memoryBarrier(cmd, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, VK_ACCESS_2_MEMORY_WRITE_BIT, VK_PIPELINE_STAGE_2_COPY_BIT,
                      VK_ACCESS_2_TRANSFER_READ_BIT);
        VkBufferCopy region{0, 0, buffer.size};
        vkCmdCopyBuffer(cmd, buffer.buffer, staging.buffer, 1, &region);
        memoryBarrier(cmd, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_2_HOST_BIT,
                      VK_ACCESS_2_HOST_READ_BIT);
    });
    std::vector<uint8_t> result(buffer.size);
    std::memcpy(result.data(), staging.mapped, buffer.size);
    destroyBuffer(ctx, staging);
    return result;
}

VkSampler createClampSampler(VulkanContext& ctx, bool compare, VkFilter filter) {
    VkSamplerCreateInfo info{.sType = VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO,
                             .magFilter = compare ? VK_FILTER_LINEAR : filter,
                             .minFilter = compare ? VK_FILTER_LINEAR : filter,
                             .mipmapMode = VK_SAMPLER_MIPMAP_MODE_NEAREST,
                             .addressModeU = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE,
                             .addressModeV = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE,
                             .addressModeW = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE,
                             .compareEnable = compare,
                             .compareOp = VK_COMPARE_OP_LESS_OR_EQUAL,
                             .maxLod = 0.0f,
                             .borderColor = VK_BORDER_COLOR_FLOAT_OPAQUE_WHITE};
    VkSampler sampler;
    VK_CHECK(vkCreateSampler(ctx.device, &info, nullptr, &sampler));
    return sampler;
}

}  // namespace lpv
