// The interface every GI method implements, and what it is created with. The renderer holds one
// IndirectLighting (none for gi.method = none), made by the factory of its entry in the method
// registry (giMethods(), src/renderer/gi_methods.cpp), and calls it at fixed places in the frame:
//
//   prepare           CPU, before recording: this frame's camera; appends the views its light
//                     passes render (RSMs) and fills frame.rsmViews
//   recordLightViews  after the shadow maps: light-space passes (the RSMs)
//   recordVolumes     after the G-buffer: world-space grids (LPV injection and propagation)
//   recordIndirect    after the light pre-pass: writes RenderTargets::indirectLight (irradiance
//                     / pi), which compose multiplies by the albedo
//   recordDebugView   after the tone map: its own debug views over RenderTargets::display
//
// Adding a method: its folder of passes and this interface's implementation, then one registry
// line (docs/OVERVIEW.md, "Adding a GI method").
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <nlohmann/json.hpp>

#include "config/config.h"
#include "renderer/frame_data.h"
#include "renderer/host_image.h"
#include "sh.h"

namespace lpv {

class PassRecorder;
class VulkanContext;
struct Buffer;
struct GpuScene;
struct Image;

// What a method is created with: the device, the scene, the frame's targets and buffers.
struct GiSetup {
    VulkanContext& ctx;
    VkDescriptorPool pool;  // the renderer's pool (methods whose passes own pools use those)
    const Scene& scene;
    const Config& config;
    const GpuScene& gpuScene;
    const RenderTargets& targets;
    const Buffer& lights;                 // gpu::LightParams per light
    const std::vector<std::string>& aovs;  // the AOV names the caller will read back
    // The environment's SH9 radiance (renderer/environment_lighting.h), zero unless gi.method
    // uses the ambient light and ambient.enabled is on.
    gpu::SH9Color ambientSh{};
    glm::vec3 eye{0.0f}, viewDirection{0.0f, 0.0f, -1.0f};  // the first frame's camera
};

// The camera of one frame, for prepare().
struct GiFrame {
    glm::vec3 eye{0.0f}, viewDirection{0.0f, 0.0f, -1.0f};
    const gpu::ViewUniforms* camera = nullptr;  // views[0]
};

// Reads an image the frame wrote into host memory (`channels` of its texels).
using ImageReader = std::function<HostImage(const Image& image, uint32_t channels)>;

class IndirectLighting {
public:
    virtual ~IndirectLighting() = default;

    virtual void prepare(const GiFrame& frame, std::vector<gpu::ViewUniforms>& views, FrameData& data) = 0;
    virtual void recordLightViews(const PassRecorder&, const FrameData&) {}
    virtual void recordVolumes(const PassRecorder&, const FrameData&) {}
    virtual void recordIndirect(const PassRecorder& rec, const FrameData& data) = 0;
    // Draws the debug view if it is one of this method's (DEBUG_VIEW_*); else nothing.
    virtual void recordDebugView(const PassRecorder&, const FrameData&, uint32_t /*debugView*/) {}
    // Only Frame-scope keys changed (config.h, KeyScope): use their new values from the next
    // frame on (Renderer::reconfigure; a method that keeps a copy of its config takes them over).
    virtual void applyFrameKeys(const Config& /*next*/) {}

    // GPU memory of its own images and buffers.
    virtual uint64_t memoryBytes() const = 0;
    // Adds its blocks to the stats JSON (e.g. "lpv", "vpl_gather"); the keys stay null otherwise.
    virtual void addStats(nlohmann::json& /*stats*/) const {}
    // Reads back one of its AOVs (ao, bent_normal, ssdo_direct, ssdo_bounce); false when the
    // name is not one of them. Throws InputError when it is, but this configuration lacks it.
    virtual bool readAov(const std::string& /*name*/, const ImageReader& /*read*/, HostImage& /*out*/) const {
        return false;
    }
};

// The views its light passes need at most, for sizing the views buffer: the RSM layers of every
// method that renders RSMs.
uint32_t giViewCount(const Scene& scene);

}  // namespace lpv
