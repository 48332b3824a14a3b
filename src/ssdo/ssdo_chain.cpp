#include "ssdo/ssdo_chain.h"

#include "core/resource_sync.h"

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
        downsampleJob = downsample.bind(ctx, sources, targets);
        atSsdoResolution = {&targets.depth, &targets.normal, &targets.light, &targets.albedo};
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
        blurJob = blur.bind(ctx, *atSsdoResolution.depth, *atSsdoResolution.normal, raw, scratch, blurred);
    if (options.factor > 1)
        upsampleJob = upsample.bind(ctx, *sources.depth, *sources.normal, targets.depth, targets.normal, low, full);
}

void SsdoChain::record(const PassRecorder& rec, const gpu::ViewUniforms& view, const SsdoSettings& settings) const {
    if (targets.factor > 1) {
        auto scope = rec.scope("ssdo_downsample");
        downsample.record(rec, downsampleJob, targets);
    }
    {
        auto scope = rec.scope(settings.mode == SSDO_MODE_AO ? "ssao" : settings.mode == SSDO_MODE_HBAO ? "hbao" : "ssdo");
        ssdo.record(rec, ssdoBindings, ssdoUniformsFor(view, settings, targets.factor));
    }
    if (blurJob.vertical) {
        auto scope = rec.scope("ssdo_blur");
        blur.record(rec, blurJob, ssdoFilterParamsFor(view, settings.radius, targets.factor));
    }
    if (upsampleJob.set) {
        auto scope = rec.scope("ssdo_upsample");
        upsample.record(rec, upsampleJob, ssdoFilterParamsFor(view, settings.radius, targets.factor));
    }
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
