// The comparison overlay: an RGBA8 image the window blits over part of the frame (the reference,
// the difference or the heat map of reference_comparison.h), uploaded when it changes and kept in
// TRANSFER_SRC layout between uploads.
#pragma once

#include <cstdint>
#include <vector>

#include "core/vk_resources.h"

namespace lpv {

class VulkanContext;

class OverlayImage {
public:
    explicit OverlayImage(VulkanContext& ctx) : ctx_(ctx) {}
    ~OverlayImage() { release(); }
    OverlayImage(const OverlayImage&) = delete;
    OverlayImage& operator=(const OverlayImage&) = delete;

    // width x height RGBA8 texels, rows top to bottom; (re)creates the image on a new size.
    void upload(uint32_t width, uint32_t height, const std::vector<uint8_t>& rgba);
    const Image* image() const { return image_.image ? &image_ : nullptr; }
    void release();

private:
    void transition(VkCommandBuffer cmd, VkImageLayout from, VkImageLayout to);
    VulkanContext& ctx_;
    Image image_;
    Buffer staging_;
    VkImageLayout layout_ = VK_IMAGE_LAYOUT_UNDEFINED;
};

}  // namespace lpv
