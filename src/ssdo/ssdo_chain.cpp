#include "ssdo/ssdo_chain.h"

namespace lpv {

void SsdoChain::create(VulkanContext& ctx, const SsdoSources& sources, uint32_t width, uint32_t height,
                       const SsdoChainOptions& options) {
    targets = createSsdoTargets(ctx, width, height, options.factor, options.blur);
    downsample.create(ctx);
    ssdo.create(ctx);
    blur.create(ctx);
    upsample.create(ctx);

    SsdoSources atSsdoResolution = sources;
    if (options.factor > 1) {
        downsampleSet = downsample.bind(ctx, sources, targets);
        atSsdoResolution = {targets.depth.view, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, targets.normal.view,
                            targets.light.view, targets.albedo.view};
    }
    ssdoBindings = ssdo.bind(ctx, atSsdoResolution, targets.raw);

    std::vector<uint32_t> filtered = {kSsdoGi, kSsdoBentCone};
    if (options.termImages) filtered.insert(filtered.end(), {kSsdoDirect, kSsdoBounce});
    std::vector<const Image*> raw, scratch, blurred, low, full;
    for (uint32_t output : filtered) {
        raw.push_back(&targets.raw[output]);
        scratch.push_back(&targets.scratch[output]);
        blurred.push_back(&targets.blurred[output]);
        low.push_back(&targets.atSsdoResolution(output));
        full.push_back(&targets.full[output]);
    }
    if (options.blur)
        blurJob = blur.bind(ctx, atSsdoResolution.depth, atSsdoResolution.depthLayout, atSsdoResolution.normal, raw,
                            scratch, blurred);
    if (options.factor > 1)
        upsampleJob = upsample.bind(ctx, sources.depth, sources.normal, targets.depth, targets.normal, low, full);
}

void SsdoChain::record(VkCommandBuffer cmd, const gpu::ViewUniforms& view, const SsdoSettings& settings,
                       GpuTimer* timer) const {
    if (targets.factor > 1) downsample.record(cmd, downsampleSet, targets, timer);
    ssdo.record(cmd, ssdoBindings, ssdoUniformsFor(view, settings, targets.factor), timer);
    if (blurJob.vertical) blur.record(cmd, blurJob, ssdoFilterParamsFor(view, settings.radius, targets.factor), timer);
    if (upsampleJob.set)
        upsample.record(cmd, upsampleJob, ssdoFilterParamsFor(view, settings.radius, targets.factor), timer);
}

void SsdoChain::destroy(VulkanContext& ctx) {
    ssdo.destroyBindings(ctx, ssdoBindings);
    downsample.destroy(ctx);
    ssdo.destroy(ctx);
    blur.destroy(ctx);
    upsample.destroy(ctx);
    destroySsdoTargets(ctx, targets);
    *this = {};
}

}  // namespace lpv
