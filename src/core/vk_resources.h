// Thin resource helpers in the style of plain structs and free functions: a buffer or image
// owns one memory allocation.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <vulkan/vulkan.h>

namespace lpv {

class VulkanContext;

struct Buffer {
    VkBuffer buffer = VK_NULL_HANDLE;
    VkDeviceMemory memory = VK_NULL_HANDLE;
    VkDeviceSize size = 0;
    void* mapped = nullptr;  // non-null for host-visible buffers (persistently mapped)
    // A view of the whole buffer as formatted texels (createTexelView), for shaders that read it
    // as a uniform texel buffer; destroyed with the buffer.
    VkBufferView texelView = VK_NULL_HANDLE;
    uint64_t id = 0;         // unique per created buffer, never reused (ResourceSync's key)
    VkDeviceSize memoryBytes = 0;  // the allocation's size (the driver's, at least `size`)
    bool deviceLocal = false;
};

struct Image {
    VkImage image = VK_NULL_HANDLE;
    VkDeviceMemory memory = VK_NULL_HANDLE;
    VkImageView view = VK_NULL_HANDLE;  // view over all mips and layers
    VkFormat format = VK_FORMAT_UNDEFINED;
    VkExtent3D extent{};
    uint32_t mipLevels = 1;
    uint32_t layers = 1;
    VkImageAspectFlags aspect = VK_IMAGE_ASPECT_COLOR_BIT;
    uint64_t id = 0;  // unique per created image, never reused (ResourceSync's key)
    VkDeviceSize memoryBytes = 0;  // the allocation's size, as the driver asked for it
};

struct ImageDesc {
    VkFormat format = VK_FORMAT_R8G8B8A8_UNORM;
    VkExtent3D extent{1, 1, 1};
    VkImageUsageFlags usage = VK_IMAGE_USAGE_SAMPLED_BIT;
    uint32_t mipLevels = 1;
    uint32_t layers = 1;
    VkImageType type = VK_IMAGE_TYPE_2D;
    VkImageViewType viewType = VK_IMAGE_VIEW_TYPE_2D;
    VkImageCreateFlags flags = 0;  // e.g. cube compatible
    // Named in the error line when the image exceeds a device limit or memory runs out.
    std::string name = "an image";
};

// Images and buffers are checked against the device before they are created: dimensions and
// array layers against its image limits, the memory they need against maxMemoryAllocationSize and
// the size of the heap they would come from. A resource over a limit, or an allocation the driver
// refuses for lack of memory, throws InputError naming the resource, what it needs and the limit.
// Throws InputError when `desc` exceeds the device's image dimension or array-layer limits.
void checkImageLimits(const VulkanContext& ctx, const ImageDesc& desc);
Buffer createBuffer(VulkanContext& ctx, VkDeviceSize size, VkBufferUsageFlags usage, bool hostVisible,
                    const std::string& name = "a buffer");

// Gives `buffer` (created with VK_BUFFER_USAGE_UNIFORM_TEXEL_BUFFER_BIT) a texel view of `format`
// over its whole size; throws InputError if it holds more texels than maxTexelBufferElements.
void createTexelView(VulkanContext& ctx, Buffer& buffer, VkFormat format, uint32_t texelBytes);
// A device-local buffer of vec4s that shaders also read as a uniform texel buffer (an RGBA32F
// texel view): on lavapipe a texel fetch serves all SIMD lanes at once, where a storage-buffer
// load loops over them (docs/BENCHMARKS.md).
Buffer createVec4TexelBuffer(VulkanContext& ctx, VkDeviceSize size, VkBufferUsageFlags usage,
                             const std::string& name = "a buffer");

// Device memory allocations made through createBuffer / createImage and not yet freed, process
// wide: the long-run check (stats JSON "run") watches it stay flat.
uint64_t liveDeviceAllocations();
// Bytes of device-local memory those allocations hold (images and device-local buffers; not the
// host-visible uniform and staging buffers): what the up-front memory plan (memory_plan.h)
// estimates, and what its test compares it with.
uint64_t liveDeviceLocalBytes();
// "12.3 MiB": how error lines give memory sizes.
std::string mebibytesText(uint64_t bytes);
void destroyBuffer(VulkanContext& ctx, Buffer& buffer);
// A device-local buffer filled from host memory through a staging copy.
Buffer createDeviceBufferWithData(VulkanContext& ctx, const void* data, VkDeviceSize size, VkBufferUsageFlags usage);

Image createImage(VulkanContext& ctx, const ImageDesc& desc);
void destroyImage(VulkanContext& ctx, Image& image);
VkImageView createImageView(VulkanContext& ctx, const Image& image, VkImageViewType type, uint32_t baseLayer,
                            uint32_t layerCount, uint32_t baseMip = 0, uint32_t mipCount = 1);
bool isDepthFormat(VkFormat format);

// One barrier on the first mip and layer of a colour image that no ResourceSync tracks (the
// interactive app's swapchain images and overlay; the renderer's passes declare uses instead).
void colorImageBarrier(VkCommandBuffer cmd, VkImage image, VkImageLayout oldLayout, VkImageLayout newLayout,
                       VkPipelineStageFlags2 srcStage, VkAccessFlags2 srcAccess, VkPipelineStageFlags2 dstStage,
                       VkAccessFlags2 dstAccess);

// Barriers around a buffer transfer submitted on its own (the uploads and readbacks of tests and
// tools, outside any frame): all earlier work on the queue is done before it, and what it writes
// is visible to all later work. Frames order their passes with ResourceSync (resource_sync.h).
void barrierBeforeTransfer(VkCommandBuffer cmd);
void barrierAfterTransfer(VkCommandBuffer cmd);

// Uploads RGBA8 pixels into mip 0 and fills the chain with linear blits; leaves the image in
// SHADER_READ_ONLY_OPTIMAL.
void uploadTextureWithMips(VulkanContext& ctx, Image& image, const uint8_t* rgba, uint32_t width, uint32_t height);
// Copies one tightly packed byte array per mip (mip k is max(1, width >> k) x max(1, height >> k)
// texels of the image's format) into a sampled image and leaves it SHADER_READ_ONLY_OPTIMAL.
void uploadImageMips(VulkanContext& ctx, Image& image, const std::vector<std::vector<uint8_t>>& mips);

// Copies a 2-D colour or depth image (layer 0, mip 0) into host memory; returns the raw texels.
// The image must be in TRANSFER_SRC_OPTIMAL layout.
std::vector<uint8_t> readbackImage(VulkanContext& ctx, const Image& image, uint32_t bytesPerTexel);
// The whole buffer's bytes (waits for earlier work on the queue).
std::vector<uint8_t> readbackBuffer(VulkanContext& ctx, const Buffer& buffer);

uint32_t mipCountFor(uint32_t width, uint32_t height);
// Bytes per texel of a format the renderer creates images in (8-bit RGBA, R32F, D32F, RGBA16F,
// RGBA32F; throws std::logic_error for any other, so that a new format is added here).
uint64_t formatTexelBytes(VkFormat format);
// Bytes an image of `desc` takes over all its layers and mip levels, before the driver's
// alignment: what the memory plan (renderer/memory_plan.h) counts before the image exists.
uint64_t imageDescBytes(const ImageDesc& desc);

// A clamp-to-edge sampler without mips: nearest for texel reads, or bilinear with a
// LESS_OR_EQUAL depth comparison (`compare`) for shadow-map PCF.
VkSampler createClampSampler(VulkanContext& ctx, bool compare, VkFilter filter = VK_FILTER_NEAREST);

}  // namespace lpv
