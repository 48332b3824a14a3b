// The LPV inside the frame (src/renderer/lpv_gi.h): colour bleeding in the Cornell box that goes
// away with the LPV off, the direct/indirect split of the output, bit-identical volumes under
// sub-cell camera moves, an identical VPL set under sub-texel light moves, multiple bounces, and
// seamless cascade blending in the courtyard. Validation layer on throughout.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <memory>

#include "config/config.h"
#include "core/vk_context.h"
#include "lpv/lpv_volume.h"
#include "lpv_blocking.h"
#include "render_test_util.h"
#include "renderer/light_setup.h"
#include "renderer/renderer.h"
#include "scene/camera.h"
#include "scene/gltf_loader.h"
#include "scene/scene_defaults.h"

namespace lpv::test {
namespace {

constexpr uint32_t kWidth = 160, kHeight = 120;

std::string scenePath(const std::string& file) { return std::string(LPV_SCENES_DIR) + "/" + file; }

Config configWith(const std::vector<std::string>& overrides) {
    Config config;
    applyOverride(config, "render.width=" + std::to_string(kWidth));
    applyOverride(config, "render.height=" + std::to_string(kHeight));
    applyOverride(config, "shadow.resolution=512");
    for (const std::string& o : overrides) applyOverride(config, o);
    validateConfig(config);
    return config;
}

Scene loadScene(const std::string& file, const Config& config) {
    Scene scene = loadGltfScene(scenePath(file));
    addDefaultCameraAndLights(scene, config, float(config.width) / float(config.height));
    return scene;
}

// What these tests read from one rendered frame: every cascade's accumulated SH and the VPLs.
struct LpvSnapshot {
    std::vector<std::vector<uint8_t>> accumulated;  // per cascade, raw float32 bytes
    std::vector<uint8_t> vpls;
    HostImage indirect;
    HostImage normal;
    HostImage albedo;
    HostImage depth;
    CameraState camera;
    std::vector<ShGrid> grids;  // per cascade, the accumulated SH as the CPU reference's grid
    // With self-exclusion, per cascade the LPV_NORMAL_BINS bins' accumulations (else empty).
    std::vector<std::vector<ShGrid>> bins;
    LpvPlan plan;
};

class LpvFrame : public GpuSuite {
protected:

    static LpvSnapshot render(const Scene& scene, const Config& config) {
        Renderer renderer(*ctx_, scene, config);
        renderer.renderFrame(true);
        LpvSnapshot snapshot;
        EXPECT_NE(renderer.lpv(), nullptr);
        if (!renderer.lpv()) return snapshot;
        for (const LpvVolume& v : renderer.lpv()->volumes()) snapshot.accumulated.push_back(readbackBuffer(*ctx_, v.accumulated));
        snapshot.vpls = readbackBuffer(*ctx_, renderer.lpv()->vplBuffer());
        snapshot.indirect = renderer.readback("indirect");
        snapshot.normal = renderer.readback("normal");
        snapshot.albedo = renderer.readback("albedo");
        snapshot.depth = renderer.readback("depth");
        snapshot.camera = renderer.camera();
        snapshot.plan = renderer.lpv()->info().plan;
        for (size_t i = 0; i < snapshot.plan.cascades.size(); ++i) {
            const LpvVolume& volume = renderer.lpv()->volumes()[i];
            const GridPlacement& placement = snapshot.plan.cascades[i].placement;
            snapshot.grids.push_back(readbackShGrid(*ctx_, volume.accumulated, placement));
            snapshot.bins.emplace_back();
            for (int b = 0; volume.bins > 1 && b < volume.bins; ++b)
                snapshot.bins.back().push_back(readbackShGrid(*ctx_, volume.accumulated, placement, 1 + b));
        }
        return snapshot;
    }
};

glm::vec3 sumRgb(const HostImage& image) {
    glm::dvec3 sum(0.0);
    for (size_t i = 0; i < image.pixels.size(); i += 3) sum += glm::dvec3(image.pixels[i], image.pixels[i + 1], image.pixels[i + 2]);
    return glm::vec3(sum);
}

}  // namespace

// ---- colour bleeding and the direct / indirect split

TEST(LpvCornellBox, BleedsWallColoursOntoTheFloorAndVanishesWhenOff) {
    const std::vector<std::string> base = {"render.frames=1"};
    RenderedFrame on = renderSceneForTest(scenePath("cornell_box.gltf"), kWidth, kHeight, base);
    std::vector<std::string> offSettings = base;
    offSettings.push_back("gi.method=none");
    RenderedFrame off = renderSceneForTest(scenePath("cornell_box.gltf"), kWidth, kHeight, offSettings);
    EXPECT_EQ(on.validationMessages, 0u);
    EXPECT_EQ(off.validationMessages, 0u);

    // Floor points 5 cm from the red (x = -0.2745) and green (x = 0.278) walls, in front of the boxes.
    const glm::vec3 nearRed{-0.22f, 0.0f, -0.12f}, nearGreen{0.23f, 0.0f, -0.12f};
    ASSERT_TRUE(showsSurface(on, nearRed, {0, 1, 0}));
    ASSERT_TRUE(showsSurface(on, nearGreen, {0, 1, 0}));
    glm::vec3 red = meanRgb(on.indirect, projectWorldPoint(on, nearRed).pixel, 2);
    glm::vec3 green = meanRgb(on.indirect, projectWorldPoint(on, nearGreen).pixel, 2);
    // The floor is white and the light warm (1, 0.85, 0.7): red dominates near the red wall
    // anyway, so compare the two sides' colour ratios rather than absolute channels.
    EXPECT_GT(red.g, 0.0f);
    EXPECT_GT(green.g, 0.0f);
    float redSide = red.r / red.g, greenSide = green.r / green.g;
    EXPECT_GT(redSide, 1.3f * greenSide) << "red/green near the red wall " << redSide << ", near the green wall " << greenSide;
    EXPECT_GT(green.g / green.b, 1.1f * (red.g / red.b));

    // Off: no indirect light at all, and the frame equals the LPV frame's direct part.
    glm::vec3 offIndirect = sumRgb(off.indirect);
    EXPECT_EQ(offIndirect, glm::vec3(0.0f));
    glm::vec3 onDirect = sumRgb(on.direct), offHdr = sumRgb(off.hdr);
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(onDirect[c], offHdr[c], 2e-3f * offHdr[c]) << c;
    // And the LPV adds a real amount of light: a closed box's indirect light is a sizeable part.
    glm::vec3 onIndirect = sumRgb(on.indirect);
    EXPECT_GT(onIndirect.r + onIndirect.g + onIndirect.b, 0.1f * (offHdr.r + offHdr.g + offHdr.b));
}

TEST_F(LpvFrame, MultipleBouncesAddLightButLessThanTheFirstBounce) {
    Config single = configWith({"lpv.multiple_bounces=false"});
    Config multiple = configWith({"lpv.multiple_bounces=true"});
    Scene scene = loadScene("cornell_box.gltf", single);
    glm::vec3 one = sumRgb(render(scene, single).indirect), many = sumRgb(render(scene, multiple).indirect);
    float ratio = (many.r + many.g + many.b) / (one.r + one.g + one.b);
    // In a closed room all bounces carry up to about twice the first; the re-emitted part cannot
    // exceed the first bounce itself (albedo < 1), and must be visible.
    EXPECT_GT(ratio, 1.05f);
    EXPECT_LT(ratio, 2.0f);
    RecordProperty("multiple_bounce_ratio", std::to_string(ratio));
}

// ---- the resolve against the CPU reference's lookup

TEST_F(LpvFrame, ResolveMatchesTheReferenceLookup) {
  // One scene-fixed cascade (auto): per pixel, the indirect radiance must be
  // albedo / pi * E(n) of the CPU reference's trilinear lookup at the point moved half a cell
  // along the normal (clamped at zero), from the very grid the GPU propagated; with
  // self-exclusion, of all bins but the one of the pixel's normal.
  for (bool selfExclusion : {true, false}) {
    SCOPED_TRACE(selfExclusion ? "self-exclusion" : "one volume");
    Config config = configWith({std::string("lpv.self_exclusion=") + (selfExclusion ? "true" : "false")});
    Scene scene = loadScene("cornell_box.gltf", config);
    LpvSnapshot frame = render(scene, config);
    ASSERT_EQ(frame.grids.size(), 1u);
    ASSERT_TRUE(frame.plan.sceneCentred);
    ASSERT_EQ(frame.bins[0].size(), selfExclusion ? size_t(LPV_NORMAL_BINS) : 0u);
    const ShGrid& grid = frame.grids[0];
    const float offset = config.lpvSampleOffset * grid.placement.cellSize;
    const CameraState& cam = frame.camera;
    glm::mat4 viewFromClip = glm::inverse(clipFromViewPerspective(cam.yfov, cam.aspect, cam.znear, cam.zfar));
    int compared = 0;
    double worst = 0.0, largest = 0.0;
    for (uint32_t y = 3; y < kHeight; y += 7) {
        for (uint32_t x = 3; x < kWidth; x += 7) {
            size_t i = size_t(y) * kWidth + x;
            float distance = frame.depth.pixels[i];
            if (distance >= cam.zfar * 0.999f) continue;  // background
            glm::vec2 ndc = (glm::vec2(x, y) + 0.5f) / glm::vec2(kWidth, kHeight) * 2.0f - 1.0f;
            glm::vec4 onRay = viewFromClip * glm::vec4(ndc, 0.5f, 1.0f);
            glm::vec3 inView = glm::vec3(onRay) / onRay.w;
            glm::vec3 world = glm::vec3(cam.worldFromView * glm::vec4(inView * (distance / -inView.z), 1.0f));
            glm::vec3 n = glm::normalize(glm::vec3(frame.normal.pixels[i * 3], frame.normal.pixels[i * 3 + 1],
                                                   frame.normal.pixels[i * 3 + 2]));
            glm::vec3 lookup = world + n * offset;
            glm::vec3 e = glm::max(selfExclusion ? irradianceExcludingOwnBin(frame.bins[0], lookup, n)
                                                 : irradianceAt(grid, lookup, n),
                                   glm::vec3(0.0f));
            for (int c = 0; c < 3; ++c) {
                double expected = frame.albedo.pixels[i * 3 + c] / 3.14159265358979 * e[c];
                double got = frame.indirect.pixels[i * 3 + c];
                worst = std::max(worst, std::abs(got - expected));
                largest = std::max(largest, expected);
            }
            ++compared;
        }
    }
    ASSERT_GT(compared, 100);
    ASSERT_GT(largest, 0.0);
    // RGBA16F light buffers, 8-bit albedo: 1 % of the brightest value (measured 0.14 %).
    EXPECT_LT(worst, 0.01 * largest) << "worst " << worst << " of " << largest;
  }
}

// ---- stability

TEST_F(LpvFrame, SubCellCameraMoveLeavesEveryCascadeBitIdentical) {
    // Manual cascades around the camera, G-buffer occlusion at its default (off): with it on, the
    // G-buffer surfels are the camera's pixels and (rightly) change with any camera move (docs/LPV.md).
    // The cascades are pushed half an extent ahead so that the innermost holds the box.
    Config config = configWith({"lpv.mode=manual", "lpv.cascades=3", "lpv.extent=1.28", "lpv.view_offset=0.5",
                                "lpv.iterations=6"});
    Scene a = loadScene("cornell_box.gltf", config);
    const float cell = 1.28f / float(config.lpvCells);
    glm::vec3 eye(a.cameras[0].worldFromView[3]);
    ASSERT_EQ(glm::vec3(a.cameras[0].worldFromView[2]), glm::vec3(0, 0, 1));  // looks down -Z
    // Each cascade's centre is the eye moved a whole number of its cells along -Z. Stay inside the
    // eye's innermost cell (then also inside its coarser cells, which are unions of fine cells).
    glm::vec3 inCell = eye / cell - glm::floor(eye / cell);
    glm::vec3 move = (1.0f - inCell) * 0.6f * cell;
    Scene b = a, c = a;
    b.cameras[0].worldFromView[3] += glm::vec4(move, 0.0f);
    c.cameras[0].worldFromView[3] += glm::vec4(cell * 1.5f, 0.0f, 0.0f, 0.0f);

    LpvSnapshot sa = render(a, config), sb = render(b, config), sc = render(c, config);
    ASSERT_EQ(sa.accumulated.size(), 3u);
    for (size_t i = 0; i < 3; ++i) EXPECT_TRUE(sa.accumulated[i] == sb.accumulated[i]) << "cascade " << i;
    // Moving by more than a cell shifts the innermost cascade: the test can see a change.
    EXPECT_FALSE(sa.accumulated[0] == sc.accumulated[0]);
    EXPECT_GT(sumRgb(sa.indirect).g, 0.0f);  // the innermost cascade really holds light
}

TEST_F(LpvFrame, SubTexelLightMoveLeavesTheVplSetIdentical) {
    Config config = configWith({});
    Scene a = loadScene("cornell_box.gltf", config);
    ASSERT_EQ(a.lights[0].type, LightType::Spot);
    const float step = spotRsmSnapStep(a.lights[0], a.bounds, config.lpvRsmResolution);
    // The snapped RSM eye sits on the grid; two light positions inside the same grid cell.
    RsmSetup setup = buildRsmSetup(a, config.lpvRsmResolution, 0);
    glm::vec3 snapped(setup.views[0].cameraPosition);
    glm::mat3 worldFromLight = glm::transpose(glm::mat3(setup.views[0].viewFromWorld));
    Scene b = a, c = a, far = a;
    b.lights[0].position = snapped + worldFromLight * (glm::vec3(0.2f, 0.7f, 0.4f) * step);
    c.lights[0].position = snapped + worldFromLight * (glm::vec3(0.9f, 0.1f, 0.6f) * step);
    far.lights[0].position = snapped + worldFromLight * (glm::vec3(3.5f, 0.5f, 0.5f) * step);
    ASSERT_LT(glm::length(b.lights[0].position - c.lights[0].position), step * 1.5f);

    LpvSnapshot sb = render(b, config), sc = render(c, config), sfar = render(far, config);
    EXPECT_TRUE(sb.vpls == sc.vpls);
    EXPECT_TRUE(sb.accumulated == sc.accumulated);
    EXPECT_FALSE(sb.vpls == sfar.vpls);
    // Without the snapping (lpv.rsm_snap=false) the same small move changes the VPLs.
    Config exact = configWith({"lpv.rsm_snap=false"});
    EXPECT_FALSE(render(b, exact).vpls == render(c, exact).vpls);
}

// ---- cascades

TEST_F(LpvFrame, CascadeBordersBlendWithoutSeams) {
    // Three manual cascades pushed ahead of the courtyard camera so that both inner borders cross
    // the visible ground. Along the ground, the indirect light changes smoothly when blended;
    // with the blend band off, the borders show as jumps.
    auto maxJump = [&](float blend, int cells) {
        Config config = configWith({"lpv.mode=manual", "lpv.cascades=3", "lpv.extent=10", "lpv.view_offset=0.3",
                                    "lpv.blend=" + std::to_string(blend), "lpv.cells=" + std::to_string(cells)});
        Scene scene = loadScene("courtyard.gltf", config);
        LpvSnapshot frame = render(scene, config);
        const HostImage& indirect = frame.indirect;
        auto onGround = [&](size_t pixel) { return frame.normal.pixels[pixel * 3 + 1] > 0.999f; };
        // Largest step between horizontal neighbours that both see the (flat) ground, relative to
        // the ground's mean indirect light (relative to the pixels themselves, the dark ground far
        // from any wall, correctly near zero, would show noise as jumps).
        double sum = 0.0;
        int count = 0;
        for (uint32_t y = kHeight / 2; y < kHeight; y += 2)
            for (uint32_t x = 0; x < kWidth; ++x) {
                size_t pixel = size_t(y) * kWidth + x;
                if (!onGround(pixel)) continue;
                sum += indirect.pixels[pixel * 3] + indirect.pixels[pixel * 3 + 1] + indirect.pixels[pixel * 3 + 2];
                ++count;
            }
        const float mean = count > 0 ? float(sum / count) : 0.0f;
        float worst = 0.0f;
        for (uint32_t y = kHeight / 2; y < kHeight; y += 2) {
            for (uint32_t x = 1; x < kWidth; ++x) {
                size_t pixel = size_t(y) * kWidth + x;
                if (!onGround(pixel) || !onGround(pixel - 1)) continue;
                const float* p = &indirect.pixels[pixel * 3];
                const float* q = p - 3;
                float a = p[0] + p[1] + p[2], b = q[0] + q[1] + q[2];
                if (mean > 0.0f) worst = std::max(worst, std::abs(a - b) / mean);
            }
        }
        return worst;
    };
    for (int cells : {16, 32}) {
        float blended = maxJump(0.25f, cells), cut = maxJump(0.0f, cells);
        std::printf("cascade borders, %d cells: largest jump blended %.3f, cut %.3f\n", cells, blended, cut);
        EXPECT_LT(blended, 0.5f * cut) << cells << " cells: blended " << blended << ", cut " << cut;
    }
}

// lpv.resolve_resolution: the resolve on the downsampled G-buffer, upsampled by depth and normal,
// keeps the indirect light of the full-resolution resolve: its mean within 2 %, its per-pixel error
// (RMSE over the full resolve's mean) under 0.1 at half and 0.25 at quarter resolution (measured
// at 320x240 in the Cornell box: 0.4 % and 0.8 % energy, 0.047 and 0.148).
TEST_F(LpvFrame, LowResolutionResolveKeepsTheIndirectLight) {
    auto indirect = [&](const std::string& resolution) {
        return renderSmallFrame(*ctx_, scenePath("cornell_box.gltf"),
                                {"render.width=320", "render.height=240", "lpv.resolve_resolution=" + resolution})
            .indirect;
    };
    const HostImage full = indirect("full");
    double fullSum = 0.0;
    for (float v : full.pixels) fullSum += v;
    ASSERT_GT(fullSum, 0.0);
    const double fullMean = fullSum / double(full.pixels.size());
    for (const auto& [resolution, maxError] : {std::pair<std::string, double>{"half", 0.1}, {"quarter", 0.25}}) {
        const HostImage low = indirect(resolution);
        ASSERT_EQ(low.pixels.size(), full.pixels.size());
        double sum = 0.0, squared = 0.0;
        for (size_t i = 0; i < low.pixels.size(); ++i) {
            sum += low.pixels[i];
            squared += double(low.pixels[i] - full.pixels[i]) * double(low.pixels[i] - full.pixels[i]);
        }
        const double energy = sum / fullSum;
        const double nrmse = std::sqrt(squared / double(low.pixels.size())) / fullMean;
        EXPECT_NEAR(energy, 1.0, 0.02) << resolution;
        EXPECT_LT(nrmse, maxError) << resolution;
        EXPECT_GT(nrmse, 0.0) << resolution << ": the same image as the full resolve (was the key applied?)";
    }
}

// ---- the geometry volume's coverage

// The Cornell box's spot points down from just under the ceiling: its RSM never sees the ceiling,
// so without the scene surfels the geometry volume has no ceiling, and light from the lit floor
// leaves through it instead of bouncing back (docs/LPV_CALIBRATION.md, "Scene surfels"). With
// them (the default) every ceiling cell blocks the light crossing it. Measured: the mean vertical
// blocking over the ceiling's cells, 1.0 with scene surfels and 0.0 without.
TEST_F(LpvFrame, SceneSurfelsPutTheUnlitCeilingIntoTheGeometryVolume) {
    auto ceilingBlocking = [&](bool sceneOcclusion) {
        Config config = configWith({std::string("lpv.scene_occlusion=") + (sceneOcclusion ? "true" : "false")});
        Scene scene = loadScene("cornell_box.gltf", config);
        Renderer renderer(*ctx_, scene, config);
        renderer.renderFrame(true);
        EXPECT_EQ(renderer.lpv()->info().sceneSurfelCount > 0, sceneOcclusion);
        const LpvVolume& volume = renderer.lpv()->volumes().front();
        const GridPlacement& p = renderer.lpv()->info().plan.cascades.front().placement;
        const std::vector<uint8_t> bytes = readbackBuffer(*ctx_, volume.geometry);
        std::vector<gpu::LpvBlocking> cells(size_t(p.size) * p.size * p.size);
        std::memcpy(cells.data(), bytes.data(), cells.size() * sizeof(gpu::LpvBlocking));
        // Geometry cell g is centred at light-cell coordinate g + 1 (lpv_types.h).
        const int y = int(std::floor((0.5488f - p.origin.y) / p.cellSize - 0.5f));
        double sum = 0.0;
        int count = 0;
        for (float x = -0.22f; x <= 0.22f; x += p.cellSize) {
            for (float z = -0.5f; z <= -0.06f; z += p.cellSize) {
                int gx = int(std::floor((x - p.origin.x) / p.cellSize - 0.5f));
                int gz = int(std::floor((z - p.origin.z) / p.cellSize - 0.5f));
                const gpu::LpvBlocking& b = cells[size_t(gx + p.size * (y + p.size * gz))];
                sum += std::clamp(gpu::lpvBlockingAt(b, glm::vec3(0.0f, 1.0f, 0.0f)), 0.0f, 1.0f);
                ++count;
            }
        }
        return sum / count;
    };
    const double with = ceilingBlocking(true), without = ceilingBlocking(false);
    std::printf("Cornell box ceiling, mean vertical blocking: %.3f with scene surfels, %.3f without\n", with, without);
    EXPECT_GT(with, 0.9);
    EXPECT_LT(without, 0.1);
}

}  // namespace lpv::test
