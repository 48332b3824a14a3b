#include "renderer/renderer.h"

#include <algorithm>
#include <cstring>

#include <glm/gtc/packing.hpp>

#include "color/color.h"
#include "color.h"
#include "core/repository_path.h"
#include "core/vk_check.h"
#include "core/vk_context.h"
#include "core/vk_pipeline.h"
#include "renderer/lpv_screen_space_gi.h"
#include "renderer/memory_plan.h"
#include "scene/camera.h"

namespace lpv {

namespace {

std::vector<uint32_t> cullDraws(const Scene& scene, const glm::mat4& clipFromWorld, bool enabled) {
    std::vector<uint32_t> visible;
    visible.reserve(scene.draws.size());
    Frustum frustum = extractFrustumPlanes(clipFromWorld);
    for (uint32_t i = 0; i < scene.draws.size(); ++i) {
        const BoundingSphere& s = scene.drawBounds[i];
        if (!enabled || sphereInFrustum(frustum, s.center, s.radius)) visible.push_back(i);
    }
    // Group by material so that the draw loop rebinds material sets as rarely as possible.
    std::stable_sort(visible.begin(), visible.end(), [&](uint32_t a, uint32_t b) {
        return scene.draws[a].materialIndex < scene.draws[b].materialIndex;
    });
    return visible;
}

}  // namespace

Renderer::Renderer(VulkanContext& ctx, const Scene& scene, const Config& config, const std::vector<std::string>& aovs)
    : ctx_(ctx), scene_(scene), config_(config), aovs_(aovs) {
    // Before anything is made: a scene or config too large for the device is one error line.
    const MemoryPlan plan = planRendererMemory(scene, config, aovs);
    checkMemoryPlan(ctx, plan);
    plannedMemoryBytes_ = plan.total();
    uint32_t shadowLayers = 0, pointLights = 0;
    countShadowMaps(scene, shadowLayers, pointLights);
    // Room for the GI views whichever method runs, so that reconfigure() can switch methods.
    uint32_t maxViews = 1 + shadowLayers + 6 * pointLights + giViewCount(scene);
    scenePool_ = createDescriptorPool(ctx, uint32_t(scene.materials.size()) + 4);
    gpuScene_ = uploadScene(ctx, scene, scenePool_, maxViews, config.textureAnisotropy);
    lightsBuffer_ = createBuffer(ctx, std::max<size_t>(scene.lights.size(), 1) * sizeof(gpu::LightParams),
                                 VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, true);
    timer_ = std::make_unique<GpuTimer>(ctx);
    shadowPass_.create(ctx, gpuScene_);
    gbufferPass_.create(ctx, gpuScene_);
    createSizedResources();

    frame_.scene = &scene_;
    frame_.gpuScene = &gpuScene_;
    frame_.targets = &targets_;
    frame_.shadowDepthBiasSlope = 1.5f;

    VkCommandBufferAllocateInfo alloc{.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO,
                                      .commandPool = ctx.commandPool,
                                      .level = VK_COMMAND_BUFFER_LEVEL_PRIMARY,
                                      .commandBufferCount = 1};
    VK_CHECK(vkAllocateCommandBuffers(ctx.device, &alloc, &cmd_));
    VkFenceCreateInfo fenceInfo{.sType = VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
    VK_CHECK(vkCreateFence(ctx.device, &fenceInfo, nullptr, &fence_));
}

Renderer::~Renderer() {
    vkDeviceWaitIdle(ctx_.device);
    vkDestroyFence(ctx_.device, fence_, nullptr);
    vkFreeCommandBuffers(ctx_.device, ctx_.commandPool, 1, &cmd_);
    destroySizedResources();
    gbufferPass_.destroy(ctx_);
    shadowPass_.destroy(ctx_);
    timer_.reset();
    destroyBuffer(ctx_, lightsBuffer_);
    destroyGpuScene(ctx_, gpuScene_);
    vkDestroyDescriptorPool(ctx_.device, scenePool_, nullptr);
}

void Renderer::createSizedResources() {
    adaptationStarted_ = false;  // a new stats buffer holds no adapted luminance
    // First, before anything is made: a film curve file that does not load changes nothing.
    filmCurve_ = config_.filmCurve.empty() ? builtinFilmCurve() : loadFilmCurve(resolveRepositoryPath(config_.filmCurve));
    gradingLuts_ = loadGradingLuts(config_);
    environment_.create(ctx_, config_);  // reads ambient.environment when the method uses it
    uint32_t shadowLayers = 0, pointLights = 0;
    countShadowMaps(scene_, shadowLayers, pointLights);
    // The passes' and the GI method's sets (a dozen at most); the scene's material sets live in
    // their own pool, which a resize keeps.
    framePool_ = createDescriptorPool(ctx_, 32);
    targets_ = createRenderTargets(ctx_, config_.width, config_.height, shadowLayers, config_.shadowResolution, pointLights,
                                   config_.pointShadowResolution);
    lightPrepass_.create(ctx_, framePool_, gpuScene_, targets_, lightsBuffer_);
    composePass_.create(ctx_, framePool_, gpuScene_, targets_, environment_);
    tonemapPass_.create(ctx_, framePool_, targets_, filmCurve_);
    bloomPass_.create(ctx_, targets_, tonemapPass_.stats, config_.bloom ? uint32_t(config_.bloomLevels) : 0u);
    colorGradingPass_.create(ctx_, targets_, gradingLuts_);
    fxaaPass_.create(ctx_, targets_);
    filmGrainPass_.create(ctx_, targets_);
    // Images that start as zero: the indirect light (without a GI pass nothing writes it) and the
    // bloom levels (without bloom the tone map binds the 1x1 placeholder), one submission.
    ctx_.submitAndWait([&](VkCommandBuffer cmd) {
        PassRecorder rec(cmd, sync_);
        const VkClearColorValue zero{};
        const VkImageSubresourceRange range{VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
        std::vector<const Image*> zeroed = {&targets_.indirectLight};
        for (const Image& level : bloomPass_.levels) zeroed.push_back(&level);
        for (const Image* image : zeroed) {
            rec.use({{image, uses::kTransferDestination}});
            vkCmdClearColorImage(cmd, image->image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, &zero, 1, &range);
        }
    });
    tonemapPass_.bindBloom(ctx_, bloomPass_.result(), bloomPass_.linearSampler);
    const GiMethodInfo& method = findGiMethod(config_.giMethod);
    if (method.create) {
        const Camera& cam = scene_.cameras.at(size_t(config_.cameraIndex));
        gi_ = method.create(GiSetup{.ctx = ctx_,
                                    .pool = framePool_,
                                    .scene = scene_,
                                    .config = config_,
                                    .gpuScene = gpuScene_,
                                    .targets = targets_,
                                    .lights = lightsBuffer_,
                                    .aovs = aovs_,
                                    .ambientSh = environment_.radianceSh,
                                    .eye = cam.eye(),
                                    .viewDirection = cam.viewDirection()});
    }
}

void Renderer::destroySizedResources() {
    gi_.reset();
    bloomPass_.destroy(ctx_);
    colorGradingPass_.destroy(ctx_);
    fxaaPass_.destroy(ctx_);
    filmGrainPass_.destroy(ctx_);
    tonemapPass_.destroy(ctx_);
    composePass_.destroy(ctx_);
    environment_.destroy(ctx_);
    lightPrepass_.destroy(ctx_);
    destroyRenderTargets(ctx_, targets_);
    vkDestroyDescriptorPool(ctx_.device, framePool_, nullptr);
    framePool_ = VK_NULL_HANDLE;
}

void Renderer::resize(uint32_t width, uint32_t height) {
    Config resized = config_;
    resized.width = width;
    resized.height = height;
    reconfigure(resized);  // checks the render.width / render.height ranges
}

void Renderer::reconfigure(const Config& next) {
    validateConfig(next);
    const KeyScope scope = widestChange(config_, next);
    if (scope == KeyScope::Scene) throw InputError("this change needs the scene reloaded (a new renderer)");
    if (scope != KeyScope::Resources) {
        if (scope == KeyScope::Frame && gi_) gi_->applyFrameKeys(next);
        config_ = next;
        return;
    }
    // Checked while the current resources still stand: a refusal changes nothing.
    const MemoryPlan plan = planRendererMemory(scene_, next, aovs_);
    checkMemoryPlan(ctx_, plan);
    vkDeviceWaitIdle(ctx_.device);
    destroySizedResources();
    plannedMemoryBytes_ = plan.total();
    const Config previous = config_;
    config_ = next;
    sync_ = ResourceSync{};  // every resource it tracked is gone
    try {
        createSizedResources();
    } catch (const InputError&) {
        // What the new config needs cannot be made (an environment map that does not load, a
        // size past a device limit): back to the previous config, which was made before.
        destroySizedResources();
        config_ = previous;
        sync_ = ResourceSync{};
        createSizedResources();
        throw;
    }
}

const Image& Renderer::displayAsTransferSource(VkCommandBuffer cmd) {
    sync_.use(cmd, {{&targets_.display, uses::kTransferSource}});
    return targets_.display;
}

void Renderer::prepareFrame() {
    const Camera& cam = scene_.cameras.at(size_t(config_.cameraIndex));
    camera_.worldFromView = cam.worldFromView;
    camera_.yfov = cam.yfov;
    camera_.aspect = float(config_.width) / float(config_.height);
    camera_.znear = cam.znear;
    glm::vec3 eye = glm::vec3(cam.worldFromView[3]);
    float farthest = glm::length(glm::max(glm::abs(scene_.bounds.min - eye), glm::abs(scene_.bounds.max - eye)));
    camera_.zfar = cam.zfar > cam.znear ? cam.zfar : std::max(farthest * 1.01f, cam.znear * 2.0f);

    glm::mat4 viewFromWorld = glm::inverse(cam.worldFromView);
    glm::mat4 clipFromView = clipFromViewPerspective(camera_.yfov, camera_.aspect, camera_.znear, camera_.zfar);
    std::vector<gpu::ViewUniforms> views = {makeViewUniforms(viewFromWorld, clipFromView, eye, config_.width, config_.height)};

    LightSetup lights = buildLightSetup(scene_, config_, 1);
    views.insert(views.end(), lights.shadowViews.begin(), lights.shadowViews.end());
    frame_.cameraYfov = camera_.yfov;
    frame_.rsmViews.clear();  // the GI method's light views, if it has any (a reconfigure may drop them)
    if (gi_) {
        const gpu::ViewUniforms camera = views[0];
        gi_->prepare(GiFrame{.eye = eye, .viewDirection = cam.viewDirection(), .camera = &camera}, views, frame_);
    }
    std::memcpy(gpuScene_.views.mapped, views.data(), views.size() * sizeof(gpu::ViewUniforms));
    if (!lights.lights.empty())
        std::memcpy(lightsBuffer_.mapped, lights.lights.data(), lights.lights.size() * sizeof(gpu::LightParams));

    frame_.cameraDraws = cullDraws(scene_, views[0].clipFromWorld, config_.frustumCulling);
    frame_.shadowViews = std::move(lights.views);
    for (ShadowView& v : frame_.shadowViews) v.draws = cullDraws(scene_, views[v.viewIndex].clipFromWorld, config_.frustumCulling);
    for (RsmView& v : frame_.rsmViews) v.draws = cullDraws(scene_, views[v.viewIndex].clipFromWorld, config_.frustumCulling);
    composePass_.update(environment_.composeParams(config_));  // ambient.intensity may change per frame
    frame_.lightScissors.clear();
    for (const Light& light : scene_.lights)
        frame_.lightScissors.push_back(lightScissor(light, scene_.bounds, views[0].clipFromWorld, config_.width, config_.height));

    tonemapParams_ = gpu::TonemapParams{.op = tonemapOperatorId(config_.tonemapOperator),
                                        .exposureMode = config_.exposureMode == "manual" ? EXPOSURE_MANUAL : EXPOSURE_AUTO,
                                        .exposureEv = config_.exposureEv,
                                        .key = config_.exposureKey,
                                        .whitePoint = config_.whitePoint,
                                        .saturation = config_.saturation,
                                        .width = config_.width,
                                        .height = config_.height,
                                        .debugView = debugViewId(config_.debugView),
                                        .nearPlane = camera_.znear,
                                        .farPlane = camera_.zfar,
                                        .dragoBias = config_.dragoBias,
                                        .displayMax = config_.displayMax,
                                        .encoding = config_.displayEncoding == "gamma22" ? DISPLAY_ENCODING_GAMMA22
                                                                                         : DISPLAY_ENCODING_SRGB,
                                        .receptorIntensity = config_.receptorIntensity,
                                        .receptorContrast = config_.receptorContrast,
                                        .receptorLightAdaptation = config_.receptorLightAdaptation,
                                        .receptorColorAdaptation = config_.receptorColorAdaptation,
                                        .hableA = config_.hableA,
                                        .hableB = config_.hableB,
                                        .hableC = config_.hableC,
                                        .hableD = config_.hableD,
                                        .hableE = config_.hableE,
                                        .hableF = config_.hableF,
                                        .hableExposureBias = config_.hableExposureBias,
                                        .keyMode = exposureKeyModeId(config_.keyMode),
                                        .adaptation = config_.adaptation ? 1u : 0u,
                                        .adaptationStep = adaptationStep(),
                                        .rodTime = config_.adaptationRodTime,
                                        .coneTime = config_.adaptationConeTime,
                                        .bloomIntensity = config_.bloomIntensity,
                                        .bloomLevels = bloomPass_.enabled() ? uint32_t(bloomPass_.levels.size()) : 0u};
    tonemapPass_.prepareOperator(ctx_, tonemapParams_.op);
    gradingParams_ = gradingParamsFor(config_, gradingLuts_, config_.width, config_.height);
    // A fixed grain pattern, or a new one every frame (any seed but 0 would do; the hash mixes it).
    grainSeed_ = config_.grainSeed != 0 ? uint32_t(config_.grainSeed) : ++grainFrame_ * 2654435761u;
}

void Renderer::recordFrame(VkCommandBuffer cmd) {
    timer_->reset(cmd);
    const PassRecorder rec(cmd, sync_, timer_.get());
    {
        auto scope = rec.scope("shadow");
        shadowPass_.record(rec, frame_);
    }
    if (gi_) gi_->recordLightViews(rec, frame_);
    {
        auto scope = rec.scope("gbuffer");
        gbufferPass_.record(rec, frame_);
    }
    if (gi_) gi_->recordVolumes(rec, frame_);
    {
        auto scope = rec.scope("light_prepass");
        lightPrepass_.record(rec, frame_);
    }
    if (gi_) gi_->recordIndirect(rec, frame_);
    {
        auto scope = rec.scope("compose");
        composePass_.record(rec, frame_);
    }
    {
        auto scope = rec.scope("exposure");
        tonemapPass_.recordExposure(rec, frame_, tonemapParams_);
    }
    if (bloomPass_.enabled()) {
        auto scope = rec.scope("bloom");
        bloomPass_.record(rec, frame_, tonemapPass_.stats, config_.bloomThreshold);
    }
    {
        auto scope = rec.scope("tonemap");
        tonemapPass_.recordTonemap(rec, frame_, tonemapParams_);
    }
    if (config_.grading && tonemapParams_.debugView == DEBUG_VIEW_FINAL) {
        auto scope = rec.scope("color_grading");
        colorGradingPass_.record(rec, frame_, gradingParams_);
    }
    if (config_.fxaa && tonemapParams_.debugView == DEBUG_VIEW_FINAL) {
        auto scope = rec.scope("fxaa");
        fxaaPass_.record(rec, frame_, fxaaParams());
    }
    if (config_.grain && tonemapParams_.debugView == DEBUG_VIEW_FINAL) {
        auto scope = rec.scope("film_grain");
        filmGrainPass_.record(rec, frame_, grainSeed_, config_.grainStrength);
    }
    if (gi_) gi_->recordDebugView(rec, frame_, tonemapParams_.debugView);
}

gpu::FxaaParams Renderer::fxaaParams() const {
    return gpu::FxaaParams{.width = config_.width,
                           .height = config_.height,
                           .edgeThreshold = config_.fxaaEdgeThreshold,
                           .edgeThresholdMin = config_.fxaaEdgeThresholdMin,
                           .subpixel = config_.fxaaSubpixel};
}

float Renderer::adaptationStep() {
    const auto now = std::chrono::steady_clock::now();
    const float measured = std::chrono::duration<float>(now - previousFrameStart_).count();
    const float step = !adaptationStarted_ ? 0.0f : config_.adaptationStep > 0.0f ? config_.adaptationStep : measured;
    previousFrameStart_ = now;
    adaptationStarted_ = true;
    return step;
}

void Renderer::renderFrame(bool countTimings) {
    prepareFrame();
    VK_CHECK(vkResetCommandBuffer(cmd_, 0));
    VkCommandBufferBeginInfo begin{.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO,
                                   .flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT};
    VK_CHECK(vkBeginCommandBuffer(cmd_, &begin));
    recordFrame(cmd_);
    VK_CHECK(vkEndCommandBuffer(cmd_));
    VkCommandBufferSubmitInfo cmdInfo{.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_SUBMIT_INFO, .commandBuffer = cmd_};
    VkSubmitInfo2 submit{.sType = VK_STRUCTURE_TYPE_SUBMIT_INFO_2, .commandBufferInfoCount = 1, .pCommandBufferInfos = &cmdInfo};
    VK_CHECK(vkQueueSubmit2(ctx_.queue, 1, &submit, fence_));
    VK_CHECK(vkWaitForFences(ctx_.device, 1, &fence_, VK_TRUE, UINT64_MAX));
    VK_CHECK(vkResetFences(ctx_.device, 1, &fence_));
    timer_->collect(countTimings);
}

HostImage Renderer::readback(const std::string& name) {
    if (name == "display") return readbackImageAs(targets_.display, 4);
    if (name == "hdr") return readbackImageAs(targets_.hdr, 3);
    if (name == "bloom" && bloomPass_.enabled()) return readbackImageAs(bloomPass_.result(), 3);
    if (name == "indirect") return readbackImageAs(targets_.indirectRadiance, 3);
    if (name == "direct") {
        // Direct = scene radiance minus the GI's part (both RGBA16F: the difference carries their
        // rounding, about 1e-3 of the larger value).
        HostImage direct = readbackImageAs(targets_.hdr, 3);
        HostImage indirect = readbackImageAs(targets_.indirectRadiance, 3);
        for (size_t i = 0; i < direct.pixels.size(); ++i)
            direct.pixels[i] = std::max(direct.pixels[i] - indirect.pixels[i], 0.0f);
        return direct;
    }
    if (name == "albedo") return readbackImageAs(targets_.albedo, 3);
    if (name == "normal") return readbackImageAs(targets_.normalSpecPower, 3);
    if (name == "depth") return readbackImageAs(targets_.depth, 1);
    HostImage aov;
    const ImageReader read = [this](const Image& image, uint32_t channels) { return readbackImageAs(image, channels); };
    if (gi_ && gi_->readAov(name, read, aov)) return aov;
    checkAovAvailable(name, config_.giMethod);  // throws for what this method lacks
    throw InputError("unknown image '" + name + "'");
}

HostImage Renderer::readbackImageAs(const Image& target, uint32_t channels) {
    const Image* image = &target;
    // The next frame's passes transition the image back to what they need.
    ctx_.submitAndWait([&](VkCommandBuffer cmd) { sync_.use(cmd, {{image, uses::kTransferSource}}); });
    uint32_t bytes = image->format == kNormalFormat || image->format == kHdrFormat || image->format == kAlbedoFormat ? 8 : 4;
    std::vector<uint8_t> raw = readbackImage(ctx_, *image, bytes);

    HostImage out{image->extent.width, image->extent.height, channels, {}};
    size_t pixels = size_t(out.width) * out.height;
    out.pixels.resize(pixels * channels);
    for (size_t i = 0; i < pixels; ++i) {
        if (image->format == kDepthFormat) {
            float d;
            std::memcpy(&d, &raw[i * 4], 4);
            float n = camera_.znear, f = camera_.zfar;
            out.pixels[i] = d >= 1.0f ? f : n * f / (f - d * (f - n));
        } else if (bytes == 8) {
            uint16_t h[4];
            std::memcpy(h, &raw[i * 8], 8);
            for (uint32_t c = 0; c < channels; ++c) out.pixels[i * channels + c] = glm::unpackHalf1x16(h[c]);
        } else {
            for (uint32_t c = 0; c < channels; ++c) {
                out.pixels[i * channels + c] = raw[i * 4 + c] / 255.0f;
            }
        }
    }
    return out;
}

uint64_t Renderer::gpuMemoryBytes() const {
    return renderTargetBytes(targets_) + gpuScene_.vertices.size + gpuScene_.indices.size + gpuScene_.textureBytes +
           environment_.memoryBytes() + (gi_ ? gi_->memoryBytes() : 0);
}

const LpvGi* Renderer::lpv() const {
    if (const auto* combined = dynamic_cast<const LpvScreenSpaceGi*>(gi_.get())) return &combined->lpv();
    return dynamic_cast<const LpvGi*>(gi_.get());
}

}  // namespace lpv
