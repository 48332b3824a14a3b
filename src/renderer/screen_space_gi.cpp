#include "renderer/screen_space_gi.h"

#include <cstdlib>
#include <filesystem>

#include "core/gpu_timer.h"
#include "core/input_error.h"
#include "core/vk_context.h"
#include "lpv/sh_environment.h"
#include "renderer/lpv_gi.h"

namespace lpv {

std::string resolveEnvironmentPath(const std::string& configured) {
    std::filesystem::path path(configured);
    if (path.is_absolute()) return configured;
    const char* root = std::getenv("LPV_DATA_DIR");
    return (std::filesystem::path(root && *root ? root : LPV_SOURCE_DIR) / path).lexically_normal().string();
}

bool ScreenSpaceGi::needed(const Config& config) {
    GiMethod method = parseGiMethod(config.giMethod);
    return method.ambient || method.occlusion != GiOcclusion::None;
}

ScreenSpaceGi::ScreenSpaceGi(VulkanContext& ctx, VkDescriptorPool pool, const Config& config, const RenderTargets& t,
                             bool termImages)
    : ctx_(ctx), config_(config), method_(parseGiMethod(config.giMethod)) {
    if (method_.ambient && config.ambientEnabled) {
        try {
            ambient_ = loadEnvironmentSh(resolveEnvironmentPath(config.ambientEnvironment));
        } catch (const InputError& e) {
            throw InputError("ambient.environment: " + e.text);
        }
    }
    gatherLpv_ = method_.lpv && method_.occlusion == GiOcclusion::Ssdo && !method_.bentCone;
    settings_ = SsdoSettings{.sampleCount = config.ssdoSamples,
                             .radius = config.ssdoRadius,
                             .bounceStrength = config.ssdoBounceStrength,
                             .mode = method_.occlusion == GiOcclusion::Ssao ? SSDO_MODE_AO : SSDO_MODE_SSDO,
                             .bentCone = method_.bentCone,
                             .gatherLpv = gatherLpv_,
                             .ambient = ambient_,
                             .ambientIntensity = config.ambientIntensity};

    VkImageView screenSpaceGi = VK_NULL_HANDLE;
    if (hasOcclusion()) {
        termImages_ = termImages;
        SsdoSources sources{t.depth.view, VK_IMAGE_LAYOUT_DEPTH_READ_ONLY_OPTIMAL, t.normalSpecPower.view,
                            t.diffuseLight.view, t.albedo.view};
        chain_.create(ctx, sources, t.width, t.height,
                      {.factor = ssdoResolutionFactor(config.ssdoResolution), .blur = config.ssdoBlur, .termImages = termImages});
        screenSpaceGi = chain_.targets.result(kSsdoGi).view;
        if (config.ssdoTemporal) {
            temporalOutputs_ = {kSsdoGi, kSsdoBentCone};
            if (termImages) temporalOutputs_.insert(temporalOutputs_.end(), {kSsdoDirect, kSsdoBounce});
            temporal_ = std::make_unique<SsdoTemporalPass>();
            temporal_->create(ctx, t.width, t.height, uint32_t(temporalOutputs_.size()));
            std::vector<const Image*> sources;
            for (SsdoOutput o : temporalOutputs_) sources.push_back(&chain_.targets.result(o));
            temporal_->bind(ctx, t.depth.view, t.normalSpecPower.view, sources);
        }
    }

    VkImageView lpvView = VK_NULL_HANDLE;
    if (method_.lpv) {
        lpvLight_ = createImage(ctx, ImageDesc{.format = kLightFormat,
                                               .extent = {t.width, t.height, 1},
                                               .usage = VK_IMAGE_USAGE_STORAGE_BIT | VK_IMAGE_USAGE_SAMPLED_BIT});
        ctx.submitAndWait([&](VkCommandBuffer cmd) {
            imageBarrier(cmd, lpvLight_, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_GENERAL, VK_PIPELINE_STAGE_2_NONE, 0,
                         VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT);
        });
        lpvView = lpvLight_.view;
    }
    combinePass_.create(ctx, pool, t, lpvView, screenSpaceGi);
    if (hasOcclusion()) debugPass_.create(ctx, pool, t, screenSpaceGi, chain_.targets.result(kSsdoBentCone).view);

    gpu::GiCombineParams params{};
    if (method_.ambient && !hasOcclusion()) {
        params.flags |= GI_COMBINE_AMBIENT;
        for (int i = 0; i < 9; ++i) params.ambientSh[i] = glm::vec4(ambient_.c[i] * config.ambientIntensity, 0.0f);
    }
    // lpv+ssdo: the SSDO gi image already holds the LPV light its unblocked samples gathered.
    if (method_.lpv && !gatherLpv_) params.flags |= GI_COMBINE_LPV;
    // Through the bent cone the LPV lookup is already limited to the unoccluded directions.
    if (method_.lpv && !gatherLpv_ && hasOcclusion() && !method_.bentCone) params.flags |= GI_COMBINE_LPV_OCCLUDED;
    if (hasOcclusion()) params.flags |= GI_COMBINE_SCREEN_SPACE;
    params.width = t.width;
    params.height = t.height;
    combinePass_.update(params);
}

ScreenSpaceGi::~ScreenSpaceGi() {
    combinePass_.destroy(ctx_);
    if (hasOcclusion()) debugPass_.destroy(ctx_);
    if (lpvLight_.image) destroyImage(ctx_, lpvLight_);
    if (temporal_) temporal_->destroy(ctx_);
    if (hasOcclusion()) chain_.destroy(ctx_);
}

void ScreenSpaceGi::bindLpv(const LpvGi& lpv) {
    if (gatherLpv_) chain_.bindLpv(ctx_, lpv.resolveParams().buffer, lpv.accumulatedBuffers());
}

VkImageView ScreenSpaceGi::lpvBentCone() const {
    return method_.lpv && method_.bentCone ? chain_.targets.result(kSsdoBentCone).view : VK_NULL_HANDLE;
}

void ScreenSpaceGi::prepare(const gpu::ViewUniforms& camera) {
    previousCamera_ = camera_;
    camera_ = camera;
}

void ScreenSpaceGi::recordOcclusion(VkCommandBuffer cmd, const FrameData& frame) {
    if (!hasOcclusion()) return;
    chain_.record(cmd, camera_, settings_, frame.timer);
    if (!temporal_) return;
    temporal_->record(cmd, camera_, previousCamera_, config_.ssdoTemporalBlend, 0.02f, frame.timer);
    // The accumulated images swap every frame; copy them over the chain's results, so that the
    // LPV resolve, the combine and the AOVs always read the same images.
    frame.timer->begin(cmd, "ssdo_temporal_copy");
    for (size_t i = 0; i < temporalOutputs_.size(); ++i) {
        const Image& from = temporal_->result(uint32_t(i));
        const Image& to = chain_.targets.result(temporalOutputs_[i]);
        imageBarrier(cmd, from, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                     VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT, VK_PIPELINE_STAGE_2_COPY_BIT,
                     VK_ACCESS_2_TRANSFER_READ_BIT);
        imageBarrier(cmd, to, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                     VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_SAMPLED_READ_BIT, VK_PIPELINE_STAGE_2_COPY_BIT,
                     VK_ACCESS_2_TRANSFER_WRITE_BIT);
        VkImageCopy region{.srcSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1},
                           .dstSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1},
                           .extent = to.extent};
        vkCmdCopyImage(cmd, from.image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, to.image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                       1, &region);
        imageBarrier(cmd, from, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                     VK_PIPELINE_STAGE_2_COPY_BIT, 0, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_SAMPLED_READ_BIT);
        imageBarrier(cmd, to, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                     VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                     VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT | VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                     VK_ACCESS_2_SHADER_SAMPLED_READ_BIT);
    }
    frame.timer->end(cmd);
}

void ScreenSpaceGi::recordCombine(VkCommandBuffer cmd, const FrameData& frame) {
    combinePass_.record(cmd, *frame.targets, *frame.timer);
}

void ScreenSpaceGi::recordDebugView(VkCommandBuffer cmd, const FrameData& frame, uint32_t debugView) {
    if (!hasOcclusion() || (debugView != DEBUG_VIEW_AO && debugView != DEBUG_VIEW_BENT_NORMAL)) return;
    debugPass_.record(cmd, *frame.targets, debugView, *frame.timer);
}

uint64_t ScreenSpaceGi::memoryBytes() const {
    uint64_t bytes = hasOcclusion() ? ssdoTargetBytes(chain_.targets) : 0;
    const uint64_t fullImage = uint64_t(lpvLight_.extent.width) * lpvLight_.extent.height * 8;
    if (lpvLight_.image) bytes += fullImage;
    if (temporal_) {
        const uint64_t pixels = uint64_t(chain_.targets.width) * chain_.targets.height;
        bytes += 2 * (pixels * 8 * temporalOutputs_.size() + pixels * 4);
    }
    return bytes;
}

}  // namespace lpv
