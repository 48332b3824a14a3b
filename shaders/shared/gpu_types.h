// GPU structs shared by C++ and GLSL. Written in the common subset of both languages:
// every struct uses std430/std140-safe members (vec4/mat4 or vec3 followed by a scalar).
// The C++ side checks the sizes with static_assert in src/core/gpu_types_check.cpp.
#ifndef LPV_GPU_TYPES_H
#define LPV_GPU_TYPES_H

#ifdef __cplusplus
#include <cstdint>
#include <glm/glm.hpp>
namespace gpu {
using vec2 = glm::vec2;
using vec3 = glm::vec3;
using vec4 = glm::vec4;
using ivec3 = glm::ivec3;
using uvec4 = glm::uvec4;
using ivec4 = glm::ivec4;
using mat4 = glm::mat4;
using uint = uint32_t;
using glm::abs;
using glm::clamp;
using glm::dot;
using glm::exp;
using glm::exp2;
using glm::log;
using glm::log2;
using glm::max;
using glm::min;
using glm::pow;
#endif

// Qualifier of functions in the shared headers (color.h, sh.h, lpv_constants.h), which reopen
// namespace gpu in C++ and use the aliases above, so that one source serves C++ and GLSL.
#ifdef __cplusplus
#define LPV_INLINE inline
#else
#define LPV_INLINE
#endif

// One vertex in object space, read by vertex pulling from a storage buffer.
struct Vertex {
    vec3 position;
    float u;
    vec3 normal;
    float v;
    vec4 tangent;  // xyz tangent, w bitangent sign (glTF convention); zero when unknown
};

// Light types (LightParams.type).
#define LIGHT_DIRECTIONAL 0u
#define LIGHT_SPOT 1u
#define LIGHT_POINT 2u

// Alpha modes (MaterialParams.alphaMode).
#define ALPHA_OPAQUE 0u
#define ALPHA_MASK 1u

// Per-material constants, one uniform buffer range per material.
struct MaterialParams {
    vec4 baseColorFactor;  // linear RGBA
    float metallic;
    float roughness;
    float alphaCutoff;
    uint alphaMode;
    uint hasBaseColorTexture;
    uint hasNormalTexture;
    float normalScale;
    uint pad0;
};

// Per-view constants (camera or light view).
struct ViewUniforms {
    mat4 clipFromWorld;
    mat4 viewFromWorld;
    mat4 worldFromClip;   // inverse of clipFromWorld, for position reconstruction
    vec4 cameraPosition;  // xyz world, w unused
    vec4 viewport;        // width, height, 1/width, 1/height
};

// One punctual light in world space, radiometric units (docs/CONVENTIONS.md).
struct LightParams {
    mat4 shadowClipFromWorld;  // spot/directional: shadow map projection; point: unused
    vec4 positionRange;        // xyz position, w range (0 = unbounded)
    vec4 directionType;        // xyz direction the light points to, w type (as float)
    vec4 colorIntensity;       // rgb colour * intensity (W/sr for spot/point, W/m^2 for directional), w unused
    vec4 spotShadow;           // x cos(outer), y 1/(cos(inner)-cos(outer)), z shadow layer (point: cube), w depth bias
    vec4 shadowParams;         // x normal offset (world; perspective: per metre of distance), y PCF radius, z point near, w point far
};

// Placement of one draw: transforms live in a storage buffer, indexed by push constant.
struct ObjectTransform {
    mat4 worldFromObject;
    mat4 normalFromObject;  // inverse-transpose of worldFromObject (upper 3x3 used)
};

// Push constants for geometry passes (shadow, RSM, G-buffer).
struct DrawPushConstants {
    uint transformIndex;
    uint materialIndex;
    uint viewIndex;  // into the views buffer: 0 = camera, then shadow views, then RSM views
    uint passIndex;  // per-pass meaning: the RSM layer in the RSM pass, else 0 (or the value below)
};
// passIndex of point and line draws (G-buffer): drawn one pixel wide, unlit when
// their normal is zero (no NORMAL in the file), marked as no surface in the G-buffer.
#define DRAW_PASS_POINTS_AND_LINES 0xFFFFFFFFu

// The G-buffer albedo's alpha (gbuffer.frag): what the pixel is. Passes that want surfaces (the
// LPV's G-buffer surfels) take alpha >= 0.5; compose draws GBUFFER_UNLIT pixels, whose rgb is the
// base colour, unlit.
#define GBUFFER_SURFACE 1.0f           // a triangle
#define GBUFFER_POINT_OR_LINE 0.0f     // a point or line with normals: lit like a surface
#define GBUFFER_UNLIT 0.4f             // a point or line without normals: its base colour, unlit

// Push constants for the per-light pre-pass.
struct LightPushConstants {
    uint lightIndex;
    uint pad0;
    uint pad1;
    uint pad2;
};

// Exposure/tone mapping constants.
#define TONEMAP_LINEAR 0u
#define TONEMAP_REINHARD 1u
#define TONEMAP_REINHARD_EXTENDED 2u
#define TONEMAP_FILMIC_HEJL 3u
#define TONEMAP_UNCHARTED2 4u
#define TONEMAP_EXPONENTIAL 5u
#define TONEMAP_LOGARITHMIC 6u
#define TONEMAP_DRAGO 7u
#define TONEMAP_REINHARD_DEVLIN 8u
#define TONEMAP_DUIKER 9u  // film curve through a 1-D lookup table (tonemapDuikerChannel)
#define TONEMAP_OPERATOR_COUNT 10u

// Display encodings (tonemap.encoding): the exact sRGB curve, or the pow(1/2.2) approximation.
#define DISPLAY_ENCODING_SRGB 0u
#define DISPLAY_ENCODING_GAMMA22 1u

#define EXPOSURE_MANUAL 0u
#define EXPOSURE_AUTO 1u

// Where auto exposure's key comes from (tonemap.key_mode): tonemap.key, Reinhard's estimate from
// the 1 %-trimmed luminance range, or Krawczyk's formula of the log-average.
#define EXPOSURE_KEY_FIXED 0u
#define EXPOSURE_KEY_REINHARD 1u
#define EXPOSURE_KEY_KRAWCZYK 2u

// The luminance histogram behind the trimmed range: log2 Y from LUMINANCE_HISTOGRAM_MIN_LOG2 in
// bins of 1 / LUMINANCE_HISTOGRAM_BINS_PER_STOP stops (2^-16 to 2^16, an eighth of a stop each).
#define LUMINANCE_HISTOGRAM_BINS 256u
#define LUMINANCE_HISTOGRAM_MIN_LOG2 (-16.0f)
#define LUMINANCE_HISTOGRAM_BINS_PER_STOP 8.0f

struct TonemapParams {
    uint op;
    uint exposureMode;
    float exposureEv;   // manual: scale = 2^ev; auto: added on top of the key
    float key;          // middle grey for auto exposure (0.18)
    float whitePoint;   // Reinhard extended / Uncharted white
    float saturation;   // colour recombination exponent s in [0,1] (1 = keep colour ratios)
    uint width;
    uint height;
    uint debugView;  // DEBUG_VIEW_*
    float nearPlane;  // for the depth debug view
    float farPlane;
    float dragoBias;   // Drago's bias b (tonemap.drago_bias)
    float displayMax;  // Drago's display maximum L_dmax, cd/m^2 (tonemap.display_max)
    uint encoding;     // DISPLAY_ENCODING_*
    float receptorIntensity;        // Reinhard-Devlin f' (tonemap.photoreceptor_intensity)
    float receptorContrast;         // m, 0 = automatic (tonemap.photoreceptor_contrast)
    float receptorLightAdaptation;  // a (tonemap.photoreceptor_light_adaptation)
    float receptorColorAdaptation;  // c (tonemap.photoreceptor_color_adaptation)
    float hableA;  // Uncharted 2 curve (tonemap.hable_*)
    float hableB;
    float hableC;
    float hableD;
    float hableE;
    float hableF;
    float hableExposureBias;
    uint keyMode;          // EXPOSURE_KEY_* (tonemap.key_mode)
    uint adaptation;       // 1: the exposure follows an adapted luminance (tonemap.adaptation)
    float adaptationStep;  // seconds since the previous frame; 0 = start adapted to this frame
    float rodTime;         // rods' adaptation time constant, s (tonemap.adaptation_rod_s)
    float coneTime;        // cones' adaptation time constant, s (tonemap.adaptation_cone_s)
    float bloomIntensity;  // post.bloom_intensity
    uint bloomLevels;      // the bloom chain's levels; 0 = no bloom
};

// Bloom (shaders/bloom_downsample.comp.glsl, bloom_upsample.comp.glsl; src/passes/bloom_pass):
// a chain of half-size levels, the first from the HDR image's bright pass, added back up.
#define BLOOM_MAX_LEVELS 8u

// Film grain (shaders/film_grain.comp.glsl, src/passes/film_grain_pass): per-pixel noise on the
// display image, after the tone map.
struct FilmGrainParams {
    uint width;
    uint height;
    uint seed;       // the frame's pattern (post.grain_seed, or a new one each frame)
    float strength;  // largest change of a display value (post.grain_strength)
};

// Colour grading (shaders/color_grading.comp.glsl, src/passes/color_grading_pass): two 3-D
// lookup tables blended, then levels, on the display image after the tone map.
struct ColorGradingParams {
    uint width;
    uint height;
    uint lutSizeA;    // entries per axis of table A (2..GRADING_LUT_MAX_SIZE)
    uint lutSizeB;    // of table B; 0: no second table
    vec4 domainMinA;  // xyz: the input that maps to the first entry (the .cube DOMAIN_MIN)
    vec4 domainMaxA;  // xyz: to the last (DOMAIN_MAX); w unused
    vec4 domainMinB;
    vec4 domainMaxB;
    float blend;        // weight of table B (post.grading_blend)
    float inBlack;      // levels: input black and white points, midtone gamma, output range
    float inWhite;
    float gamma;
    float outBlack;
    float outWhite;
    float pad0;
    float pad1;
};

// Anti-aliasing (shaders/fxaa.comp.glsl, src/passes/fxaa_pass; shaders/shared/fxaa.h).
struct FxaaParams {
    uint width;
    uint height;
    float edgeThreshold;     // post.fxaa_edge_threshold
    float edgeThresholdMin;  // post.fxaa_edge_threshold_min
    float subpixel;          // post.fxaa_subpixel
    float pad0;
    float pad1;
    float pad2;
};

struct BloomParams {
    uint sourceWidth;
    uint sourceHeight;
    uint targetWidth;
    uint targetHeight;
    float threshold;  // exposure-scaled luminance above which light blooms (post.bloom_threshold)
    uint brightPass;  // 1 for the first level, which reads the HDR image
    uint pad0;
    uint pad1;
};

#define DEBUG_VIEW_FINAL 0u
#define DEBUG_VIEW_ALBEDO 1u
#define DEBUG_VIEW_NORMAL 2u
#define DEBUG_VIEW_DEPTH 3u
#define DEBUG_VIEW_DIFFUSE_LIGHT 4u
#define DEBUG_VIEW_SPECULAR_LIGHT 5u
#define DEBUG_VIEW_INDIRECT_LIGHT 6u  // the GI light buffer (irradiance / pi), tone-mapped
// LPV views, drawn by lpv_debug.comp over the tone-mapped output (lpv_types.h)
#define DEBUG_VIEW_RSM_FLUX 7u
#define DEBUG_VIEW_RSM_NORMAL 8u
#define DEBUG_VIEW_RSM_POSITION 9u
#define DEBUG_VIEW_LPV_SLICE 10u
#define DEBUG_VIEW_GEOMETRY_SLICE 11u
// Drawn by ssdo_debug.comp after the tone map (SSAO or SSDO methods only).
#define DEBUG_VIEW_AO 12u           // visibility V as grey
#define DEBUG_VIEW_BENT_NORMAL 13u  // bent normal xyz * 0.5 + 0.5 (background black)

// Result of the luminance reduction (written by exposure.comp, read by tonemap.frag).
// The exposure reduction (exposure.comp, exposure_reduce.comp): each workgroup of the first
// dispatch sums one block of this many pixels into a partial (log sum, count, min, max), the
// second dispatch reduces the partials. Keeps every invocation's loops far below lavapipe's
// 65535-iteration limit at any render size (16384^2 pixels: 4096 blocks).
#define EXPOSURE_BLOCK_PIXELS 65536u

struct LuminanceStats {
    float logAverage;  // exp(mean(log(delta + Y)))
    float minLum;
    float maxLum;
    float exposureScale;     // the final multiplier applied to radiance before the operator
    float trimmedMinLum;     // the 1 % quantile of the lit pixels' luminance (histogram bin centre)
    float trimmedMaxLum;     // the 99 % quantile
    float key;               // the key the exposure used (tonemap.key_mode)
    float adaptedLuminance;  // the luminance the eye is adapted to (= logAverage without adaptation)
};

// Screen-space directional occlusion (shaders/ssdo.comp.glsl; shaders/shared/ssdo.h, docs/SSDO.md).
// A uniform buffer (std140): the struct members are all 16-byte aligned.
struct SsdoUniforms {
    ViewUniforms view;    // the camera; view.viewport = the full-resolution size (read when factor > 1)
    vec4 ambientSh[9];    // SH9 radiance of the ambient light, rgb per coefficient (sh.h order), w unused
    float radius;         // r_max, world metres
    float bounceStrength; // 1 = physical one-bounce term
    float ambientIntensity;  // multiplies ambientSh
    uint sampleCount;     // 1..SSDO_MAX_SAMPLES
    uint mode;            // SSDO_MODE_*
    uint flags;           // SSDO_FLAG_*
    uint factor;          // 1 at full resolution; 2 or 4 on the downsampled G-buffer (view.viewport
                          // is then the full size, and normal.w the chosen pixel of each block)
    uint hbaoDirections;  // SSDO_MODE_HBAO: directions (2..HBAO_MAX_DIRECTIONS)
    uint hbaoSteps;       // steps along each (2..HBAO_MAX_STEPS)
    float hbaoSinBias;    // sin(angle bias)
    uint pad0;
    uint pad1;
    // ssdoSample(p, k, sampleCount) of shaders/shared/ssdo.h at [p * 64 + k] (64 = SSDO_MAX_SAMPLES),
    // evaluated once on the CPU: the shader reads the table instead of evaluating cos, sin and
    // sqrt for every sample of every pixel (costly on a CPU rasteriser).
    vec4 samples[16 * 64];
};

// Push constants of the depth- and normal-aware filters (ssdo_blur.comp, ssdo_upsample.comp) and of
// ssdo_downsample.comp (factor only).
struct SsdoFilterParams {
    mat4 worldFromClip;    // reconstructs world positions from depth (camera's)
    float planeSigma;      // world metres: weight falls to 0 at this distance from the centre's plane
    uint normalSquarings;  // normal weight max(0, n.n')^(2^normalSquarings)
    uint factor;           // low-resolution factor (1, 2 or 4)
    uint imageCount;       // blur/upsample: how many of the 4 source/destination slots are used
    uint direction;        // blur: 0 horizontal, 1 vertical (the blur is separable)
    float fullWidth;       // full-resolution size, for positions on the downsampled G-buffer
    float fullHeight;
    uint pad0;
};

// Temporal accumulation of SSDO results (ssdo_temporal.comp): reprojection into the previous
// frame and a disocclusion test. A uniform buffer (std140).
struct SsdoTemporalUniforms {
    mat4 worldFromClip;          // this frame's camera
    mat4 previousClipFromWorld;  // last frame's camera
    mat4 previousWorldFromClip;
    vec4 cameraPosition;         // this frame's, xyz world
    float blend;                 // weight of this frame: out = mix(history, current, blend)
    float planeTolerance;        // history kept when |n.(p_prev - p)| < planeTolerance * |p - camera|
    uint imageCount;             // 1..4
    uint historyValid;           // 0 on the first frame or after a reset: history ignored
};

// GI combine (gi_combine.comp): what each gi.method adds to the indirect light buffer
// (docs/SSDO.md, "Composition order"). A uniform buffer (std140).
#define GI_COMBINE_AMBIENT 1u        // + E_ambient(n) / pi from ambientSh (the plain SH ambient)
#define GI_COMBINE_LPV 2u            // + the LPV resolve's irradiance / pi
#define GI_COMBINE_LPV_OCCLUDED 4u   //   ... times the screen-space visibility V (gi.a)
#define GI_COMBINE_SCREEN_SPACE 8u   // + the SSAO/SSDO gi image's rgb (occluded ambient, bounce)
// The buffer's alpha holds the visibility V (1 without SSAO/SSDO): compose scales the
// environment's specular reflection by it (ambient occlusion as specular occlusion).

struct GiCombineParams {
    vec4 ambientSh[9];  // SH9 radiance of the ambient light times ambient.intensity, rgb (sh.h order)
    uint flags;         // GI_COMBINE_*
    uint width;
    uint height;
    uint pad0;
};

// Material compose (compose.frag): the environment's specular reflection, split-sum image-based
// lighting (lpv/specular_environment.h, docs/ENVIRONMENT_REFLECTIONS.md). A uniform buffer (std140).
#define COMPOSE_ENVIRONMENT_SPECULAR 1u  // add specular colour * prefiltered(r) * albedo(n.v) * V
struct ComposeParams {
    uint flags;                    // COMPOSE_*
    float environmentIntensity;    // ambient.intensity
    float environmentMaxLod;       // the prefiltered chain's last mip (roughness 1)
    float albedoTableSize;         // texels per side of the specular albedo table
};

#ifdef __cplusplus
}  // namespace gpu
#endif

#endif
