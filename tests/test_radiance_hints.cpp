// Radiance hints (gi.method = radiance_hints; docs/RADIANCE_HINTS.md): the CPU reference against
// closed forms (a probe above a lit plane sees its radiosity; parallel squares against the exact
// form factor; a lit plane does not light itself; a wall blocks the light crossing it, not the
// light along it; the closed box of the LPV oracles against its exact first bounce), the GPU pass
// against the CPU reference, and whole frames (a sunlit plane alone, two parallel squares). Every
// test prints what it measured. Validation layer on for the GPU tests.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>
#include <vector>

#include "config/config.h"
#include "core/vk_context.h"
#include "lpv/lpv_volume.h"
#include "lpv/radiance_hints_reference.h"
#include "lpv_oracles.h"
#include "lpv_types.h"
#include "passes/radiance_hints_pass.h"
#include "radiance_hints.h"
#include "render_test_util.h"
#include "renderer/renderer.h"
#include "scene/gltf_loader.h"
#include "scene/scene_defaults.h"
#include "test_support.h"

namespace lpv::test {
namespace {

constexpr double kPi = std::numbers::pi;

// The lit surfels as VPLs of flux exitance * area.
std::vector<AreaVpl> vplsOf(const std::vector<LitSurfel>& surfels) {
    std::vector<AreaVpl> vpls;
    for (const LitSurfel& s : surfels)
        if (s.exitance != glm::vec3(0.0f)) vpls.push_back({{s.position, s.normal, s.exitance * s.area}, s.area});
    return vpls;
}

// Every surfel blocking (oriented, clamped), as the renderer fills the geometry volume.
GeometryGrid geometryOf(const GridPlacement& p, const std::vector<LitSurfel>& surfels) {
    GeometryGrid geometry(p, true);
    for (const LitSurfel& s : surfels) injectSurfel(geometry, {s.position, s.normal, s.area});
    clampBlocking(geometry);
    return geometry;
}

// A square of exitance 1 in the plane y = y0, facing +y, centred on (cx, cz), surfels `spacing` wide.
std::vector<LitSurfel> litSquare(float cx, float cz, float y0, float half, float spacing) {
    std::vector<LitSurfel> surfels;
    const int count = int(std::lround(2.0f * half / spacing));
    for (int i = 0; i < count; ++i)
        for (int j = 0; j < count; ++j)
            surfels.push_back({{cx - half + (i + 0.5f) * spacing, y0, cz - half + (j + 0.5f) * spacing},
                               {0, 1, 0},
                               spacing * spacing,
                               glm::vec3(1.0f)});
    return surfels;
}

// Irradiance at a probe (a cell centre, where the trilinear lookup is the probe itself).
double probeIrradiance(const ShGrid& grid, glm::ivec3 cell, glm::vec3 normal) {
    return irradianceAt(grid, grid.placement.cellCentreWorld(cell), normal).g;
}

// Differential area facing a parallel a x b rectangle over one of its corners at height h
// (Howell's catalogue of configuration factors, case B-3).
double cornerFormFactor(double a, double b, double h) {
    const double x = a / h, y = b / h;
    const double sx = std::sqrt(1.0 + x * x), sy = std::sqrt(1.0 + y * y);
    return (x / sx * std::atan(y / sx) + y / sy * std::atan(x / sy)) / (2.0 * kPi);
}

// The 2-band lookup of a uniform disk of angular radius alpha seen head-on, over the exact
// irradiance: 1 / (2 (1 + cos alpha)) + 1 / 2 (docs/RADIANCE_HINTS.md): 1 for a half-space, 3/4
// for a point.
double twoBandHeadOnRatio(double cosAlpha) { return 0.5 / (1.0 + cosAlpha) + 0.5; }

}  // namespace

// A probe h cells above a lit square 80 cells wide (nearly a half-space) receives its radiosity:
// E = B F, F = 4 corner form factors (0.992 to 0.9999 here). The 2-band lookup is exact for a
// half-space and gives 1 / (2 (1 + cos a)) + 1 / 2 of a disk of angular radius a, so it must
// match that for the disk of the same form factor (F = sin^2 a) to 1 %, and the exact value to 5 %.
// Measured: 0.985, 0.980 and 0.958 of exact at 0.5, 1.5 and 4 cells.
TEST(RadianceHints, ProbeAboveALitPlaneSeesItsRadiosity) {
    const GridPlacement p = placement(4);
    for (float h : {0.5f, 1.5f, 4.0f}) {
        // The probe of cell (1, 1, 1) sits at (1.5, 1.5, 1.5): the square is h below it.
        std::vector<LitSurfel> square = litSquare(1.5f, 1.5f, 1.5f - h, 40.0f, h < 1.0f ? 0.125f : 0.25f);
        ShGrid grid = gatherRadianceHints(p, vplsOf(square));
        const double e = probeIrradiance(grid, {1, 1, 1}, {0, -1, 0});
        const double exact = 4.0 * cornerFormFactor(40.0, 40.0, h);
        const double expected = twoBandHeadOnRatio(std::sqrt(1.0 - exact));
        std::printf("probe %.1f cells above a lit 80x80-cell square: E %.5f, exact B F %.5f (ratio %.4f; 2-band disk "
                    "expectation %.4f)\n", h, e, exact, e / exact, expected);
        EXPECT_NEAR(e / exact, expected, 0.01) << "h " << h;
        EXPECT_NEAR(e / exact, 1.0, 0.05) << "h " << h;
        // Facing away from the plane it receives nothing: the clamped lookup is zero or below.
        EXPECT_LE(probeIrradiance(grid, {1, 1, 1}, {0, 1, 0}), 1e-6) << "h " << h;
    }
}

// Two parallel squares, 8 cells wide, d = 2, 4 and 8 cells apart: the probe facing the lit one
// against B times the exact form factor. The 2-band lookup of a disk of angular radius alpha is
// 1 / (2 (1 + cos alpha)) + 1 / 2 of the exact value (0.75 for a point), so the target is the
// issue's 25 %. Measured 0.84, 0.79 and 0.76.
TEST(RadianceHints, ParallelSquaresAgainstTheExactFormFactor) {
    const GridPlacement p = placement(4);
    for (float d : {2.0f, 4.0f, 8.0f}) {
        std::vector<LitSurfel> square = litSquare(1.5f, 1.5f, 1.5f - d, 4.0f, 0.125f);
        ShGrid grid = gatherRadianceHints(p, vplsOf(square));
        const double e = probeIrradiance(grid, {1, 1, 1}, {0, -1, 0});
        const double exact = 4.0 * cornerFormFactor(4.0, 4.0, d);
        // The disk of the same form factor (F = sin^2 alpha) gives the expected 2-band ratio.
        const double expected = twoBandHeadOnRatio(std::sqrt(1.0 - exact));
        std::printf("parallel 8x8-cell squares %.0f cells apart: E %.5f, exact %.5f (ratio %.4f; 2-band disk expectation %.4f)\n",
                    d, e, exact, e / exact, expected);
        EXPECT_GT(e / exact, 0.75) << "d " << d;
        EXPECT_LT(e / exact, 1.25) << "d " << d;
        EXPECT_NEAR(e / exact, expected, 0.03) << "d " << d;
    }
}

// A lit plane alone (exitance 1, VPLs 4 per cell edge over a 12^3 grid) looked up on itself as the
// resolve does (half a cell along the normal, trilinear, clamped at zero): what it returns to
// itself over its direct light. The exact value is 0 (a plane does not see itself); the gathered
// field above an even plane is uniform over the hemisphere the light travels into, whose 2-band
// lookup facing the plane is exactly zero, so only the plane's edges and the discrete VPLs leave a
// residue; with self-exclusion the plane's light sits in its own normal's bin and none returns.
// Every orientation and sub-cell offset of the LPV oracle, with and without occlusion. Measured:
// at most 0.2 % clamped without self-exclusion, but a signed mean down to -6 % (negative light that
// would cancel light from elsewhere); exactly 0 with it.
TEST(RadianceHints, LitPlaneDoesNotLightItself) {
    const int size = 12;
    const GridPlacement p = placement(size);
    double worst = 0.0, mostNegative = 0.0, worstExcluded = 0.0;
    for (PlaneCase plane : kPlanes) {
        plane.centre *= float(size) / 16.0f;  // the LPV oracle's planes are placed in a 16^3 grid
        glm::vec3 n = glm::normalize(plane.normal), t, b;
        tangents(n, t, b);
        std::vector<LitSurfel> surfels;
        for (float u = -2.0f * size; u < 2.0f * size; u += 0.25f)
            for (float v = -2.0f * size; v < 2.0f * size; v += 0.25f) {
                glm::vec3 x = plane.centre + t * (u + 0.125f) + b * (v + 0.125f);
                if (glm::all(glm::greaterThanEqual(x, glm::vec3(0.0f))) && glm::all(glm::lessThan(x, glm::vec3(float(size)))))
                    surfels.push_back({x, n, 0.0625f, glm::vec3(1.0f)});
            }
        const GeometryGrid geometry = geometryOf(p, surfels);
        for (bool occlusion : {false, true}) {
            const GeometryGrid* blockers = occlusion ? &geometry : nullptr;
            ShGrid grid = gatherRadianceHints(p, vplsOf(surfels), blockers);
            std::vector<ShGrid> bins = gatherRadianceHintsBins(p, vplsOf(surfels), blockers);
            double clamped = 0.0, signedSum = 0.0, excluded = 0.0;
            int count = 0;
            for (float u = -2.0f; u < 2.0f; u += 0.25f)
                for (float v = -2.0f; v < 2.0f; v += 0.25f) {
                    glm::vec3 x = plane.centre + t * (u + 0.125f) + b * (v + 0.125f) + 0.5f * n;
                    double e = irradianceAt(grid, x, n).g;
                    clamped += std::max(e, 0.0);
                    signedSum += e;
                    excluded = std::max(excluded, std::abs(double(irradianceExcludingOwnBin(bins, x, n).g)));
                    ++count;
                }
            clamped /= count;
            signedSum /= count;
            worst = std::max(worst, clamped);
            mostNegative = std::min(mostNegative, signedSum);
            worstExcluded = std::max(worstExcluded, excluded);
            EXPECT_LT(clamped, 0.01) << describe(plane) << (occlusion ? ", occlusion" : "");
            EXPECT_LT(excluded, 1e-6) << describe(plane) << (occlusion ? ", occlusion" : "");
        }
    }
    std::printf("lit plane alone, radiance hints: own light returned at most %.5f of its direct light (clamped), signed "
                "mean down to %+.4f; with self-exclusion at most %.2g\n", worst, mostNegative, worstExcluded);
    EXPECT_LT(mostNegative, -0.01);  // the oracle sees the negative lookup that self-exclusion removes
}

// Walls of surfels (4 per cell edge, spanning the grid) and a probe lit by a plane: with
// occlusion the probe gets what passes. A wall across the light's path blocks it; a wall along the
// path, through the cells the light crosses, blocks 3/16 k per cell with oriented blocking (the
// band-2 tensor's value along a surfel, lpv_blocking.h) against k/2 with isotropic blocking; a
// wall beside the path blocks nothing. Measured: across 0.0000, along 0.62 (isotropic 0.50),
// beside 1.0 of the unoccluded light.
TEST(RadianceHints, WallsBlockTheLightCrossingThem) {
    const int size = 12;
    const GridPlacement p = placement(size);
    // The lit plane: x = 2, facing +x, y in [5, 6], z in [4, 8]; the probe at (9.5, 5.5, 5.5).
    std::vector<LitSurfel> lit;
    for (float y = 5.125f; y < 6.0f; y += 0.25f)
        for (float z = 4.125f; z < 8.0f; z += 0.25f) lit.push_back({{2.0f, y, z}, {1, 0, 0}, 0.0625f, glm::vec3(1.0f)});
    auto wall = [&](int axis, float at) {
        std::vector<LitSurfel> w = lit;
        for (float u = 0.125f; u < size; u += 0.25f)
            for (float v = 0.125f; v < size; v += 0.25f) {
                glm::vec3 x(0.0f), normal(0.0f);
                x[axis] = at;
                x[(axis + 1) % 3] = u;
                x[(axis + 2) % 3] = v;
                normal[axis] = 1.0f;
                w.push_back({x, normal, 0.0625f, glm::vec3(0.0f)});
            }
        return w;
    };
    const glm::ivec3 probe(9, 5, 5);
    const double unblocked = probeIrradiance(gatherRadianceHints(p, vplsOf(lit)), probe, {-1, 0, 0});
    auto transmitted = [&](int axis, float at, bool oriented) {
        std::vector<LitSurfel> scene = wall(axis, at);
        GeometryGrid geometry(p, oriented);
        for (const LitSurfel& s : scene) injectSurfel(geometry, {s.position, s.normal, s.area});
        clampBlocking(geometry);
        return probeIrradiance(gatherRadianceHints(p, vplsOf(lit), &geometry), probe, {-1, 0, 0}) / unblocked;
    };
    const double across = transmitted(0, 6.0f, true);             // x = 6, between plane and probe
    const double along = transmitted(1, 5.3f, true);              // y = 5.3, in the cells the light crosses
    const double alongIsotropic = transmitted(1, 5.3f, false);
    const double beside = transmitted(1, 3.0f, true);             // y = 3, below the light's cells
    std::printf("walls between a lit plane and a probe, transmitted: across %.4f, along %.3f (isotropic %.3f), beside %.3f "
                "(unoccluded %.5f)\n", across, along, alongIsotropic, beside, unblocked);
    ASSERT_GT(unblocked, 0.0);
    EXPECT_LT(across, 0.05);
    EXPECT_GT(along, alongIsotropic);
    EXPECT_GT(beside, 0.99);
}

// The closed box of the LPV oracles (lpv_oracles.h: a white disk on the floor, a red one on a
// wall, every wall blocking) gathered with occlusion and self-exclusion, against the exact first
// bounce of the same surfels at points on every wall. The LPV with self-exclusion gives
// 1.05-2.3x there (test_lpv_calibration.cpp). Without self-exclusion the floor's centre and the
// red wall's centre look up their own light negative and come out below zero. Measured with it:
// 0.54-0.96x, lowest on the floor next to the red wall, which the red disk lights at grazing
// angles (the 2-band lookup of a narrow source gives 3/4 of it head-on and less off-axis).
TEST(RadianceHints, ClosedBoxAgainstExactTransport) {
    const GridPlacement p = placement(16);
    const std::vector<LitSurfel> surfels = closedBoxSurfels(0.25f);
    const GeometryGrid geometry = geometryOf(p, surfels);
    const std::vector<ShGrid> bins = gatherRadianceHintsBins(p, vplsOf(surfels), &geometry);
    const ShGrid all = sumBins(bins);
    double low = 1e9, high = 0.0, mostNegative = 0.0;
    for (const BoxReceiver& r : kBoxReceivers) {
        glm::dvec3 exact = exactFirstBounce(r, surfels);
        const glm::vec3 at = r.position + 0.5f * r.normal;
        glm::vec3 e = irradianceExcludingOwnBin(bins, at, r.normal), without = irradianceAt(all, at, r.normal);
        mostNegative = std::min({mostNegative, double(without.r), double(without.g)});
        std::printf("closed box, radiance hints, %-15s exact R %.4f G %.4f | self-exclusion %+.4f %+.4f | without %+.4f %+.4f\n",
                    r.name, exact.r, exact.g, e.r, e.g, without.r, without.g);
        for (int c = 0; c < 2; ++c) {
            if (exact[c] < 0.01) continue;  // no green light reaches the red wall: nothing to compare
            low = std::min(low, e[c] / exact[c]);
            high = std::max(high, e[c] / exact[c]);
            EXPECT_GT(e[c], 0.5 * exact[c]) << r.name << " channel " << c;
            EXPECT_LT(e[c], 1.1 * exact[c]) << r.name << " channel " << c;
        }
    }
    std::printf("closed box, radiance hints with self-exclusion over exact first bounce: %.3f to %.3f; without, "
                "down to %+.4f\n", low, high, mostNegative);
    EXPECT_LT(mostNegative, 0.0);
}

// ---- the GPU pass against the CPU reference

namespace {

class RadianceHintsGpu : public GpuSuite {};

}  // namespace

// Random VPLs (some of zero area, as empty RSM texels are) in a 10^3 grid with a few walls of
// blocking surfels: the pass's accumulated grid against gatherRadianceHints, with and without
// occlusion (the VPLs split over three dispatches, lavapipe's loop limit), and with normal bins
// (slot 0 the sum, slot 1 + b bin b) against gatherRadianceHintsBins, to float rounding.
TEST_F(RadianceHintsGpu, MatchesTheCpuReference) {
    const GridPlacement p = placement(10, 0.3f, glm::vec3(-1.0f, 0.2f, -2.0f));
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> unit(0.0f, 1.0f), signedUnit(-1.0f, 1.0f);
    std::vector<AreaVpl> vpls;
    // More VPLs than one dispatch takes with occlusion (3328 in a 10^3 grid, rhVplsPerDispatch), the
    // last shared-memory tile partial.
    for (int i = 0; i < 7000; ++i) {
        glm::vec3 n = glm::normalize(glm::vec3(signedUnit(rng), signedUnit(rng), signedUnit(rng)) + glm::vec3(0, 0.01f, 0));
        glm::vec3 x = p.worldFromCell(glm::vec3(unit(rng), unit(rng), unit(rng)) * 10.0f);
        vpls.push_back({{x, n, {unit(rng), unit(rng), unit(rng)}}, i % 7 == 0 ? 0.0f : 0.01f * unit(rng)});
    }
    ASSERT_GT(vpls.size(), 2 * gpu::rhVplsPerDispatch(p.size, true));
    GeometryGrid geometry(p, true);
    for (float u = 0.1f; u < 3.0f; u += 0.1f)
        for (float v = 0.1f; v < 3.0f; v += 0.1f) {
            injectSurfel(geometry, {p.worldFromCell(glm::vec3(4.3f, u / 0.3f, v / 0.3f)), {1, 0, 0}, 0.01f});
            injectSurfel(geometry, {p.worldFromCell(glm::vec3(u / 0.3f, 6.6f, v / 0.3f)), {0, 1, 0}, 0.01f});
        }
    clampBlocking(geometry);

    std::vector<gpu::LpvVpl> gpuVpls;
    std::vector<gpu::LpvSurfel> gpuSurfels;
    for (const AreaVpl& v : vpls) {
        gpuVpls.push_back({v.vpl.position, 0.0f, v.vpl.normal, 0.0f, v.vpl.flux, 0.0f});
        gpuSurfels.push_back({v.vpl.position, v.area, v.vpl.normal, LPV_SURFEL_FROM_RSM, glm::vec3(0.0f), 0.0f});
    }
    // The pass reads both as texels (createVec4TexelBuffer).
    const VkBufferUsageFlags usage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_UNIFORM_TEXEL_BUFFER_BIT;
    Buffer vplBuffer = createDeviceBufferWithData(*ctx_, gpuVpls.data(), gpuVpls.size() * sizeof(gpu::LpvVpl), usage);
    Buffer surfelBuffer = createDeviceBufferWithData(*ctx_, gpuSurfels.data(), gpuSurfels.size() * sizeof(gpu::LpvSurfel), usage);
    createTexelView(*ctx_, vplBuffer, VK_FORMAT_R32G32B32A32_SFLOAT, 16);
    createTexelView(*ctx_, surfelBuffer, VK_FORMAT_R32G32B32A32_SFLOAT, 16);
    RadianceHintsPass pass;
    pass.create(*ctx_, 2);
    // The largest difference between two grids, over the largest coefficient of the expected one.
    auto relativeDifference = [](const ShGrid& gpu, const ShGrid& cpu) {
        float largest = 0.0f, worst = 0.0f;
        for (int c = 0; c < 3; ++c)
            for (size_t i = 0; i < cpu.channels[c].size(); ++i)
                for (int k = 0; k < 4; ++k) {
                    largest = std::max(largest, std::abs(cpu.channels[c][i][k]));
                    worst = std::max(worst, std::abs(gpu.channels[c][i][k] - cpu.channels[c][i][k]));
                }
        return largest > 0.0f ? worst / largest : 1.0f;
    };
    for (int bins : {1, LPV_NORMAL_BINS}) {
        LpvVolume volume = createLpvVolume(*ctx_, p.size, bins);
        uploadGeometryGrid(*ctx_, volume, geometry);
        RadianceHintsPass::Bindings bindings = pass.bind(*ctx_, volume, vplBuffer, surfelBuffer);
        for (bool occlusion : {false, true}) {
            record([&](const lpv::PassRecorder& rec) { pass.record(rec, volume, bindings, p, uint32_t(vpls.size()), occlusion); });
            const GeometryGrid* blockers = occlusion ? &geometry : nullptr;
            std::vector<ShGrid> expected = {gatherRadianceHints(p, vpls, blockers)};
            if (bins > 1)
                for (const ShGrid& bin : gatherRadianceHintsBins(p, vpls, blockers)) expected.push_back(bin);
            for (size_t slot = 0; slot < expected.size(); ++slot) {
                float difference = relativeDifference(readbackShGrid(*ctx_, volume.accumulated, p, int(slot)), expected[slot]);
                std::printf("radiance hints GPU against CPU (%d bin%s, %s, slot %zu): largest difference %.3g of the largest "
                            "coefficient\n", bins, bins > 1 ? "s" : "", occlusion ? "occlusion" : "no occlusion", slot, difference);
                EXPECT_LT(difference, 2e-5f) << bins << " bins, " << (occlusion ? "occlusion" : "no occlusion") << ", slot " << slot;
            }
        }
        destroyLpvVolume(*ctx_, volume);
    }
    pass.destroy(*ctx_);
    destroyBuffer(*ctx_, vplBuffer);
    destroyBuffer(*ctx_, surfelBuffer);
}

// ---- whole frames

namespace {

class RadianceHintsFrame : public GpuSuite {
protected:
    static RenderedFrame render(const std::filesystem::path& file, std::vector<std::string> overrides) {
        overrides.insert(overrides.begin(), "gi.method=radiance_hints");
        return renderSmallFrame(*ctx_, file, overrides, [](const Renderer& renderer) {
            EXPECT_TRUE(renderer.lpv() && renderer.lpv()->info().radianceHints);
        });
    }
};

double meanGreen(const HostImage& image) {
    double sum = 0.0;
    for (size_t i = 0; i < image.pixels.size(); i += image.channels) sum += image.pixels[i + 1];
    return sum / double(image.pixels.size() / image.channels);
}

}  // namespace

// The repository's sunlit plane alone (scenes/open_plane.gltf, the fitted camera and sun): the
// indirect light it returns to itself over its direct light, which the path tracer puts at 0.
// Measured: 0.000 (the LPV: under 0.5 %, docs/LPV_CALIBRATION.md).
TEST_F(RadianceHintsFrame, SunlitPlaneAloneDoesNotLightItself) {
    RenderedFrame frame = render(std::filesystem::path(LPV_SCENES_DIR) / "open_plane.gltf", {});
    const double direct = meanGreen(frame.direct), indirect = meanGreen(frame.indirect);
    std::printf("sunlit plane alone, radiance hints: indirect %.5f over direct %.5f = %.5f\n", indirect, direct, indirect / direct);
    ASSERT_GT(direct, 0.0);
    EXPECT_LT(indirect / direct, 0.01);
}

// Two parallel squares, the lower one sunlit at 45 degrees (exitance B = albedo I cos 45), the
// receiver's lower face h above it: its indirect light against B times the exact form factor
// (4 corner rectangles), within the 25 %, at three distances. Measured 0.86, 0.86 and 0.84
// at 1.5, 2.5 and 4 m (the 2-band lookup of a source of this size, see above); with the LPV's
// half-cell lookup offset 1.29 at 1.5 m, where the trilinear lookup reached a probe just above the
// sunlit receiver, which sees all of the receiver's own light (docs/RADIANCE_HINTS.md).
TEST_F(RadianceHintsFrame, ParallelSquaresMatchTheExactFormFactor) {
    const float illuminance = 2.0f, r = 0.25f, albedo = 0.5f;
    for (float height : {4.0f, 2.5f, 1.5f}) {
        TestQuad source{.corners = {glm::vec3(-1, 0, 1), glm::vec3(1, 0, 1), glm::vec3(1, 0, -1), glm::vec3(-1, 0, -1)},
                        .baseColor = glm::vec3(albedo)};
        TestQuad receiver{.corners = {glm::vec3(-r, height, -r), glm::vec3(r, height, -r), glm::vec3(r, height, r),
                                      glm::vec3(-r, height, r)},
                          .baseColor = glm::vec3(albedo)};
        TestLight sun{.type = LightType::Directional, .direction = glm::normalize(glm::vec3(1, -1, 0)), .intensity = illuminance};
        TestCamera below{.eye = {0.0f, 0.3f, 0.0f}, .forward = {0, 1, 0}, .up = {0, 0, -1}, .yfov = 0.6f};
        std::filesystem::path file =
            writeTestScene(scratchDirectory("radiance_hints_squares"), "squares",
                           TestScene{.quads = {source, receiver}, .lights = {sun}, .cameras = {below}});
        RenderedFrame frame = render(file, {"radiance_hints.rsm_resolution=128"});
        ProjectedPoint at = projectWorldPoint(frame, glm::vec3(0.0f, height, 0.0f));
        ASSERT_TRUE(at.onScreen);
        const double gathered = meanRgb(frame.indirect, at.pixel, 1).g * kPi / albedo;
        const double exact = albedo * illuminance * std::cos(kPi / 4.0) * 4.0 * cornerFormFactor(1.0, 1.0, height);
        std::printf("radiance hints, parallel squares %.1f m apart: %.5f, exact %.5f (ratio %.3f)\n", height, gathered, exact,
                    gathered / exact);
        EXPECT_GT(gathered / exact, 0.75) << "height " << height;
        EXPECT_LT(gathered / exact, 1.25) << "height " << height;
    }
}

}  // namespace lpv::test
