// gi.method = ambient, ssao, ssdo (and the screen-space half of lpv+ss*,
// renderer/lpv_screen_space_gi.h): the SH ambient light, the screen-space occlusion (SSAO or
// SSDO, bent cones) and the GI combine (docs/SSDO.md). Owns the environment's SH9, the SSDO chain
// (src/ssdo/ssdo_chain), the optional temporal accumulation, the LPV light image the LPV resolve
// writes when it is combined with the rest, and the GI combine pass. Its stages
// (renderer/indirect_lighting.h):
//   prepare: this frame's camera
//   recordIndirect = recordOcclusion, then recordCombine:
//     recordOcclusion (after the light pre-pass, which the bounce reads; before the LPV resolve,
//       which reads the bent cone): ssdo_downsample, ssao or ssdo, ssdo_blur, ssdo_upsample,
//       ssdo_temporal (each when used)
//     recordCombine (after the LPV resolve, before compose): gi_combine, into
//       RenderTargets::indirectLight
//   recordDebugView: ssdo_debug, the ao and bent_normal debug views, when selected
#pragma once

#include <memory>
#include <string>

#include "config/config.h"
#include "passes/gi_combine_pass.h"
#include "passes/ssdo_debug_pass.h"
#include "passes/ssdo_temporal_pass.h"
#include "renderer/frame_data.h"
#include "renderer/indirect_lighting.h"
#include "sh.h"
#include "ssdo/ssdo_chain.h"

namespace lpv {

class LpvGi;

class VulkanContext;

// Whether the AOVs asked for need the SSDO direct and bounce terms at full resolution.
bool wantsSsdoTermImages(const std::vector<std::string>& aovs);

class ScreenSpaceGi : public IndirectLighting {
public:
    // termImages: keep the SSDO direct and bounce terms at full resolution (for their AOVs).
    // ambientSh: the environment's SH9 radiance (GiSetup::ambientSh; zero without one).
    ScreenSpaceGi(VulkanContext& ctx, VkDescriptorPool pool, const Config& config, const RenderTargets& targets,
                  const gpu::SH9Color& ambientSh, bool termImages);
    ~ScreenSpaceGi() override;
    ScreenSpaceGi(const ScreenSpaceGi&) = delete;
    ScreenSpaceGi& operator=(const ScreenSpaceGi&) = delete;

    // The image the LPV resolve writes instead of RenderTargets::indirectLight.
    const Image& lpvLight() const { return lpvLight_; }
    // The bent cone for the LPV resolve: null unless gi.method is lpv+ssdo+bentcone.
    const Image* lpvBentCone() const;

    void applyFrameKeys(const Config& next) override;
    void prepare(const GiFrame& frame, std::vector<gpu::ViewUniforms>& views, FrameData& data) override;
    void recordIndirect(const PassRecorder& rec, const FrameData& data) override;
    void recordOcclusion(const PassRecorder& rec, const FrameData& data);
    void recordCombine(const PassRecorder& rec, const FrameData& data);
    // DEBUG_VIEW_AO / DEBUG_VIEW_BENT_NORMAL.
    void recordDebugView(const PassRecorder& rec, const FrameData& data, uint32_t debugView) override;
    uint64_t memoryBytes() const override;
    // ao (1 channel, visibility V), bent_normal (3, world), ssdo_direct and ssdo_bounce (radiance:
    // albedo times the term; only with termImages).
    bool readAov(const std::string& name, const ImageReader& read, HostImage& out) const override;

    // Whether SSAO/SSDO runs (else the results below do not exist).
    bool hasOcclusion() const { return method_.occlusion != GiOcclusion::None; }
    // lpv+ssdo: the SSDO samples gather the LPV's radiance themselves (the resolve is not needed).
    bool gathersLpv() const { return gatherLpv_; }
    // Hands the SSDO pass the LPV to gather (call once, after the LPV exists).
    void bindLpv(const LpvGi& lpv);
    bool hasTermImages() const { return termImages_; }
    // Full-resolution results: kSsdoGi (rgb GI light,
    // a visibility), kSsdoDirect, kSsdoBounce (only with termImages), kSsdoBentCone.
    const Image& result(SsdoOutput output) const { return chain_.targets.result(output); }
    const gpu::SH9Color& ambientSh() const { return ambient_; }
    const SsdoSettings& settings() const { return settings_; }

private:
    gpu::GiCombineParams combineParams() const;  // from the method and the config
    VulkanContext& ctx_;
    Config config_;
    const RenderTargets& targets_;
    GiMethod method_;
    bool termImages_ = false;
    gpu::SH9Color ambient_{};  // SH9 radiance of the environment (zero when the ambient is off)
    SsdoSettings settings_;
    SsdoChain chain_;
    std::unique_ptr<SsdoTemporalPass> temporal_;
    std::vector<SsdoOutput> temporalOutputs_;
    Image lpvLight_;
    bool gatherLpv_ = false;
    GiCombinePass combinePass_;
    SsdoDebugPass debugPass_;  // created with the occlusion only
    gpu::ViewUniforms camera_{}, previousCamera_{};
};

// gi.method = ambient, ssao or ssdo.
std::unique_ptr<IndirectLighting> createScreenSpaceGi(const GiSetup& setup);
// Adds what ScreenSpaceGi allocates to `plan` (GiMethodInfo::planMemory).
void planScreenSpaceGiMemory(const Scene& scene, const Config& config, const std::vector<std::string>& aovs,
                             MemoryPlan& plan);

}  // namespace lpv
