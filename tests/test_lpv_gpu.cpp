// The GPU LPV kernels (shaders/lpv_inject.comp.glsl, shaders/lpv_propagate.comp.glsl) against the
// CPU reference (src/lpv/lpv_reference.h) and against the reference's closed-form oracles.
//
// Tolerance: float32 storage, differences only from the order of float additions (atomics, the
// shader compiler's contraction and reassociation). Compared per value against the largest
// magnitude in the reference grid: |gpu - cpu| <= 1e-5 * max|cpu| (kRelativeTolerance).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <numbers>
#include <random>

#include "core/gpu_timer.h"
#include "core/input_error.h"
#include "core/vk_context.h"
#include "lpv_constants.h"
#include "lpv/lpv_reference.h"
#include "lpv/lpv_volume.h"
#include "lpv_types.h"
#include "passes/lpv_inject_pass.h"
#include "passes/lpv_lookup_grid_pass.h"
#include "passes/lpv_propagate_pass.h"
#include "sh.h"
#include "render_test_util.h"
#include "test_support.h"

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kRelativeTolerance = 1e-5;

// Band-1 gain of one step on a uniform field, derived from the face geometry (see the reference's
// UniformFieldGainsMatchOracle): (1/2)(1/pi) * 6 * (far + 4 side / sqrt(5)) / 3.
double band1GainOracle() {
    double far = 4.0 * std::asin(0.1);
    double side = (2.0 * kPi / 3.0 - far) / 4.0;
    return 0.5 / kPi * 6.0 * (far + 4.0 * side / std::sqrt(5.0)) / 3.0;
}

using lpv::test::placement;

lpv::ShGrid randomShGrid(const lpv::GridPlacement& p, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> band0(0.0f, 2.0f), band1(-1.0f, 1.0f);
    lpv::ShGrid grid(p);
    for (auto& channel : grid.channels)
        for (glm::vec4& cell : channel) cell = glm::vec4(band0(rng), band1(rng), band1(rng), band1(rng));
    return grid;
}

// Random oriented blocking: sums of up to 4 surfels of random normals and areas up to 1.5 cell
// areas (clamped), so the per-face occlusion factors differ; a third of the cells are empty.
lpv::GeometryGrid randomGeometry(const lpv::GridPlacement& p, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> u(0.0f, 1.0f);
    std::normal_distribution<float> gauss;
    lpv::GeometryGrid geometry(p, true);
    for (gpu::LpvBlocking& cell : geometry.blocking) {
        if (u(rng) < 0.33f) continue;
        for (int s = 1 + int(4.0f * u(rng)); s > 0; --s) {
            glm::vec3 n = glm::normalize(glm::vec3(gauss(rng), gauss(rng), gauss(rng)));
            cell = gpu::lpvBlockingAdd(cell, gpu::lpvSurfelBlocking(1.5f * u(rng), n, true));
        }
        cell = gpu::lpvClampBlocking(cell);
    }
    return geometry;
}

// Random albedos (per channel in [0, 1]) for the multiple-bounce reflectance.
void setRandomReflectance(lpv::GeometryGrid& geometry, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> albedo(0.0f, 1.0f);
    std::vector<glm::vec3> albedos(geometry.blocking.size());
    for (glm::vec3& a : albedos) a = glm::vec3(albedo(rng), albedo(rng), albedo(rng));
    lpv::setReflectanceFromAlbedo(geometry, albedos);
}

float maxAbs(const lpv::ShGrid& grid) {
    float m = 0.0f;
    for (const auto& channel : grid.channels)
        for (const glm::vec4& cell : channel)
            for (int i = 0; i < 4; ++i) m = std::max(m, std::abs(cell[i]));
    return m;
}

// Largest |a - b| over all values, divided by the largest |reference| value.
double relativeMaxError(const lpv::ShGrid& gpu, const lpv::ShGrid& reference) {
    double worst = 0.0;
    for (int c = 0; c < 3; ++c)
        for (size_t i = 0; i < reference.channels[c].size(); ++i)
            for (int k = 0; k < 4; ++k)
                worst = std::max(worst, double(std::abs(gpu.channels[c][i][k] - reference.channels[c][i][k])));
    return worst / std::max(double(maxAbs(reference)), 1e-30);
}

lpv::Vpl vplInCell(const lpv::GridPlacement& p, glm::ivec3 cell, glm::vec3 normal, glm::vec3 flux) {
    glm::vec3 n = glm::normalize(normal);
    return {p.cellCentreWorld(cell) - n * (0.5f * p.cellSize), n, flux};
}

std::vector<gpu::LpvVpl> toGpu(const std::vector<lpv::Vpl>& vpls) {
    std::vector<gpu::LpvVpl> result;
    for (const lpv::Vpl& v : vpls) result.push_back({v.position, 0.0f, v.normal, 0.0f, v.flux, 0.0f});
    return result;
}

std::vector<gpu::LpvSurfel> toGpu(const std::vector<lpv::Surfel>& surfels) {
    std::vector<gpu::LpvSurfel> result;
    for (const lpv::Surfel& s : surfels) result.push_back({s.position, s.area, s.normal, LPV_SURFEL_FROM_RSM, glm::vec3(0.0f), 0.0f});
    return result;
}

// The shared GPU suite (validation layer on, LPV_TEST_DEVICE or llvmpipe) with the two LPV passes.
class LpvGpu : public lpv::test::GpuSuite {
protected:
    static void SetUpTestSuite() {
        GpuSuite::SetUpTestSuite();
        inject_.create(*ctx_, 64);
        propagate_.create(*ctx_, 64);
    }
    static void TearDownTestSuite() {
        inject_.destroy(*ctx_);
        propagate_.destroy(*ctx_);
        GpuSuite::TearDownTestSuite();
    }

    struct Volume {
        lpv::LpvVolume volume;
        lpv::LpvPropagatePass::Bindings propagation;
    };
    static Volume makeVolume(int size, int bins = 1) {
        Volume v;
        v.volume = lpv::createLpvVolume(*ctx_, size, bins);
        v.propagation = propagate_.bind(*ctx_, v.volume);
        return v;
    }

    // Seeds the volume with an injected grid (step 0) and geometry, runs `steps` steps on the GPU.
    static void seedAndPropagate(Volume& v, const lpv::ShGrid& injected, const lpv::GeometryGrid& geometry, int steps,
                                 int occlusionFromStep, int kernel = lpv::kDefaultPropagation) {
        lpv::uploadShGrid(*ctx_, v.volume.propagation[0], injected);
        lpv::uploadShGrid(*ctx_, v.volume.accumulated, injected);
        lpv::uploadGeometryGrid(*ctx_, v.volume, geometry);
        record([&](const lpv::PassRecorder& rec) {
            propagate_.record(rec, v.volume, v.propagation, steps, occlusionFromStep, false, kernel);
        });
    }
    static lpv::ShGrid latest(const Volume& v, const lpv::GridPlacement& p, int steps) {
        return lpv::readbackShGrid(*ctx_, v.volume.propagation[lpv::lpvLatestPropagationIndex(steps)], p);
    }

    // The total flux of the VPLs in their brightest channel: the fixed-point range of the injection.
    static double fluxBound(const std::vector<lpv::Vpl>& vpls) {
        glm::dvec3 total(0.0);
        for (const lpv::Vpl& vpl : vpls) total += glm::dvec3(vpl.flux);
        return std::max({total.x, total.y, total.z});
    }

    // GPU injection of VPLs and surfels into a fresh volume.
    static Volume injectOnGpu(const lpv::GridPlacement& p, const std::vector<lpv::Vpl>& vpls,
                              const std::vector<lpv::Surfel>& surfels, int bins = 1,
                              bool oriented = lpv::kDefaultOrientedBlocking) {
        Volume v = makeVolume(p.size, bins);
        // One spare element each: a buffer cannot be empty.
        std::vector<gpu::LpvVpl> gpuVpls = toGpu(vpls);
        gpuVpls.push_back({});
        std::vector<gpu::LpvSurfel> gpuSurfels = toGpu(surfels);
        gpuSurfels.push_back({});
        const VkBufferUsageFlags usage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT;
        lpv::Buffer vplBuffer = lpv::createDeviceBufferWithData(*ctx_, gpuVpls.data(), gpuVpls.size() * sizeof(gpu::LpvVpl), usage);
        lpv::Buffer surfelBuffer =
            lpv::createDeviceBufferWithData(*ctx_, gpuSurfels.data(), gpuSurfels.size() * sizeof(gpu::LpvSurfel), usage);
        lpv::LpvInjectPass::Bindings bindings = inject_.bind(*ctx_, v.volume, &vplBuffer, &surfelBuffer);
        record([&](const lpv::PassRecorder& rec) {
            inject_.recordVpls(rec, v.volume, bindings, p, uint32_t(vpls.size()), fluxBound(vpls));
            inject_.recordSurfels(rec, v.volume, bindings, p, uint32_t(surfels.size()), oriented);
        });
        lpv::destroyBuffer(*ctx_, vplBuffer);
        lpv::destroyBuffer(*ctx_, surfelBuffer);
        return v;
    }

    static lpv::LpvInjectPass inject_;
    static lpv::LpvPropagatePass propagate_;
};

lpv::LpvInjectPass LpvGpu::inject_;
lpv::LpvPropagatePass LpvGpu::propagate_;

}  // namespace

// ---- storage

TEST_F(LpvGpu, VolumeByteCountsAndRoundTrip) {
    Volume v = makeVolume(8);
    // Three SH grids of 8^3 cells x 3 channels x vec4: 3 * 512 * 48 bytes, and the half-precision
    // lookup grid, two uvec4 per cell: 512 * 32; geometry (two vec4) and reflectance 512 * (32 + 16);
    // 64-bit sums: light 512 * 12 values, surfels 3 sources (RSM, G-buffer, scene) * 512 * 10.
    EXPECT_EQ(v.volume.shBytes(), 3u * 512u * 48u + 512u * 32u);
    EXPECT_EQ(v.volume.geometryBytes(), 512u * (32u + 16u));
    EXPECT_EQ(v.volume.injectionBufferBytes(), 512u * 12u * 8u + 3u * 512u * 10u * 8u);
    lpv::GridPlacement p = placement(8);
    // Created cleared.
    EXPECT_EQ(maxAbs(lpv::readbackShGrid(*ctx_, v.volume.accumulated, p)), 0.0f);
    lpv::ShGrid grid = randomShGrid(p, 3);
    lpv::uploadShGrid(*ctx_, v.volume.propagation[1], grid);
    lpv::ShGrid back = lpv::readbackShGrid(*ctx_, v.volume.propagation[1], p);
    EXPECT_EQ(relativeMaxError(back, grid), 0.0);
    lpv::destroyLpvVolume(*ctx_, v.volume);
    EXPECT_THROW(lpv::createLpvVolume(*ctx_, 1), lpv::InputError);
}

// ---- propagation against the CPU reference

TEST_F(LpvGpu, OneStepMatchesReference) {
    for (int size : {8, 16}) {
        lpv::GridPlacement p = placement(size);
        lpv::ShGrid injected = randomShGrid(p, 11 + size);
        lpv::GeometryGrid geometry = randomGeometry(p, 13 + size);
        for (int occlusionFromStep : {1, 2}) {  // with and without occlusion on the step
            Volume v = makeVolume(size);
            seedAndPropagate(v, injected, geometry, 1, occlusionFromStep);
            lpv::ShGrid expectedAccumulated = lpv::propagate(injected, &geometry, 1, occlusionFromStep);
            lpv::ShGrid expectedStep = lpv::propagateStep(injected, occlusionFromStep == 1 ? &geometry : nullptr).output;
            EXPECT_LE(relativeMaxError(latest(v, p, 1), expectedStep), kRelativeTolerance)
                << size << "^3, occlusion from step " << occlusionFromStep;
            EXPECT_LE(relativeMaxError(lpv::readbackShGrid(*ctx_, v.volume.accumulated, p), expectedAccumulated),
                      kRelativeTolerance);
            lpv::destroyLpvVolume(*ctx_, v.volume);
        }
    }
}

TEST_F(LpvGpu, EightStepsMatchReference) {
  for (int kernel : {gpu::LPV_PROPAGATION_CLASSIC, gpu::LPV_PROPAGATION_DIRECTIONAL}) {
    SCOPED_TRACE("kernel " + std::to_string(kernel));
    for (int size : {8, 16}) {
        lpv::GridPlacement p = placement(size, 0.5f, {-2.0f, 0.0f, 1.0f});
        lpv::ShGrid injected = randomShGrid(p, 17 + size);
        lpv::GeometryGrid geometry = randomGeometry(p, 19 + size);
        const int steps = 8;
        Volume v = makeVolume(size);
        seedAndPropagate(v, injected, geometry, steps, 2, kernel);
        lpv::ShGrid expected = lpv::propagate(injected, &geometry, steps, 2, false, kernel);
        EXPECT_LE(relativeMaxError(lpv::readbackShGrid(*ctx_, v.volume.accumulated, p), expected), kRelativeTolerance)
            << size << "^3";
        // The last step's output on its own: replay the reference step by step.
        lpv::ShGrid current = injected;
        for (int step = 1; step <= steps; ++step)
            current = lpv::propagateStep(current, step >= 2 ? &geometry : nullptr, false, kernel).output;
        EXPECT_LE(relativeMaxError(latest(v, p, steps), current), kRelativeTolerance) << size << "^3";
        lpv::destroyLpvVolume(*ctx_, v.volume);
    }
  }
}

TEST_F(LpvGpu, MultipleBouncesMatchReference) {
    lpv::GridPlacement p = placement(8);
    lpv::ShGrid injected = randomShGrid(p, 41);
    lpv::GeometryGrid geometry = randomGeometry(p, 43);
    setRandomReflectance(geometry, 47);
    const int steps = 4;
    Volume v = makeVolume(8);
    lpv::uploadShGrid(*ctx_, v.volume.propagation[0], injected);
    lpv::uploadShGrid(*ctx_, v.volume.accumulated, injected);
    lpv::uploadGeometryGrid(*ctx_, v.volume, geometry);
    record([&](const lpv::PassRecorder& rec) { propagate_.record(rec, v.volume, v.propagation, steps, 2, true); });
    lpv::ShGrid expected = lpv::propagate(injected, &geometry, steps, 2, true);
    lpv::ShGrid withoutBounces = lpv::propagate(injected, &geometry, steps, 2, false);
    EXPECT_LE(relativeMaxError(lpv::readbackShGrid(*ctx_, v.volume.accumulated, p), expected), kRelativeTolerance);
    EXPECT_GT(relativeMaxError(withoutBounces, expected), 1e-3);  // the bounce term is really there
    lpv::destroyLpvVolume(*ctx_, v.volume);
}

// Self-exclusion: six bins through the same geometry, with bounces moving light between bins.
TEST_F(LpvGpu, BinnedPropagationWithBouncesMatchesReference) {
    lpv::GridPlacement p = placement(8);
    std::vector<lpv::ShGrid> injected;
    for (unsigned b = 0; b < LPV_NORMAL_BINS; ++b) injected.push_back(randomShGrid(p, 61 + b));
    lpv::GeometryGrid geometry = randomGeometry(p, 67);
    setRandomReflectance(geometry, 71);
    const int steps = 5;
    for (bool bounces : {false, true}) {
        SCOPED_TRACE(bounces ? "bounces" : "no bounces");
        Volume v = makeVolume(8, LPV_NORMAL_BINS);
        lpv::uploadShGrids(*ctx_, v.volume.propagation[0], injected);
        std::vector<lpv::ShGrid> slots = {lpv::sumBins(injected)};
        slots.insert(slots.end(), injected.begin(), injected.end());
        lpv::uploadShGrids(*ctx_, v.volume.accumulated, slots);
        lpv::uploadGeometryGrid(*ctx_, v.volume, geometry);
        record([&](const lpv::PassRecorder& rec) {
            propagate_.record(rec, v.volume, v.propagation, steps, 2, bounces, gpu::LPV_PROPAGATION_DIRECTIONAL);
        });
        std::vector<lpv::ShGrid> expected =
            lpv::propagateBins(injected, &geometry, steps, 2, bounces, gpu::LPV_PROPAGATION_DIRECTIONAL);
        EXPECT_LE(relativeMaxError(lpv::readbackShGrid(*ctx_, v.volume.accumulated, p, 0), lpv::sumBins(expected)),
                  kRelativeTolerance);
        for (int b = 0; b < LPV_NORMAL_BINS; ++b)
            EXPECT_LE(relativeMaxError(lpv::readbackShGrid(*ctx_, v.volume.accumulated, p, 1 + b), expected[size_t(b)]),
                      kRelativeTolerance) << "bin " << b;
        // Without bounces the bins do not mix: together they are the one-grid propagation.
        if (!bounces) {
            lpv::ShGrid oneGrid = lpv::propagate(lpv::sumBins(injected), &geometry, steps, 2, false,
                                                 gpu::LPV_PROPAGATION_DIRECTIONAL);
            EXPECT_LE(relativeMaxError(lpv::sumBins(expected), oneGrid), 1e-5);
        }
        lpv::destroyLpvVolume(*ctx_, v.volume);
    }
}

// Lookup grids: with self-exclusion bins, slot b holds the sum minus bin b (the subtraction each
// lookup used to make at every corner), without bins the accumulated grid; both rounded to half
// precision once, so within half a unit in the last place of the half (2^-11 relative) of the
// float values.
TEST_F(LpvGpu, LookupGridsAreTheSumMinusEachBinInHalfPrecision) {
    lpv::GridPlacement p = placement(8);
    std::vector<lpv::ShGrid> slots;
    for (int s = 0; s < 1 + LPV_NORMAL_BINS; ++s) slots.push_back(randomShGrid(p, 83 + unsigned(s)));
    lpv::LpvLookupGridPass pass;
    pass.create(*ctx_, 2);
    // The largest difference relative to the value (or, near zero, to the smallest normal half).
    auto worstRelative = [](const lpv::ShGrid& got, const lpv::ShGrid& sum, const lpv::ShGrid* bin) {
        float worst = 0.0f;
        for (int c = 0; c < 3; ++c)
            for (size_t i = 0; i < got.channels[c].size(); ++i)
                for (int k = 0; k < 4; ++k) {
                    const float expected = bin ? sum.channels[c][i][k] - bin->channels[c][i][k] : sum.channels[c][i][k];
                    const float scale = std::max(std::abs(expected), 6.1e-5f);
                    worst = std::max(worst, std::abs(got.channels[c][i][k] - expected) / scale);
                }
        return worst;
    };
    const float halfUlp = 1.0f / 2048.0f;
    Volume v = makeVolume(8, LPV_NORMAL_BINS);
    lpv::uploadShGrids(*ctx_, v.volume.accumulated, slots);
    lpv::LpvLookupGridPass::Bindings bindings = pass.bind(*ctx_, v.volume);
    record([&](const lpv::PassRecorder& rec) { pass.record(rec, v.volume, bindings); });
    for (int b = 0; b < LPV_NORMAL_BINS; ++b)
        EXPECT_LE(worstRelative(lpv::readbackLookupGrid(*ctx_, v.volume, p, b), slots[0], &slots[size_t(1 + b)]),
                  halfUlp)
            << "bin " << b;
    lpv::destroyLpvVolume(*ctx_, v.volume);

    Volume single = makeVolume(8);
    lpv::uploadShGrid(*ctx_, single.volume.accumulated, slots[0]);
    lpv::LpvLookupGridPass::Bindings singleBindings = pass.bind(*ctx_, single.volume);
    record([&](const lpv::PassRecorder& rec) { pass.record(rec, single.volume, singleBindings); });
    EXPECT_LE(worstRelative(lpv::readbackLookupGrid(*ctx_, single.volume, p, 0), slots[0], nullptr), halfUlp);
    pass.destroy(*ctx_);
    lpv::destroyLpvVolume(*ctx_, single.volume);
}

// ---- the reference's oracles, on the GPU

TEST_F(LpvGpu, UniformFieldGainsMatchOracle) {
  // Classic: band-1 gain 0.36864318 per step (Kaplanyan's kernel); directional: 1, a uniform field
  // is a fixed point (docs/LPV_CALIBRATION.md).
  for (int kernel : {gpu::LPV_PROPAGATION_CLASSIC, gpu::LPV_PROPAGATION_DIRECTIONAL}) {
    SCOPED_TRACE("kernel " + std::to_string(kernel));
    const double band1Gain = kernel == gpu::LPV_PROPAGATION_CLASSIC ? band1GainOracle() : 1.0;
    if (kernel == gpu::LPV_PROPAGATION_CLASSIC) {
        EXPECT_NEAR(band1Gain, 0.36864318, 1e-8);
    }
    const int size = 20;
    lpv::GridPlacement p = placement(size);
    const glm::vec4 field(1.0f, 0.5f, -0.25f, 0.75f);
    lpv::ShGrid grid(p);
    for (int c = 0; c < 3; ++c)
        for (glm::vec4& cell : grid.channels[c]) cell = field * float(c + 1);
    for (int steps = 1; steps <= 8; ++steps) {
        Volume v = makeVolume(size);
        seedAndPropagate(v, grid, lpv::GeometryGrid(p), steps, 2, kernel);
        lpv::ShGrid out = latest(v, p, steps);
        double expected1 = std::pow(band1Gain, steps);
        // Cells at least `steps` away from the border have not seen it yet.
        for (int z = steps; z < size - steps; z += 3)
            for (int y = steps; y < size - steps; y += 3)
                for (int x = steps; x < size - steps; ++x)
                    for (int c = 0; c < 3; ++c) {
                        glm::vec4 o = out.at(c, {x, y, z});
                        glm::vec4 in = grid.at(c, {x, y, z});
                        ASSERT_NEAR(o.x / in.x, 1.0, 1e-5) << "step " << steps;
                        for (int i = 1; i < 4; ++i)
                            ASSERT_NEAR(o[i] / in[i], expected1, 1e-5 * expected1 + 1e-7) << "step " << steps;
                    }
        lpv::destroyLpvVolume(*ctx_, v.volume);
    }
  }
}

TEST_F(LpvGpu, EnergyIsConservedUntilLightReachesTheBorder) {
    // A VPL in cell (8,8,8) of 16^3: light moves one cell per step, so after 7 steps none has
    // reached the ring outside the grid, and the flux sqrt(4 pi) c00 summed over cells is the VPL's.
    lpv::GridPlacement p = placement(16, 0.25f, {1.0f, -2.0f, 0.5f});
    const glm::vec3 flux(1.0f, 2.0f, 0.5f);
    std::vector<lpv::Vpl> vpls = {vplInCell(p, {8, 8, 8}, {0.3f, -0.6f, 0.7f}, flux)};
    for (int steps = 0; steps <= 7; ++steps) {
        Volume v = injectOnGpu(p, vpls, {});
        record([&](const lpv::PassRecorder& rec) { propagate_.record(rec, v.volume, v.propagation, steps); });
        glm::dvec3 remaining = lpv::totalFlux(latest(v, p, steps));
        for (int c = 0; c < 3; ++c) EXPECT_NEAR(remaining[c], flux[c], 1e-5 * flux[c]) << "step " << steps;
        lpv::destroyLpvVolume(*ctx_, v.volume);
    }
}

TEST_F(LpvGpu, EnergyBalancesWithOcclusion) {
    // Remaining flux on the GPU = injected - left - absorbed, the last two from the reference's
    // bookkeeping (its own balance is tested in LpvReference.EnergyBalancesWithOcclusion).
    lpv::GridPlacement p = placement(8);
    std::mt19937 rng(23);
    std::uniform_real_distribution<float> position(0.0f, 8.0f), area(0.0f, 1.5f), axis(-1.0f, 1.0f);
    std::vector<lpv::Surfel> surfels;
    for (int i = 0; i < 300; ++i) {
        glm::vec3 n = glm::normalize(glm::vec3(axis(rng), axis(rng), axis(rng)) + 1e-3f);
        surfels.push_back({{position(rng), position(rng), position(rng)}, n, area(rng)});
    }
    const glm::vec3 flux(3.0f, 1.0f, 2.0f);
    std::vector<lpv::Vpl> vpls = {vplInCell(p, {4, 3, 4}, {0, 1, 0}, flux)};
    lpv::GeometryGrid geometry(p);
    for (const lpv::Surfel& s : surfels) lpv::injectSurfel(geometry, s);
    lpv::clampBlocking(geometry);
    lpv::ShGrid current(p);
    ASSERT_TRUE(lpv::injectVpl(current, vpls[0]));
    glm::dvec3 lost(0.0);
    for (int steps = 1; steps <= 10; ++steps) {
        lpv::StepResult result = lpv::propagateStep(current, &geometry);  // occlusion on every step
        lost += result.fluxLeft + result.fluxAbsorbed;
        current = std::move(result.output);
        Volume v = injectOnGpu(p, vpls, surfels);
        record([&](const lpv::PassRecorder& rec) { propagate_.record(rec, v.volume, v.propagation, steps, 1); });
        glm::dvec3 remaining = lpv::totalFlux(latest(v, p, steps));
        for (int c = 0; c < 3; ++c)
            EXPECT_NEAR(remaining[c], flux[c] - lost[c], 1e-5 * flux[c]) << "step " << steps;
        lpv::destroyLpvVolume(*ctx_, v.volume);
    }
    EXPECT_GT(lost.x, 0.05 * flux.x);
}

// ---- injection against the CPU reference

TEST_F(LpvGpu, VplInjectionMatchesReference) {
    lpv::GridPlacement p = placement(16, 0.3f, {-2.0f, 0.5f, 1.0f});
    std::mt19937 rng(5);
    // Positions a little beyond the grid too: those VPLs (or their offset positions) drop out.
    std::uniform_real_distribution<float> u(-0.05f, 1.05f), f(0.0f, 3.0f);
    std::normal_distribution<float> gauss;
    std::vector<lpv::Vpl> vpls;
    for (int i = 0; i < 3000; ++i) {
        glm::vec3 n = glm::normalize(glm::vec3(gauss(rng), gauss(rng), gauss(rng)));
        vpls.push_back({p.worldFromCell(glm::vec3(u(rng), u(rng), u(rng)) * 16.0f), n, {f(rng), f(rng), f(rng)}});
    }
    // And the same VPL many times: 200 atomic adds to one cell.
    for (int i = 0; i < 200; ++i) vpls.push_back(vplInCell(p, {3, 4, 5}, {0.2f, 0.9f, -0.1f}, {1.0f, 0.5f, 0.25f}));
    lpv::ShGrid expected(p);
    int dropped = 0;
    for (const lpv::Vpl& vpl : vpls) dropped += lpv::injectVpl(expected, vpl) ? 0 : 1;
    EXPECT_GT(dropped, 0);

    Volume v = injectOnGpu(p, vpls, {});
    lpv::ShGrid injected = lpv::readbackShGrid(*ctx_, v.volume.propagation[0], p);
    lpv::ShGrid accumulated = lpv::readbackShGrid(*ctx_, v.volume.accumulated, p);
    EXPECT_LE(relativeMaxError(injected, expected), kRelativeTolerance);
    EXPECT_EQ(relativeMaxError(accumulated, injected), 0.0);  // step 0 of the accumulation
    // Same cells hit: every VPL has positive flux, so a hit cell has c00 > 0.
    for (int c = 0; c < 3; ++c)
        for (size_t i = 0; i < expected.channels[c].size(); ++i)
            ASSERT_EQ(injected.channels[c][i].x > 0.0f, expected.channels[c][i].x > 0.0f) << "cell " << i;
    glm::dvec3 gpuFlux = lpv::totalFlux(injected), cpuFlux = lpv::totalFlux(expected);
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(gpuFlux[c], cpuFlux[c], 1e-5 * cpuFlux[c]);

    // Injecting again replaces, not adds: the injection buffer is cleared each time.
    lpv::Buffer buffer = lpv::createDeviceBufferWithData(*ctx_, toGpu(vpls).data(), vpls.size() * sizeof(gpu::LpvVpl),
                                                         VK_BUFFER_USAGE_STORAGE_BUFFER_BIT);
    lpv::LpvInjectPass::Bindings bindings = inject_.bind(*ctx_, v.volume, &buffer, nullptr);
    record([&](const lpv::PassRecorder& rec) { inject_.recordVpls(rec, v.volume, bindings, p, 100, fluxBound(vpls)); });
    lpv::ShGrid first100(p);
    for (int i = 0; i < 100; ++i) lpv::injectVpl(first100, vpls[i]);
    EXPECT_LE(relativeMaxError(lpv::readbackShGrid(*ctx_, v.volume.propagation[0], p), first100), kRelativeTolerance);
    lpv::destroyBuffer(*ctx_, buffer);
    lpv::destroyLpvVolume(*ctx_, v.volume);
}

// Self-exclusion: each VPL lands in its normal's bin (propagation[0] holds the bins one after the
// other); the accumulation holds their sum in slot 0 and each bin in slot 1 + b.
TEST_F(LpvGpu, BinnedVplInjectionMatchesReference) {
    lpv::GridPlacement p = placement(8, 0.5f, {0.5f, -1.0f, 2.0f});
    std::mt19937 rng(9);
    std::uniform_real_distribution<float> u(0.0f, 1.0f), f(0.0f, 2.0f);
    std::normal_distribution<float> gauss;
    std::vector<lpv::Vpl> vpls;
    for (int i = 0; i < 2000; ++i) {
        glm::vec3 n = glm::normalize(glm::vec3(gauss(rng), gauss(rng), gauss(rng)));
        vpls.push_back({p.worldFromCell(glm::vec3(u(rng), u(rng), u(rng)) * 8.0f), n, {f(rng), f(rng), f(rng)}});
    }
    // Normals exactly between two axes go to the lower axis, on both sides.
    vpls.push_back(vplInCell(p, {2, 3, 4}, {1.0f, 1.0f, 0.0f}, {1.0f, 1.0f, 1.0f}));
    vpls.push_back(vplInCell(p, {4, 3, 2}, {0.0f, -1.0f, 1.0f}, {1.0f, 1.0f, 1.0f}));
    std::vector<lpv::ShGrid> expected = lpv::makeNormalBins(p);
    for (const lpv::Vpl& vpl : vpls) lpv::injectVplBinned(expected, vpl);
    EXPECT_EQ(gpu::lpvNormalBin({1.0f, 1.0f, 0.0f}), 0);
    EXPECT_EQ(gpu::lpvNormalBin({0.0f, -1.0f, 1.0f}), 3);

    Volume v = injectOnGpu(p, vpls, {}, LPV_NORMAL_BINS);
    for (int b = 0; b < LPV_NORMAL_BINS; ++b) {
        EXPECT_GT(lpv::totalFlux(expected[size_t(b)]).x, 0.0) << "bin " << b;
        EXPECT_LE(relativeMaxError(lpv::readbackShGrid(*ctx_, v.volume.propagation[0], p, b), expected[size_t(b)]),
                  kRelativeTolerance) << "bin " << b;
        EXPECT_LE(relativeMaxError(lpv::readbackShGrid(*ctx_, v.volume.accumulated, p, 1 + b), expected[size_t(b)]),
                  kRelativeTolerance) << "accumulation slot " << 1 + b;
    }
    EXPECT_LE(relativeMaxError(lpv::readbackShGrid(*ctx_, v.volume.accumulated, p, 0), lpv::sumBins(expected)),
              kRelativeTolerance);
    lpv::destroyLpvVolume(*ctx_, v.volume);
}

TEST_F(LpvGpu, SurfelInjectionMatchesReference) {
    lpv::GridPlacement p = placement(16, 0.5f, {1.0f, 2.0f, -3.0f});
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> u(-0.05f, 1.05f), area(0.0f, 1.0f);
    std::normal_distribution<float> gauss;
    std::vector<lpv::Surfel> surfels;
    for (int i = 0; i < 12000; ++i) {
        glm::vec3 n = glm::normalize(glm::vec3(gauss(rng), gauss(rng), gauss(rng)));
        // Areas up to one cell area, several per cell: many cells saturate and are clamped.
        surfels.push_back({p.worldFromCell(glm::vec3(u(rng), u(rng), u(rng)) * 16.0f), n, area(rng) * 0.25f});
    }
    for (bool oriented : {false, true}) {
        SCOPED_TRACE(oriented ? "oriented" : "isotropic");
        lpv::GeometryGrid expected(p, oriented);
        for (const lpv::Surfel& s : surfels) lpv::injectSurfel(expected, s);
        int saturated = 0;
        for (const gpu::LpvBlocking& cell : expected.blocking) saturated += gpu::lpvBlockingMean(cell) > 1.0f ? 1 : 0;
        lpv::clampBlocking(expected);
        EXPECT_GT(saturated, 10);

        Volume v = injectOnGpu(p, {vplInCell(p, {1, 1, 1}, {0, 0, 1}, glm::vec3(1.0f))}, surfels, 1, oriented);
        lpv::GeometryGrid geometry = lpv::readbackGeometryGrid(*ctx_, v.volume, p);
        float worst = 0.0f;
        for (size_t i = 0; i < expected.blocking.size(); ++i) {
            for (int k = 0; k < 4; ++k) {
                worst = std::max(worst, std::abs(geometry.blocking[i].diagonal[k] - expected.blocking[i].diagonal[k]));
                worst = std::max(worst, std::abs(geometry.blocking[i].offDiagonal[k] - expected.blocking[i].offDiagonal[k]));
            }
            ASSERT_EQ(gpu::lpvBlockingMean(geometry.blocking[i]) > 0.0f, gpu::lpvBlockingMean(expected.blocking[i]) > 0.0f)
                << "cell " << i;
        }
        EXPECT_LE(worst, 3.0f * kRelativeTolerance);  // tensor entries are at most 3 after the clamp
        lpv::destroyLpvVolume(*ctx_, v.volume);
    }
}

// ---- validation and timing

TEST_F(LpvGpu, ValidationLayerReportedNothing) {
    ASSERT_TRUE(ctx_->validationEnabled());
    EXPECT_EQ(ctx_->validationMessageCount(), 0u);
}
