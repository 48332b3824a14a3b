#include "passes/lpv_extract_pass.h"

#include "core/resource_sync.h"
#include "core/vk_context.h"
#include "core/vk_pipeline.h"
#include "lpv_types.h"

namespace lpv {

namespace {

constexpr uint32_t kGroup = 8;  // local size of lpv_vpls.comp in x and y

}  // namespace

uint32_t gbufferSurfelCount(uint32_t width, uint32_t height, uint32_t stride) {
    return ((width + stride - 1) / stride) * ((height + stride - 1) / stride);
}

void LpvExtractPass::create(VulkanContext& ctx, VkDescriptorPool pool, const RsmTargets& rsm, const RenderTargets& t,
                            const Buffer& views, const Buffer& vpls, const Buffer& surfels) {
    const VkShaderStageFlags comp = VK_SHADER_STAGE_COMPUTE_BIT;
    const VkDescriptorType sampled = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
    const VkDescriptorType storage = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
    std::vector<BindingDesc> bindings;
    for (uint32_t b = 0; b < 7; ++b) bindings.push_back({b, sampled, comp});
    for (uint32_t b = 7; b < 10; ++b) bindings.push_back({b, storage, comp});
    program = createComputeProgram(ctx, "lpv_vpls.comp", bindings, sizeof(gpu::LpvExtractParams));
    set = allocateSet(ctx, pool, program.setLayout);
    const VkImageLayout read = VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL;
    const Image* rsmImages[4] = {&rsm.positionArea, &rsm.normal, &rsm.flux, &rsm.albedo};
    for (uint32_t b = 0; b < 4; ++b) writeImageDescriptor(ctx, set, b, sampled, rsmImages[b]->view, t.pointSampler, read);
    writeImageDescriptor(ctx, set, 4, sampled, t.depth.view, t.pointSampler, VK_IMAGE_LAYOUT_DEPTH_READ_ONLY_OPTIMAL);
    writeImageDescriptor(ctx, set, 5, sampled, t.normalSpecPower.view, t.pointSampler, read);
    writeImageDescriptor(ctx, set, 6, sampled, t.albedo.view, t.pointSampler, read);
    writeBufferDescriptor(ctx, set, 7, storage, views.buffer);
    writeBufferDescriptor(ctx, set, 8, storage, vpls.buffer);
    writeBufferDescriptor(ctx, set, 9, storage, surfels.buffer);
    // The shader reads every binding (which ones depends on the mode), so each record declares all.
    io.images = {{&rsm.positionArea, uses::kSampled}, {&rsm.normal, uses::kSampled},    {&rsm.flux, uses::kSampled},
                 {&rsm.albedo, uses::kSampled},       {&t.depth, uses::kDepthReadOnly}, {&t.normalSpecPower, uses::kSampled},
                 {&t.albedo, uses::kSampled}};
    io.buffers = {{&vpls, uses::kStorageWrite}, {&surfels, uses::kStorageWrite}};
}

void LpvExtractPass::recordRsm(const PassRecorder& rec, const RsmTargets& rsm, uint32_t layers) const {
    rec.use(io);
    const uint32_t res = rsm.resolution;
    for (uint32_t layer = 0; layer < layers; ++layer) {
        gpu::LpvExtractParams params{.mode = LPV_EXTRACT_RSM,
                                     .layer = layer,
                                     .firstRecord = layer * res * res,
                                     .width = res,
                                     .height = res,
                                     .stride = 1,
                                     .texelMeasure = 0.0f,
                                     .pad0 = 0};
        dispatchCompute2D(rec.cmd(), program, set, res, res, kGroup, &params, sizeof(params));
    }
}

uint32_t LpvExtractPass::recordGbuffer(const PassRecorder& rec, const RenderTargets& t, uint32_t stride, float pixelAngle,
                                       uint32_t firstRecord) const {
    rec.use(io);
    const uint32_t w = (t.width + stride - 1) / stride, h = (t.height + stride - 1) / stride;
    gpu::LpvExtractParams params{.mode = LPV_EXTRACT_GBUFFER,
                                 .layer = 0,
                                 .firstRecord = firstRecord,
                                 .width = w,
                                 .height = h,
                                 .stride = stride,
                                 .texelMeasure = pixelAngle,
                                 .pad0 = 0};
    dispatchCompute2D(rec.cmd(), program, set, w, h, kGroup, &params, sizeof(params));
    return w * h;
}

void LpvExtractPass::destroy(VulkanContext& ctx) {
    destroyComputeProgram(ctx, program);
    *this = {};
}

}  // namespace lpv
