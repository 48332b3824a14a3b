#include "passes/tonemap_pass.h"

#include <cassert>
#include <cstring>

#include "core/resource_sync.h"
#include "core/vk_context.h"
#include "core/vk_pipeline.h"

namespace lpv {

void TonemapPass::create(VulkanContext& ctx, VkDescriptorPool pool, const RenderTargets& t,
                         const std::vector<float>& filmCurveTable) {
    const VkShaderStageFlags comp = VK_SHADER_STAGE_COMPUTE_BIT;
    const VkDescriptorType sampled = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
    const VkImageLayout read = VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL;
    const VkDescriptorType storage = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
    stats = createBuffer(ctx, sizeof(gpu::LuminanceStats),
                         VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT, true);
    exposureBlocks = uint32_t((uint64_t(t.width) * t.height + EXPOSURE_BLOCK_PIXELS - 1) / EXPOSURE_BLOCK_PIXELS);
    partials = createBuffer(ctx, uint64_t(exposureBlocks) * 4 * sizeof(float), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, false,
                            "exposure partial sums");

    histogram = createBuffer(ctx, LUMINANCE_HISTOGRAM_BINS * sizeof(uint32_t), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, true,
                             "luminance histogram");
    // Zero once: from then on the reduction clears every bin after reading it.
    std::memset(histogram.mapped, 0, LUMINANCE_HISTOGRAM_BINS * sizeof(uint32_t));
    std::memset(stats.mapped, 0, sizeof(gpu::LuminanceStats));
    // A uniform texel buffer: lavapipe serves a texel fetch to all SIMD lanes at once.
    filmCurve = createBuffer(ctx, filmCurveTable.size() * sizeof(float), VK_BUFFER_USAGE_UNIFORM_TEXEL_BUFFER_BIT, true,
                             "film curve");
    std::memcpy(filmCurve.mapped, filmCurveTable.data(), filmCurveTable.size() * sizeof(float));
    createTexelView(ctx, filmCurve, VK_FORMAT_R32_SFLOAT, sizeof(float));

    exposureProgram = createComputeProgram(ctx, "exposure.comp",
                                           {{0, sampled, comp}, {1, sampled, comp}, {2, storage, comp}, {3, storage, comp}},
                                           sizeof(gpu::TonemapParams));
    exposureSet = allocateSet(ctx, pool, exposureProgram.setLayout);
    writeImageDescriptor(ctx, exposureSet, 0, sampled, t.hdr.view, t.pointSampler, read);
    writeImageDescriptor(ctx, exposureSet, 1, sampled, t.depth.view, t.pointSampler, VK_IMAGE_LAYOUT_DEPTH_READ_ONLY_OPTIMAL);
    writeBufferDescriptor(ctx, exposureSet, 2, storage, partials.buffer);
    writeBufferDescriptor(ctx, exposureSet, 3, storage, histogram.buffer);
    exposureReduceProgram = createComputeProgram(ctx, "exposure_reduce.comp",
                                                 {{0, storage, comp}, {1, storage, comp}, {2, storage, comp}},
                                                 sizeof(gpu::TonemapParams));
    exposureReduceSet = allocateSet(ctx, pool, exposureReduceProgram.setLayout);
    writeBufferDescriptor(ctx, exposureReduceSet, 0, storage, partials.buffer);
    writeBufferDescriptor(ctx, exposureReduceSet, 1, storage, stats.buffer);
    writeBufferDescriptor(ctx, exposureReduceSet, 2, storage, histogram.buffer);

    const std::vector<BindingDesc> tonemapBindings =
                                          {{0, sampled, comp},
                                           {1, sampled, comp},
                                           {2, sampled, comp},
                                           {3, sampled, comp},
                                           {4, sampled, comp},
                                           {5, sampled, comp},
                                           {6, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, comp},
                                           {7, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, comp},
                                           {8, sampled, comp},
                                           {9, sampled, comp},
                                           {10, VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER, comp}};
    // The layouts only: the pipelines, one per operator, come with prepareOperator().
    tonemapProgram.setLayout = createSetLayout(ctx, tonemapBindings);
    tonemapProgram.layout =
        createPipelineLayout(ctx, {tonemapProgram.setLayout}, sizeof(gpu::TonemapParams), VK_SHADER_STAGE_COMPUTE_BIT);
    tonemapSet = allocateSet(ctx, pool, tonemapProgram.setLayout);
    writeImageDescriptor(ctx, tonemapSet, 0, sampled, t.hdr.view, t.pointSampler, read);
    writeImageDescriptor(ctx, tonemapSet, 1, sampled, t.depth.view, t.pointSampler, VK_IMAGE_LAYOUT_DEPTH_READ_ONLY_OPTIMAL);
    writeImageDescriptor(ctx, tonemapSet, 2, sampled, t.normalSpecPower.view, t.pointSampler, read);
    writeImageDescriptor(ctx, tonemapSet, 3, sampled, t.albedo.view, t.pointSampler, read);
    writeImageDescriptor(ctx, tonemapSet, 4, sampled, t.diffuseLight.view, t.pointSampler, read);
    writeImageDescriptor(ctx, tonemapSet, 5, sampled, t.specularLight.view, t.pointSampler, read);
    writeBufferDescriptor(ctx, tonemapSet, 6, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, stats.buffer);
    writeImageDescriptor(ctx, tonemapSet, 7, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, t.display.view, VK_NULL_HANDLE,
                         VK_IMAGE_LAYOUT_GENERAL);
    writeImageDescriptor(ctx, tonemapSet, 8, sampled, t.indirectLight.view, t.pointSampler, VK_IMAGE_LAYOUT_GENERAL);
    writeTexelBufferDescriptor(ctx, tonemapSet, 10, filmCurve.texelView);
}

void TonemapPass::bindBloom(VulkanContext& ctx, const Image& bloomImage, VkSampler linearSampler) {
    bloom = &bloomImage;
    writeImageDescriptor(ctx, tonemapSet, 9, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, bloomImage.view, linearSampler,
                         VK_IMAGE_LAYOUT_GENERAL);
}

void TonemapPass::prepareOperator(VulkanContext& ctx, uint32_t op) {
    assert(op < operatorPipelines.size());
    if (operatorPipelines[op] == VK_NULL_HANDLE)
        operatorPipelines[op] = createComputePipeline(ctx, "tonemap.comp", tonemapProgram.layout, {op});
}

void TonemapPass::recordExposure(const PassRecorder& rec, const FrameData& frame, const gpu::TonemapParams& params) const {
    RenderTargets& t = *frame.targets;
    rec.use({{&t.hdr, uses::kSampled}, {&t.depth, uses::kDepthReadOnly}},
            {{&partials, uses::kStorageWrite}, {&histogram, uses::kStorageReadWrite}});
    dispatchCompute1D(rec.cmd(), exposureProgram, exposureSet, exposureBlocks, 1, &params, sizeof(params));
    // The stats are read too: the adapted luminance carries over from the previous frame.
    rec.use({}, {{&partials, uses::kStorageRead}, {&histogram, uses::kStorageReadWrite}, {&stats, uses::kStorageReadWrite}});
    dispatchCompute1D(rec.cmd(), exposureReduceProgram, exposureReduceSet, 1, 1, &params, sizeof(params));
}

void TonemapPass::recordTonemap(const PassRecorder& rec, const FrameData& frame, const gpu::TonemapParams& params) const {
    RenderTargets& t = *frame.targets;
    rec.use({{&t.hdr, uses::kSampled},
             {&t.depth, uses::kDepthReadOnly},
             {&t.normalSpecPower, uses::kSampled},
             {&t.albedo, uses::kSampled},
             {&t.diffuseLight, uses::kSampled},
             {&t.specularLight, uses::kSampled},
             {&t.indirectLight, uses::kSampledGeneral},
             {&t.display, uses::kStorageImageWrite},
             {bloom, uses::kSampledGeneral}},
            {{&stats, uses::kUniformRead}});
    ComputeProgram program = tonemapProgram;
    program.pipeline = operatorPipelines.at(params.op);
    assert(program.pipeline != VK_NULL_HANDLE);  // prepareOperator(params.op) came first
    dispatchCompute2D(rec.cmd(), program, tonemapSet, t.width, t.height, 8, &params, sizeof(params));
}

gpu::LuminanceStats TonemapPass::lastStats() const {
    gpu::LuminanceStats result;
    std::memcpy(&result, stats.mapped, sizeof(result));
    return result;
}

void TonemapPass::destroy(VulkanContext& ctx) {
    destroyComputeProgram(ctx, exposureProgram);
    destroyComputeProgram(ctx, exposureReduceProgram);
    for (VkPipeline& pipeline : operatorPipelines) {
        if (pipeline != VK_NULL_HANDLE) vkDestroyPipeline(ctx.device, pipeline, nullptr);
        pipeline = VK_NULL_HANDLE;
    }
    destroyComputeProgram(ctx, tonemapProgram);
    destroyBuffer(ctx, stats);
    destroyBuffer(ctx, partials);
    destroyBuffer(ctx, histogram);
    destroyBuffer(ctx, filmCurve);
    *this = {};  // destroying twice (a failed rebuild's clean-up) is harmless
}

}  // namespace lpv
