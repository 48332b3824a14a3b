#include "passes/film_grain_pass.h"

#include "core/resource_sync.h"
#include "core/vk_context.h"

namespace lpv {

void FilmGrainPass::create(VulkanContext& ctx, const RenderTargets& t) {
    const std::vector<BindingDesc> bindings = {{0, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, VK_SHADER_STAGE_COMPUTE_BIT}};
    program = createComputeProgram(ctx, "film_grain.comp", bindings, sizeof(gpu::FilmGrainParams));
    pool = createDescriptorPoolFor(ctx, bindings, 1);
    set = allocateSet(ctx, pool, program.setLayout);
    writeImageDescriptor(ctx, set, 0, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, t.display.view, VK_NULL_HANDLE, VK_IMAGE_LAYOUT_GENERAL);
}

void FilmGrainPass::record(const PassRecorder& rec, const FrameData& frame, uint32_t seed, float strength) const {
    RenderTargets& t = *frame.targets;
    rec.use({{&t.display, uses::kStorageImageReadWrite}});
    const gpu::FilmGrainParams params{.width = t.width, .height = t.height, .seed = seed, .strength = strength};
    dispatchCompute2D(rec.cmd(), program, set, t.width, t.height, 8, &params, sizeof(params));
}

void FilmGrainPass::destroy(VulkanContext& ctx) {
    destroyComputeProgram(ctx, program);
    vkDestroyDescriptorPool(ctx.device, pool, nullptr);
    *this = {};
}

}  // namespace lpv
