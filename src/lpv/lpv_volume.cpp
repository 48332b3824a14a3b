#include "lpv/lpv_volume.h"

#include <cassert>
#include <cstring>
#include <string>
#include <vector>

#include <glm/gtc/packing.hpp>

#include "core/input_error.h"
#include "core/vk_context.h"

namespace lpv {

namespace {

constexpr VkImageUsageFlags kVolumeUsage = VK_IMAGE_USAGE_STORAGE_BIT | VK_IMAGE_USAGE_SAMPLED_BIT |
                                           VK_IMAGE_USAGE_TRANSFER_SRC_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT;

bool isSupportedFormat(VkFormat format) {
    return format == VK_FORMAT_R32G32B32A32_SFLOAT || format == VK_FORMAT_R16G16B16A16_SFLOAT;
}

Image createVolumeImage(VulkanContext& ctx, int size, VkFormat format) {
    ImageDesc desc;
    desc.format = format;
    desc.extent = {uint32_t(size), uint32_t(size), uint32_t(size)};
    desc.usage = kVolumeUsage;
    desc.type = VK_IMAGE_TYPE_3D;
    desc.viewType = VK_IMAGE_VIEW_TYPE_3D;
    return createImage(ctx, desc);
}

std::vector<Image*> allImages(LpvVolume& volume) {
    std::vector<Image*> images;
    for (auto& set : volume.propagation)
        for (Image& image : set) images.push_back(&image);
    for (Image& image : volume.accumulated) images.push_back(&image);
    images.push_back(&volume.geometry);
    return images;
}

// Everything earlier on the queue is done with the image before the transfer, and the transfer
// is visible to everything after it (the next submission included). Copies run in the transfer
// layouts (GENERAL would do, but the validation layer flags it as slow); the image returns to
// GENERAL afterwards.
void toTransferLayout(VkCommandBuffer cmd, const Image& image, VkImageLayout layout) {
    imageBarrier(cmd, image, VK_IMAGE_LAYOUT_GENERAL, layout, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT,
                 VK_ACCESS_2_MEMORY_WRITE_BIT, VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT,
                 VK_ACCESS_2_TRANSFER_READ_BIT | VK_ACCESS_2_TRANSFER_WRITE_BIT);
}

void backToGeneral(VkCommandBuffer cmd, const Image& image, VkImageLayout layout) {
    imageBarrier(cmd, image, layout, VK_IMAGE_LAYOUT_GENERAL, VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT,
                 VK_ACCESS_2_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT,
                 VK_ACCESS_2_MEMORY_READ_BIT | VK_ACCESS_2_MEMORY_WRITE_BIT);
}

void transferBarrierAfter(VkCommandBuffer cmd) {
    memoryBarrier(cmd, VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                  VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, VK_ACCESS_2_MEMORY_READ_BIT | VK_ACCESS_2_MEMORY_WRITE_BIT);
}

VkBufferImageCopy wholeVolumeCopy(const Image& image) {
    return {.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1}, .imageExtent = image.extent};
}

// Texels in memory order x + N (y + N z), which is the reference's linear index.
void writeTexels(const std::vector<glm::vec4>& texels, VkFormat format, void* destination) {
    if (format == VK_FORMAT_R32G32B32A32_SFLOAT) {
        std::memcpy(destination, texels.data(), texels.size() * sizeof(glm::vec4));
        return;
    }
    auto* halves = static_cast<glm::uint64*>(destination);
    for (size_t i = 0; i < texels.size(); ++i) halves[i] = glm::packHalf4x16(texels[i]);
}

std::vector<glm::vec4> readTexels(const void* source, size_t count, VkFormat format) {
    std::vector<glm::vec4> texels(count);
    if (format == VK_FORMAT_R32G32B32A32_SFLOAT) {
        std::memcpy(texels.data(), source, count * sizeof(glm::vec4));
        return texels;
    }
    const auto* halves = static_cast<const glm::uint64*>(source);
    for (size_t i = 0; i < count; ++i) texels[i] = glm::unpackHalf4x16(halves[i]);
    return texels;
}

void uploadTexels(VulkanContext& ctx, const std::vector<std::pair<const Image*, const std::vector<glm::vec4>*>>& items) {
    std::vector<Buffer> staging;
    for (const auto& [image, texels] : items) {
        assert(texels->size() == size_t(image->extent.width) * image->extent.height * image->extent.depth);
        Buffer buffer = createBuffer(ctx, texels->size() * bytesPerTexel(image->format), VK_BUFFER_USAGE_TRANSFER_SRC_BIT, true);
        writeTexels(*texels, image->format, buffer.mapped);
        staging.push_back(buffer);
    }
    ctx.submitAndWait([&](VkCommandBuffer cmd) {
        const VkImageLayout layout = VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL;
        for (size_t i = 0; i < items.size(); ++i) {
            const Image& image = *items[i].first;
            VkBufferImageCopy region = wholeVolumeCopy(image);
            toTransferLayout(cmd, image, layout);
            vkCmdCopyBufferToImage(cmd, staging[i].buffer, image.image, layout, 1, &region);
            backToGeneral(cmd, image, layout);
        }
    });
    for (Buffer& buffer : staging) destroyBuffer(ctx, buffer);
}

std::vector<std::vector<glm::vec4>> readbackTexels(VulkanContext& ctx, const std::vector<const Image*>& images) {
    std::vector<Buffer> staging;
    for (const Image* image : images) {
        VkDeviceSize texels = VkDeviceSize(image->extent.width) * image->extent.height * image->extent.depth;
        staging.push_back(createBuffer(ctx, texels * bytesPerTexel(image->format), VK_BUFFER_USAGE_TRANSFER_DST_BIT, true));
    }
    ctx.submitAndWait([&](VkCommandBuffer cmd) {
        const VkImageLayout layout = VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL;
        for (size_t i = 0; i < images.size(); ++i) {
            VkBufferImageCopy region = wholeVolumeCopy(*images[i]);
            toTransferLayout(cmd, *images[i], layout);
            vkCmdCopyImageToBuffer(cmd, images[i]->image, layout, staging[i].buffer, 1, &region);
            backToGeneral(cmd, *images[i], layout);
        }
        memoryBarrier(cmd, VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_2_HOST_BIT,
                      VK_ACCESS_2_HOST_READ_BIT);
    });
    std::vector<std::vector<glm::vec4>> result;
    for (size_t i = 0; i < images.size(); ++i) {
        const Image& image = *images[i];
        size_t count = size_t(image.extent.width) * image.extent.height * image.extent.depth;
        result.push_back(readTexels(staging[i].mapped, count, image.format));
        destroyBuffer(ctx, staging[i]);
    }
    return result;
}

}  // namespace

uint32_t bytesPerTexel(VkFormat format) {
    assert(isSupportedFormat(format));
    return format == VK_FORMAT_R32G32B32A32_SFLOAT ? 16u : 8u;
}

uint64_t LpvVolume::shImageBytes() const {
    return 9ull * cellCount() * bytesPerTexel(shFormat);
}

uint64_t LpvVolume::geometryImageBytes() const {
    return uint64_t(cellCount()) * bytesPerTexel(geometryFormat);
}

uint64_t LpvVolume::injectionBufferBytes() const {
    return lightInjection.size + geometryInjection.size;
}

LpvVolume createLpvVolume(VulkanContext& ctx, const LpvVolumeDesc& desc) {
    if (desc.size < 2) throw InputError("lpv grid size " + std::to_string(desc.size) + ": must be at least 2");
    if (!isSupportedFormat(desc.shFormat) || !isSupportedFormat(desc.geometryFormat))
        throw InputError("lpv storage format: only RGBA16F and RGBA32F are supported");
    LpvVolume volume;
    volume.size = desc.size;
    volume.shFormat = desc.shFormat;
    volume.geometryFormat = desc.geometryFormat;
    for (auto& set : volume.propagation)
        for (Image& image : set) image = createVolumeImage(ctx, desc.size, desc.shFormat);
    for (Image& image : volume.accumulated) image = createVolumeImage(ctx, desc.size, desc.shFormat);
    volume.geometry = createVolumeImage(ctx, desc.size, desc.geometryFormat);

    const VkBufferUsageFlags usage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT;
    volume.lightInjection = createBuffer(ctx, 3ull * volume.cellCount() * sizeof(glm::vec4), usage, false);
    volume.geometryInjection = createBuffer(ctx, uint64_t(volume.cellCount()) * sizeof(glm::vec4), usage, false);

    ctx.submitAndWait([&](VkCommandBuffer cmd) {
        const VkClearColorValue zero{};
        const VkImageSubresourceRange range{VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
        for (Image* image : allImages(volume)) {
            imageBarrier(cmd, *image, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_GENERAL, VK_PIPELINE_STAGE_2_NONE, 0,
                         VK_PIPELINE_STAGE_2_CLEAR_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT);
            vkCmdClearColorImage(cmd, image->image, VK_IMAGE_LAYOUT_GENERAL, &zero, 1, &range);
        }
        transferBarrierAfter(cmd);
    });
    return volume;
}

void destroyLpvVolume(VulkanContext& ctx, LpvVolume& volume) {
    for (Image* image : allImages(volume)) destroyImage(ctx, *image);
    destroyBuffer(ctx, volume.lightInjection);
    destroyBuffer(ctx, volume.geometryInjection);
    volume = {};
}

void uploadShGrid(VulkanContext& ctx, const std::array<Image, 3>& images, const ShGrid& grid) {
    for ([[maybe_unused]] const Image& image : images) assert(int(image.extent.width) == grid.placement.size);
    uploadTexels(ctx, {{&images[0], &grid.channels[0]}, {&images[1], &grid.channels[1]}, {&images[2], &grid.channels[2]}});
}

ShGrid readbackShGrid(VulkanContext& ctx, const std::array<Image, 3>& images, const GridPlacement& placement) {
    for ([[maybe_unused]] const Image& image : images) assert(int(image.extent.width) == placement.size);
    std::vector<std::vector<glm::vec4>> texels = readbackTexels(ctx, {&images[0], &images[1], &images[2]});
    ShGrid grid(placement);
    for (int c = 0; c < 3; ++c) grid.channels[c] = std::move(texels[c]);
    return grid;
}

void uploadGeometryGrid(VulkanContext& ctx, const Image& image, const GeometryGrid& geometry) {
    assert(int(image.extent.width) == geometry.placement.size);
    uploadTexels(ctx, {{&image, &geometry.blocking}});
}

GeometryGrid readbackGeometryGrid(VulkanContext& ctx, const Image& image, const GridPlacement& placement) {
    assert(int(image.extent.width) == placement.size);
    GeometryGrid geometry(placement);
    geometry.blocking = std::move(readbackTexels(ctx, {&image})[0]);
    return geometry;
}

}  // namespace lpv
