// gi.method = lpv+ssao, lpv+ssdo, lpv+ssdo+bentcone: the LPV (renderer/lpv_gi.h) and the
// screen-space GI (renderer/screen_space_gi.h) in one frame (docs/SSDO.md, "Composition order").
// The LPV resolve writes the screen-space module's LPV light image instead of the indirect light,
// looking up through the SSDO bent cone with bentcone; with lpv+ssdo the SSDO samples gather the
// LPV themselves and the resolve does not run. Stages (renderer/indirect_lighting.h):
//   recordLightViews, recordVolumes: the LPV's (rsm; lpv_inject, lpv_geometry, lpv_propagate_c<i>)
//   recordIndirect: the SSDO chain (ssdo_*, which the resolve's bent cone needs), lpv_resolve,
//     then gi_combine into RenderTargets::indirectLight
//   recordDebugView: both modules' debug views
#pragma once

#include <memory>

#include "renderer/indirect_lighting.h"
#include "renderer/lpv_gi.h"
#include "renderer/screen_space_gi.h"

namespace lpv {

class LpvScreenSpaceGi : public IndirectLighting {
public:
    explicit LpvScreenSpaceGi(const GiSetup& setup);

    void prepare(const GiFrame& frame, std::vector<gpu::ViewUniforms>& views, FrameData& data) override;
    void recordLightViews(const PassRecorder& rec, const FrameData& data) override;
    void recordVolumes(const PassRecorder& rec, const FrameData& data) override;
    void recordIndirect(const PassRecorder& rec, const FrameData& data) override;
    void recordDebugView(const PassRecorder& rec, const FrameData& data, uint32_t debugView) override;
    void applyFrameKeys(const Config& next) override {
        lpv_->applyFrameKeys(next);
        screenSpace_->applyFrameKeys(next);
    }
    uint64_t memoryBytes() const override;
    void addStats(nlohmann::json& stats) const override;
    bool readAov(const std::string& name, const ImageReader& read, HostImage& out) const override;

    const LpvGi& lpv() const { return *lpv_; }
    const ScreenSpaceGi& screenSpace() const { return *screenSpace_; }

private:
    // Destroyed in reverse: the LPV resolve writes an image the screen-space module owns.
    std::unique_ptr<ScreenSpaceGi> screenSpace_;
    std::unique_ptr<LpvGi> lpv_;
};

std::unique_ptr<IndirectLighting> createLpvScreenSpaceGi(const GiSetup& setup);
// Adds what LpvScreenSpaceGi allocates to `plan` (GiMethodInfo::planMemory).
void planLpvScreenSpaceGiMemory(const Scene& scene, const Config& config, const std::vector<std::string>& aovs,
                                MemoryPlan& plan);

}  // namespace lpv
