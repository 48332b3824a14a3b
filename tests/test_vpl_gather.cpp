// gi.method = vpl_gather (src/renderer/vpl_gather_gi.h, docs/VPL_GATHER.md) and the VPLs both it
// and the LPV start from: the VPLs' total flux against the reflected flux of the lit surface in
// closed form (directional and spot lights, both RSM sizes), and the gathered irradiance between
// two parallel squares against the exact form factor at three distances. Validation layer on.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <memory>
#include <numbers>

#include "config/config.h"
#include "core/vk_context.h"
#include "lpv_types.h"
#include "render_test_util.h"
#include "renderer/renderer.h"
#include "scene/gltf_loader.h"
#include "scene/scene_defaults.h"

namespace lpv::test {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr float kAlbedo = 0.5f;

// A 2 x 2 m square of albedo kAlbedo in the y = 0 plane, facing up, centred on the origin.
TestQuad sourceSquare(float half = 1.0f) {
    return TestQuad{.corners = {glm::vec3(-half, 0, half), glm::vec3(half, 0, half), glm::vec3(half, 0, -half),
                                glm::vec3(-half, 0, -half)},
                    .baseColor = glm::vec3(kAlbedo)};
}

std::vector<gpu::LpvVpl> readVpls(VulkanContext& ctx, const Buffer& buffer, uint32_t count) {
    std::vector<uint8_t> raw = readbackBuffer(ctx, buffer);
    EXPECT_GE(raw.size(), size_t(count) * sizeof(gpu::LpvVpl));
    std::vector<gpu::LpvVpl> vpls(std::min<size_t>(count, raw.size() / sizeof(gpu::LpvVpl)));
    std::memcpy(vpls.data(), raw.data(), vpls.size() * sizeof(gpu::LpvVpl));
    return vpls;
}

struct VplSum {
    glm::dvec3 flux{0.0};
    uint32_t lit = 0;  // VPLs of non-zero flux (RSM texels that saw the lit surface)
};

VplSum sumVpls(const std::vector<gpu::LpvVpl>& vpls) {
    VplSum sum;
    for (const gpu::LpvVpl& v : vpls) {
        sum.flux += glm::dvec3(v.flux);
        if (v.flux.g > 0.0f) ++sum.lit;
    }
    return sum;
}

// What the tests read from one frame: the VPLs and the images.
struct GatherFrame {
    std::vector<gpu::LpvVpl> vpls;
    RenderedFrame images;  // display (for its size), indirect, direct and the camera only
};

class VplGatherFrame : public GpuSuite {
protected:
    static GatherFrame render(const std::filesystem::path& file, const std::vector<std::string>& overrides) {
        GatherFrame frame;
        frame.images = renderSmallFrame(*ctx_, file, overrides, [&](const Renderer& renderer) {
            if (renderer.vplGather()) {
                frame.vpls = readVpls(*ctx_, renderer.vplGather()->vplBuffer(), renderer.vplGather()->vplCount());
            } else {
                EXPECT_NE(renderer.lpv(), nullptr);
                if (renderer.lpv()) frame.vpls = readVpls(*ctx_, renderer.lpv()->vplBuffer(), renderer.lpv()->info().vplCount);
            }
        });
        return frame;
    }
};

TestCamera lookingDown() { return TestCamera{.eye = {0.0f, 3.0f, 0.0f}, .forward = {0, -1, 0}, .up = {0, 0, -1}, .yfov = 1.2f}; }

// World edge of one texel of a directional light's RSM: the orthographic view spans the scene's
// bounding sphere, 2 R over `resolution` texels, R half the bounds' diagonal (renderer/light_setup.cpp).
double directionalTexel(const glm::vec3& boundsExtent, uint32_t resolution) {
    return glm::length(boundsExtent) / double(resolution);
}

}  // namespace

// A sun of illuminance I at 45 degrees on a 2 x 2 m square of albedo rho. Per RSM texel the VPL
// carries rho I t^2 (t the texel edge) exactly; the texels whose centres fall on the square
// together reflect rho I cos 45 * area up to the rasterised outline: at most half a texel along
// the projected perimeter, a bound that shrinks as 1 / resolution. Both the gather's RSM and the
// LPV's are checked.
TEST_F(VplGatherFrame, DirectionalLightVplsCarryTheReflectedFlux) {
    const float illuminance = 2.0f;
    TestLight sun{.type = LightType::Directional, .direction = glm::normalize(glm::vec3(1, -1, 0)), .intensity = illuminance};
    std::filesystem::path file = writeTestScene(scratchDirectory("vpl_flux_sun"), "sun",
                                                TestScene{.quads = {sourceSquare()}, .lights = {sun}, .cameras = {lookingDown()}});
    const double reflected = kAlbedo * illuminance * std::cos(kPi / 4.0) * 4.0;
    const double projectedArea = 2.0 * 2.0 * std::cos(kPi / 4.0), projectedPerimeter = 2.0 * (2.0 + 2.0 * std::cos(kPi / 4.0));
    for (uint32_t resolution : {64u, 256u}) {
        const bool gather = resolution == 64;
        GatherFrame frame = render(file, {gather ? "gi.method=vpl_gather" : "gi.method=lpv",
                                          (gather ? "vpl_gather.rsm_resolution=" : "lpv.rsm_resolution=") + std::to_string(resolution)});
        VplSum sum = sumVpls(frame.vpls);
        const double texel = directionalTexel({2.0f, 0.0f, 2.0f}, resolution);
        const double perTexel = kAlbedo * illuminance * texel * texel * sum.lit;
        const double outline = 0.5 * texel * projectedPerimeter / projectedArea;
        std::printf("directional, RSM %u^2: VPL flux %.5f, lit texels x rho I t^2 %.5f, reflected flux %.5f (%+.2f %%, "
                    "outline bound %.2f %%)\n",
                    resolution, sum.flux.g, perTexel, reflected, 100.0 * (sum.flux.g / reflected - 1.0), 100.0 * outline);
        for (int c = 0; c < 3; ++c) {
            EXPECT_NEAR(sum.flux[c], perTexel, 1e-5 * perTexel) << "RSM " << resolution << ", channel " << c;
            EXPECT_NEAR(sum.flux[c], reflected, outline * reflected) << "RSM " << resolution << ", channel " << c;
        }
    }
}

// A spot of intensity I straight above a floor that catches its whole cone: the floor receives
// the integral of I t(w)^2 over the cone, t the KHR_lights_punctual smooth step from the outer to
// the inner cone, which is 2 pi (1 - cos inner + (cos inner - cos outer) / 3). The RSM sums the
// same integral over its texels' solid angles (midpoint rule; the falloff is smooth, so no
// outline error).
TEST_F(VplGatherFrame, SpotLightVplsCarryTheReflectedFlux) {
    const float intensity = 3.0f, inner = 0.3f, outer = 0.5f;
    TestLight spot{.type = LightType::Spot, .position = {0.0f, 1.0f, 0.0f}, .direction = {0, -1, 0}, .intensity = intensity,
                   .innerConeAngle = inner, .outerConeAngle = outer};
    std::filesystem::path file =
        writeTestScene(scratchDirectory("vpl_flux_spot"), "spot",
                       TestScene{.quads = {sourceSquare(5.0f)}, .lights = {spot}, .cameras = {lookingDown()}});
    const double cosInner = std::cos(double(inner)), cosOuter = std::cos(double(outer));
    const double reflected = kAlbedo * intensity * 2.0 * kPi * (1.0 - cosInner + (cosInner - cosOuter) / 3.0);
    for (const char* method : {"gi.method=vpl_gather", "gi.method=lpv"}) {
        VplSum sum = sumVpls(render(file, {method}).vpls);
        std::printf("spot, %s: VPL flux %.5f, reflected flux %.5f (%+.3f %%)\n", method, sum.flux.g, reflected,
                    100.0 * (sum.flux.g / reflected - 1.0));
        for (int c = 0; c < 3; ++c) EXPECT_NEAR(sum.flux[c], reflected, 1e-3 * reflected) << method << ", channel " << c;
    }
}

namespace {

// Differential area facing a parallel a x b rectangle over one of its corners at height h: the
// classic closed form (e.g. Howell's catalogue of configuration factors, case B-3).
double cornerFormFactor(double a, double b, double h) {
    const double x = a / h, y = b / h;
    const double sx = std::sqrt(1.0 + x * x), sy = std::sqrt(1.0 + y * y);
    return (x / sx * std::atan(y / sx) + y / sy * std::atan(x / sy)) / (2.0 * kPi);
}

// The VPLs' irradiance at a point facing `normal` (point-light form; the pi r^2 + A regulariser of
// the shader differs by A / (pi r^2) < 1e-3 at the distances used here).
double cpuGather(const std::vector<gpu::LpvVpl>& vpls, glm::dvec3 point, glm::dvec3 normal) {
    double sum = 0.0;
    for (const gpu::LpvVpl& v : vpls) {
        glm::dvec3 d = point - glm::dvec3(v.position);
        double r2 = glm::dot(d, d);
        if (v.flux.g <= 0.0f || r2 <= 0.0) continue;
        double emit = std::max(glm::dot(glm::dvec3(v.normal), d), 0.0), receive = std::max(-glm::dot(normal, d), 0.0);
        sum += v.flux.g * emit * receive / (kPi * r2 * r2);
    }
    return sum;
}

}  // namespace

// Two parallel squares: the 2 x 2 m source lit by a sun at 45 degrees (exitance B = albedo *
// I cos 45), a 0.5 m receiver facing it at height h, placed so that its shadow falls beside the
// source. At the receiver's centre the gather must equal the CPU sum over the same VPLs (float
// rounding), and B times the exact form factor (four 1 x 1 m corner rectangles) up to the
// RSM's rasterised outline (see above).
TEST_F(VplGatherFrame, ParallelSquaresMatchTheExactFormFactor) {
    const float illuminance = 2.0f, r = 0.25f;
    const uint32_t resolution = 128;
    for (float height : {1.5f, 2.5f, 4.0f}) {
        TestQuad receiver{.corners = {glm::vec3(-r, height, -r), glm::vec3(r, height, -r), glm::vec3(r, height, r),
                                      glm::vec3(-r, height, r)},
                          .baseColor = glm::vec3(kAlbedo)};
        TestLight sun{.type = LightType::Directional, .direction = glm::normalize(glm::vec3(1, -1, 0)), .intensity = illuminance};
        TestCamera below{.eye = {0.0f, 0.3f, 0.0f}, .forward = {0, 1, 0}, .up = {0, 0, -1}, .yfov = 0.6f};
        std::filesystem::path file =
            writeTestScene(scratchDirectory("vpl_gather_squares"), "squares",
                           TestScene{.quads = {sourceSquare(), receiver}, .lights = {sun}, .cameras = {below}});
        GatherFrame frame = render(file, {"gi.method=vpl_gather", "vpl_gather.rsm_resolution=" + std::to_string(resolution)});
        const glm::vec3 centre(0.0f, height, 0.0f);
        ProjectedPoint at = projectWorldPoint(frame.images, centre);
        ASSERT_TRUE(at.onScreen);
        // The indirect AOV is the Lambertian radiance albedo / pi * E.
        const double gathered = meanRgb(frame.images.indirect, at.pixel, 0).g * kPi / kAlbedo;
        const double cpu = cpuGather(frame.vpls, glm::dvec3(centre), {0.0, -1.0, 0.0});
        const double exact = kAlbedo * illuminance * std::cos(kPi / 4.0) * 4.0 * cornerFormFactor(1.0, 1.0, height);
        const double texel = directionalTexel({2.0f, height, 2.0f}, resolution);
        const double outline = 0.5 * texel * 2.0 * (2.0 + 2.0 * std::cos(kPi / 4.0)) / (4.0 * std::cos(kPi / 4.0));
        std::printf("parallel squares %.1f m apart: gathered %.5f, CPU sum of the VPLs %.5f, exact %.5f (ratio %.4f, "
                    "outline bound %.2f %%)\n",
                    height, gathered, cpu, exact, gathered / exact, 100.0 * outline);
        EXPECT_NEAR(gathered, cpu, 3e-3 * cpu) << "height " << height;
        EXPECT_NEAR(gathered, exact, outline * exact) << "height " << height;
        // No direct light reaches the receiver's lower face.
        EXPECT_LT(meanRgb(frame.images.direct, at.pixel, 1).g, 1e-4f);
    }
}

}  // namespace lpv::test

namespace lpv::test {

// More VPLs than lavapipe lets one invocation loop over (65535 loop iterations in all, after which
// every loop ends silently): before the gather was split over dispatches, 384^2 VPLs in the
// Cornell box gave a quarter of the indirect light. The mean indirect light with 300^2 VPLs
// (90000, two dispatches) against 128^2 (one): the same within the RSM sampling difference.
TEST_F(VplGatherFrame, MoreVplsThanOneDispatchTakes) {
    const std::filesystem::path scene = std::filesystem::path(LPV_SCENES_DIR) / "cornell_box.gltf";
    double mean[2] = {0.0, 0.0};
    const uint32_t resolutions[2] = {128, 300};
    for (int i = 0; i < 2; ++i) {
        GatherFrame frame = render(scene, {"gi.method=vpl_gather", "vpl_gather.rsm_resolution=" + std::to_string(resolutions[i])});
        const HostImage& indirect = frame.images.indirect;
        for (size_t p = 0; p < indirect.pixels.size(); p += indirect.channels) mean[i] += indirect.pixels[p + 1];
        mean[i] /= double(indirect.pixels.size() / indirect.channels);
    }
    std::printf("vpl_gather, Cornell box: mean indirect %.5f with 128^2 VPLs, %.5f with 300^2 (ratio %.4f)\n", mean[0], mean[1],
                mean[1] / mean[0]);
    ASSERT_GT(uint64_t(300) * 300, uint64_t(VPL_GATHER_VPLS_PER_DISPATCH));
    EXPECT_NEAR(mean[1] / mean[0], 1.0, 0.03);
}

}  // namespace lpv::test
