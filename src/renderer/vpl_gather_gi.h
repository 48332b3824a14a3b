// gi.method = vpl_gather: the brute-force reference of the LPV's one-bounce light (Dachsbacher
// and Stamminger 2005; docs/VPL_GATHER.md). Owns RSMs of vpl_gather.rsm_resolution texels, the VPL
// and surfel buffers and the gather pass. Its stages (renderer/indirect_lighting.h):
//   recordLightViews: rsm
//   recordIndirect: lpv_vpls (the RSM texels as VPLs, the extraction the LPV injects from), then
//     vpl_gather, into RenderTargets::indirectLight.
// Not a real-time method: its cost is VPLs x pixels (docs/BENCHMARKS.md).
#pragma once

#include <cstdint>

#include "config/config.h"
#include "passes/lpv_extract_pass.h"
#include "passes/rsm_pass.h"
#include "passes/vpl_gather_pass.h"
#include "renderer/frame_data.h"
#include "renderer/indirect_lighting.h"

namespace lpv {

class VulkanContext;

// The most VPL-pixel pairs one frame may gather (2^34: about 6 minutes on lavapipe, a few tens
// of milliseconds on a desktop GPU). Above it the constructor throws InputError.
inline constexpr uint64_t kMaxVplGatherPairs = uint64_t(1) << 34;

class VplGatherGi : public IndirectLighting {
public:
    VplGatherGi(VulkanContext& ctx, VkDescriptorPool pool, const Scene& scene, const Config& config, const GpuScene& gpuScene,
                const RenderTargets& targets, const Buffer& views, const Buffer& lights);
    ~VplGatherGi() override;
    VplGatherGi(const VplGatherGi&) = delete;
    VplGatherGi& operator=(const VplGatherGi&) = delete;

    // Appends the RSM views to `views` and fills data.rsmViews (without draws).
    void prepare(const GiFrame& frame, std::vector<gpu::ViewUniforms>& views, FrameData& data) override;
    void recordLightViews(const PassRecorder& rec, const FrameData& data) override;
    void recordIndirect(const PassRecorder& rec, const FrameData& data) override;
    uint64_t memoryBytes() const override { return rsm_.bytes() + vpls_.size + surfels_.size; }
    // The "vpl_gather" block: its RSM size and VPL count.
    void addStats(nlohmann::json& stats) const override;

    uint32_t vplCount() const { return vplCount_; }  // RSM texels, the empty ones included
    const Buffer& vplBuffer() const { return vpls_; }

private:
    VulkanContext& ctx_;
    const Scene& scene_;
    const Config& config_;
    RsmTargets rsm_;
    uint32_t rsmLayers_ = 0, vplCount_ = 0;
    Buffer vpls_, surfels_;
    RsmPass rsmPass_;
    LpvExtractPass extractPass_;
    VplGatherPass gatherPass_;
};

std::unique_ptr<IndirectLighting> createVplGatherGi(const GiSetup& setup);
// Adds what VplGatherGi allocates to `plan` (GiMethodInfo::planMemory).
void planVplGatherGiMemory(const Scene& scene, const Config& config, const std::vector<std::string>& aovs, MemoryPlan& plan);

}  // namespace lpv
