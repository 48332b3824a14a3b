// The deferred-lighting renderer: owns the GPU scene, the targets and the passes, and chains
// them in recordFrame(). Independent of where the image goes: the headless CLI reads the
// targets back; the interactive app copies `targets().display` into its swapchain.
#pragma once

#include <chrono>

#include <memory>
#include <string>
#include <vector>

#include "config/config.h"
#include "core/gpu_timer.h"
#include "core/resource_sync.h"
#include "passes/bloom_pass.h"
#include "passes/compose_pass.h"
#include "passes/color_grading_pass.h"
#include "passes/film_grain_pass.h"
#include "passes/fxaa_pass.h"
#include "passes/gbuffer_pass.h"
#include "passes/light_prepass.h"
#include "passes/shadow_pass.h"
#include "passes/tonemap_pass.h"
#include "renderer/host_image.h"
#include "renderer/indirect_lighting.h"
#include "renderer/light_setup.h"
#include "renderer/lpv_gi.h"
#include "renderer/vpl_gather_gi.h"

namespace lpv {

class VulkanContext;

// The camera the frame was rendered with (glTF's or the fitted one), for the stats JSON and
// the reference renderer.
struct CameraState {
    glm::mat4 worldFromView{1.0f};
    float yfov = 0.8f, aspect = 1.0f, znear = 0.05f, zfar = 100.0f;
};

class Renderer {
public:
    // aovs: the readback() names the caller will ask for beyond the always-available ones (the
    // SSDO terms cost extra filtering and are kept only when asked for).
    Renderer(VulkanContext& ctx, const Scene& scene, const Config& config, const std::vector<std::string>& aovs = {});
    ~Renderer();
    Renderer(const Renderer&) = delete;
    Renderer& operator=(const Renderer&) = delete;

    // A new output size: recreates the render targets, the passes bound to them and the GI method
    // (the GPU scene, its pipelines and the timer's history stay). Throws InputError for a size
    // outside render.width / render.height's range.
    void resize(uint32_t width, uint32_t height);

    // A new config, applied the cheapest way its changed keys allow (config.h, KeyScope): Frame
    // keys from the next frame on, Resources keys by rebuilding what resize() rebuilds. Throws
    // InputError before anything changes for an invalid config or a changed Scene key
    // (material.anisotropy, the defaults, render.camera: the caller makes a new Renderer), and
    // after going back to the previous config when the new one's resources cannot be made.
    void reconfigure(const Config& next);
    const Config& config() const { return config_; }

    // Records the transition of `targets().display` for a transfer read (the interactive app
    // blits it into its swapchain after renderFrame()) and returns it.
    const Image& displayAsTransferSource(VkCommandBuffer cmd);

    // CPU work before recording: camera, culling, shadow views, light bounds.
    void prepareFrame();
    // The frame: only chains the passes.
    void recordFrame(VkCommandBuffer cmd);
    // prepare + record + submit + wait + collect timestamps (recorded when `countTimings`).
    void renderFrame(bool countTimings);

    // Read back after renderFrame(). Names: "display" (RGBA8 as 0..1 floats, 4 channels),
    // "hdr", "direct" (hdr minus indirect), "indirect" (the GI's radiance alone), "albedo",
    // "normal" (3 channels), "depth" (1 channel, view distance along -Z); with SSAO or SSDO:
    // "ao" (1 channel, visibility V), "bent_normal" (3 channels, world), and when asked for at
    // construction "ssdo_direct", "ssdo_bounce" (radiance: albedo times the term); with post.bloom:
    // "bloom" (the chain's first level, half size: the sum of every level, before the division
    // by their count).
    HostImage readback(const std::string& name);

    const GpuTimer& timer() const { return *timer_; }
    const CameraState& camera() const { return camera_; }
    const RenderTargets& targets() const { return targets_; }
    gpu::LuminanceStats luminanceStats() const { return tonemapPass_.lastStats(); }
    // The last frame's tone-mapping parameters (with luminanceStats(): the curve it applied).
    const gpu::TonemapParams& tonemapParams() const { return tonemapParams_; }
    // Duiker's film curve table the tone map reads (tonemap.film_curve or the built-in one).
    const std::vector<float>& filmCurve() const { return filmCurve_; }
    // The colour grading tables (post.grading_lut, post.grading_lut_b) and the last frame's
    // grading parameters: with them, lpv::gradeColor is what the grading pass computed.
    const GradingLuts& gradingLuts() const { return gradingLuts_; }
    const gpu::ColorGradingParams& gradingParams() const { return gradingParams_; }
    // The anti-aliasing pass's parameters (post.fxaa_*): with them, lpv::fxaaImage is its CPU reference.
    gpu::FxaaParams fxaaParams() const;
    uint64_t gpuMemoryBytes() const;
    // What the up-front memory plan (renderer/memory_plan.h) counted for the current config.
    uint64_t plannedMemoryBytes() const { return plannedMemoryBytes_; }
    const FrameData& frameData() const { return frame_; }
    // The GI method (null for gi.method = none).
    const IndirectLighting* gi() const { return gi_.get(); }
    // For the tests: the LPV, when gi.method uses it (else null), and the brute-force VPL gather,
    // when gi.method is vpl_gather (else null).
    const LpvGi* lpv() const;
    const VplGatherGi* vplGather() const { return dynamic_cast<const VplGatherGi*>(gi_.get()); }

private:
    HostImage readbackImageAs(const Image& image, uint32_t channels);
    // The adaptation time of this frame: tonemap.adaptation_step_s, else the time since the
    // previous frame began; 0 (start adapted) for the first frame of new resources.
    float adaptationStep();
    void createSizedResources();
    void destroySizedResources();

    VulkanContext& ctx_;
    const Scene& scene_;
    Config config_;
    std::vector<std::string> aovs_;
    VkDescriptorPool scenePool_ = VK_NULL_HANDLE;  // the GPU scene's material sets
    VkDescriptorPool framePool_ = VK_NULL_HANDLE;  // the sets of the passes and the GI method
    GpuScene gpuScene_;
    RenderTargets targets_;
    Buffer lightsBuffer_;
    std::unique_ptr<GpuTimer> timer_;
    ResourceSync sync_;  // the last use of every image and buffer the passes declare
    ShadowPass shadowPass_;
    GBufferPass gbufferPass_;
    LightPrepass lightPrepass_;
    EnvironmentLighting environment_;  // the SH ambient and the specular reflection's images
    ComposePass composePass_;
    TonemapPass tonemapPass_;
    BloomPass bloomPass_;
    ColorGradingPass colorGradingPass_;
    FxaaPass fxaaPass_;
    FilmGrainPass filmGrainPass_;
    uint32_t grainFrame_ = 0;  // frames rendered, for a new grain pattern each frame
    uint32_t grainSeed_ = 0;   // this frame's grain pattern
    std::unique_ptr<IndirectLighting> gi_;
    FrameData frame_;
    CameraState camera_;
    std::vector<float> filmCurve_;
    GradingLuts gradingLuts_;
    gpu::ColorGradingParams gradingParams_{};
    gpu::TonemapParams tonemapParams_{};
    std::chrono::steady_clock::time_point previousFrameStart_{};
    uint64_t plannedMemoryBytes_ = 0;
    bool adaptationStarted_ = false;  // false until the first frame after createSizedResources()
    VkCommandBuffer cmd_ = VK_NULL_HANDLE;
    VkFence fence_ = VK_NULL_HANDLE;
};

}  // namespace lpv
