// The whole screen-space occlusion chain for one output size, ready to record in a frame:
// [downsample] -> ssao/ssdo -> [blur] -> [upsample], with its targets (ssdo_targets.h) and
// descriptor sets. The frame reads targets.result(kSsdoGi) etc. afterwards. Timer scopes (when
// the recorder has a timer): "ssdo_downsample", "ssao" or "ssdo", "ssdo_blur", "ssdo_upsample".
#pragma once

#include <vector>

#include "passes/ssdo_blur_pass.h"
#include "passes/ssdo_downsample_pass.h"
#include "passes/ssdo_pass.h"
#include "passes/ssdo_upsample_pass.h"
#include "ssdo/ssdo_reference.h"
#include "ssdo/ssdo_targets.h"

namespace lpv {

class PassRecorder;
class VulkanContext;

struct SsdoChainOptions {
    uint32_t factor = 1;  // 1 full, 2 half, 4 quarter resolution
    bool blur = true;
    // Which outputs are blurred and upsampled: gi and bent cone always; the direct and bounce
    // terms only when their AOVs are wanted (each costs one more blur and upsample).
    bool termImages = false;
};

struct SsdoChain {
    SsdoDownsamplePass downsample;
    SsdoPass ssdo;
    SsdoBlurPass blur;
    SsdoUpsamplePass upsample;
    SsdoTargets targets;
    SsdoDownsamplePass::Job downsampleJob;  // empty at full resolution
    SsdoPass::Bindings ssdoBindings;
    SsdoBlurPass::Job blurJob;          // empty when blur is off
    SsdoUpsamplePass::Job upsampleJob;  // empty at full resolution

    // `sources`: the full-resolution G-buffer (ssdo_pass.h states the formats and layouts).
    void create(VulkanContext& ctx, const SsdoSources& sources, uint32_t width, uint32_t height,
                const SsdoChainOptions& options);
    // view.viewport must hold the full size (width, height, 1/width, 1/height), as the frame's
    // camera ViewUniforms do.
    void record(const PassRecorder& rec, const gpu::ViewUniforms& view, const SsdoSettings& settings) const;
    // The LPV the SSDO pass gathers with SSDO_FLAG_LPV_GATHER (SsdoPass::bindLpv).
    void bindLpv(VulkanContext& ctx, const Buffer& resolveParams, const std::vector<const Buffer*>& lookupGrids) {
        ssdo.bindLpv(ctx, ssdoBindings, &resolveParams, lookupGrids);
    }
    void destroy(VulkanContext& ctx);
};

}  // namespace lpv
