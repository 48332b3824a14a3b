#include "renderer/screen_space_gi.h"

#include <cstdlib>
#include <filesystem>

#include "core/resource_sync.h"
#include "core/input_error.h"
#include "core/vk_context.h"
#include "renderer/lpv_gi.h"
#include "renderer/memory_plan.h"

namespace lpv {

std::unique_ptr<IndirectLighting> createScreenSpaceGi(const GiSetup& s) {
    return std::make_unique<ScreenSpaceGi>(s.ctx, s.pool, s.config, s.targets, s.ambientSh, wantsSsdoTermImages(s.aovs));
}

void planScreenSpaceGiMemory(const Scene&, const Config& config, const std::vector<std::string>& aovs, MemoryPlan& plan) {
    const GiMethod method = parseGiMethod(config.giMethod);
    const uint64_t pixels = uint64_t(config.width) * config.height;
    const uint64_t light = pixels * formatTexelBytes(kLightFormat);
    if (method.occlusion != GiOcclusion::None) {
        const uint32_t factor = ssdoResolutionFactor(config.ssdoResolution);
        plan.add("the SSDO images (render size / ssdo.resolution)",
                 plannedSsdoTargetBytes(config.width, config.height, factor, config.ssdoBlur),
                 pixels * formatTexelBytes(kSsdoFormat));
        if (config.ssdoTemporal) {
            const uint64_t images = wantsSsdoTermImages(aovs) ? 4 : 2;
            const uint64_t one = pixels * formatTexelBytes(kSsdoFormat);
            plan.add("the SSDO temporal history (ssdo.temporal)", 2 * (images * one + pixels * formatTexelBytes(kSsdoDepthFormat)),
                     one);
        }
    }
    if (method.lpv) plan.add("the LPV light image (render size)", light, light);
}

bool wantsSsdoTermImages(const std::vector<std::string>& aovs) {
    for (const std::string& name : aovs)
        if (name == "ssdo_direct" || name == "ssdo_bounce") return true;
    return false;
}

ScreenSpaceGi::ScreenSpaceGi(VulkanContext& ctx, VkDescriptorPool pool, const Config& config, const RenderTargets& t,
                             const gpu::SH9Color& ambientSh, bool termImages)
    : ctx_(ctx), config_(config), targets_(t), method_(parseGiMethod(config.giMethod)), ambient_(ambientSh) {
    gatherLpv_ = method_.lpv && method_.occlusion == GiOcclusion::Ssdo && !method_.bentCone;
    settings_ = SsdoSettings{.sampleCount = config.ssdoSamples,
                             .radius = config.ssdoRadius,
                             .bounceStrength = config.ssdoBounceStrength,
                             .mode = method_.occlusion == GiOcclusion::Ssao   ? SSDO_MODE_AO
                                     : method_.occlusion == GiOcclusion::Hbao ? SSDO_MODE_HBAO
                                                                              : SSDO_MODE_SSDO,
                             .bentCone = method_.bentCone,
                             .gatherLpv = gatherLpv_,
                             .hbaoDirections = config.hbaoDirections,
                             .hbaoSteps = config.hbaoSteps,
                             .hbaoAngleBiasDeg = config.hbaoAngleBiasDeg,
                             .ambient = ambient_,
                             .ambientIntensity = config.ambientIntensity};

    const Image* screenSpaceGi = nullptr;
    if (hasOcclusion()) {
        termImages_ = termImages;
        SsdoSources sources{&t.depth, &t.normalSpecPower, &t.diffuseLight, &t.albedo};
        chain_.create(ctx, sources, t.width, t.height,
                      {.factor = ssdoResolutionFactor(config.ssdoResolution), .blur = config.ssdoBlur, .termImages = termImages});
        screenSpaceGi = &chain_.targets.result(kSsdoGi);
        if (config.ssdoTemporal) {
            temporalOutputs_ = {kSsdoGi, kSsdoBentCone};
            if (termImages) temporalOutputs_.insert(temporalOutputs_.end(), {kSsdoDirect, kSsdoBounce});
            temporal_ = std::make_unique<SsdoTemporalPass>();
            temporal_->create(ctx, t.width, t.height, uint32_t(temporalOutputs_.size()));
            std::vector<const Image*> sources;
            for (SsdoOutput o : temporalOutputs_) sources.push_back(&chain_.targets.result(o));
            temporal_->bind(ctx, t.depth, t.normalSpecPower, sources);
        }
    }

    if (method_.lpv)
        lpvLight_ = createImage(ctx, ImageDesc{.format = kLightFormat,
                                               .extent = {t.width, t.height, 1},
                                               .usage = VK_IMAGE_USAGE_STORAGE_BIT | VK_IMAGE_USAGE_SAMPLED_BIT});
    combinePass_.create(ctx, pool, t, method_.lpv ? &lpvLight_ : nullptr, screenSpaceGi);
    if (hasOcclusion()) debugPass_.create(ctx, pool, t, *screenSpaceGi, chain_.targets.result(kSsdoBentCone));

    combinePass_.update(combineParams());
}

gpu::GiCombineParams ScreenSpaceGi::combineParams() const {
    gpu::GiCombineParams params{};
    if (method_.ambient && !hasOcclusion()) {
        params.flags |= GI_COMBINE_AMBIENT;
        for (int i = 0; i < 9; ++i) params.ambientSh[i] = glm::vec4(ambient_.c[i] * config_.ambientIntensity, 0.0f);
    }
    // lpv+ssdo: the SSDO gi image already holds the LPV light its unblocked samples gathered.
    if (method_.lpv && !gatherLpv_) params.flags |= GI_COMBINE_LPV;
    // Through the bent cone the LPV lookup is already limited to the unoccluded directions.
    if (method_.lpv && !gatherLpv_ && hasOcclusion() && !method_.bentCone) params.flags |= GI_COMBINE_LPV_OCCLUDED;
    if (hasOcclusion()) params.flags |= GI_COMBINE_SCREEN_SPACE;
    params.width = targets_.width;
    params.height = targets_.height;
    return params;
}

ScreenSpaceGi::~ScreenSpaceGi() {
    combinePass_.destroy(ctx_);
    if (hasOcclusion()) debugPass_.destroy(ctx_);
    if (lpvLight_.image) destroyImage(ctx_, lpvLight_);
    if (temporal_) temporal_->destroy(ctx_);
    if (hasOcclusion()) chain_.destroy(ctx_);
}

void ScreenSpaceGi::bindLpv(const LpvGi& lpv) {
    if (gatherLpv_) chain_.bindLpv(ctx_, lpv.resolveParams(), lpv.lookupGrids());
}

const Image* ScreenSpaceGi::lpvBentCone() const {
    return method_.lpv && method_.bentCone ? &chain_.targets.result(kSsdoBentCone) : nullptr;
}

void ScreenSpaceGi::applyFrameKeys(const Config& next) {
    copyKeysOfScope(config_, next, KeyScope::Frame);
    settings_.radius = config_.ssdoRadius;
    settings_.bounceStrength = config_.ssdoBounceStrength;
    settings_.sampleCount = config_.ssdoSamples;
    settings_.hbaoDirections = config_.hbaoDirections;
    settings_.hbaoSteps = config_.hbaoSteps;
    settings_.hbaoAngleBiasDeg = config_.hbaoAngleBiasDeg;
    settings_.ambientIntensity = config_.ambientIntensity;
    combinePass_.update(combineParams());
}

void ScreenSpaceGi::prepare(const GiFrame& frame, std::vector<gpu::ViewUniforms>&, FrameData&) {
    previousCamera_ = camera_;
    camera_ = *frame.camera;
}

void ScreenSpaceGi::recordIndirect(const PassRecorder& rec, const FrameData& frame) {
    recordOcclusion(rec, frame);
    recordCombine(rec, frame);
}

void ScreenSpaceGi::recordOcclusion(const PassRecorder& rec, const FrameData&) {
    if (!hasOcclusion()) return;
    chain_.record(rec, camera_, settings_);
    if (!temporal_) return;
    {
        auto scope = rec.scope("ssdo_temporal");
        temporal_->record(rec, camera_, previousCamera_, config_.ssdoTemporalBlend, 0.02f);
    }
    // The accumulated images swap every frame; copy them over the chain's results, so that the
    // LPV resolve, the combine and the AOVs always read the same images.
    auto scope = rec.scope("ssdo_temporal_copy");
    for (size_t i = 0; i < temporalOutputs_.size(); ++i) {
        const Image& from = temporal_->result(uint32_t(i));
        const Image& to = chain_.targets.result(temporalOutputs_[i]);
        rec.use({{&from, uses::kTransferSource}, {&to, uses::kTransferDestination}});
        VkImageCopy region{.srcSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1},
                           .dstSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1},
                           .extent = to.extent};
        vkCmdCopyImage(rec.cmd(), from.image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, to.image,
                       VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &region);
    }
}

void ScreenSpaceGi::recordCombine(const PassRecorder& rec, const FrameData& frame) {
    auto scope = rec.scope("gi_combine");
    combinePass_.record(rec, *frame.targets);
}

void ScreenSpaceGi::recordDebugView(const PassRecorder& rec, const FrameData& frame, uint32_t debugView) {
    if (!hasOcclusion() || (debugView != DEBUG_VIEW_AO && debugView != DEBUG_VIEW_BENT_NORMAL)) return;
    auto scope = rec.scope("ssdo_debug");
    debugPass_.record(rec, *frame.targets, debugView);
}

bool ScreenSpaceGi::readAov(const std::string& name, const ImageReader& read, HostImage& out) const {
    if (name != "ao" && name != "bent_normal" && name != "ssdo_direct" && name != "ssdo_bounce") return false;
    if (!hasOcclusion())
        throw InputError("the " + name + " image needs a gi.method with ssao or ssdo (it is " + config_.giMethod + ")");
    const bool term = name == "ssdo_direct" || name == "ssdo_bounce";
    if (term && !hasTermImages())
        throw InputError("the " + name + " image was not asked for when the renderer was created");
    const SsdoOutput output = name == "ao"            ? kSsdoGi
                              : name == "bent_normal" ? kSsdoBentCone
                              : name == "ssdo_direct" ? kSsdoDirect
                                                      : kSsdoBounce;
    HostImage texels = read(result(output), 4);
    const size_t pixels = size_t(texels.width) * texels.height;
    out = HostImage{texels.width, texels.height, name == "ao" ? 1u : 3u, {}};
    out.pixels.resize(pixels * out.channels);
    HostImage albedo = term ? read(targets_.albedo, 3) : HostImage{};
    // The bounce AOV is what the frame adds: bounce_strength times the one-bounce term.
    const float scale = name == "ssdo_bounce" ? settings_.bounceStrength : 1.0f;
    for (size_t i = 0; i < pixels; ++i) {
        if (name == "ao") {
            out.pixels[i] = texels.pixels[i * 4 + 3];
            continue;
        }
        for (uint32_t c = 0; c < 3; ++c)
            out.pixels[i * 3 + c] = texels.pixels[i * 4 + c] * (term ? scale * albedo.pixels[i * 3 + c] : 1.0f);
    }
    return true;
}

uint64_t ScreenSpaceGi::memoryBytes() const {
    uint64_t bytes = hasOcclusion() ? ssdoTargetBytes(chain_.targets) : 0;
    bytes += lpvLight_.memoryBytes;
    if (temporal_) bytes += temporal_->memoryBytes();
    return bytes;
}

}  // namespace lpv
