#include "view/overlay_image.h"

#include <cstring>

#include "core/vk_context.h"

namespace lpv {

void OverlayImage::upload(uint32_t width, uint32_t height, const std::vector<uint8_t>& rgba) {
    if (image_.extent.width != width || image_.extent.height != height) {
        release();
        image_ = createImage(ctx_, ImageDesc{.format = VK_FORMAT_R8G8B8A8_UNORM,
                                              .extent = {width, height, 1},
                                              .usage = VK_IMAGE_USAGE_TRANSFER_SRC_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT |
                                                       VK_IMAGE_USAGE_SAMPLED_BIT,  // every Image gets a view
                                              .name = "the comparison overlay"});
        staging_ = createBuffer(ctx_, VkDeviceSize(width) * height * 4, VK_BUFFER_USAGE_TRANSFER_SRC_BIT, true,
                                "the comparison overlay's staging buffer");
        layout_ = VK_IMAGE_LAYOUT_UNDEFINED;
    }
    std::memcpy(staging_.mapped, rgba.data(), rgba.size());
    ctx_.submitAndWait([&](VkCommandBuffer cmd) {
        transition(cmd, layout_, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL);
        VkBufferImageCopy copy{.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1}, .imageExtent = {width, height, 1}};
        vkCmdCopyBufferToImage(cmd, staging_.buffer, image_.image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &copy);
        transition(cmd, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL);
    });
    layout_ = VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL;
}

void OverlayImage::release() {
    if (!image_.image) return;
    vkDeviceWaitIdle(ctx_.device);
    destroyImage(ctx_, image_);
    destroyBuffer(ctx_, staging_);
    image_ = Image{};
}

void OverlayImage::transition(VkCommandBuffer cmd, VkImageLayout from, VkImageLayout to) {
    const VkAccessFlags2 access = VK_ACCESS_2_TRANSFER_READ_BIT | VK_ACCESS_2_TRANSFER_WRITE_BIT;
    colorImageBarrier(cmd, image_.image, from, to, VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, access,
                      VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, access);
}

}  // namespace lpv
