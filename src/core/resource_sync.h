// Barriers from declarations. A pass states how it uses each image and buffer (a ResourceUse:
// the pipeline stages, the access and, for images, the layout it needs); ResourceSync remembers
// the last use of every resource and records the one barrier that orders the new use after it:
// layout transitions, read-after-write, write-after-write and write-after-read. Passes never
// spell out stage/access pairs; they name a use from `uses` below.
//
// The tracker works on whole resources (all mips and layers) in the order commands are recorded,
// across command buffers submitted in that order to one queue (the renderer's case). It keys
// resources by their creation id (Image::id, Buffer::id; handles are reused, ids are not). A
// resource it has not seen starts in UNDEFINED layout with no pending access. Resources that no pass
// writes after their upload (material textures, host-written uniform buffers) are not declared.
#pragma once

#include <initializer_list>
#include <string>
#include <unordered_map>
#include <vector>

#include <vulkan/vulkan.h>

#include "core/vk_resources.h"

namespace lpv {

class GpuTimer;

struct ResourceUse {
    VkPipelineStageFlags2 stages = VK_PIPELINE_STAGE_2_NONE;
    VkAccessFlags2 access = VK_ACCESS_2_NONE;
    VkImageLayout layout = VK_IMAGE_LAYOUT_UNDEFINED;  // images only
};

// The uses the passes need, by name.
namespace uses {
constexpr VkPipelineStageFlags2 kShaders = VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT | VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT;
constexpr VkPipelineStageFlags2 kDepthTests =
    VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT;

// Images.
constexpr ResourceUse kColorAttachment{VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                                       VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT,
                                       VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL};
constexpr ResourceUse kDepthAttachment{kDepthTests,
                                       VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT |
                                           VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT,
                                       VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL};
// Depth tested without writes (compose's EQUAL test) and sampled by fragment or compute shaders.
constexpr ResourceUse kDepthReadOnly{kDepthTests | kShaders,
                                     VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT | VK_ACCESS_2_SHADER_SAMPLED_READ_BIT,
                                     VK_IMAGE_LAYOUT_DEPTH_READ_ONLY_OPTIMAL};
// Sampled by fragment or compute shaders.
constexpr ResourceUse kSampled{kShaders, VK_ACCESS_2_SHADER_SAMPLED_READ_BIT, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
// Sampled in GENERAL layout: images that compute shaders write as storage and fragment shaders
// sample, without a transition between.
constexpr ResourceUse kSampledGeneral{kShaders, VK_ACCESS_2_SHADER_SAMPLED_READ_BIT, VK_IMAGE_LAYOUT_GENERAL};
constexpr ResourceUse kStorageImageRead{VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_READ_BIT,
                                        VK_IMAGE_LAYOUT_GENERAL};
constexpr ResourceUse kStorageImageWrite{VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                                         VK_IMAGE_LAYOUT_GENERAL};
constexpr ResourceUse kStorageImageReadWrite{VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                                             VK_ACCESS_2_SHADER_STORAGE_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                                             VK_IMAGE_LAYOUT_GENERAL};
constexpr ResourceUse kTransferSource{VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_READ_BIT,
                                      VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL};
constexpr ResourceUse kTransferDestination{VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                                           VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL};

// Buffers.
constexpr ResourceUse kStorageRead{VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_READ_BIT};
constexpr ResourceUse kStorageWrite{VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT};
constexpr ResourceUse kStorageReadWrite{VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                                        VK_ACCESS_2_SHADER_STORAGE_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT};
// Read by compute shaders as a uniform block.
constexpr ResourceUse kUniformRead{VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_UNIFORM_READ_BIT};
// Read by compute shaders as a uniform texel buffer (the buffer's texel view).
constexpr ResourceUse kTexelRead{VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_SAMPLED_READ_BIT};
// Read through its texel view and written as a storage buffer by the same compute pass.
constexpr ResourceUse kTexelReadStorageWrite{VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                                             VK_ACCESS_2_SHADER_SAMPLED_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT};
// Read by fragment or compute shaders (storage or uniform).
constexpr ResourceUse kShaderRead{kShaders, VK_ACCESS_2_SHADER_STORAGE_READ_BIT | VK_ACCESS_2_UNIFORM_READ_BIT};
constexpr ResourceUse kFill{VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT};

// Sampled by shaders: kDepthReadOnly for a depth image, else kSampled.
inline ResourceUse sampled(const Image& image) { return isDepthFormat(image.format) ? kDepthReadOnly : kSampled; }
}  // namespace uses

struct ImageUse {
    const Image* image;
    ResourceUse use;
};

struct BufferUse {
    const Buffer* buffer;
    ResourceUse use;
};

// What a pass reads and writes: declared once, where the pass binds its resources, and handed to
// PassRecorder::use before it records.
struct PassIo {
    std::vector<ImageUse> images;
    std::vector<BufferUse> buffers;
};

class ResourceSync {
public:
    // Records (into cmd) the barriers that order these uses after the resources' last ones, in one
    // vkCmdPipelineBarrier2, and makes them the resources' last uses.
    void use(VkCommandBuffer cmd, std::initializer_list<ImageUse> images, std::initializer_list<BufferUse> buffers = {});
    void use(VkCommandBuffer cmd, const std::vector<ImageUse>& images, const std::vector<BufferUse>& buffers = {});
    // The layout the tracker holds the image in (UNDEFINED when not seen).
    VkImageLayout layout(const Image& image) const;
    // Barriers recorded so far (the tests count them).
    uint64_t barrierCount() const { return barriers_; }

private:
    struct State {
        VkImageLayout layout = VK_IMAGE_LAYOUT_UNDEFINED;
        VkPipelineStageFlags2 writeStages = 0;   // the last write (or layout transition)
        VkAccessFlags2 writeAccess = 0;
        VkPipelineStageFlags2 readStages = 0;     // reads since that write
        // Stage/access pairs the last write is already visible to.
        std::vector<std::pair<VkPipelineStageFlags2, VkAccessFlags2>> visible;
    };
    struct Dependency {
        VkPipelineStageFlags2 srcStages = 0, dstStages = 0;
        VkAccessFlags2 srcAccess = 0, dstAccess = 0;
        VkImageLayout oldLayout = VK_IMAGE_LAYOUT_UNDEFINED, newLayout = VK_IMAGE_LAYOUT_UNDEFINED;
        bool needed = false;
    };
    static Dependency advance(State& state, const ResourceUse& use, bool image);
    template <typename Images, typename Buffers>
    void record(VkCommandBuffer cmd, const Images& images, const Buffers& buffers);

    std::unordered_map<uint64_t, State> images_;   // by Image::id
    std::unordered_map<uint64_t, State> buffers_;  // by Buffer::id
    uint64_t barriers_ = 0;
};

// What a pass records with: the command buffer and the tracker. Timer scopes are opened by the
// code that chains the passes (the frame and the GI methods), through scope().
class PassRecorder {
public:
    PassRecorder(VkCommandBuffer cmd, ResourceSync& sync, GpuTimer* timer = nullptr) : cmd_(cmd), sync_(sync), timer_(timer) {}

    VkCommandBuffer cmd() const { return cmd_; }
    void use(std::initializer_list<ImageUse> images, std::initializer_list<BufferUse> buffers = {}) const {
        sync_.use(cmd_, images, buffers);
    }
    void use(const std::vector<ImageUse>& images, const std::vector<BufferUse>& buffers = {}) const {
        sync_.use(cmd_, images, buffers);
    }
    void use(const PassIo& io) const { sync_.use(cmd_, io.images, io.buffers); }

    // A named GPU timer scope from construction to destruction (nothing without a timer).
    class Scope {
    public:
        Scope(const PassRecorder& recorder, const std::string& name);
        ~Scope();
        Scope(const Scope&) = delete;
        Scope& operator=(const Scope&) = delete;

    private:
        const PassRecorder& recorder_;
    };
    [[nodiscard]] Scope scope(const std::string& name) const { return Scope(*this, name); }
    GpuTimer* timer() const { return timer_; }

private:
    VkCommandBuffer cmd_;
    ResourceSync& sync_;
    GpuTimer* timer_;
};

}  // namespace lpv
