// Plain C++ reference of screen-space ambient occlusion, directional occlusion (Ritschel, Grosch
// and Seidel 2009), bent normals and bent cones, on CPU buffers laid out like the G-buffer. The
// compute shader shaders/ssdo.comp.glsl implements the same per-pixel estimate; both take their
// samples from shaders/shared/ssdo.h. Formulas: docs/SSDO.md.
//
// Per pixel p (position P, normal n), for the N samples w_k (uniform over the hemisphere about n,
// distance s_k r_max): the sample point S = P + s_k r_max w_k projects to pixel q, whose surface
// point Q and normal n_q are reconstructed from the buffers. S is blocked when it lies behind the
// plane of Q: -SSDO_RANGE r_max < n_q.(S - Q) < -SSDO_PLANE_BIAS r_max. A sample off screen, behind
// the camera or over the background is unblocked.
//   visibility  V = unblocked / N
//   bent normal b = normalize(sum of unblocked w_k)   (n when no sample is unblocked)
//   cone        cos(alpha) = 1 - V
//   direct      E_d / pi = (1 / pi) sum_unblocked L_amb(w_k) (n.w_k) 2 pi / N        (mode ssdo)
//               E_d / pi = V E_amb(n) / pi                                            (mode ao)
//               E_d / pi = E_amb through the cone (b, alpha) / pi                     (bent cone flag)
//   bounce      E_b / pi = sum_blocked L_q A_s cos_q cos_p / (pi d^2), A_s = pi r_max^2 / N,
//               d = max(|Q - P|, SSDO_BOUNCE_MIN_DISTANCE r_max), L_q = light_q * albedo_q
//   gi          = E_d / pi + bounceStrength E_b / pi   (added to the diffuse light buffer, E / pi)
// L_amb(w) = max(0, SH9 radiance(w)) * ambientIntensity; E_amb its 9-coefficient irradiance.
// Mode hbao replaces the sample-point tests with horizons along screen directions (Bavoil and
// Sainz 2008; shaders/shared/ssdo.h states the estimate): V from the horizons, the ambient term
// as in mode ao, bent normal n, no bounce.
#pragma once

#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "gpu_types.h"
#include "sh.h"
#include "ssdo.h"

namespace lpv {

// CPU stand-ins for the images the GPU pass reads, rows top to bottom.
struct SsdoBuffers {
    uint32_t width = 0, height = 0;
    std::vector<float> depth;       // z/w in [0, 1] (Vulkan clip depth, 1 = background)
    std::vector<glm::vec3> normal;  // world, unit length
    std::vector<glm::vec3> light;   // direct diffuse light E / pi (the light pre-pass's buffer)
    std::vector<glm::vec3> albedo;  // linear diffuse albedo
    size_t index(int x, int y) const { return size_t(y) * width + size_t(x); }
};

struct SsdoSettings {
    uint32_t sampleCount = 16;
    float radius = 0.5f;
    float bounceStrength = 1.0f;
    uint32_t mode = SSDO_MODE_SSDO;
    bool bentCone = false;
    // GPU only (SSDO_FLAG_LPV_GATHER): unblocked samples also gather the LPV's radiance. The CPU
    // reference has no LPV; the frame test checks the gather against the LPV's own lookup.
    bool gatherLpv = false;
    // SSDO_MODE_HBAO (hbao.*): screen directions, steps along each, horizon angle bias.
    uint32_t hbaoDirections = 8;
    uint32_t hbaoSteps = 6;
    float hbaoAngleBiasDeg = 10.0f;
    gpu::SH9Color ambient{};  // SH9 radiance
    float ambientIntensity = 1.0f;
};

struct SsdoPixel {
    glm::vec3 direct{0.0f};  // E_d / pi
    glm::vec3 bounce{0.0f};  // E_b / pi (before bounceStrength)
    glm::vec3 bentNormal{0.0f};
    float visibility = 1.0f;
    float cosAperture = 0.0f;
    glm::vec3 gi{0.0f};  // direct + bounceStrength * bounce
};

// The camera of the buffers: a pinhole (camera.h conventions), viewFromWorld from a look-at.
struct PinholeCamera {
    float yfov = 0.8f;
    float aspect = 16.0f / 9.0f;
    float znear = 0.1f;
    float zfar = 50.0f;
    glm::mat4 viewFromWorld{1.0f};
};
gpu::ViewUniforms viewUniformsFor(const PinholeCamera& camera, uint32_t width, uint32_t height);

// World position of pixel (x, y)'s centre at clip depth `depth`.
glm::vec3 reconstructWorldPosition(const gpu::ViewUniforms& view, uint32_t width, uint32_t height, int x, int y,
                                   float depth);

// One pixel with an explicit interleave pattern (0..15); background pixels give SsdoPixel{}.
SsdoPixel ssdoReferencePixel(const SsdoBuffers& buffers, const gpu::ViewUniforms& view, const SsdoSettings& settings,
                             int x, int y, uint32_t pattern);

// Every pixel, pattern (x & 3) + 4 (y & 3) as on the GPU.
std::vector<SsdoPixel> ssdoReference(const SsdoBuffers& buffers, const gpu::ViewUniforms& view,
                                     const SsdoSettings& settings);

}  // namespace lpv
