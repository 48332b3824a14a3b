#include "renderer/lpv_screen_space_gi.h"

namespace lpv {

std::unique_ptr<IndirectLighting> createLpvScreenSpaceGi(const GiSetup& setup) {
    return std::make_unique<LpvScreenSpaceGi>(setup);
}

void planLpvScreenSpaceGiMemory(const Scene& scene, const Config& config, const std::vector<std::string>& aovs,
                                MemoryPlan& plan) {
    planScreenSpaceGiMemory(scene, config, aovs, plan);
    planLpvGiMemory(scene, config, aovs, plan);
}

LpvScreenSpaceGi::LpvScreenSpaceGi(const GiSetup& s) {
    screenSpace_ = std::make_unique<ScreenSpaceGi>(s.ctx, s.pool, s.config, s.targets, s.ambientSh, wantsSsdoTermImages(s.aovs));
    lpv_ = std::make_unique<LpvGi>(s.ctx, s.pool, s.scene, s.config, s.gpuScene, s.targets, s.gpuScene.views, s.lights,
                                   s.eye, s.viewDirection, screenSpace_->lpvLight(), screenSpace_->lpvBentCone());
    screenSpace_->bindLpv(*lpv_);
    lpv_->setResolveEnabled(!screenSpace_->gathersLpv());
}

void LpvScreenSpaceGi::prepare(const GiFrame& frame, std::vector<gpu::ViewUniforms>& views, FrameData& data) {
    lpv_->prepare(frame, views, data);
    screenSpace_->prepare(frame, views, data);
}

void LpvScreenSpaceGi::recordLightViews(const PassRecorder& rec, const FrameData& data) { lpv_->recordLightViews(rec, data); }

void LpvScreenSpaceGi::recordVolumes(const PassRecorder& rec, const FrameData& data) { lpv_->recordVolumes(rec, data); }

void LpvScreenSpaceGi::recordIndirect(const PassRecorder& rec, const FrameData& data) {
    screenSpace_->recordOcclusion(rec, data);
    lpv_->recordIndirect(rec, data);
    screenSpace_->recordCombine(rec, data);
}

void LpvScreenSpaceGi::recordDebugView(const PassRecorder& rec, const FrameData& data, uint32_t debugView) {
    lpv_->recordDebugView(rec, data, debugView);
    screenSpace_->recordDebugView(rec, data, debugView);
}

uint64_t LpvScreenSpaceGi::memoryBytes() const { return lpv_->memoryBytes() + screenSpace_->memoryBytes(); }

void LpvScreenSpaceGi::addStats(nlohmann::json& stats) const { lpv_->addStats(stats); }

bool LpvScreenSpaceGi::readAov(const std::string& name, const ImageReader& read, HostImage& out) const {
    return screenSpace_->readAov(name, read, out);
}

}  // namespace lpv
