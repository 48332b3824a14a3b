// Config parsing, overrides, validation and serialisation, all driven by one key table so that
// the four can never disagree: a key exists, has a type and a range in exactly one place.
#include "config/config.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <optional>
#include <string_view>
#include <type_traits>
#include <variant>

#include <nlohmann/json.hpp>

#include "core/json_limits.h"
#include "gpu_types.h"

namespace lpv {

namespace {

using nlohmann::json;

using MemberPointer = std::variant<uint32_t Config::*, int32_t Config::*, float Config::*, bool Config::*,
                                   std::string Config::*, glm::vec3 Config::*>;

// One configuration key. The member pointer's type is the key's type; the range applies to
// numbers and to each component of a vec3; `allowed` (when not empty) lists the valid strings.
struct KeyDescriptor {
    std::string_view name;
    MemberPointer member;
    double minValue = 0.0;
    double maxValue = 0.0;
    std::vector<std::string_view> allowed = {};
    std::string_view help = {};  // one line for --help and the interactive app's tooltips
    KeyScope scope = KeyScope::Resources;
};

// The gi.method and render.debug_view values, for the key table.
std::vector<std::string_view> giMethodNames() {
    std::vector<std::string_view> names;
    for (const GiMethodInfo& method : giMethods()) names.push_back(method.name);
    return names;
}

std::vector<std::string_view> debugViewNames() {
    std::vector<std::string_view> names;
    for (const DebugViewInfo& view : debugViews()) names.push_back(view.name);
    return names;
}

// Whether gi.method gives what a debug view or an AOV needs; else the error's reason.
const char* missingFor(GiNeed need, const GiMethod& method) {
    if (need == GiNeed::Lpv && !method.lpv) return "needs a gi.method with the LPV";
    if (need == GiNeed::Occlusion && method.occlusion == GiOcclusion::None) return "needs a gi.method with ssao or ssdo";
    return nullptr;
}

const std::vector<KeyDescriptor>& keyTable() {
    static const std::vector<KeyDescriptor> table = {
        {.name = "render.width", .member = &Config::width, .minValue = 1, .maxValue = 16384, .help = "output width in pixels", .scope = KeyScope::Resources},
        {.name = "render.height", .member = &Config::height, .minValue = 1, .maxValue = 16384, .help = "output height in pixels", .scope = KeyScope::Resources},
        {.name = "render.frames", .member = &Config::frames, .minValue = 1, .maxValue = 100000, .help = "counted frames of an lpv render run", .scope = KeyScope::Run},
        {.name = "render.warmup", .member = &Config::warmup, .minValue = 0, .maxValue = 100000, .help = "frames rendered before counting (lpv render)", .scope = KeyScope::Run},
        {.name = "render.camera", .member = &Config::cameraIndex, .minValue = 0, .maxValue = 1023, .help = "which glTF camera (the fitted one when the scene has none)", .scope = KeyScope::Scene},
        {.name = "render.frustum_culling", .member = &Config::frustumCulling, .help = "skip draws outside each view's frustum", .scope = KeyScope::Frame},
        {.name = "render.animate_camera_deg", .member = &Config::animateCameraDeg, .minValue = -45, .maxValue = 45, .help = "orbit the camera about the scene's vertical axis, degrees per frame", .scope = KeyScope::Run},
        {.name = "render.animate_light_deg", .member = &Config::animateLightDeg, .minValue = -45, .maxValue = 45, .help = "turn every light about the scene's vertical axis, degrees per frame", .scope = KeyScope::Run},
        {.name = "render.debug_view",
         .member = &Config::debugView,
         .allowed = debugViewNames(), .help = "what the image shows: the final frame or one buffer (docs/LPV.md, docs/SSDO.md)", .scope = KeyScope::Frame},
        {.name = "camera.fit_fov_deg", .member = &Config::fitFovDeg, .minValue = 1, .maxValue = 170, .help = "vertical field of view of the fitted camera (scenes without a camera)", .scope = KeyScope::Scene},
        {.name = "sun.elevation_deg", .member = &Config::sunElevationDeg, .minValue = -90, .maxValue = 90, .help = "elevation of the default sun (scenes without lights)", .scope = KeyScope::Scene},
        {.name = "sun.azimuth_deg", .member = &Config::sunAzimuthDeg, .minValue = -360, .maxValue = 360, .help = "azimuth of the default sun, from +Z towards +X", .scope = KeyScope::Scene},
        {.name = "sun.illuminance", .member = &Config::sunIlluminance, .minValue = 0, .maxValue = 1e6, .help = "illuminance of the default sun, lux read as W/m^2", .scope = KeyScope::Scene},
        {.name = "sun.color", .member = &Config::sunColor, .minValue = 0, .maxValue = 1000, .help = "colour of the default sun (linear RGB)", .scope = KeyScope::Scene},
        {.name = "shadow.resolution", .member = &Config::shadowResolution, .minValue = 64, .maxValue = 8192, .help = "shadow map texels per side (spot and directional lights)", .scope = KeyScope::Resources},
        {.name = "shadow.point_resolution",
         .member = &Config::pointShadowResolution,
         .minValue = 16,
         .maxValue = 4096, .help = "cube shadow map face size (point lights)", .scope = KeyScope::Resources},
        {.name = "shadow.depth_bias", .member = &Config::shadowDepthBias, .minValue = 0, .maxValue = 1, .help = "shadow depth bias, light depth units", .scope = KeyScope::Frame},
        {.name = "shadow.normal_offset", .member = &Config::shadowNormalOffset, .minValue = 0, .maxValue = 100, .help = "shadow lookup offset along the normal, shadow texels", .scope = KeyScope::Frame},
        {.name = "shadow.pcf_radius", .member = &Config::shadowPcfRadius, .minValue = 0, .maxValue = 4, .help = "percentage-closer filter radius r: (2r+1)^2 taps", .scope = KeyScope::Frame},
        {.name = "material.anisotropy", .member = &Config::textureAnisotropy, .minValue = 1, .maxValue = 16, .help = "texture anisotropic filtering", .scope = KeyScope::Scene},
        {.name = "tonemap.operator",
         .member = &Config::tonemapOperator,
         .allowed = {"linear", "reinhard", "reinhard_extended", "filmic_hejl", "uncharted2", "exponential", "logarithmic", "drago", "reinhard_devlin", "duiker"},
         .help = "tone-mapping curve (docs/CONVENTIONS.md)",
         .scope = KeyScope::Frame},
        {.name = "tonemap.film_curve", .member = &Config::filmCurve, .help = "duiker: text file of display values over the film's log axis (empty: the built-in curve; relative to the repository root)", .scope = KeyScope::Resources},
        {.name = "tonemap.exposure_mode", .member = &Config::exposureMode, .allowed = {"auto", "manual"}, .help = "auto: from the log-average luminance; manual: exposure_ev", .scope = KeyScope::Frame},
        {.name = "tonemap.exposure_ev", .member = &Config::exposureEv, .minValue = -30, .maxValue = 30, .help = "exposure in stops (manual mode; added to auto)", .scope = KeyScope::Frame},
        {.name = "tonemap.key", .member = &Config::exposureKey, .minValue = 0.001, .maxValue = 10, .help = "middle grey the log-average luminance maps to (auto exposure)", .scope = KeyScope::Frame},
        {.name = "tonemap.white_point", .member = &Config::whitePoint, .minValue = 0.01, .maxValue = 1e6, .help = "luminance that maps to white (reinhard_extended, uncharted2)", .scope = KeyScope::Frame},
        {.name = "tonemap.drago_bias", .member = &Config::dragoBias, .minValue = 0.5, .maxValue = 1.0, .help = "Drago's bias b: lower keeps more contrast in the darks (0.85 in the paper)", .scope = KeyScope::Frame},
        {.name = "tonemap.display_max", .member = &Config::displayMax, .minValue = 1, .maxValue = 10000, .help = "Drago's display maximum L_dmax, cd/m^2 (100 maps the frame's brightest to white)", .scope = KeyScope::Frame},
        {.name = "tonemap.encoding", .member = &Config::displayEncoding, .allowed = {"srgb", "gamma22"}, .help = "display encoding: the exact sRGB curve or pow(1/2.2)", .scope = KeyScope::Frame},
        {.name = "tonemap.photoreceptor_intensity", .member = &Config::receptorIntensity, .minValue = -8, .maxValue = 8, .help = "Reinhard-Devlin intensity f' (f = exp(-f')): higher is brighter", .scope = KeyScope::Frame},
        {.name = "tonemap.photoreceptor_contrast", .member = &Config::receptorContrast, .minValue = 0, .maxValue = 1, .help = "Reinhard-Devlin contrast m (0: 0.3 + 0.7 k^1.4 from the frame's key k)", .scope = KeyScope::Frame},
        {.name = "tonemap.photoreceptor_light_adaptation", .member = &Config::receptorLightAdaptation, .minValue = 0, .maxValue = 1, .help = "Reinhard-Devlin light adaptation a: 1 adapts to each pixel, 0 to the frame's average", .scope = KeyScope::Frame},
        {.name = "tonemap.photoreceptor_color_adaptation", .member = &Config::receptorColorAdaptation, .minValue = 0, .maxValue = 1, .help = "Reinhard-Devlin chromatic adaptation c: 1 adapts each channel, 0 to luminance", .scope = KeyScope::Frame},
        {.name = "tonemap.hable_shoulder_strength", .member = &Config::hableA, .minValue = 0.01, .maxValue = 1, .help = "Uncharted 2 curve A (Hable: 0.15)", .scope = KeyScope::Frame},
        {.name = "tonemap.hable_linear_strength", .member = &Config::hableB, .minValue = 0.01, .maxValue = 1, .help = "Uncharted 2 curve B (Hable: 0.50)", .scope = KeyScope::Frame},
        {.name = "tonemap.hable_linear_angle", .member = &Config::hableC, .minValue = 0.01, .maxValue = 1, .help = "Uncharted 2 curve C (Hable: 0.10)", .scope = KeyScope::Frame},
        {.name = "tonemap.hable_toe_strength", .member = &Config::hableD, .minValue = 0.01, .maxValue = 1, .help = "Uncharted 2 curve D (Hable: 0.20)", .scope = KeyScope::Frame},
        {.name = "tonemap.hable_toe_numerator", .member = &Config::hableE, .minValue = 0, .maxValue = 1, .help = "Uncharted 2 curve E (Hable: 0.02; below C x F)", .scope = KeyScope::Frame},
        {.name = "tonemap.hable_toe_denominator", .member = &Config::hableF, .minValue = 0.01, .maxValue = 1, .help = "Uncharted 2 curve F (Hable: 0.30)", .scope = KeyScope::Frame},
        {.name = "tonemap.hable_exposure_bias", .member = &Config::hableExposureBias, .minValue = 0.01, .maxValue = 16, .help = "Uncharted 2 exposure bias (Hable: 2)", .scope = KeyScope::Frame},
        {.name = "tonemap.key_mode", .member = &Config::keyMode, .allowed = {"fixed", "reinhard", "krawczyk"}, .help = "auto exposure's key: tonemap.key, Reinhard's estimate from the 1 %-trimmed range, or Krawczyk's formula", .scope = KeyScope::Frame},
        {.name = "tonemap.adaptation", .member = &Config::adaptation, .help = "auto exposure follows a luminance adapted over time (rods and cones)", .scope = KeyScope::Frame},
        {.name = "tonemap.adaptation_rod_s", .member = &Config::adaptationRodTime, .minValue = 0.01, .maxValue = 100, .help = "adaptation time constant of the rods (dark scenes), seconds", .scope = KeyScope::Frame},
        {.name = "tonemap.adaptation_cone_s", .member = &Config::adaptationConeTime, .minValue = 0.01, .maxValue = 100, .help = "adaptation time constant of the cones (bright scenes), seconds", .scope = KeyScope::Frame},
        {.name = "tonemap.adaptation_step_s", .member = &Config::adaptationStep, .minValue = 0, .maxValue = 10, .help = "adaptation time per frame, seconds (0: the measured frame time; a fixed step makes runs repeatable)", .scope = KeyScope::Frame},
        {.name = "tonemap.saturation", .member = &Config::saturation, .minValue = 0, .maxValue = 1, .help = "colour saturation after tone mapping", .scope = KeyScope::Frame},
        {.name = "post.bloom", .member = &Config::bloom, .help = "bloom: the bright pass of the HDR image, blurred down a chain of half-size levels, added before the tone map", .scope = KeyScope::Resources},
        {.name = "post.bloom_threshold", .member = &Config::bloomThreshold, .minValue = 0, .maxValue = 1000, .help = "exposure-scaled luminance above which light blooms (1: what the tone map shows near white)", .scope = KeyScope::Frame},
        {.name = "post.bloom_intensity", .member = &Config::bloomIntensity, .minValue = 0, .maxValue = 10, .help = "how much of the blurred bright pass is added", .scope = KeyScope::Frame},
        {.name = "post.bloom_levels", .member = &Config::bloomLevels, .minValue = 1, .maxValue = 8, .help = "half-size levels of the bloom chain (its blur reaches about 2^levels pixels)", .scope = KeyScope::Resources},
        {.name = "post.grain", .member = &Config::grain, .help = "film grain: uniform noise on the display image after the tone map", .scope = KeyScope::Frame},
        {.name = "post.grain_strength", .member = &Config::grainStrength, .minValue = 0, .maxValue = 0.5, .help = "largest change the grain makes to a display value (0..1 units)", .scope = KeyScope::Frame},
        {.name = "post.grain_seed", .member = &Config::grainSeed, .minValue = 0, .maxValue = 1000000000, .help = "the grain's pattern: 0 draws a new one every frame, any other value fixes it (tests, sweeps)", .scope = KeyScope::Frame},
        {.name = "post.grading", .member = &Config::grading, .help = "colour grading of the display image: 3-D lookup table(s), then levels", .scope = KeyScope::Frame},
        {.name = "post.grading_lut", .member = &Config::gradingLut, .help = ".cube 3-D lookup table (empty: identity, levels only; relative to the repository root)", .scope = KeyScope::Resources},
        {.name = "post.grading_lut_b", .member = &Config::gradingLutB, .help = "a second .cube table blended in with post.grading_blend (empty: none)", .scope = KeyScope::Resources},
        {.name = "post.grading_blend", .member = &Config::gradingBlend, .minValue = 0, .maxValue = 1, .help = "weight of the second table: 0 table A only, 1 table B only", .scope = KeyScope::Frame},
        {.name = "post.levels_in_black", .member = &Config::levelsInBlack, .minValue = 0, .maxValue = 1, .help = "levels: display value that becomes black", .scope = KeyScope::Frame},
        {.name = "post.levels_in_white", .member = &Config::levelsInWhite, .minValue = 0, .maxValue = 1, .help = "levels: display value that becomes white (above levels_in_black)", .scope = KeyScope::Frame},
        {.name = "post.levels_gamma", .member = &Config::levelsGamma, .minValue = 0.1, .maxValue = 10, .help = "levels: midtone gamma, x^(1/gamma) (above 1 brightens)", .scope = KeyScope::Frame},
        {.name = "post.levels_out_black", .member = &Config::levelsOutBlack, .minValue = 0, .maxValue = 1, .help = "levels: output value of black", .scope = KeyScope::Frame},
        {.name = "post.levels_out_white", .member = &Config::levelsOutWhite, .minValue = 0, .maxValue = 1, .help = "levels: output value of white", .scope = KeyScope::Frame},
        {.name = "post.fxaa", .member = &Config::fxaa, .help = "anti-aliasing: FXAA on the display image (after grading, before grain)", .scope = KeyScope::Frame},
        {.name = "post.fxaa_edge_threshold", .member = &Config::fxaaEdgeThreshold, .minValue = 0.03, .maxValue = 0.5, .help = "FXAA: smallest luma contrast, relative to the brightest around, that is an edge", .scope = KeyScope::Frame},
        {.name = "post.fxaa_edge_threshold_min", .member = &Config::fxaaEdgeThresholdMin, .minValue = 0, .maxValue = 0.25, .help = "FXAA: smallest absolute luma contrast that is an edge (keeps dark noise)", .scope = KeyScope::Frame},
        {.name = "post.fxaa_subpixel", .member = &Config::fxaaSubpixel, .minValue = 0, .maxValue = 1, .help = "FXAA: how much sub-pixel aliasing is blurred away (0 off, 1 most)", .scope = KeyScope::Frame},
        {.name = "gi.method", .member = &Config::giMethod, .allowed = giMethodNames(), .help = "the global illumination method (lpv methods lists them)", .scope = KeyScope::Resources},
        {.name = "vpl_gather.rsm_resolution", .member = &Config::vplGatherRsmResolution, .minValue = 16, .maxValue = 512, .help = "RSM texels per side per light of the brute-force VPL gather (cost: VPLs x pixels)", .scope = KeyScope::Resources},
        {.name = "radiance_hints.rsm_resolution",
         .member = &Config::radianceHintsRsmResolution,
         .minValue = 8,
         .maxValue = 256, .help = "RSM texels per side per light the radiance-hint probes gather", .scope = KeyScope::Resources},
        {.name = "radiance_hints.occlusion", .member = &Config::radianceHintsOcclusion, .help = "the geometry volume attenuates each VPL on its way to the probe", .scope = KeyScope::Resources},
        {.name = "radiance_hints.sample_offset",
         .member = &Config::radianceHintsSampleOffset,
         .minValue = 0,
         .maxValue = 2, .help = "cells along the normal the probes are looked up at", .scope = KeyScope::Frame},
        {.name = "ambient.enabled", .member = &Config::ambientEnabled, .help = "SH ambient light from ambient.environment (off: a glTF scene names no environment)", .scope = KeyScope::Resources},
        {.name = "ambient.environment", .member = &Config::ambientEnvironment, .help = "lat-long environment map, EXR or an encoded PNG (ambient.environment_encoding; relative to the repository root)", .scope = KeyScope::Resources},
        {.name = "ambient.environment_encoding", .member = &Config::ambientEnvironmentEncoding, .allowed = {"float", "rgbm", "rgbd", "rgbe", "logluv"}, .help = "how ambient.environment stores HDR: float (EXR) or an encoded 8-bit RGBA PNG", .scope = KeyScope::Resources},
        {.name = "ambient.environment_range", .member = &Config::ambientEnvironmentRange, .minValue = 1, .maxValue = 65536, .help = "largest value an rgbm or rgbd environment holds (as it was encoded)", .scope = KeyScope::Resources},
        {.name = "ambient.intensity", .member = &Config::ambientIntensity, .minValue = 0, .maxValue = 100, .help = "scale of the environment radiance", .scope = KeyScope::Frame},
        {.name = "ambient.reflections", .member = &Config::ambientReflections, .help = "specular reflection of ambient.environment on glossy and metal surfaces (GGX-prefiltered, split sum)", .scope = KeyScope::Resources},
        {.name = "ssdo.samples", .member = &Config::ssdoSamples, .minValue = 2, .maxValue = 64, .help = "samples per pixel of SSAO/SSDO", .scope = KeyScope::Frame},
        {.name = "ssdo.radius", .member = &Config::ssdoRadius, .minValue = 0.01, .maxValue = 10, .help = "sampling radius r_max, world metres", .scope = KeyScope::Frame},
        {.name = "ssdo.resolution", .member = &Config::ssdoResolution, .allowed = {"full", "half", "quarter"}, .help = "SSAO/SSDO resolution: full, half or quarter", .scope = KeyScope::Resources},
        {.name = "ssdo.blur", .member = &Config::ssdoBlur, .help = "depth- and normal-aware blur of the SSAO/SSDO terms", .scope = KeyScope::Resources},
        {.name = "ssdo.bounce_strength", .member = &Config::ssdoBounceStrength, .minValue = 0, .maxValue = 4, .help = "scale of the SSDO one-bounce term (1 = physical)", .scope = KeyScope::Frame},
        {.name = "ssdo.temporal", .member = &Config::ssdoTemporal, .help = "temporal accumulation of SSAO/SSDO with reprojection", .scope = KeyScope::Resources},
        {.name = "ssdo.temporal_blend", .member = &Config::ssdoTemporalBlend, .minValue = 0.01, .maxValue = 1, .help = "weight of the new frame in the temporal accumulation", .scope = KeyScope::Frame},
        {.name = "hbao.directions", .member = &Config::hbaoDirections, .minValue = 2, .maxValue = 16, .help = "HBAO: screen-space directions per pixel", .scope = KeyScope::Frame},
        {.name = "hbao.steps", .member = &Config::hbaoSteps, .minValue = 2, .maxValue = 32, .help = "HBAO: samples along each direction, out to ssdo.radius", .scope = KeyScope::Frame},
        {.name = "hbao.angle_bias_deg", .member = &Config::hbaoAngleBiasDeg, .minValue = 0, .maxValue = 60, .help = "HBAO: horizons below this elevation above the surface count as open", .scope = KeyScope::Frame},
        {.name = "lpv.mode", .member = &Config::lpvMode, .allowed = {"auto", "manual"}, .help = "auto: cascades, extents and iterations from the scene; manual: the keys below", .scope = KeyScope::Resources},
        {.name = "lpv.cascades", .member = &Config::lpvCascades, .minValue = 1, .maxValue = 6, .help = "number of cascades (manual)", .scope = KeyScope::Resources},
        {.name = "lpv.cells", .member = &Config::lpvCells, .minValue = 8, .maxValue = 64, .help = "cells per axis of every cascade", .scope = KeyScope::Resources},
        {.name = "lpv.iterations", .member = &Config::lpvIterations, .minValue = 1, .maxValue = 128, .help = "propagation steps (manual)", .scope = KeyScope::Resources},
        {.name = "lpv.extent", .member = &Config::lpvExtent, .minValue = 0.01, .maxValue = 1e5, .help = "world edge of the innermost cascade (manual)", .scope = KeyScope::Resources},
        {.name = "lpv.view_offset", .member = &Config::lpvViewOffset, .minValue = 0, .maxValue = 0.5, .help = "cascade centres pushed ahead along the view, in extents", .scope = KeyScope::Resources},
        {.name = "lpv.grid_snap", .member = &Config::lpvGridSnap, .help = "camera-centred cascades snap to whole cells", .scope = KeyScope::Frame},
        {.name = "lpv.rsm_snap", .member = &Config::lpvRsmSnap, .help = "RSM frusta snap to whole texels", .scope = KeyScope::Frame},
        {.name = "lpv.rsm_resolution", .member = &Config::lpvRsmResolution, .minValue = 64, .maxValue = 2048, .help = "RSM texels per side per light", .scope = KeyScope::Resources},
        {.name = "lpv.occlusion", .member = &Config::lpvOcclusion, .help = "the geometry volume blocks propagation", .scope = KeyScope::Resources},
        {.name = "lpv.gbuffer_occlusion", .member = &Config::lpvGbufferOcclusion, .help = "camera G-buffer surfels join the geometry volume (view-dependent)", .scope = KeyScope::Resources},
        {.name = "lpv.gbuffer_stride", .member = &Config::lpvGbufferStride, .minValue = 1, .maxValue = 16, .help = "one G-buffer surfel per stride x stride pixels", .scope = KeyScope::Resources},
        {.name = "lpv.scene_occlusion", .member = &Config::lpvSceneOcclusion, .help = "the scene's triangles, sampled once into surfels, fill the geometry volume (every surface blocks and reflects, lit or not)", .scope = KeyScope::Resources},
        {.name = "lpv.scene_surfel_spacing", .member = &Config::lpvSceneSurfelSpacing, .minValue = 0.1, .maxValue = 4, .help = "scene surfel spacing, in cells of the finest cascade", .scope = KeyScope::Resources},
        {.name = "lpv.scene_surfels_max", .member = &Config::lpvSceneSurfelsMax, .minValue = 1024, .maxValue = 4194304, .help = "scene surfel budget: a scene whose area needs more gets a wider spacing", .scope = KeyScope::Resources},
        {.name = "lpv.multiple_bounces", .member = &Config::lpvMultipleBounces, .allowed = {"auto", "true", "false"}, .help = "blocked light is re-emitted with the blocker's albedo; auto: in enclosed scenes", .scope = KeyScope::Resources},
        {.name = "lpv.self_exclusion", .member = &Config::lpvSelfExclusion, .help = "6 light volumes by VPL normal; a receiver skips its own normal's", .scope = KeyScope::Resources},
        {.name = "lpv.oriented_blocking", .member = &Config::lpvOrientedBlocking, .help = "a wall blocks light crossing it, not light along it", .scope = KeyScope::Resources},
        {.name = "lpv.propagation", .member = &Config::lpvPropagation, .allowed = {"classic", "directional"}, .help = "propagation kernel: classic or directional (docs/LPV_CALIBRATION.md)", .scope = KeyScope::Resources},
        {.name = "lpv.injection_offset", .member = &Config::lpvInjectionOffset, .minValue = 0, .maxValue = 2, .help = "VPLs move this many cells along their normal", .scope = KeyScope::Frame},
        {.name = "lpv.sample_offset", .member = &Config::lpvSampleOffset, .minValue = 0, .maxValue = 2, .help = "lookup this many cells along the surface normal", .scope = KeyScope::Frame},
        {.name = "lpv.resolve_resolution",
         .member = &Config::lpvResolveResolution,
         .allowed = {"full", "half", "quarter"}, .help = "resolve on a full, half or quarter G-buffer, upsampled by depth and normal", .scope = KeyScope::Resources},
        {.name = "lpv.blend", .member = &Config::lpvBlend, .minValue = 0, .maxValue = 0.5, .help = "cascade blend band, in inner-cascade extents", .scope = KeyScope::Frame},
        {.name = "lpv.intensity", .member = &Config::lpvIntensity, .minValue = 0, .maxValue = 100, .help = "scale of the indirect light (1 = physical; scored runs keep 1)", .scope = KeyScope::Frame},
        {.name = "lpv.debug_cascade", .member = &Config::lpvDebugCascade, .minValue = 0, .maxValue = 5, .help = "cascade the LPV debug views show", .scope = KeyScope::Resources},
        {.name = "lpv.debug_coefficient", .member = &Config::lpvDebugCoefficient, .minValue = 0, .maxValue = 3, .help = "SH coefficient the lpv_slice view shows", .scope = KeyScope::Frame},
        {.name = "lpv.debug_slice", .member = &Config::lpvDebugSlice, .minValue = 0, .maxValue = 1, .help = "z slice (fraction of the grid) the LPV debug views show", .scope = KeyScope::Frame},
    };
    return table;
}

const KeyDescriptor* findKey(std::string_view name) {
    for (const KeyDescriptor& key : keyTable()) {
        if (key.name == name) {
            return &key;
        }
    }
    return nullptr;
}

size_t editDistance(std::string_view a, std::string_view b) {
    std::vector<size_t> previous(b.size() + 1), current(b.size() + 1);
    for (size_t j = 0; j <= b.size(); ++j) {
        previous[j] = j;
    }
    for (size_t i = 1; i <= a.size(); ++i) {
        current[0] = i;
        for (size_t j = 1; j <= b.size(); ++j) {
            size_t substitution = previous[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1);
            current[j] = std::min({previous[j] + 1, current[j - 1] + 1, substitution});
        }
        std::swap(previous, current);
    }
    return previous[b.size()];
}

std::string unknownKeyMessage(std::string_view name) {
    std::string_view closest;
    size_t bestDistance = SIZE_MAX;
    for (const KeyDescriptor& key : keyTable()) {
        size_t distance = editDistance(name, key.name);
        if (distance < bestDistance) {
            bestDistance = distance;
            closest = key.name;
        }
    }
    return "unknown key '" + std::string(name) + "' (did you mean '" + std::string(closest) + "'?)";
}

// Bounds print as integers where they are ("[0, 1000000]" rather than "[0, 1e+06]").
std::string formatBound(double value) {
    char buffer[64];
    if (value == std::floor(value) && std::fabs(value) < 1e15) {
        std::snprintf(buffer, sizeof(buffer), "%.0f", value);
    } else {
        std::snprintf(buffer, sizeof(buffer), "%.9g", value);
    }
    return buffer;
}

// A value as the user wrote it, shortened so that the error stays one readable line.
std::string shown(const json& value) {
    // Invalid UTF-8 (a --set value or a file's string) is shown replaced, not thrown on: the
    // serializer's default is to throw, which a fuzzed --set value turned into std::terminate.
    std::string text = value.dump(-1, ' ', false, json::error_handler_t::replace);
    return text.size() > 60 ? text.substr(0, 57) + "..." : text;
}

// Floats are widened through their shortest decimal form, so 0.0015f serialises as 0.0015 and
// not as 0.001500000013038516.
double shortestDouble(float value) {
    char buffer[32];
    auto [end, ec] = std::to_chars(buffer, buffer + sizeof(buffer), value);
    double widened = value;
    if (ec == std::errc()) {
        std::from_chars(buffer, end, widened);
    }
    return widened;
}

[[noreturn]] void throwOutOfRange(const KeyDescriptor& key, const std::string& valueText) {
    throw InputError(std::string(key.name) + " = " + valueText + " is out of range [" + formatBound(key.minValue) +
                     ", " + formatBound(key.maxValue) + "]");
}

[[noreturn]] void throwWrongType(const KeyDescriptor& key, const char* expected, const json& value) {
    throw InputError(std::string(key.name) + " must be " + expected + ", got " + shown(value));
}

// Float keys compare in float, so that a bound such as 0.01 (not exactly representable) accepts
// the float the user's 0.01 rounds to, both when parsing and when validating the stored value.
bool inRange(const KeyDescriptor& key, double value, bool asFloat) {
    if (asFloat) {
        return float(value) >= float(key.minValue) && float(value) <= float(key.maxValue);
    }
    return value >= key.minValue && value <= key.maxValue;
}

double parseFiniteNumber(const KeyDescriptor& key, const json& value, bool asFloat) {
    if (!value.is_number()) {
        throwWrongType(key, "a number", value);
    }
    double number = value.get<double>();
    if (!std::isfinite(number) || (asFloat && !std::isfinite(float(number)))) {
        throw InputError(std::string(key.name) + " = " + shown(value) + " is not a finite number");
    }
    if (!inRange(key, number, asFloat)) {
        throwOutOfRange(key, shown(value));
    }
    return number;
}

template <typename T>
T parseValue(const KeyDescriptor& key, const json& value) {
    if constexpr (std::is_same_v<T, bool>) {
        if (!value.is_boolean()) {
            throwWrongType(key, "a boolean (true or false)", value);
        }
        return value.get<bool>();
    } else if constexpr (std::is_integral_v<T>) {
        if (!value.is_number()) {
            throwWrongType(key, "an integer", value);
        }
        // Check integrality before the range so that 1.5 reads "not an integer"; the range
        // (non-negative for unsigned keys) is checked on the exact value, never after a wrap.
        double number = value.get<double>();
        if (value.is_number_float() && (!std::isfinite(number) || number != std::floor(number))) {
            throw InputError(std::string(key.name) + " = " + shown(value) + " is not an integer");
        }
        if (value.is_number_unsigned()) {
            number = double(value.get<uint64_t>());
        } else if (value.is_number_integer()) {
            number = double(value.get<int64_t>());
        }
        if (!inRange(key, number, false)) {
            throwOutOfRange(key, shown(value));
        }
        return T(number);
    } else if constexpr (std::is_same_v<T, float>) {
        return float(parseFiniteNumber(key, value, true));
    } else if constexpr (std::is_same_v<T, std::string>) {
        // A key whose values include "true" and "false" (and "auto") also takes a JSON boolean.
        const bool takesBoolean = std::find(key.allowed.begin(), key.allowed.end(), "true") != key.allowed.end();
        if (takesBoolean && value.is_boolean()) {
            return std::string(value.get<bool>() ? "true" : "false");
        }
        if (!value.is_string()) {
            throwWrongType(key, takesBoolean ? "a string or a boolean" : "a string", value);
        }
        std::string text = value.get<std::string>();
        if (!key.allowed.empty() && std::find(key.allowed.begin(), key.allowed.end(), text) == key.allowed.end()) {
            std::string list;
            for (std::string_view allowed : key.allowed) {
                list += (list.empty() ? "" : ", ") + std::string(allowed);
            }
            throw InputError(std::string(key.name) + " = " + shown(value) + " is not one of: " + list);
        }
        return text;
    } else {
        static_assert(std::is_same_v<T, glm::vec3>);
        if (!value.is_array() || value.size() != 3) {
            throwWrongType(key, "an array of 3 numbers", value);
        }
        glm::vec3 result;
        for (int i = 0; i < 3; ++i) {
            if (!value[size_t(i)].is_number()) {
                throwWrongType(key, "an array of 3 numbers", value);
            }
            if (!inRange(key, value[size_t(i)].get<double>(), true)) {
                throwOutOfRange(key, shown(value));  // name the whole colour, not one component
            }
            result[i] = float(parseFiniteNumber(key, value[size_t(i)], true));
        }
        return result;
    }
}

void assignValue(Config& config, const KeyDescriptor& key, const json& value) {
    std::visit(
        [&](auto member) {
            using T = std::remove_reference_t<decltype(config.*member)>;
            config.*member = parseValue<T>(key, value);
        },
        key.member);
}

json valueToJson(const Config& config, const KeyDescriptor& key) {
    return std::visit(
        [&](auto member) -> json {
            const auto& field = config.*member;
            using T = std::remove_cvref_t<decltype(field)>;
            if constexpr (std::is_same_v<T, float>) {
                return shortestDouble(field);
            } else if constexpr (std::is_same_v<T, glm::vec3>) {
                return json::array({shortestDouble(field.x), shortestDouble(field.y), shortestDouble(field.z)});
            } else {
                return field;
            }
        },
        key.member);
}

std::string_view trim(std::string_view text) {
    const char* spaces = " \t\r\n";
    size_t first = text.find_first_not_of(spaces);
    if (first == std::string_view::npos) {
        return {};
    }
    size_t last = text.find_last_not_of(spaces);
    return text.substr(first, last - first + 1);
}

// Strict number syntax for --set: the whole text must be one number (from_chars accepts no
// leading '+' or spaces, which keeps "1 2" or "12abc" from slipping through).
std::optional<json> parseNumberText(std::string_view text) {
    text = trim(text);
    if (text.empty()) {
        return std::nullopt;
    }
    const char* end = text.data() + text.size();
    int64_t integer = 0;
    auto intResult = std::from_chars(text.data(), end, integer);
    if (intResult.ec == std::errc() && intResult.ptr == end) {
        return json(integer);
    }
    double number = 0.0;
    auto floatResult = std::from_chars(text.data(), end, number);
    if (floatResult.ec == std::errc() && floatResult.ptr == end && std::isfinite(number)) {
        return json(number);
    }
    return std::nullopt;
}

// Turns --set text into the JSON value a config file would hold for this key, so that both
// sources go through the same checks.
json overrideTextToJson(const KeyDescriptor& key, std::string_view text) {
    auto fail = [&](const char* expected) -> json {
        throw InputError(std::string(key.name) + " expects " + expected + ", got '" + std::string(text) + "'");
    };
    return std::visit(
        [&](auto member) -> json {
            using T = std::remove_reference_t<decltype(std::declval<Config&>().*member)>;
            if constexpr (std::is_same_v<T, bool>) {
                std::string_view word = trim(text);
                if (word == "true" || word == "1") {
                    return true;
                }
                if (word == "false" || word == "0") {
                    return false;
                }
                return fail("true, false, 1 or 0");
            } else if constexpr (std::is_same_v<T, std::string>) {
                return std::string(text);
            } else if constexpr (std::is_same_v<T, glm::vec3>) {
                json components = json::array();
                std::string_view rest = text;
                for (int i = 0; i < 3; ++i) {
                    size_t comma = rest.find(',');
                    bool last = i == 2;
                    if (last != (comma == std::string_view::npos)) {
                        return fail("three numbers \"r,g,b\"");
                    }
                    std::optional<json> number = parseNumberText(rest.substr(0, comma));
                    if (!number) {
                        return fail("three numbers \"r,g,b\"");
                    }
                    components.push_back(*number);
                    rest = last ? std::string_view() : rest.substr(comma + 1);
                }
                return components;
            } else {
                std::optional<json> number = parseNumberText(text);
                if (!number) {
                    return fail(std::is_integral_v<T> ? "an integer" : "a number");
                }
                return *number;
            }
        },
        key.member);
}

// nlohmann's message reads "[json.exception...] parse error at line L, column C: <detail>";
// keep the detail only, the line is reported separately.
std::string parseErrorDetail(const std::string& what) {
    size_t column = what.find("column");
    size_t colon = column == std::string::npos ? std::string::npos : what.find(": ", column);
    std::string detail = colon == std::string::npos ? what : what.substr(colon + 2);
    std::replace(detail.begin(), detail.end(), '\n', ' ');
    return detail;
}

}  // namespace

void applyConfigFile(Config& config, const std::string& path) {
    std::error_code error;
    std::ifstream in(path, std::ios::binary);
    if (!in || std::filesystem::is_directory(path, error)) {
        throw InputError(path + ": cannot open");
    }
    // Bounded: a device such as /dev/zero would otherwise be read until memory runs out.
    std::string text(kMaxConfigFileBytes + 1, '\0');
    in.read(text.data(), std::streamsize(text.size()));
    if (in.bad()) {
        throw InputError(path + ": cannot open");
    }
    text.resize(size_t(in.gcount()));
    if (text.size() > kMaxConfigFileBytes) {
        throw InputError(path + ": larger than " + std::to_string(kMaxConfigFileBytes) + " bytes (a config is a flat object of keys)");
    }
    if (jsonNestingDepth(text) > kMaxJsonNesting) {
        throw InputError(path + ": JSON nested more than " + std::to_string(kMaxJsonNesting) + " levels deep");
    }

    json document;
    try {
        document = json::parse(text);
    } catch (const json::parse_error& e) {
        size_t errorOffset = std::min<size_t>(e.byte > 0 ? e.byte - 1 : 0, text.size());
        auto line = 1 + std::count(text.begin(), text.begin() + std::ptrdiff_t(errorOffset), '\n');
        throw InputError(path + ": malformed JSON at line " + std::to_string(line) + ": " + parseErrorDetail(e.what()));
    } catch (const json::out_of_range&) {
        throw InputError(path + ": a number is out of range for a 64-bit float (like 1e400)");
    }
    applyConfigValues(config, document, path);
}

void applyConfigValues(Config& config, const nlohmann::json& values, const std::string& where) {
    if (!values.is_object()) {
        throw InputError(where + ": expected a flat JSON object of config keys, got " + std::string(values.type_name()));
    }
    // Apply to a copy so that a bad value leaves the caller's config untouched.
    Config updated = config;
    for (const auto& [name, value] : values.items()) {
        const KeyDescriptor* key = findKey(name);
        if (!key) {
            if (value.is_object()) {
                throw InputError(where + ": key '" + name + "' holds an object; config files are flat, write '" +
                                 name + ".<key>'");
            }
            throw InputError(where + ": " + unknownKeyMessage(name));
        }
        try {
            assignValue(updated, *key, value);
        } catch (const InputError& e) {
            throw InputError(where + ": " + e.text);
        }
    }
    config = updated;
}

void applyOverride(Config& config, const std::string& keyEqualsValue) {
    size_t equals = keyEqualsValue.find('=');
    std::string_view name = trim(std::string_view(keyEqualsValue).substr(0, equals));
    if (equals == std::string::npos || name.empty()) {
        throw InputError("--set '" + keyEqualsValue + "': expected key=value");
    }
    const KeyDescriptor* key = findKey(name);
    if (!key) {
        throw InputError("--set: " + unknownKeyMessage(name));
    }
    std::string_view valueText = std::string_view(keyEqualsValue).substr(equals + 1);
    try {
        assignValue(config, *key, overrideTextToJson(*key, valueText));
    } catch (const InputError& e) {
        throw InputError("--set: " + e.text);
    }
}

void validateConfig(const Config& config) {
    // Every stored value must pass its own key's check: code may have written the struct
    // directly, bypassing the parser.
    Config scratch = config;
    for (const KeyDescriptor& key : keyTable()) {
        assignValue(scratch, key, valueToJson(config, key));
    }
    // Cross-key rules go here.
    for (const DebugViewInfo& view : debugViews())
        if (view.name == config.debugView)
            if (const char* missing = missingFor(view.needs, parseGiMethod(config.giMethod)))
                throw InputError("render.debug_view = " + config.debugView + " " + missing + " (it is " + config.giMethod +
                                 ")");
    if (config.lpvResolveResolution != "full" && parseGiMethod(config.giMethod).bentCone)
        throw InputError("lpv.resolve_resolution = " + config.lpvResolveResolution + " does not combine with gi.method = " +
                         config.giMethod + " (the bent cone is at full resolution); use full");
    if (config.hableE >= config.hableC * config.hableF) {
        // Then the curve is not positive for small inputs: (F - E) A x^2 + (C F - E) B x > 0 needs E < C F.
        throw InputError("tonemap.hable_toe_numerator = " + formatBound(shortestDouble(config.hableE)) +
                         " must be below hable_linear_angle x hable_toe_denominator = " +
                         formatBound(shortestDouble(config.hableC) * shortestDouble(config.hableF)) + " (else the Uncharted 2 curve is not positive)");
    }
    if (config.levelsInWhite < config.levelsInBlack + 1.0f / 255.0f) {
        throw InputError("post.levels_in_white = " + formatBound(shortestDouble(config.levelsInWhite)) +
                         " must be at least one 8-bit level above post.levels_in_black = " +
                         formatBound(shortestDouble(config.levelsInBlack)));
    }
    if (config.ambientEnvironment.empty()) {
        throw InputError("ambient.environment is empty (give a lat-long EXR or encoded PNG path)");
    }
    if (config.lpvDebugCascade >= config.lpvCascades && config.lpvMode == "manual") {
        throw InputError("lpv.debug_cascade = " + std::to_string(config.lpvDebugCascade) + " is not below lpv.cascades = " +
                         std::to_string(config.lpvCascades));
    }
    const uint64_t maxPixels = uint64_t(16384) * 16384;
    if (uint64_t(config.width) * config.height > maxPixels) {
        throw InputError("render.width x render.height = " + std::to_string(uint64_t(config.width) * config.height) +
                         " pixels exceeds " + std::to_string(maxPixels));
    }
}

const GiMethodInfo& findGiMethod(const std::string& name) {
    for (const GiMethodInfo& method : giMethods())
        if (method.name == name) return method;
    throw InputError("gi.method = \"" + name + "\" is not a known method");
}

GiMethod parseGiMethod(const std::string& name) { return findGiMethod(name).parts; }

const std::vector<DebugViewInfo>& debugViews() {
    static const std::vector<DebugViewInfo> views = {
        {"final", DEBUG_VIEW_FINAL},
        {"albedo", DEBUG_VIEW_ALBEDO},
        {"normal", DEBUG_VIEW_NORMAL},
        {"depth", DEBUG_VIEW_DEPTH},
        {"diffuse_light", DEBUG_VIEW_DIFFUSE_LIGHT},
        {"specular_light", DEBUG_VIEW_SPECULAR_LIGHT},
        {"indirect_light", DEBUG_VIEW_INDIRECT_LIGHT},
        {"rsm_flux", DEBUG_VIEW_RSM_FLUX, GiNeed::Lpv},
        {"rsm_normal", DEBUG_VIEW_RSM_NORMAL, GiNeed::Lpv},
        {"rsm_position", DEBUG_VIEW_RSM_POSITION, GiNeed::Lpv},
        {"lpv_slice", DEBUG_VIEW_LPV_SLICE, GiNeed::Lpv},
        {"geometry_slice", DEBUG_VIEW_GEOMETRY_SLICE, GiNeed::Lpv},
        {"ao", DEBUG_VIEW_AO, GiNeed::Occlusion},
        {"bent_normal", DEBUG_VIEW_BENT_NORMAL, GiNeed::Occlusion},
    };
    return views;
}

uint32_t debugViewId(const std::string& name) {
    for (const DebugViewInfo& view : debugViews())
        if (view.name == name) return view.id;
    throw InputError("render.debug_view = \"" + name + "\" is not a known view");
}

const std::vector<AovInfo>& aovs() {
    static const std::vector<AovInfo> list = {
        {"direct"}, {"indirect"}, {"albedo"}, {"normal"}, {"depth"},
        {"ao", GiNeed::Occlusion}, {"bent_normal", GiNeed::Occlusion},
        {"ssdo_direct", GiNeed::Occlusion}, {"ssdo_bounce", GiNeed::Occlusion},
    };
    return list;
}

void checkAovAvailable(const std::string& name, const std::string& giMethod) {
    for (const AovInfo& aov : aovs()) {
        if (aov.name != name) continue;
        if (const char* missing = missingFor(aov.needs, parseGiMethod(giMethod)))
            throw InputError("the " + name + " image " + missing + " (it is " + giMethod + ")");
        return;
    }
    std::string known;
    for (const AovInfo& aov : aovs()) {
        if (!known.empty()) known += ", ";
        known += aov.name;
    }
    throw InputError("unknown AOV '" + name + "' (known: " + known + ")");
}

uint32_t ssdoResolutionFactor(const std::string& resolution) {
    return resolution == "half" ? 2u : resolution == "quarter" ? 4u : 1u;
}

nlohmann::json configToJson(const Config& config) {
    json result = json::object();
    for (const KeyDescriptor& key : keyTable()) {
        result[std::string(key.name)] = valueToJson(config, key);
    }
    return result;
}

std::vector<std::string> allowedValues(const std::string& keyName) {
    for (const KeyDescriptor& key : keyTable()) {
        if (key.name == keyName) return std::vector<std::string>(key.allowed.begin(), key.allowed.end());
    }
    throw InputError("no config key '" + keyName + "'");
}

std::vector<ConfigKeyInfo> configKeyInfos() {
    std::vector<ConfigKeyInfo> infos;
    for (const KeyDescriptor& key : keyTable()) {
        ConfigKeyInfo info{.name = std::string(key.name),
                           .minValue = key.minValue,
                           .maxValue = key.maxValue,
                           .allowed = std::vector<std::string>(key.allowed.begin(), key.allowed.end()),
                           .help = std::string(key.help),
                           .scope = key.scope};
        std::visit(
            [&](auto member) {
                using T = std::remove_reference_t<decltype(std::declval<Config&>().*member)>;
                if constexpr (std::is_same_v<T, bool>) info.type = ConfigKeyType::Boolean;
                else if constexpr (std::is_same_v<T, std::string>) info.type = ConfigKeyType::String;
                else if constexpr (std::is_same_v<T, glm::vec3>) info.type = ConfigKeyType::Colour;
                else if constexpr (std::is_same_v<T, float>) info.type = ConfigKeyType::Float;
                else info.type = ConfigKeyType::Integer;
            },
            key.member);
        if (info.type == ConfigKeyType::Boolean) info.range = "true|false";
        else if (info.type == ConfigKeyType::String)
            for (const std::string& value : info.allowed) info.range += (info.range.empty() ? "" : "|") + value;
        else info.range = "[" + formatBound(key.minValue) + ", " + formatBound(key.maxValue) + "]";
        infos.push_back(std::move(info));
    }
    return infos;
}

KeyScope widestChange(const Config& before, const Config& after) {
    KeyScope widest = KeyScope::None;
    for (const KeyDescriptor& key : keyTable())
        if (valueToJson(before, key) != valueToJson(after, key)) widest = std::max(widest, key.scope);
    return widest;
}

void copyKeysOfScope(Config& to, const Config& from, KeyScope scope) {
    for (const KeyDescriptor& key : keyTable())
        if (key.scope == scope) std::visit([&](auto member) { to.*member = from.*member; }, key.member);
}

std::vector<std::string> configKeys() {
    std::vector<std::string> names;
    for (const KeyDescriptor& key : keyTable()) {
        names.emplace_back(key.name);
    }
    return names;
}

}  // namespace lpv
