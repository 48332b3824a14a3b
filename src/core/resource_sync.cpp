#include "core/resource_sync.h"

#include "core/gpu_timer.h"

namespace lpv {

namespace {

constexpr VkAccessFlags2 kWriteAccess =
    VK_ACCESS_2_SHADER_WRITE_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT |
    VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT | VK_ACCESS_2_TRANSFER_WRITE_BIT | VK_ACCESS_2_HOST_WRITE_BIT |
    VK_ACCESS_2_MEMORY_WRITE_BIT;

VkImageSubresourceRange wholeImage(const Image& image) { return {image.aspect, 0, image.mipLevels, 0, image.layers}; }

}  // namespace

ResourceSync::Dependency ResourceSync::advance(State& state, const ResourceUse& use, bool image) {
    Dependency dep;
    const VkAccessFlags2 writes = use.access & kWriteAccess;
    const bool transition = image && use.layout != state.layout;
    dep.oldLayout = state.layout;
    dep.newLayout = image ? use.layout : VK_IMAGE_LAYOUT_UNDEFINED;
    dep.dstStages = use.stages;
    dep.dstAccess = use.access;
    if (writes || transition) {
        // The new use writes (or the transition does): it waits for every earlier access.
        dep.srcStages = state.writeStages | state.readStages;
        dep.srcAccess = state.writeAccess;
        dep.needed = transition || dep.srcStages != 0;
        state.layout = dep.newLayout;
        state.writeStages = use.stages;
        state.writeAccess = writes;
        state.readStages = 0;
        // What a write stores is visible to no one yet; a transition alone is visible to its use.
        state.visible.clear();
        if (!writes) state.visible.push_back({use.stages, use.access});
        return dep;
    }
    // A read: it waits for the last write unless that write is already visible to it.
    bool visible = state.writeStages == 0;
    for (const auto& [stages, access] : state.visible)
        if ((use.stages & ~stages) == 0 && (use.access & ~access) == 0) visible = true;
    if (!visible) {
        dep.srcStages = state.writeStages;
        dep.srcAccess = state.writeAccess;
        dep.needed = true;
        state.visible.push_back({use.stages, use.access});
    }
    state.readStages |= use.stages;
    return dep;
}

template <typename Images, typename Buffers>
void ResourceSync::record(VkCommandBuffer cmd, const Images& images, const Buffers& buffers) {
    std::vector<VkImageMemoryBarrier2> imageBarriers;
    std::vector<VkBufferMemoryBarrier2> bufferBarriers;
    for (const ImageUse& u : images) {
        Dependency dep = advance(images_[u.image->id], u.use, true);
        if (!dep.needed) continue;
        imageBarriers.push_back({.sType = VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER_2,
                                 .srcStageMask = dep.srcStages ? dep.srcStages : VK_PIPELINE_STAGE_2_NONE,
                                 .srcAccessMask = dep.srcAccess,
                                 .dstStageMask = dep.dstStages,
                                 .dstAccessMask = dep.dstAccess,
                                 .oldLayout = dep.oldLayout,
                                 .newLayout = dep.newLayout,
                                 .srcQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED,
                                 .dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED,
                                 .image = u.image->image,
                                 .subresourceRange = wholeImage(*u.image)});
    }
    for (const BufferUse& u : buffers) {
        Dependency dep = advance(buffers_[u.buffer->id], u.use, false);
        if (!dep.needed) continue;
        bufferBarriers.push_back({.sType = VK_STRUCTURE_TYPE_BUFFER_MEMORY_BARRIER_2,
                                  .srcStageMask = dep.srcStages,
                                  .srcAccessMask = dep.srcAccess,
                                  .dstStageMask = dep.dstStages,
                                  .dstAccessMask = dep.dstAccess,
                                  .srcQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED,
                                  .dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED,
                                  .buffer = u.buffer->buffer,
                                  .offset = 0,
                                  .size = VK_WHOLE_SIZE});
    }
    if (imageBarriers.empty() && bufferBarriers.empty()) return;
    VkDependencyInfo info{.sType = VK_STRUCTURE_TYPE_DEPENDENCY_INFO,
                          .bufferMemoryBarrierCount = uint32_t(bufferBarriers.size()),
                          .pBufferMemoryBarriers = bufferBarriers.data(),
                          .imageMemoryBarrierCount = uint32_t(imageBarriers.size()),
                          .pImageMemoryBarriers = imageBarriers.data()};
    vkCmdPipelineBarrier2(cmd, &info);
    barriers_ += imageBarriers.size() + bufferBarriers.size();
}

void ResourceSync::use(VkCommandBuffer cmd, std::initializer_list<ImageUse> images, std::initializer_list<BufferUse> buffers) {
    record(cmd, images, buffers);
}

void ResourceSync::use(VkCommandBuffer cmd, const std::vector<ImageUse>& images, const std::vector<BufferUse>& buffers) {
    record(cmd, images, buffers);
}

VkImageLayout ResourceSync::layout(const Image& image) const {
    auto it = images_.find(image.id);
    return it == images_.end() ? VK_IMAGE_LAYOUT_UNDEFINED : it->second.layout;
}


PassRecorder::Scope::Scope(const PassRecorder& recorder, const std::string& name) : recorder_(recorder) {
    if (recorder_.timer()) recorder_.timer()->begin(recorder_.cmd(), name);
}

PassRecorder::Scope::~Scope() {
    if (recorder_.timer()) recorder_.timer()->end(recorder_.cmd());
}

}  // namespace lpv
