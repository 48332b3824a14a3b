// The renderer's configuration: one flat struct with defaults, mirrored by flat JSON files in
// configs/ whose keys are the dotted names below ("shadow.resolution"). `--set key=value`
// overrides any key. Unknown keys and out-of-range values are input errors naming the key.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include <glm/glm.hpp>
#include <nlohmann/json_fwd.hpp>

#include "../core/input_error.h"

namespace lpv {

struct Config {
    // render.*
    uint32_t width = 640;        // render.width   [1, 16384]
    uint32_t height = 360;       // render.height  [1, 16384]
    uint32_t frames = 1;         // render.frames  [1, 100000] counted frames
    uint32_t warmup = 0;         // render.warmup  [0, 100000] frames rendered before counting
    int32_t cameraIndex = 0;     // render.camera  [0, 1023] which glTF camera
    bool frustumCulling = true;  // render.frustum_culling
    float animateCameraDeg = 0.0f;  // render.animate_camera_deg: orbit the camera about the scene's vertical axis, degrees per frame
    float animateLightDeg = 0.0f;   // render.animate_light_deg: turn every light about the scene's vertical axis, degrees per frame
    // render.debug_view: final, albedo, normal, depth, diffuse_light, specular_light, indirect_light;
    // with the LPV: rsm_flux, rsm_normal, rsm_position, lpv_slice, geometry_slice (docs/LPV.md);
    // with SSAO or SSDO: ao, bent_normal (docs/SSDO.md)
    std::string debugView = "final";

    // camera.* (used when the scene has no camera)
    float fitFovDeg = 50.0f;  // camera.fit_fov_deg [1, 170] vertical fov of the fitted camera

    // sun.* (used when the scene has no lights)
    float sunElevationDeg = 55.0f;        // sun.elevation_deg [-90, 90]
    float sunAzimuthDeg = 30.0f;          // sun.azimuth_deg   [-360, 360], from +Z towards +X
    float sunIlluminance = 5.0f;          // sun.illuminance   [0, 1e6] lux, read as W/m^2
    glm::vec3 sunColor{1.0f, 1.0f, 1.0f}; // sun.color         each in [0, 1000]

    // shadow.*
    uint32_t shadowResolution = 1024;      // shadow.resolution       [64, 8192] spot/directional
    uint32_t pointShadowResolution = 512;  // shadow.point_resolution [16, 4096] cube face size
    float shadowDepthBias = 0.0015f;       // shadow.depth_bias       [0, 1] in light depth units
    float shadowNormalOffset = 1.5f;       // shadow.normal_offset    [0, 100] in shadow texels
    uint32_t shadowPcfRadius = 1;          // shadow.pcf_radius       [0, 4] (2r+1)^2 taps

    // material.*
    float textureAnisotropy = 8.0f;  // material.anisotropy [1, 16]

    // tonemap.*
    std::string tonemapOperator = "filmic_hejl";  // tonemap.operator: linear, reinhard, reinhard_extended, filmic_hejl, uncharted2, exponential, logarithmic, drago, reinhard_devlin, duiker
    // tonemap.film_curve: Duiker's film curve as a text file of display values over the log axis
    // (lpv::loadFilmCurve; relative to the repository root like ambient.environment); empty:
    // the built-in curve (lpv::builtinFilmCurve).
    std::string filmCurve;
    std::string exposureMode = "auto";            // tonemap.exposure_mode: auto, manual
    float exposureEv = 0.0f;                      // tonemap.exposure_ev [-30, 30]
    float exposureKey = 0.18f;                    // tonemap.key         [0.001, 10]
    float whitePoint = 11.2f;                     // tonemap.white_point [0.01, 1e6]
    float saturation = 1.0f;                      // tonemap.saturation  [0, 1]
    float dragoBias = 0.85f;                      // tonemap.drago_bias  [0.5, 1] Drago et al. 2003's bias b
    float displayMax = 100.0f;                    // tonemap.display_max [1, 10000] Drago's L_dmax, cd/m^2
    std::string displayEncoding = "srgb";         // tonemap.encoding: srgb (exact curve), gamma22 (pow 1/2.2)
    float receptorIntensity = 0.0f;               // tonemap.photoreceptor_intensity [-8, 8] Reinhard-Devlin f'
    float receptorContrast = 0.0f;                // tonemap.photoreceptor_contrast [0, 1] m (0: from the frame)
    float receptorLightAdaptation = 1.0f;         // tonemap.photoreceptor_light_adaptation [0, 1] a
    float receptorColorAdaptation = 0.0f;         // tonemap.photoreceptor_color_adaptation [0, 1] c
    float hableA = 0.15f;                         // tonemap.hable_shoulder_strength [0.01, 1] Uncharted 2's A
    float hableB = 0.50f;                         // tonemap.hable_linear_strength   [0.01, 1] B
    float hableC = 0.10f;                         // tonemap.hable_linear_angle      [0.01, 1] C
    float hableD = 0.20f;                         // tonemap.hable_toe_strength      [0.01, 1] D
    float hableE = 0.02f;                         // tonemap.hable_toe_numerator     [0, 1]    E (below C F)
    float hableF = 0.30f;                         // tonemap.hable_toe_denominator   [0.01, 1] F
    float hableExposureBias = 2.0f;               // tonemap.hable_exposure_bias     [0.01, 16]
    std::string keyMode = "fixed";                // tonemap.key_mode: fixed (tonemap.key), reinhard, krawczyk
    bool adaptation = false;                      // tonemap.adaptation: the exposure follows an adapted luminance
    float adaptationRodTime = 0.4f;               // tonemap.adaptation_rod_s  [0.01, 100] rods' time constant
    float adaptationConeTime = 0.1f;              // tonemap.adaptation_cone_s [0.01, 100] cones' time constant
    float adaptationStep = 0.0f;                  // tonemap.adaptation_step_s [0, 10] 0: the measured frame time

    // post.* (effects on the display image; the HDR outputs and the error metrics are before them)
    bool bloom = false;            // post.bloom
    float bloomThreshold = 1.0f;   // post.bloom_threshold [0, 1000] exposure-scaled luminance that starts to bloom
    float bloomIntensity = 0.3f;   // post.bloom_intensity [0, 10]
    int bloomLevels = 5;           // post.bloom_levels    [1, 8] half-size levels (blur radius ~2^levels pixels)
    bool grain = false;            // post.grain
    float grainStrength = 0.04f;   // post.grain_strength  [0, 0.5] largest change of a display value
    int grainSeed = 0;             // post.grain_seed      [0, 1000000000] 0: a new pattern every frame
    // Colour grading on the display image (lpv::GradingLuts): table A blended towards table B,
    // then levels. Tables are .cube files (relative to the repository root); empty A: identity.
    bool grading = false;            // post.grading
    std::string gradingLut;          // post.grading_lut
    std::string gradingLutB;         // post.grading_lut_b   (empty: no second table)
    float gradingBlend = 0.5f;       // post.grading_blend   [0, 1] weight of table B
    float levelsInBlack = 0.0f;      // post.levels_in_black [0, 1]
    float levelsInWhite = 1.0f;      // post.levels_in_white [0, 1] above levels_in_black
    float levelsGamma = 1.0f;        // post.levels_gamma    [0.1, 10] midtones x^(1/gamma)
    float levelsOutBlack = 0.0f;     // post.levels_out_black [0, 1]
    float levelsOutWhite = 1.0f;     // post.levels_out_white [0, 1]
    // FXAA on the display image (shaders/shared/fxaa.h); thresholds as in Lottes' defaults.
    bool fxaa = false;                     // post.fxaa
    float fxaaEdgeThreshold = 0.166f;      // post.fxaa_edge_threshold     [0.03, 0.5] relative contrast of an edge
    float fxaaEdgeThresholdMin = 0.0833f;  // post.fxaa_edge_threshold_min [0, 0.25] absolute floor (darks)
    float fxaaSubpixel = 0.75f;            // post.fxaa_subpixel           [0, 1] sub-pixel aliasing removed

    // gi.*
    // gi.method: none, ambient, ssao, ssdo, lpv, lpv+ssao, lpv+ssdo, lpv+ssdo+bentcone (docs/SSDO.md
    // gives the composition of each), vpl_gather (the brute-force reference, docs/VPL_GATHER.md),
    // radiance_hints (the LPV's grid filled by gathering instead of propagating, docs/RADIANCE_HINTS.md)
    std::string giMethod = "lpv";
    // vpl_gather.rsm_resolution [16, 512] RSM texels per side per light of the gather: its cost is
    // VPLs x pixels, so it defaults far below lpv.rsm_resolution; set both equal to gather the
    // LPV's own VPLs.
    uint32_t vplGatherRsmResolution = 64;
    // radiance_hints.* (docs/RADIANCE_HINTS.md); the grid itself follows the lpv.* keys (cells,
    // cascades, mode, blend, intensity, occlusion surfels, self-exclusion).
    // radiance_hints.rsm_resolution [8, 256] RSM texels per side per light: the VPLs every probe
    // gathers (cost: VPLs x probes).
    uint32_t radianceHintsRsmResolution = 32;
    // radiance_hints.occlusion: attenuate each VPL's light by the geometry volume on its way to
    // the probe (else light reaches through walls).
    bool radianceHintsOcclusion = true;
    // radiance_hints.sample_offset [0, 2] cells along the normal the probes are looked up at (in
    // place of lpv.sample_offset): one cell keeps every probe the trilinear lookup reads in front of
    // an axis-aligned surface, since a probe just behind a lit surface sees all of its light.
    float radianceHintsSampleOffset = 1.0f;

    // ambient.* (SH ambient light, docs/SSDO.md): used by every method but none and lpv.
    bool ambientEnabled = false;     // ambient.enabled: off unless a config turns it on (a glTF scene names no environment)
    // ambient.environment: lat-long EXR; a relative path is relative to the repository root
    // (LPV_DATA_DIR overrides it), an absolute path is used as given.
    std::string ambientEnvironment = "scenes/environments/sky.exr";
    // ambient.environment_encoding: float (an EXR) or rgbm, rgbd, rgbe, logluv (an 8-bit RGBA PNG,
    // color/hdr_encoding.h; `lpv encode-hdr` writes one); ambient.environment_range: the largest
    // value rgbm and rgbd hold.
    std::string ambientEnvironmentEncoding = "float";
    float ambientEnvironmentRange = 6.0f;
    float ambientIntensity = 1.0f;   // ambient.intensity [0, 100] multiplies the environment radiance
    // ambient.reflections: the environment's specular reflection on glossy and metal surfaces
    // (split-sum image-based lighting, docs/ENVIRONMENT_REFLECTIONS.md); off: the ambient is
    // diffuse only and specular comes from the scene's lights alone.
    bool ambientReflections = true;

    // ssdo.* (screen-space occlusion, docs/SSDO.md): used by the methods with ssao or ssdo.
    uint32_t ssdoSamples = 16;             // ssdo.samples         [2, 64] per pixel (even keeps the pair symmetry)
    float ssdoRadius = 0.5f;               // ssdo.radius          [0.01, 10] r_max, world metres
    std::string ssdoResolution = "full";   // ssdo.resolution: full, half, quarter
    bool ssdoBlur = true;                  // ssdo.blur            depth- and normal-aware blur
    float ssdoBounceStrength = 1.0f;       // ssdo.bounce_strength [0, 4] one-bounce term (1 = physical)
    bool ssdoTemporal = false;             // ssdo.temporal        accumulation with reprojection
    float ssdoTemporalBlend = 0.2f;        // ssdo.temporal_blend  [0.01, 1] weight of the new frame
    // hbao.* (horizon-based AO, docs/SSDO.md): the methods with hbao; its radius is ssdo.radius.
    uint32_t hbaoDirections = 8;           // hbao.directions      [2, 16] screen-space directions per pixel
    uint32_t hbaoSteps = 6;                // hbao.steps           [2, 32] samples along each direction
    float hbaoAngleBiasDeg = 10.0f;        // hbao.angle_bias_deg  [0, 60] horizons below this elevation count as open

    // lpv.* (docs/LPV.md). In auto mode the cascade count, extents and iterations come from the
    // scene bounds and the camera (src/lpv/lpv_cascades.h); the manual keys are then ignored.
    std::string lpvMode = "auto";        // lpv.mode: auto, manual
    uint32_t lpvCascades = 3;            // lpv.cascades        [1, 6] (manual)
    uint32_t lpvCells = 16;              // lpv.cells           [8, 64] cells per axis of every cascade (16: as accurate as 32 at 1/15 the cost, docs/LPV_CALIBRATION.md)
    uint32_t lpvIterations = 8;          // lpv.iterations      [1, 128] propagation steps (manual)
    float lpvExtent = 8.0f;              // lpv.extent          [0.01, 1e5] world edge of the innermost cascade (manual)
    float lpvViewOffset = 0.0f;          // lpv.view_offset     [0, 0.5] cascade centres pushed ahead along the view, in extents
    bool lpvGridSnap = true;             // lpv.grid_snap       camera-centred cascades snap to whole cells (off: for stability studies)
    bool lpvRsmSnap = true;              // lpv.rsm_snap        RSM frusta snap to whole texels / the spot snap grid (off: ditto)
    uint32_t lpvRsmResolution = 128;     // lpv.rsm_resolution  [64, 2048] RSM texels per side, per light (docs/BENCHMARKS.md: 256 costs 2x, within 0.03 NRMSE)
    bool lpvOcclusion = true;            // lpv.occlusion       geometry volume blocks propagation
    bool lpvGbufferOcclusion = false;    // lpv.gbuffer_occlusion camera G-buffer surfels join the geometry volume (view-dependent)
    uint32_t lpvGbufferStride = 4;       // lpv.gbuffer_stride  [1, 16] one surfel per stride x stride pixels
    bool lpvSceneOcclusion = true;       // lpv.scene_occlusion the scene's triangles, sampled once, fill the geometry volume (renderer/lpv_scene_surfels.h)
    float lpvSceneSurfelSpacing = 0.5f;  // lpv.scene_surfel_spacing [0.1, 4] scene surfel spacing, in cells of the finest cascade
    uint32_t lpvSceneSurfelsMax = 262144;  // lpv.scene_surfels_max [1024, 4194304] budget: a larger scene gets a wider spacing
    std::string lpvMultipleBounces = "auto";  // lpv.multiple_bounces blocked light is re-emitted with the blocker's albedo; auto: in enclosed scenes (lpv_cascades.h)
    bool lpvSelfExclusion = true;        // lpv.self_exclusion  6 light volumes by VPL normal; a receiver skips its own normal's (4.5x propagation)
    bool lpvOrientedBlocking = true;     // lpv.oriented_blocking a wall blocks light crossing it, not light along it (band-2 geometry volume)
    std::string lpvPropagation = "directional";  // lpv.propagation: classic, directional (docs/LPV_CALIBRATION.md)
    float lpvInjectionOffset = 0.5f;     // lpv.injection_offset [0, 2] VPLs move this many cells along their normal
    float lpvSampleOffset = 0.5f;        // lpv.sample_offset   [0, 2] lookup this many cells along the surface normal
    std::string lpvResolveResolution = "full";  // lpv.resolve_resolution full, half, quarter: the resolve on a downsampled G-buffer, upsampled by depth and normal
    float lpvBlend = 0.25f;              // lpv.blend           [0, 0.5] cascade blend band, in inner-cascade extents
    float lpvIntensity = 1.0f;           // lpv.intensity       [0, 100] scale of the indirect light (1 = physical)
    uint32_t lpvDebugCascade = 0;        // lpv.debug_cascade   [0, 5] cascade shown by the LPV debug views
    uint32_t lpvDebugCoefficient = 0;    // lpv.debug_coefficient [0, 3] SH coefficient shown by debug_view lpv_slice
    float lpvDebugSlice = 0.5f;          // lpv.debug_slice     [0, 1] z slice (fraction of the grid) shown
};

// What a gi.method string turns on (docs/SSDO.md, "Composition order").
enum class GiOcclusion { None, Ssao, Ssdo, Hbao };
struct GiMethod {
    bool lpv = false;      // the LPV's irradiance
    bool vplGather = false;  // every VPL to every pixel (the reference of the LPV's transport)
    bool radianceHints = false;  // with lpv: the grid gathered at its cell centres, not propagated
    bool ambient = false;  // the SH ambient light (unless ambient.enabled is false)
    GiOcclusion occlusion = GiOcclusion::None;
    bool bentCone = false;  // LPV and ambient looked up through the SSDO bent cone
};
class IndirectLighting;
struct GiSetup;
// Makes a method's IndirectLighting (src/renderer/indirect_lighting.h).
using GiFactory = std::unique_ptr<IndirectLighting> (*)(const GiSetup& setup);

struct MemoryPlan;
struct Scene;
// What a method's factory will allocate for this scene, config and AOV list, added to a plan
// before anything is made (src/renderer/memory_plan.h).
using GiMemoryPlanner = void (*)(const Scene& scene, const Config& config, const std::vector<std::string>& aovs,
                                 MemoryPlan& plan);

// One value of gi.method: its name, what it turns on, one line of help, its factory (null for
// none: the renderer then records no GI at all) and its memory planner (null: nothing to plan).
struct GiMethodInfo {
    std::string_view name;
    GiMethod parts;
    std::string_view summary;
    GiFactory create = nullptr;
    GiMemoryPlanner planMemory = nullptr;
};
// The registry of GI methods, in chart order (src/renderer/gi_methods.cpp): the gi.method key's
// allowed values, parseGiMethod, --help, the renderer's choice of module, the stats JSON and
// `lpv methods` (which the toolkit's sweeps and tests read) all come from it. Adding a method is
// one entry there plus its module (docs/OVERVIEW.md, "Adding a GI method").
const std::vector<GiMethodInfo>& giMethods();
// The entry of `name`; throws InputError for a name the gi.method key does not allow.
const GiMethodInfo& findGiMethod(const std::string& name);

// Throws InputError for a name the gi.method key does not allow.
GiMethod parseGiMethod(const std::string& name);

// What a debug view or an AOV needs from gi.method.
enum class GiNeed { Nothing, Lpv, Occlusion };

// The render.debug_view values: name, shader id (DEBUG_VIEW_* in gpu_types.h), what it needs.
struct DebugViewInfo {
    std::string_view name;
    uint32_t id;
    GiNeed needs = GiNeed::Nothing;
};
const std::vector<DebugViewInfo>& debugViews();
// The id of a render.debug_view value (the config validation allows no other names).
uint32_t debugViewId(const std::string& name);

// The images --aov can write besides frame.png and frame.exr, and what each needs.
struct AovInfo {
    std::string_view name;
    GiNeed needs = GiNeed::Nothing;
};
const std::vector<AovInfo>& aovs();
// Throws InputError naming the AOV when gi.method lacks what it needs (or when it is unknown).
void checkAovAvailable(const std::string& name, const std::string& giMethod);

// ssdo.resolution as a downsampling factor: full 1, half 2, quarter 4.
uint32_t ssdoResolutionFactor(const std::string& resolution);

// Applies every key of a flat JSON object file to `config` (keys missing from the file keep
// their current values). Throws InputError naming the file on I/O or JSON errors, naming the
// key on unknown keys, wrong types or out-of-range values.
void applyConfigFile(Config& config, const std::string& path);

// Applies a flat JSON object of key -> value (a config file's document, a script's "set" step)
// with the same checks; `where` prefixes the error (a file name). All or nothing.
void applyConfigValues(Config& config, const nlohmann::json& values, const std::string& where);

// Applies one "key=value" override (as given to --set). Values are parsed by the key's type:
// numbers, true/false, strings, and vec3 as "r,g,b". Throws InputError naming the key.
void applyOverride(Config& config, const std::string& keyEqualsValue);

// Checks cross-key constraints not covered by per-key ranges. Throws InputError.
void validateConfig(const Config& config);

// The full resolved configuration as a flat JSON object with every key (for the stats JSON).
nlohmann::json configToJson(const Config& config);

// What a change of a key's value needs before the next frame shows it (the interactive app
// applies each change the cheapest way its scope allows). Ordered from cheapest to widest.
enum class KeyScope {
    None,       // (widestChange only: nothing changed)
    Run,        // steers an `lpv render` run (frame counts, animation), not the frame itself
    Frame,      // read by every frame's CPU setup: the next frame shows it, nothing is rebuilt
    Resources,  // the render targets, the passes bound to them and the GI method are rebuilt
    Scene,      // the scene's defaults (fitted camera, default sun) or its GPU copy are rebuilt
};
enum class ConfigKeyType { Boolean, Integer, Float, String, Colour };

// One key of the table, for front ends that build their controls from it (--help, the
// interactive app): range for numbers and each colour component, allowed strings (empty: any).
struct ConfigKeyInfo {
    std::string name;
    ConfigKeyType type = ConfigKeyType::Float;
    double minValue = 0.0, maxValue = 0.0;
    std::vector<std::string> allowed;
    std::string help;
    std::string range;  // as --help prints it: "[8, 64]", "auto|manual", "true|false" ("" for any string)
    KeyScope scope = KeyScope::Resources;
};
std::vector<ConfigKeyInfo> configKeyInfos();

// The widest scope among the keys whose values differ between the two configs (None if none).
KeyScope widestChange(const Config& before, const Config& after);

// Copies the values of every key of `scope` from `from` into `to` (a GI method's copy of its
// config takes over the Frame keys of a live change).
void copyKeysOfScope(Config& to, const Config& from, KeyScope scope);

// All known keys, in declaration order (for --help and error messages).
std::vector<std::string> configKeys();

// The values a string key allows, in the order the key table lists them (empty for keys that take
// any string); gi.method's are the GI methods, render.debug_view's the debug views. The one list
// `lpv methods` prints and the sweep harness is tested against. Throws InputError for an unknown key.
std::vector<std::string> allowedValues(const std::string& keyName);

}  // namespace lpv
