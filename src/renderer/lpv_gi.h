// gi.method = lpv (and radiance_hints): the light propagation volume GI (Dachsbacher and
// Stamminger 2005; Kaplanyan and Dachsbacher 2010; docs/LPV.md). Owns the RSMs, the VPL and surfel
// buffers, one LpvVolume per cascade and the passes that fill and read them. Its stages
// (renderer/indirect_lighting.h) and their timer scopes:
//   recordLightViews: rsm
//   recordVolumes: lpv_inject (VPLs into every cascade), lpv_geometry (RSM, G-buffer and scene
//     surfels into every geometry volume), lpv_propagate_c<i> (per cascade), lpv_lookup_grid (the
//     half-precision grids the lookups read, with lpv.self_exclusion one per normal bin,
//     LpvLookupGridPass)
//   recordIndirect: lpv_resolve (with lpv.resolve_resolution half or quarter between
//     lpv_downsample and lpv_upsample), into RenderTargets::indirectLight or, combined with screen-space
//     GI (renderer/lpv_screen_space_gi.h), into the image the GI combine pass reads
//   recordDebugView: lpv_debug, the LPV debug views, when one is selected.
// With gi.method = radiance_hints (Papaioannou 2011; docs/RADIANCE_HINTS.md) the same grid is filled
// another way: recordVolumes runs rh_vpls (the RSM texels as VPLs), lpv_geometry (only with
// radiance_hints.occlusion) and rh_gather_c<i> (every VPL gathered at every cell centre) instead
// of injection and propagation; the RSMs, cascades, resolve and debug views are the LPV's.
#pragma once

#include <memory>
#include <vector>

#include "config/config.h"
#include "lpv/lpv_cascades.h"
#include "lpv/lpv_volume.h"
#include "passes/lpv_debug_pass.h"
#include "passes/lpv_lookup_grid_pass.h"
#include "passes/lpv_extract_pass.h"
#include "passes/lpv_inject_pass.h"
#include "passes/lpv_propagate_pass.h"
#include "passes/lpv_resolve_pass.h"
#include "passes/radiance_hints_pass.h"
#include "passes/ssdo_blur_pass.h"
#include "passes/ssdo_downsample_pass.h"
#include "passes/ssdo_upsample_pass.h"
#include "passes/rsm_pass.h"
#include "renderer/frame_data.h"
#include "renderer/indirect_lighting.h"

namespace lpv {

class VulkanContext;

// What the LPV used this frame (for the stats JSON and the tests).
struct LpvFrameInfo {
    LpvPlan plan;
    uint32_t vplCount = 0;     // RSM texels (VPLs, many of zero flux where the RSM saw nothing)
    uint32_t surfelCount = 0;  // RSM texels + G-buffer surfels
    uint32_t sceneSurfelCount = 0;  // the scene's triangles sampled (lpv.scene_occlusion), 0 without
    float sceneSurfelSpacing = 0.0f;  // their world spacing, after lpv.scene_surfels_max
    uint64_t memoryBytes = 0;  // volumes, RSMs, VPL and surfel buffers
    float enclosure = 0.0f;    // sceneRays (computed only when lpv.multiple_bounces is auto)
    float meanFreePath = 0.0f;  // ditto: the probe rays' mean distance to the nearest hit (world)
    bool multipleBounces = false;  // lpv.multiple_bounces, resolved (lpvMultipleBounces)
    bool radianceHints = false;    // the grid is gathered (radiance hints), not propagated
};

// The most VPL-probe pairs one frame of radiance hints may gather (2^34, as for the VPL gather:
// minutes on lavapipe). Above it the constructor throws InputError.
inline constexpr uint64_t kMaxRadianceHintsPairs = uint64_t(1) << 34;

class LpvGi : public IndirectLighting {
public:
    // views: the GpuScene views buffer; lights: the lights buffer; resolveOutput: the image the
    // resolve writes; bentCone: the SSDO bent cone to look up through, or null.
    LpvGi(VulkanContext& ctx, VkDescriptorPool pool, const Scene& scene, const Config& config, const GpuScene& gpuScene,
          const RenderTargets& targets, const Buffer& views, const Buffer& lights, const glm::vec3& eye,
          const glm::vec3& viewDirection, const Image& resolveOutput, const Image* bentCone = nullptr);
    ~LpvGi() override;
    LpvGi(const LpvGi&) = delete;
    LpvGi& operator=(const LpvGi&) = delete;

    // Places the cascades for this camera, appends the RSM views to `views` and fills
    // data.rsmViews (without draws).
    void prepare(const GiFrame& frame, std::vector<gpu::ViewUniforms>& views, FrameData& data) override;
    void recordLightViews(const PassRecorder& rec, const FrameData& data) override;
    void recordVolumes(const PassRecorder& rec, const FrameData& data) override;
    // The resolve (unless setResolveEnabled(false)).
    void recordIndirect(const PassRecorder& rec, const FrameData& data) override;
    // The LPV debug views (DEBUG_VIEW_RSM_* and the slices).
    void recordDebugView(const PassRecorder& rec, const FrameData& data, uint32_t debugView) override;
    uint64_t memoryBytes() const override { return info_.memoryBytes; }
    // The "lpv" block: what the LPV chose (auto mode's cascades and iterations) and what it holds.
    void addStats(nlohmann::json& stats) const override;
    void applyFrameKeys(const Config& next) override { copyKeysOfScope(config_, next, KeyScope::Frame); }

    const LpvFrameInfo& info() const { return info_; }
    const std::vector<LpvVolume>& volumes() const { return volumes_; }
    const RsmTargets& rsm() const { return rsm_; }
    const Buffer& vplBuffer() const { return vpls_; }
    // For the SSDO gather: the cascades' lookup parameters and the grids it looks up
    // (LpvVolume::lookupGrid).
    const Buffer& resolveParams() const { return resolvePass_.params; }
    std::vector<const Buffer*> lookupGrids() const;
    // Off when another pass reads the LPV itself (lpv+ssdo gathers it per sample).
    void setResolveEnabled(bool enabled) { resolveEnabled_ = enabled; }

private:
    uint32_t rsmResolution() const;
    void recordGeometry(const PassRecorder& rec, const FrameData& frame);
    void recordRadianceHints(const PassRecorder& rec, const FrameData& frame);
    void recordLookupGrids(const PassRecorder& rec);

    VulkanContext& ctx_;
    const Scene& scene_;
    Config config_;
    RsmTargets rsm_;
    uint32_t rsmLayers_ = 0;
    Buffer vpls_, surfels_;
    // lpv.scene_occlusion: the scene surfels, their bindings per cascade and the placement each
    // cascade's scene sums were made for (re-injected when it changes).
    Buffer sceneSurfels_;
    std::vector<LpvInjectPass::Bindings> sceneInjectBindings_;
    std::vector<GridPlacement> sceneInjectedAt_;
    RsmPass rsmPass_;
    LpvExtractPass extractPass_;
    std::vector<LpvVolume> volumes_;
    LpvInjectPass injectPass_;
    std::vector<LpvInjectPass::Bindings> injectBindings_;
    LpvPropagatePass propagatePass_;
    std::vector<LpvPropagatePass::Bindings> propagateBindings_;
    LpvLookupGridPass lookupGridPass_;
    std::vector<LpvLookupGridPass::Bindings> lookupGridBindings_;
    RadianceHintsPass radianceHintsPass_;
    std::vector<RadianceHintsPass::Bindings> radianceHintsBindings_;
    LpvResolvePass resolvePass_;
    // lpv.resolve_resolution half / quarter: the downsampled G-buffer, the low-resolution resolve
    // image and the SSDO chain's downsample and upsample passes (factor 1 and empty otherwise).
    SsdoTargets lowGbuffer_;
    Image lowLight_;
    SsdoDownsamplePass downsamplePass_;
    SsdoDownsamplePass::Job downsampleJob_;
    SsdoUpsamplePass upsamplePass_;
    SsdoUpsamplePass::Job upsampleJob_;
    gpu::ViewUniforms camera_{};
    LpvDebugPass debugPass_;
    LpvFrameInfo info_;
    float pixelAngle_ = 0.0f;
    double fluxBound_ = 0.0;
    bool resolveEnabled_ = true;
};

// gi.method = lpv or radiance_hints alone: the resolve writes RenderTargets::indirectLight.
std::unique_ptr<IndirectLighting> createLpvGi(const GiSetup& setup);
// Adds what LpvGi allocates to `plan` (GiMethodInfo::planMemory).
void planLpvGiMemory(const Scene& scene, const Config& config, const std::vector<std::string>& aovs, MemoryPlan& plan);

}  // namespace lpv
