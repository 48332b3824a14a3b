#include "renderer/lpv_gi.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "core/resource_sync.h"
#include "core/input_error.h"
#include "core/vk_context.h"
#include "lpv_constants.h"
#include "renderer/light_setup.h"
#include "renderer/lpv_scene_surfels.h"
#include "renderer/memory_plan.h"
#include "scene/scene_enclosure.h"

namespace lpv {

namespace {

int propagationKernel(const Config& config) {
    return config.lpvPropagation == "directional" ? gpu::LPV_PROPAGATION_DIRECTIONAL : gpu::LPV_PROPAGATION_CLASSIC;
}

uint32_t rsmResolutionFor(const Config& config, bool radianceHints) {
    return radianceHints ? config.radianceHintsRsmResolution : config.lpvRsmResolution;
}

// The G-buffer surfels the geometry volume takes besides the RSMs' (radiance hints need the
// geometry volume only for their occlusion).
uint32_t gbufferSurfelsFor(const Config& config, bool radianceHints, uint32_t width, uint32_t height) {
    const bool geometry = !radianceHints || config.radianceHintsOcclusion;
    return geometry && config.lpvGbufferOcclusion ? gbufferSurfelCount(width, height, config.lpvGbufferStride) : 0;
}

// Whether the geometry volume takes the scene's surfels, and their wanted spacing (world): a
// fraction of the finest cascade's cell.
bool sceneSurfelsFor(const Config& config, bool radianceHints) {
    return (!radianceHints || config.radianceHintsOcclusion) && config.lpvSceneOcclusion;
}

float sceneSurfelSpacing(const Config& config, const LpvPlan& plan) {
    return config.lpvSceneSurfelSpacing * plan.cascades.front().placement.cellSize;
}

std::string twoDecimals(float value) {
    char text[32];
    std::snprintf(text, sizeof(text), "%.2f", double(value));
    return text;
}

bool samePlacement(const GridPlacement& a, const GridPlacement& b) {
    return a.origin == b.origin && a.cellSize == b.cellSize && a.size == b.size;
}

}  // namespace

void planLpvGiMemory(const Scene& scene, const Config& config, const std::vector<std::string>&, MemoryPlan& plan) {
    const bool radianceHints = parseGiMethod(config.giMethod).radianceHints;
    const Camera& camera = scene.cameras.at(size_t(config.cameraIndex));
    const LpvPlan cascadePlan = planLpvCascades(config, scene.bounds, camera.eye(), camera.viewDirection());
    const size_t cascades = cascadePlan.cascades.size();
    const uint32_t layers = countRsmLayers(scene);
    const uint32_t res = rsmResolutionFor(config, radianceHints);
    planRsmMemory(res, layers, radianceHints ? "radiance_hints.rsm_resolution" : "lpv.rsm_resolution", plan);
    const uint64_t vpls = uint64_t(layers) * res * res;
    const uint64_t surfels = vpls + gbufferSurfelsFor(config, radianceHints, config.width, config.height);
    plan.addBuffer("the VPLs (" + std::to_string(vpls) + ", the RSM texels)", std::max<uint64_t>(vpls, 1) * sizeof(gpu::LpvVpl));
    plan.addBuffer("the LPV surfels (" + std::to_string(surfels) + ", RSM texels and G-buffer samples)",
                   std::max<uint64_t>(surfels, 1) * sizeof(gpu::LpvSurfel));
    if (sceneSurfelsFor(config, radianceHints)) {
        const uint64_t sceneSurfels = sceneSurfelCountBound(scene, sceneSurfelSpacing(config, cascadePlan), config.lpvSceneSurfelsMax);
        plan.addBuffer("the LPV scene surfels (" + std::to_string(sceneSurfels) + ", lpv.scene_surfels_max)",
                       std::max<uint64_t>(sceneSurfels, 1) * sizeof(gpu::LpvSurfel));
    }
    const int bins = config.lpvSelfExclusion ? LPV_NORMAL_BINS : 1;
    const LpvVolumeSizes volume = lpvVolumeSizes(int(config.lpvCells), bins);
    plan.add("the LPV's " + std::to_string(cascades) + " cascade(s) (lpv.cascades), each " + lpvVolumeName(int(config.lpvCells), bins),
             cascades * volume.total(), volume.largest());
    const uint32_t factor = ssdoResolutionFactor(config.lpvResolveResolution);
    if (factor > 1) {
        const uint64_t low = uint64_t((config.width + factor - 1) / factor) * ((config.height + factor - 1) / factor);
        plan.add("the LPV resolve at lpv.resolve_resolution",
                 plannedSsdoTargetBytes(config.width, config.height, factor, false, true) + low * formatTexelBytes(kLightFormat),
                 low * formatTexelBytes(kLightFormat));
    }
}

std::unique_ptr<IndirectLighting> createLpvGi(const GiSetup& s) {
    return std::make_unique<LpvGi>(s.ctx, s.pool, s.scene, s.config, s.gpuScene, s.targets, s.gpuScene.views, s.lights,
                                   s.eye, s.viewDirection, s.targets.indirectLight);
}

LpvGi::LpvGi(VulkanContext& ctx, VkDescriptorPool pool, const Scene& scene, const Config& config, const GpuScene& gpuScene,
             const RenderTargets& targets, const Buffer& views, const Buffer& lights, const glm::vec3& eye,
             const glm::vec3& viewDirection, const Image& resolveOutput, const Image* bentCone)
    : ctx_(ctx), scene_(scene), config_(config) {
    info_.radianceHints = parseGiMethod(config.giMethod).radianceHints;
    // The cascade count is fixed here; prepare() re-places the cascades every frame.
    if (config.lpvMultipleBounces == "auto" && !info_.radianceHints) {
        const SceneRays rays = sceneRays(scene);
        info_.enclosure = rays.enclosure;
        info_.meanFreePath = rays.meanFreePath;
    }
    info_.multipleBounces = !info_.radianceHints && lpvMultipleBounces(config, info_.enclosure);
    info_.plan = planLpvCascades(config, scene.bounds, eye, viewDirection, info_.multipleBounces);
    rsmLayers_ = countRsmLayers(scene);
    const uint32_t res = rsmResolution();
    info_.vplCount = rsmLayers_ * res * res;
    const uint32_t cascades = uint32_t(info_.plan.cascades.size());
    if (info_.radianceHints) {
        // Every VPL goes to every probe: past this a frame takes minutes on a CPU device.
        const uint64_t probes = uint64_t(cascades) * config.lpvCells * config.lpvCells * config.lpvCells;
        const uint64_t pairs = probes * info_.vplCount;
        if (pairs > kMaxRadianceHintsPairs)
            throw InputError("radiance_hints: " + std::to_string(info_.vplCount) + " VPLs x " + std::to_string(probes) +
                             " probes = " + std::to_string(pairs) + " VPL-probe pairs per frame, more than " +
                             std::to_string(kMaxRadianceHintsPairs) +
                             "; lower radiance_hints.rsm_resolution, lpv.cells or lpv.cascades");
    }
    rsm_ = createRsmTargets(ctx, res, rsmLayers_,
                            info_.radianceHints ? "radiance_hints.rsm_resolution" : "lpv.rsm_resolution");
    info_.surfelCount = info_.vplCount + gbufferSurfelsFor(config, info_.radianceHints, targets.width, targets.height);
    const VkBufferUsageFlags usage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_SRC_BIT;
    vpls_ = createVec4TexelBuffer(ctx, std::max(info_.vplCount, 1u) * sizeof(gpu::LpvVpl), usage);
    surfels_ = createVec4TexelBuffer(ctx, std::max(info_.surfelCount, 1u) * sizeof(gpu::LpvSurfel), usage);
    if (sceneSurfelsFor(config, info_.radianceHints)) {
        SceneSurfels sampled = sampleSceneSurfels(scene, sceneSurfelSpacing(config, info_.plan), config.lpvSceneSurfelsMax);
        info_.sceneSurfelCount = uint32_t(sampled.surfels.size());
        info_.sceneSurfelSpacing = sampled.spacing;
        // Allocated for the count before masked texels are dropped, as the memory plan counts it.
        sampled.surfels.resize(size_t(std::max<uint64_t>(sampled.unmaskedCount, 1)), gpu::LpvSurfel{});
        sceneSurfels_ = createDeviceBufferWithData(ctx, sampled.surfels.data(), sampled.surfels.size() * sizeof(gpu::LpvSurfel),
                                                   VK_BUFFER_USAGE_STORAGE_BUFFER_BIT);
    }

    rsmPass_.create(ctx, pool, gpuScene, lights, rsmLayers_);
    extractPass_.create(ctx, pool, rsm_, targets, views, vpls_, surfels_);
    injectPass_.create(ctx, 2 * cascades);  // the frame's surfels and the scene's, per cascade
    if (info_.radianceHints)
        radianceHintsPass_.create(ctx, cascades);
    else
        propagatePass_.create(ctx, cascades);
    const int bins = config.lpvSelfExclusion ? LPV_NORMAL_BINS : 1;
    lookupGridPass_.create(ctx, cascades);
    for (uint32_t i = 0; i < cascades; ++i) {
        volumes_.push_back(createLpvVolume(ctx, int(config.lpvCells), bins));
        lookupGridBindings_.push_back(lookupGridPass_.bind(ctx, volumes_.back()));
        injectBindings_.push_back(injectPass_.bind(ctx, volumes_.back(), &vpls_, &surfels_));
        if (info_.sceneSurfelCount > 0) sceneInjectBindings_.push_back(injectPass_.bind(ctx, volumes_.back(), nullptr, &sceneSurfels_));
        if (info_.radianceHints)
            radianceHintsBindings_.push_back(radianceHintsPass_.bind(ctx, volumes_.back(), vpls_, surfels_));
        else
            propagateBindings_.push_back(propagatePass_.bind(ctx, volumes_.back()));
    }
    const uint32_t factor = ssdoResolutionFactor(config.lpvResolveResolution);
    if (factor > 1) {
        // The resolve on a downsampled G-buffer, then a depth- and normal-aware upsample into the
        // output (the SSDO chain's passes; indirect light is low-frequency).
        lowGbuffer_ = createDownsampledGbuffer(ctx, targets.width, targets.height, factor);
        lowLight_ = createImage(ctx, ImageDesc{.format = kLightFormat,
                                               .extent = {lowGbuffer_.lowWidth, lowGbuffer_.lowHeight, 1},
                                               .usage = VK_IMAGE_USAGE_STORAGE_BIT | VK_IMAGE_USAGE_SAMPLED_BIT,
                                               .name = "the low-resolution LPV resolve image"});
        downsamplePass_.create(ctx, 1);
        upsamplePass_.create(ctx, 1);
        downsampleJob_ = downsamplePass_.bind(
            ctx, SsdoSources{&targets.depth, &targets.normalSpecPower, &targets.diffuseLight, &targets.albedo}, lowGbuffer_);
        upsampleJob_ = upsamplePass_.bind(ctx, targets.depth, targets.normalSpecPower, lowGbuffer_.depth, lowGbuffer_.normal,
                                          {&lowLight_}, {&resolveOutput});
        resolvePass_.create(ctx, pool, targets, views, volumes_, lowLight_, bentCone, &lowGbuffer_);
    } else {
        resolvePass_.create(ctx, pool, targets, views, volumes_, resolveOutput, bentCone);
    }
    debugPass_.create(ctx, pool, rsm_, volumes_[std::min<size_t>(config.lpvDebugCascade, volumes_.size() - 1)], targets);

    // An upper bound of the VPLs' total flux (fixed-point range of the injection sums): all the
    // light the RSM lights send into the scene, reflected with albedo 1.
    const float radius = 0.5f * glm::length(scene.bounds.extent());
    for (const Light& light : scene.lights) {
        float brightest = light.intensity * std::max({light.color.r, light.color.g, light.color.b});
        if (light.type == LightType::Directional) fluxBound_ += double(brightest) * 4.0 * radius * radius;
        if (light.type == LightType::Spot) fluxBound_ += double(brightest) * 4.0 * 3.14159265358979;
    }

    sceneInjectedAt_.assign(volumes_.size(), GridPlacement{.origin = glm::vec3(0.0f), .cellSize = 0.0f, .size = 0});
    info_.memoryBytes = rsm_.bytes() + vpls_.size + surfels_.size + sceneSurfels_.size;
    for (const LpvVolume& v : volumes_) info_.memoryBytes += v.totalBytes();
}

LpvGi::~LpvGi() {
    debugPass_.destroy(ctx_);
    resolvePass_.destroy(ctx_);
    if (lowGbuffer_.factor > 1) {
        upsamplePass_.destroy(ctx_);
        downsamplePass_.destroy(ctx_);
        destroyImage(ctx_, lowLight_);
        destroySsdoTargets(ctx_, lowGbuffer_);
    }
    radianceHintsPass_.destroy(ctx_);
    lookupGridPass_.destroy(ctx_);
    propagatePass_.destroy(ctx_);
    injectPass_.destroy(ctx_);
    for (LpvVolume& v : volumes_) destroyLpvVolume(ctx_, v);
    extractPass_.destroy(ctx_);
    rsmPass_.destroy(ctx_);
    destroyBuffer(ctx_, vpls_);
    destroyBuffer(ctx_, surfels_);
    destroyBuffer(ctx_, sceneSurfels_);
    destroyRsmTargets(ctx_, rsm_);
}

void LpvGi::prepare(const GiFrame& camera, std::vector<gpu::ViewUniforms>& views, FrameData& frame) {
    LpvPlan plan = planLpvCascades(config_, scene_.bounds, camera.eye, camera.viewDirection, info_.multipleBounces);
    // Auto mode may want another cascade count as the camera moves; the volumes were sized at
    // start-up, so the count stays (docs/LPV.md).
    plan.cascades.resize(volumes_.size(), plan.cascades.back());
    info_.plan = plan;

    rsmPass_.prepare(scene_, rsmResolution(), config_.lpvRsmSnap, views, frame);

    gpu::LpvResolveParams params{};
    params.cascadeCount = int(plan.cascades.size());
    params.gridSize = int(config_.lpvCells);
    params.sampleOffsetCells = info_.radianceHints ? config_.radianceHintsSampleOffset : config_.lpvSampleOffset;
    params.blendBand = config_.lpvBlend * float(config_.lpvCells);
    params.intensity = config_.lpvIntensity;
    params.fadeOutermost = plan.sceneCentred ? 0u : 1u;
    params.bins = uint32_t(volumes_.front().bins);
    for (size_t i = 0; i < plan.cascades.size(); ++i)
        params.cascades[i] = {plan.cascades[i].placement.origin, plan.cascades[i].placement.cellSize};
    resolvePass_.update(params);
    camera_ = *camera.camera;
    // One camera pixel spans this angle (for the G-buffer surfels' area).
    pixelAngle_ = 2.0f * std::tan(0.5f * frame.cameraYfov) / float(frame.targets->height);
}

void LpvGi::recordLightViews(const PassRecorder& rec, const FrameData& frame) {
    if (rsmLayers_ == 0) return;
    auto scope = rec.scope("rsm");
    rsmPass_.record(rec, frame, rsm_);
}

uint32_t LpvGi::rsmResolution() const { return rsmResolutionFor(config_, info_.radianceHints); }

void LpvGi::recordGeometry(const PassRecorder& rec, const FrameData& frame) {
    auto scope = rec.scope("lpv_geometry");
    uint32_t surfels = info_.vplCount;
    if (config_.lpvGbufferOcclusion)
        surfels += extractPass_.recordGbuffer(rec, *frame.targets, config_.lpvGbufferStride, pixelAngle_, info_.vplCount);
    for (size_t i = 0; i < volumes_.size(); ++i) {
        const GridPlacement& placement = info_.plan.cascades[i].placement;
        LpvInjectPass::SceneSurfels scene;
        if (info_.sceneSurfelCount > 0) {
            scene = {.bindings = &sceneInjectBindings_[i], .count = info_.sceneSurfelCount,
                     .reinject = !samePlacement(sceneInjectedAt_[i], placement)};
            sceneInjectedAt_[i] = placement;
        }
        injectPass_.recordSurfels(rec, volumes_[i], injectBindings_[i], placement, surfels, config_.lpvOrientedBlocking,
                                  info_.sceneSurfelCount > 0 ? &scene : nullptr);
    }
}

void LpvGi::recordRadianceHints(const PassRecorder& rec, const FrameData& frame) {
    {
        auto scope = rec.scope("rh_vpls");
        extractPass_.recordRsm(rec, rsm_, rsmLayers_);
    }
    if (config_.radianceHintsOcclusion) recordGeometry(rec, frame);
    for (size_t i = 0; i < volumes_.size(); ++i) {
        auto scope = rec.scope("rh_gather_c" + std::to_string(i));
        radianceHintsPass_.record(rec, volumes_[i], radianceHintsBindings_[i], info_.plan.cascades[i].placement,
                                  info_.vplCount, config_.radianceHintsOcclusion);
    }
    recordLookupGrids(rec);
}

void LpvGi::recordLookupGrids(const PassRecorder& rec) {
    auto scope = rec.scope("lpv_lookup_grid");
    for (size_t i = 0; i < volumes_.size(); ++i) lookupGridPass_.record(rec, volumes_[i], lookupGridBindings_[i]);
}

void LpvGi::recordVolumes(const PassRecorder& rec, const FrameData& frame) {
    if (info_.radianceHints) {
        recordRadianceHints(rec, frame);
        return;
    }
    {
        auto scope = rec.scope("lpv_inject");
        extractPass_.recordRsm(rec, rsm_, rsmLayers_);
        for (size_t i = 0; i < volumes_.size(); ++i)
            injectPass_.recordVpls(rec, volumes_[i], injectBindings_[i], info_.plan.cascades[i].placement,
                                   info_.vplCount, fluxBound_, config_.lpvInjectionOffset);
    }

    recordGeometry(rec, frame);

    // Without occlusion the geometry volume is still filled (debug views show it) but not applied.
    const int occlusionFromStep = config_.lpvOcclusion ? 2 : INT32_MAX;
    for (size_t i = 0; i < volumes_.size(); ++i) {
        auto scope = rec.scope("lpv_propagate_c" + std::to_string(i));
        propagatePass_.record(rec, volumes_[i], propagateBindings_[i], info_.plan.cascades[i].iterations,
                              occlusionFromStep, info_.multipleBounces, propagationKernel(config_));
    }
    recordLookupGrids(rec);
}

void LpvGi::recordIndirect(const PassRecorder& rec, const FrameData&) {
    if (!resolveEnabled_) return;
    if (lowGbuffer_.factor > 1) {
        auto scope = rec.scope("lpv_downsample");
        downsamplePass_.record(rec, downsampleJob_, lowGbuffer_);
    }
    {
        auto scope = rec.scope("lpv_resolve");
        resolvePass_.record(rec);
    }
    if (lowGbuffer_.factor > 1) {
        // Neighbours within one inner cell of the receiver's tangent plane share its light.
        auto scope = rec.scope("lpv_upsample");
        const float radius = 4.0f * info_.plan.cascades.front().placement.cellSize;
        upsamplePass_.record(rec, upsampleJob_, ssdoFilterParamsFor(camera_, radius, lowGbuffer_.factor));
    }
}

std::vector<const Buffer*> LpvGi::lookupGrids() const {
    std::vector<const Buffer*> grids;
    for (const LpvVolume& v : volumes_) grids.push_back(&v.lookupGrid);
    return grids;
}
void LpvGi::recordDebugView(const PassRecorder& rec, const FrameData& frame, uint32_t debugView) {
    if (debugView < DEBUG_VIEW_RSM_FLUX || debugView > DEBUG_VIEW_GEOMETRY_SLICE) return;
    gpu::LpvDebugParams params{};
    params.boundsMin = scene_.bounds.min;
    params.boundsMax = scene_.bounds.max;
    params.view = debugView;
    params.width = frame.targets->width;
    params.height = frame.targets->height;
    params.gridSize = int(config_.lpvCells);
    params.slice = std::min(int(config_.lpvDebugSlice * float(config_.lpvCells)), int(config_.lpvCells) - 1);
    params.coefficient = config_.lpvDebugCoefficient;
    auto scope = rec.scope("lpv_debug");
    debugPass_.record(rec, params);
}

void LpvGi::addStats(nlohmann::json& stats) const {
    const auto vec3 = [](const glm::vec3& v) { return nlohmann::json{v.x, v.y, v.z}; };
    const LpvFrameInfo& info = info_;
    const Config& config = config_;
    nlohmann::json cascades = nlohmann::json::array();
    // Radiance hints gather instead of propagating: no iterations, kernel or bounces.
    const bool rh = info.radianceHints;
    for (const LpvCascade& c : info.plan.cascades)
        cascades.push_back({{"origin", vec3(c.placement.origin)},
                            {"cell_size", c.placement.cellSize},
                            {"extent", c.placement.cellSize * float(c.placement.size)},
                            {"iterations", rh ? nlohmann::json(nullptr) : nlohmann::json(c.iterations)}});
    nlohmann::json result = {{"transport", rh ? "radiance_hints" : "propagation"},
                             {"mode", config.lpvMode},
                             {"scene_centred", info.plan.sceneCentred},
                             {"cells", config.lpvCells},
                             {"cascades", cascades},
                             {"oriented_blocking", config.lpvOrientedBlocking},
                             {"vpls", info.vplCount},
                             {"surfels", info.surfelCount},
                             {"scene_surfels", info.sceneSurfelCount},
                             {"scene_surfel_spacing", info.sceneSurfelSpacing},
                             {"memory_bytes", info.memoryBytes}};
    if (rh) {
        result["rsm_resolution"] = config.radianceHintsRsmResolution;
        result["occlusion"] = config.radianceHintsOcclusion;
    } else {
        result["rsm_resolution"] = config.lpvRsmResolution;
        result["propagation"] = config.lpvPropagation;
        result["light_volumes_per_cascade"] = volumes_.empty() ? 0 : volumes_.front().bins;
        result["multiple_bounces"] = info.multipleBounces;
        result["multiple_bounces_setting"] = config.lpvMultipleBounces;
        // The probe rays run only for lpv.multiple_bounces = auto.
        const bool probed = config.lpvMultipleBounces == "auto";
        result["enclosure"] = probed ? nlohmann::json(info.enclosure) : nlohmann::json(nullptr);
        result["mean_free_path"] = probed ? nlohmann::json(info.meanFreePath) : nlohmann::json(nullptr);
        // In an enclosed scene whose rooms are under two cells wide the light cannot be resolved
        // across them (far_light: 1.4 cells; 32 cells bring its indirect energy from 0.55 to 0.96
        // of the path tracer's, docs/LPV_CALIBRATION.md). Said, not acted on: the cost is 16x.
        const float finest = info.plan.cascades.front().placement.cellSize;
        const float freePathCells = finest > 0.0f ? info.meanFreePath / finest : 0.0f;
        result["mean_free_path_cells"] = probed ? nlohmann::json(freePathCells) : nlohmann::json(nullptr);
        result["resolution_note"] = probed && info.multipleBounces && freePathCells > 0.0f && freePathCells < kNarrowFreePathCells
                                        ? nlohmann::json("the scene's mean free path is " + twoDecimals(freePathCells) +
                                                         " cells of the finest cascade: its rooms are under two cells wide, "
                                                         "and a larger lpv.cells resolves their light (docs/LPV_CALIBRATION.md)")
                                        : nlohmann::json(nullptr);
        result["storage"] = "float32 buffers, half-precision lookup grid";
    }
    stats["lpv"] = result;
}

}  // namespace lpv
