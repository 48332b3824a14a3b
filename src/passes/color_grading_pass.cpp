#include "passes/color_grading_pass.h"

#include <cstring>

#include "core/resource_sync.h"
#include "core/vk_context.h"

namespace lpv {

namespace {

Buffer uploadLut(VulkanContext& ctx, const std::vector<gpu::vec3>& entries, const char* name) {
    std::vector<gpu::vec4> texels;
    texels.reserve(std::max<size_t>(entries.size(), 1));
    for (const gpu::vec3& entry : entries) texels.push_back(gpu::vec4(entry, 1.0f));
    if (texels.empty()) texels.push_back(gpu::vec4(0.0f));
    Buffer buffer = createBuffer(ctx, texels.size() * sizeof(gpu::vec4), VK_BUFFER_USAGE_UNIFORM_TEXEL_BUFFER_BIT, true, name);
    std::memcpy(buffer.mapped, texels.data(), texels.size() * sizeof(gpu::vec4));
    createTexelView(ctx, buffer, VK_FORMAT_R32G32B32A32_SFLOAT, sizeof(gpu::vec4));
    return buffer;
}

}  // namespace

void ColorGradingPass::create(VulkanContext& ctx, const RenderTargets& t, const GradingLuts& luts) {
    const VkShaderStageFlags comp = VK_SHADER_STAGE_COMPUTE_BIT;
    const std::vector<BindingDesc> bindings = {{0, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, comp},
                                               {1, VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER, comp},
                                               {2, VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER, comp}};
    program = createComputeProgram(ctx, "color_grading.comp", bindings, sizeof(gpu::ColorGradingParams));
    pool = createDescriptorPoolFor(ctx, bindings, 1);
    set = allocateSet(ctx, pool, program.setLayout);
    lutA = uploadLut(ctx, luts.a.entries, "colour grading table A");
    lutB = uploadLut(ctx, luts.b.entries, "colour grading table B");
    writeImageDescriptor(ctx, set, 0, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, t.display.view, VK_NULL_HANDLE, VK_IMAGE_LAYOUT_GENERAL);
    writeTexelBufferDescriptor(ctx, set, 1, lutA.texelView);
    writeTexelBufferDescriptor(ctx, set, 2, lutB.texelView);
}

void ColorGradingPass::record(const PassRecorder& rec, const FrameData& frame, const gpu::ColorGradingParams& params) const {
    RenderTargets& t = *frame.targets;
    rec.use({{&t.display, uses::kStorageImageReadWrite}});
    dispatchCompute2D(rec.cmd(), program, set, t.width, t.height, 8, &params, sizeof(params));
}

void ColorGradingPass::destroy(VulkanContext& ctx) {
    destroyComputeProgram(ctx, program);
    vkDestroyDescriptorPool(ctx.device, pool, nullptr);
    destroyBuffer(ctx, lutA);
    destroyBuffer(ctx, lutB);
    *this = {};
}

}  // namespace lpv
