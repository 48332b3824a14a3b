// Layout checks for the structs shared with GLSL (shaders/shared/gpu_types.h): a size that
// drifts from the std430 layout the shaders assume fails the build here.
#include "gpu_types.h"

static_assert(sizeof(gpu::Vertex) == 48);
static_assert(sizeof(gpu::ComposeParams) == 16);
static_assert(sizeof(gpu::MaterialParams) == 48);
static_assert(sizeof(gpu::ViewUniforms) == 3 * 64 + 2 * 16);
static_assert(sizeof(gpu::LightParams) == 64 + 5 * 16);
static_assert(sizeof(gpu::ObjectTransform) == 128);
static_assert(sizeof(gpu::DrawPushConstants) == 16);
static_assert(sizeof(gpu::LightPushConstants) == 16);
static_assert(sizeof(gpu::TonemapParams) == 128);  // push constants: within the 128 bytes every device has
static_assert(sizeof(gpu::LuminanceStats) == 32);
static_assert(sizeof(gpu::BloomParams) == 32);
static_assert(sizeof(gpu::FxaaParams) == 32);
static_assert(sizeof(gpu::ColorGradingParams) == 112);  // push constants
static_assert(alignof(gpu::Vertex) <= 16);
