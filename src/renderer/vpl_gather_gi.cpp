#include "renderer/vpl_gather_gi.h"

#include <algorithm>

#include "core/resource_sync.h"
#include "core/input_error.h"
#include "core/vk_context.h"
#include "renderer/light_setup.h"
#include "renderer/memory_plan.h"

namespace lpv {

void planVplGatherGiMemory(const Scene& scene, const Config& config, const std::vector<std::string>&, MemoryPlan& plan) {
    const uint32_t layers = countRsmLayers(scene);
    const uint32_t res = config.vplGatherRsmResolution;
    planRsmMemory(res, layers, "vpl_gather.rsm_resolution", plan);
    const uint64_t vpls = std::max<uint64_t>(uint64_t(layers) * res * res, 1);
    plan.addBuffer("the VPLs and their surfels (" + std::to_string(vpls) + ", the RSM texels)",
                   vpls * (sizeof(gpu::LpvVpl) + sizeof(gpu::LpvSurfel)));
}

std::unique_ptr<IndirectLighting> createVplGatherGi(const GiSetup& s) {
    return std::make_unique<VplGatherGi>(s.ctx, s.pool, s.scene, s.config, s.gpuScene, s.targets, s.gpuScene.views, s.lights);
}

VplGatherGi::VplGatherGi(VulkanContext& ctx, VkDescriptorPool pool, const Scene& scene, const Config& config,
                         const GpuScene& gpuScene, const RenderTargets& targets, const Buffer& views, const Buffer& lights)
    : ctx_(ctx), scene_(scene), config_(config) {
    rsmLayers_ = countRsmLayers(scene);
    const uint32_t res = config.vplGatherRsmResolution;
    vplCount_ = rsmLayers_ * res * res;
    // Every VPL lights every pixel: past this many pairs a frame takes minutes on a CPU device
    // (about 45 million pairs per second on lavapipe, docs/BENCHMARKS.md), which is a hang to
    // the user, not a reference.
    const uint64_t pairs = uint64_t(vplCount_) * targets.width * targets.height;
    if (pairs > kMaxVplGatherPairs)
        throw InputError("vpl_gather: " + std::to_string(vplCount_) + " VPLs x " + std::to_string(targets.width) + "x" +
                         std::to_string(targets.height) + " pixels = " + std::to_string(pairs) +
                         " VPL-pixel pairs per frame, more than " + std::to_string(kMaxVplGatherPairs) +
                         "; lower vpl_gather.rsm_resolution or the render size");
    rsm_ = createRsmTargets(ctx, res, rsmLayers_, "vpl_gather.rsm_resolution");
    const VkBufferUsageFlags usage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_SRC_BIT;
    vpls_ = createVec4TexelBuffer(ctx, std::max(vplCount_, 1u) * sizeof(gpu::LpvVpl), usage);
    surfels_ = createVec4TexelBuffer(ctx, std::max(vplCount_, 1u) * sizeof(gpu::LpvSurfel), usage);
    rsmPass_.create(ctx, pool, gpuScene, lights, rsmLayers_);
    extractPass_.create(ctx, pool, rsm_, targets, views, vpls_, surfels_);
    gatherPass_.create(ctx, pool, targets, views, vpls_, surfels_, targets.indirectLight);
}

VplGatherGi::~VplGatherGi() {
    gatherPass_.destroy(ctx_);
    extractPass_.destroy(ctx_);
    rsmPass_.destroy(ctx_);
    destroyBuffer(ctx_, vpls_);
    destroyBuffer(ctx_, surfels_);
    destroyRsmTargets(ctx_, rsm_);
}

void VplGatherGi::prepare(const GiFrame&, std::vector<gpu::ViewUniforms>& views, FrameData& frame) {
    rsmPass_.prepare(scene_, config_.vplGatherRsmResolution, config_.lpvRsmSnap, views, frame);
}

void VplGatherGi::recordLightViews(const PassRecorder& rec, const FrameData& frame) {
    if (rsmLayers_ == 0) return;
    auto scope = rec.scope("rsm");
    rsmPass_.record(rec, frame, rsm_);
}

void VplGatherGi::recordIndirect(const PassRecorder& rec, const FrameData& frame) {
    // The extraction's descriptor set also names the G-buffer (for the LPV's G-buffer surfels),
    // so it runs after the G-buffer pass, like the LPV's.
    if (rsmLayers_ > 0) {
        auto scope = rec.scope("lpv_vpls");
        extractPass_.recordRsm(rec, rsm_, rsmLayers_);
    }
    auto scope = rec.scope("vpl_gather");
    gatherPass_.record(rec, *frame.targets, rsmLayers_ == 0 ? 0u : vplCount_);
}

void VplGatherGi::addStats(nlohmann::json& stats) const {
    stats["vpl_gather"] = {{"rsm_resolution", config_.vplGatherRsmResolution},
                           {"vpls", vplCount_},
                           {"memory_bytes", memoryBytes()}};
}

}  // namespace lpv
