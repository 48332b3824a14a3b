#include "passes/fxaa_pass.h"

#include "core/resource_sync.h"
#include "core/vk_context.h"
#include "renderer/render_targets.h"

namespace lpv {

ImageDesc fxaaSourceDesc(uint32_t width, uint32_t height) {
    return ImageDesc{.format = kDisplayFormat,
                     .extent = {width, height, 1},
                     .usage = VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT,
                     .name = "the anti-aliasing source (render.width x render.height)"};
}

void FxaaPass::create(VulkanContext& ctx, const RenderTargets& t) {
    const VkShaderStageFlags comp = VK_SHADER_STAGE_COMPUTE_BIT;
    const std::vector<BindingDesc> bindings = {{0, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, comp},
                                               {1, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, comp}};
    program = createComputeProgram(ctx, "fxaa.comp", bindings, sizeof(gpu::FxaaParams));
    pool = createDescriptorPoolFor(ctx, bindings, 1);
    set = allocateSet(ctx, pool, program.setLayout);
    source = createImage(ctx, fxaaSourceDesc(t.width, t.height));
    writeImageDescriptor(ctx, set, 0, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, source.view, t.pointSampler,
                         VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
    writeImageDescriptor(ctx, set, 1, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, t.display.view, VK_NULL_HANDLE, VK_IMAGE_LAYOUT_GENERAL);
}

void FxaaPass::record(const PassRecorder& rec, const FrameData& frame, const gpu::FxaaParams& params) const {
    RenderTargets& t = *frame.targets;
    rec.use({{&t.display, uses::kTransferSource}, {&source, uses::kTransferDestination}});
    const VkImageCopy region{.srcSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1},
                             .dstSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1},
                             .extent = {t.width, t.height, 1}};
    vkCmdCopyImage(rec.cmd(), t.display.image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, source.image,
                   VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &region);
    rec.use({{&source, uses::kSampled}, {&t.display, uses::kStorageImageWrite}});
    dispatchCompute2D(rec.cmd(), program, set, t.width, t.height, 8, &params, sizeof(params));
}

void FxaaPass::destroy(VulkanContext& ctx) {
    destroyComputeProgram(ctx, program);
    vkDestroyDescriptorPool(ctx.device, pool, nullptr);
    destroyImage(ctx, source);
    *this = {};
}

}  // namespace lpv
