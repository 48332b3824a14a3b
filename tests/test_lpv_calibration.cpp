// Calibration oracles of the LPV transport on the CPU reference (docs/LPV_CALIBRATION.md): the
// directional kernel's uniform-field gains, a lit plane or patch alone lighting itself, a closed
// box and two parallel squares against their exact VPL-to-point transport, with and without
// self-exclusion. Every test prints what it measured.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>
#include <vector>

#include "lpv/lpv_reference.h"
#include "lpv_constants.h"
#include "lpv_oracles.h"
#include "sh.h"
#include "test_support.h"

namespace {

using namespace lpv::test;
constexpr double kPi = std::numbers::pi;
constexpr int kClassic = gpu::LPV_PROPAGATION_CLASSIC;
constexpr int kDirectional = gpu::LPV_PROPAGATION_DIRECTIONAL;

// How the LPV is run in an oracle: kernel, multiple bounces, self-exclusion (six normal bins).
struct LpvVariant {
    int kernel = kDirectional;
    bool bounces = false;
    bool selfExclusion = false;
    bool orientedBlocking = lpv::kDefaultOrientedBlocking;
};

std::string describe(const LpvVariant& v) {
    return std::string(v.kernel == kDirectional ? "directional" : "classic") + (v.bounces ? " + bounces" : "") +
           (v.selfExclusion ? " + self-exclusion" : "") + (v.orientedBlocking ? "" : " + isotropic blocking");
}

// Lit surfels of exitance `exitance` per unit area (VPLs of flux exitance * area), every surfel
// blocking; propagates with the variant and returns a lookup: irradiance at a point for a normal,
// signed (not clamped at zero, so that light cancelled by a negative lobe shows).
struct LpvRun {
    std::vector<lpv::ShGrid> bins;  // self-exclusion: per normal bin; else one grid
    bool selfExclusion = false;
    glm::vec3 irradiance(glm::vec3 world, glm::vec3 normal) const {
        return selfExclusion ? lpv::irradianceExcludingOwnBin(bins, world, normal) : lpv::irradianceAt(bins[0], world, normal);
    }
};

LpvRun runLpv(const lpv::GridPlacement& p, const std::vector<LitSurfel>& surfels, int steps, const LpvVariant& variant,
              bool occlusion = true, float albedo = 1.0f) {
    std::vector<lpv::ShGrid> injected = variant.selfExclusion ? lpv::makeNormalBins(p) : std::vector<lpv::ShGrid>{lpv::ShGrid(p)};
    lpv::GeometryGrid geometry(p, variant.orientedBlocking);
    for (const LitSurfel& s : surfels) {
        lpv::injectSurfel(geometry, {s.position, s.normal, s.area});
        if (s.exitance == glm::vec3(0.0f)) continue;
        lpv::Vpl vpl{s.position, s.normal, s.exitance * s.area};
        if (variant.selfExclusion) lpv::injectVplBinned(injected, vpl);
        else lpv::injectVpl(injected[0], vpl);
    }
    lpv::clampBlocking(geometry);
    lpv::setReflectanceFromAlbedo(geometry, std::vector<glm::vec3>(size_t(p.cellCount()), glm::vec3(albedo)));
    const lpv::GeometryGrid* blockers = occlusion ? &geometry : nullptr;
    LpvRun run;
    run.selfExclusion = variant.selfExclusion;
    if (variant.selfExclusion) run.bins = lpv::propagateBins(injected, blockers, steps, 2, variant.bounces, variant.kernel);
    else run.bins = {lpv::propagate(injected[0], blockers, steps, 2, variant.bounces, variant.kernel)};
    return run;
}

// A lit diffuse plane (albedo 1, direct irradiance 1, so its exitance is 1) alone in an N^3 grid:
// surfels 4 per cell edge over the whole grid, lit where `lit` says. Returns the mean signed
// indirect irradiance the LPV gives back to the plane's points within `halfWidth` cells of
// `centre`, looked up half a cell along the normal like the resolve: the fraction of its own
// direct light the plane receives from itself (0 in the path tracer: a plane does not see itself).
// Signed, because a negative value cancels light arriving from elsewhere (the resolve clamps only
// the sum).
double planeSelfIllumination(const PlaneCase& plane, int steps, const LpvVariant& variant, float litHalfWidth = 1e9f,
                             float halfWidth = 2.0f, int size = 16) {
    lpv::GridPlacement p = placement(size);
    glm::vec3 n = glm::normalize(plane.normal), t, b;
    tangents(n, t, b);
    const float spacing = 0.25f;
    const int half = int(2.0f * size / spacing);
    std::vector<LitSurfel> surfels;
    for (int i = -half; i < half; ++i) {
        for (int j = -half; j < half; ++j) {
            float u = (i + 0.5f) * spacing, v = (j + 0.5f) * spacing;
            glm::vec3 x = plane.centre + t * u + b * v;
            if (glm::any(glm::lessThan(x, glm::vec3(0.0f))) || glm::any(glm::greaterThanEqual(x, glm::vec3(float(size)))))
                continue;
            bool lit = std::abs(u) < litHalfWidth && std::abs(v) < litHalfWidth;
            surfels.push_back({x, n, spacing * spacing, glm::vec3(lit ? 1.0f : 0.0f)});
        }
    }
    LpvRun run = runLpv(p, surfels, steps, variant);
    double sum = 0.0;
    int count = 0;
    for (float u = -halfWidth; u < halfWidth; u += 0.25f) {
        for (float v = -halfWidth; v < halfWidth; v += 0.25f) {
            sum += run.irradiance(plane.centre + t * (u + 0.125f) + b * (v + 0.125f) + 0.5f * n, n).x;
            ++count;
        }
    }
    return sum / count;
}

}  // namespace

TEST(LpvCalibration, DirectionalKernelKeepsUniformFields) {
    // Derivation (docs/LPV_CALIBRATION.md): re-emitting face flux as Y(w_f), band 1 gains
    // Y1^2 * sum over the 30 faces of omega_f (e . w_f)^2 = (3 / 4 pi) * (4 pi / 3) = 1, the sum
    // being 2 far faces * 0.40067 + 8 side faces * 0.42343 * (0.8 + 0.2) = 4 pi / 3 exactly.
    double sum = 2.0 * gpu::LPV_FAR_FACE_SOLID_ANGLE + 8.0 * gpu::LPV_SIDE_FACE_SOLID_ANGLE;
    EXPECT_NEAR(sum, 4.0 * kPi / 3.0, 1e-6);
    for (glm::vec4 field : {glm::vec4(1.0f, 0.3f, -0.2f, 0.1f), glm::vec4(0.2f, -0.9f, 0.5f, 0.7f)}) {
        lpv::ShGrid grid(placement(6));
        for (int c = 0; c < 3; ++c)
            for (glm::vec4& cell : grid.channels[c]) cell = field * float(c + 1);
        lpv::ShGrid out = lpv::propagateStep(grid, nullptr, false, kDirectional).output;
        for (int z = 1; z < 5; ++z)
            for (int y = 1; y < 5; ++y)
                for (int x = 1; x < 5; ++x)
                    for (int c = 0; c < 3; ++c)
                        for (int i = 0; i < 4; ++i)
                            EXPECT_NEAR(out.at(c, {x, y, z})[i] / grid.at(c, {x, y, z})[i], 1.0, 1e-5);
    }
}

// A lit plane alone must not light itself: the path tracer gives 0. Measured, signed
// (docs/LPV_CALIBRATION.md): classic +7 to +56 %, growing with the steps (the kernel turns the
// plane's outgoing light isotropic and half of it comes back down); directional -13 to +1 %: the
// 2-band lookup of the plane's own outgoing light is negative (it cancels light from elsewhere);
// with self-exclusion exactly 0, the plane's light lying in its own normal's bin.
TEST(LpvCalibration, LitPlaneDoesNotLightItself) {
    double directionalLow = 1.0, directionalHigh = -1.0, leastClassic = 1.0, worstExcluded = 0.0;
    for (const PlaneCase& plane : kPlanes) {
        for (int steps : {4, 16}) {
            double directional = planeSelfIllumination(plane, steps, {.kernel = kDirectional});
            double classic = planeSelfIllumination(plane, steps, {.kernel = kClassic});
            double excluded = planeSelfIllumination(plane, steps, {.kernel = kDirectional, .selfExclusion = true});
            directionalLow = std::min(directionalLow, directional);
            directionalHigh = std::max(directionalHigh, directional);
            if (steps == 16) leastClassic = std::min(leastClassic, classic);
            worstExcluded = std::max(worstExcluded, std::abs(excluded));
            EXPECT_LT(std::abs(excluded), 0.01) << describe(plane) << ", " << steps << " steps: " << excluded;
            EXPECT_LT(std::abs(directional), 0.15) << describe(plane) << ", " << steps << " steps: " << directional;
        }
    }
    std::printf("lit plane, own light returned: directional %+.4f to %+.4f; classic at 16 steps at least %+.4f; "
                "directional with self-exclusion at most %.4f\n",
                directionalLow, directionalHigh, leastClassic, worstExcluded);
    // The oracle sees both kernels' errors: it is not a test that cannot fail.
    EXPECT_GT(leastClassic, 0.10);
    EXPECT_LT(directionalLow, -0.05);
}

// A lit square of 1 to 8 cells on an unlit plane (a spot's footprint on a wall): at its centre the
// directional kernel's lookup of the square's own light is strongly negative, -10 % (1 cell) to
// -47 % (4 cells) of its exitance, which is what turns a lit red wall cyan; the classic kernel
// gives +2 to +51 %. Self-exclusion removes it.
TEST(LpvCalibration, LitPatchDoesNotLightItself) {
    const PlaneCase planes[] = {{{8.0f, 6.25f, 8.0f}, {0, 1, 0}}, {{8.0f, 6.5f, 8.0f}, {0, 1, 0}}};
    double worstDirectional = 0.0, worstClassic = 0.0;
    for (const PlaneCase& plane : planes) {
        for (float side : {1.0f, 2.0f, 4.0f, 8.0f}) {
            double directional = planeSelfIllumination(plane, 16, {.kernel = kDirectional}, 0.5f * side, 0.25f);
            double classic = planeSelfIllumination(plane, 16, {.kernel = kClassic}, 0.5f * side, 0.25f);
            double excluded = planeSelfIllumination(plane, 16, {.kernel = kDirectional, .selfExclusion = true}, 0.5f * side, 0.25f);
            std::printf("lit %.0f x %.0f-cell square, %s: own light at its centre, directional %+.3f, classic %+.3f, "
                        "self-exclusion %+.3f\n", side, side, describe(plane).c_str(), directional, classic, excluded);
            worstDirectional = std::min(worstDirectional, directional);
            worstClassic = std::max(worstClassic, classic);
            EXPECT_EQ(excluded, 0.0) << side;
        }
    }
    EXPECT_LT(worstDirectional, -0.3);
    EXPECT_GT(worstClassic, 0.3);
}

// With multiple bounces the plane's own light that the geometry volume blocks beside it (light
// grazing along the plane, in the cells whose face samples hold part of it) is re-emitted and
// partly comes back, facing the other way, so into other bins: self-exclusion does not remove it.
// Measured with oriented blocking: directional at most 9.3 %, with self-exclusion 5.4 % (isotropic
// blocking, which blocks grazing light as much as crossing light: 11 %). The 1 % target is not
// met: docs/LPV_CALIBRATION.md.
TEST(LpvCalibration, LitPlaneWithBouncesMeasured) {
    double worst = 0.0, worstExcluded = 0.0;
    for (const PlaneCase& plane : kPlanes) {
        for (int steps : {4, 16}) {
            double value = planeSelfIllumination(plane, steps, {.kernel = kDirectional, .bounces = true});
            double excluded = planeSelfIllumination(plane, steps, {.kernel = kDirectional, .bounces = true, .selfExclusion = true});
            worst = std::max(worst, std::abs(value));
            worstExcluded = std::max(worstExcluded, std::abs(excluded));
            EXPECT_LT(std::abs(value), 0.15) << describe(plane) << ", " << steps << " steps: " << value;
            EXPECT_LT(std::abs(excluded), 0.12) << describe(plane) << ", " << steps << " steps: " << excluded;
        }
    }
    std::printf("lit plane with bounces (%s), own light returned: directional at most %.4f, with self-exclusion %.4f\n",
                describe(LpvVariant{.kernel = kDirectional, .bounces = true}).c_str(), worst, worstExcluded);
}

// The box of lpv_oracles.h lit as described, all walls blocking: the LPV's irradiance at points on every wall
// against the exact transport of the same VPLs (the box is convex: no visibility needed).
// Measured (32 steps, twice the box: with fewer the far walls have not received all the light
// yet, 0.28x of exact at the ceiling after 16): directional gives -0.41 at the floor's centre where
// the exact value is +0.04, and -0.40 of red on the red wall; with self-exclusion every point is
// positive and within 1.05-2.3x of exact (isotropic blocking 1.1-1.9x; 2-band lobes are wide: too
// much light reaches the walls, most near the floor's edge, where light along the floor arrives at
// grazing angles that oriented blocking no longer dims).
TEST(LpvCalibration, ClosedBoxAgainstExactTransport) {
    const int size = 16;
    lpv::GridPlacement p = placement(size);
    const std::vector<LitSurfel> surfels = closedBoxSurfels(0.25f);
    const int steps = 32;
    const LpvRun excluded = runLpv(p, surfels, steps, {.kernel = kDirectional, .selfExclusion = true});
    const LpvRun isotropic = runLpv(p, surfels, steps, {.kernel = kDirectional, .selfExclusion = true, .orientedBlocking = false});
    const LpvRun directional = runLpv(p, surfels, steps, {.kernel = kDirectional});
    double mostNegative = 0.0;
    for (const BoxReceiver& r : kBoxReceivers) {
        glm::dvec3 e = exactFirstBounce(r, surfels);
        glm::vec3 lookup = r.position + 0.5f * r.normal;
        glm::vec3 withExclusion = excluded.irradiance(lookup, r.normal), without = directional.irradiance(lookup, r.normal);
        glm::vec3 isotropicBlocking = isotropic.irradiance(lookup, r.normal);
        std::printf("closed box, %-15s exact R %.4f G %.4f | directional %+.4f %+.4f | + self-exclusion %+.4f %+.4f | "
                    "isotropic blocking %+.4f %+.4f\n", r.name, e.r, e.g, without.r, without.g, withExclusion.r,
                    withExclusion.g, isotropicBlocking.r, isotropicBlocking.g);
        mostNegative = std::min({mostNegative, double(without.r), double(without.g)});
        for (int c = 0; c < 2; ++c) {
            if (e[c] < 0.01) continue;  // no green light reaches the floor: nothing to compare
            EXPECT_GT(withExclusion[c], 1.0 * e[c]) << r.name << " channel " << c;
            EXPECT_LT(withExclusion[c], 2.5 * e[c]) << r.name << " channel " << c;
        }
    }
    EXPECT_LT(mostNegative, -0.2);  // without self-exclusion the oracle sees the cancellation
}

// Multiple bounces in the closed box, walls of albedo 0.7: the LPV with bounces against the exact
// radiosity solution of the same box (all bounces). The first bounce comes from the fine surfels
// as above; the later bounces from a radiosity solve on patches one cell wide (smooth light).
// This is where the isotropic geometry volume loses light: a wall blocks only half the light
// crossing it and the rest leaves the box, so the bounces cannot build up. Oriented blocking keeps
// it inside and reflects it.
TEST(LpvCalibration, ClosedBoxWithBouncesAgainstRadiosity) {
    const int size = 16;
    const float albedo = 0.7f;
    lpv::GridPlacement p = placement(size);
    const std::vector<LitSurfel> fine = closedBoxSurfels(0.25f);
    const std::vector<LitSurfel> patches = closedBoxSurfels(1.0f);
    // Each patch's emission: the mean exitance of the fine surfels inside it.
    std::vector<glm::dvec3> emission(patches.size(), glm::dvec3(0.0));
    for (size_t i = 0; i < patches.size(); ++i) {
        for (const LitSurfel& s : fine) {
            glm::vec3 d = glm::abs(s.position - patches[i].position);
            if (s.normal == patches[i].normal && std::max({d.x, d.y, d.z}) < 0.5f) emission[i] += glm::dvec3(s.exitance) / 16.0;
        }
    }
    std::vector<glm::dvec3> radiosity = emission;
    for (int iteration = 0; iteration < 60; ++iteration) {
        std::vector<glm::dvec3> next(patches.size());
        for (size_t i = 0; i < patches.size(); ++i)
            next[i] = emission[i] + double(albedo) * irradianceFromSurfels(patches[i].position, patches[i].normal, patches, radiosity);
        radiosity = std::move(next);
    }
    std::vector<glm::dvec3> reflectedOnly(patches.size());
    for (size_t i = 0; i < patches.size(); ++i) reflectedOnly[i] = radiosity[i] - emission[i];

    const int steps = 48;  // three times the box: the bounces need longer paths
    struct Variant {
        const char* name;
        LpvVariant variant;
    };
    const Variant variants[] = {
        {"oriented, bounces", {.kernel = kDirectional, .bounces = true, .selfExclusion = true, .orientedBlocking = true}},
        {"isotropic, bounces", {.kernel = kDirectional, .bounces = true, .selfExclusion = true, .orientedBlocking = false}},
        {"oriented, no bounces", {.kernel = kDirectional, .bounces = false, .selfExclusion = true, .orientedBlocking = true}},
    };
    double meanRatio[3] = {0.0, 0.0, 0.0};
    double worstOriented = 1.0;
    for (int v = 0; v < 3; ++v) {
        const LpvRun run = runLpv(p, fine, steps, variants[v].variant, true, albedo);
        int count = 0;
        for (const BoxReceiver& r : kBoxReceivers) {
            glm::dvec3 exact = exactFirstBounce(r, fine) + irradianceFromSurfels(r.position, r.normal, patches, reflectedOnly);
            glm::vec3 lpv = run.irradiance(r.position + 0.5f * r.normal, r.normal);
            for (int c = 0; c < 2; ++c) {
                double ratio = lpv[c] / exact[c];
                meanRatio[v] += ratio;
                ++count;
                if (v == 0) worstOriented = std::max(worstOriented, std::max(ratio, 1.0 / ratio));
            }
            if (v == 0)
                std::printf("closed box, albedo %.1f, %-15s exact (all bounces) R %.4f G %.4f | LPV oriented + bounces %.4f %.4f\n",
                            albedo, r.name, exact.r, exact.g, lpv.r, lpv.g);
        }
        meanRatio[v] /= count;
        std::printf("closed box, albedo %.1f: LPV / exact (all bounces), mean over receivers and channels, %s: %.3f\n",
                    albedo, variants[v].name, meanRatio[v]);
    }
    EXPECT_GT(meanRatio[0], 0.8);
    EXPECT_LT(meanRatio[0], 1.25);
    EXPECT_LT(worstOriented, 2.5);
    // The oracle sees the isotropic volume's loss.
    EXPECT_LT(meanRatio[1], 0.9 * meanRatio[0]);
}

namespace {

// Two parallel squares of side L cells, the lower one lit (exitance 1, VPLs 4 per cell edge), the
// upper one a receiver d cells above it, no occlusion. Returns the LPV's mean irradiance over the
// receiver (looked up half a cell below it, facing down) over the exact VPL-to-point transport
// sum Phi / pi cos cos / r^2 of the same VPLs at the same points.
double parallelSquaresRatio(float side, float distance, int steps, int kernel) {
    const int size = 24;
    lpv::GridPlacement p = placement(size);
    lpv::ShGrid injected(p);
    const float spacing = 0.25f, y0 = 0.5f * size - 0.5f * distance;
    const int count = int(side / spacing);
    std::vector<lpv::Vpl> vpls;
    for (int i = 0; i < count; ++i)
        for (int j = 0; j < count; ++j) {
            glm::vec3 x(0.5f * size - 0.5f * side + (i + 0.5f) * spacing, y0, 0.5f * size - 0.5f * side + (j + 0.5f) * spacing);
            vpls.push_back({x, {0, 1, 0}, glm::vec3(spacing * spacing)});
            lpv::injectVpl(injected, vpls.back());
        }
    lpv::ShGrid accumulated = lpv::propagate(injected, nullptr, steps, 2, false, kernel);
    double lpvSum = 0.0, exactSum = 0.0;
    for (int i = 0; i < count; i += 2)
        for (int j = 0; j < count; j += 2) {
            glm::vec3 r(vpls[size_t(i * count + j)].position.x, y0 + distance, vpls[size_t(i * count + j)].position.z);
            lpvSum += std::max(0.0f, lpv::irradianceAt(accumulated, r - glm::vec3(0, 0.5f, 0), {0, -1, 0}).x);
            for (const lpv::Vpl& vpl : vpls) {
                glm::dvec3 v = glm::dvec3(r - vpl.position);
                double d2 = glm::dot(v, v), cosine = v.y / std::sqrt(d2);
                exactSum += vpl.flux.x / kPi * cosine * cosine / d2;
            }
        }
    return lpvSum / exactSum;
}

}  // namespace

// Form-factor oracle: 8 x 8-cell squares at 2, 4 and 8 cells. Measured: classic 1.09, 0.42, 0.03
// (light spreads like a random walk and does not reach 8 cells in 16 steps); directional 1.15,
// 1.35, 1.85 (it reaches, but 2-band lobes cannot narrow with distance as a real beam does, so the
// far receiver gets too much). The 25 % target holds at 2 cells only; docs/LPV_CALIBRATION.md.
TEST(LpvCalibration, ParallelSquaresAgainstExactTransport) {
    const float distances[] = {2.0f, 4.0f, 8.0f};
    for (float d : distances) {
        int steps = int(d) + 8;
        double directional = parallelSquaresRatio(8.0f, d, steps, kDirectional);
        double classic = parallelSquaresRatio(8.0f, d, steps, kClassic);
        std::printf("squares 8x8 cells, %.0f cells apart, %d steps: LPV / exact directional %.3f classic %.3f\n", d, steps,
                    directional, classic);
        EXPECT_GT(directional, 0.9) << d;
        EXPECT_LT(directional, d <= 2.0f ? 1.25 : 2.0) << d;
    }
    // The classic kernel's range limit, the other side of the same oracle.
    EXPECT_LT(parallelSquaresRatio(8.0f, 8.0f, 16, kClassic), 0.1);
}

// A 3-band (9-coefficient) light volume with the directional kernel (re-emitting each face's flux
// as Y(w_f), now to band 2): its uniform-field gain matrix is the 30-face quadrature
// G_ij = sum_f omega_f Y_i(w_f) Y_j(w_f). The face set has the cube's symmetry, so G is diagonal;
// bands 0 and 1 are exact (gain 1), but the quadrature is only of degree 3: band 2's xy, yz, xz
// components get 0.647 per step and its 3z^2 - 1 and x^2 - y^2 components 1.530 per step, so a
// 3-band field would blow up (1.53^16 = 900 after 16 steps) while the cross terms died out. The
// mode is therefore not built (docs/LPV_CALIBRATION.md): it needs another face set or a corrected
// re-emission, whose stability would have to be shown first.
TEST(LpvCalibration, ThreeBandDirectionalKernelGainsMeasured) {
    double gain[9][9] = {};
    for (int face = 0; face < gpu::LPV_DIRECTION_COUNT * gpu::LPV_FACES_PER_DIRECTION; ++face) {
        gpu::SH9 y = gpu::shBasis3(gpu::LPV_FACE_EVAL_DIRECTIONS[face]);
        double omega = gpu::lpvFaceSolidAngle(face % gpu::LPV_FACES_PER_DIRECTION);
        for (int i = 0; i < 9; ++i)
            for (int j = 0; j < 9; ++j) gain[i][j] += omega * y.c[i] * y.c[j];
    }
    double offDiagonal = 0.0;
    for (int i = 0; i < 9; ++i)
        for (int j = 0; j < 9; ++j)
            if (i != j) offDiagonal = std::max(offDiagonal, std::abs(gain[i][j]));
    std::printf("3-band directional kernel, uniform-field gains per step: band 0 %.4f, band 1 %.4f %.4f %.4f, band 2 "
                "xy %.4f yz %.4f (3z^2-1) %.4f xz %.4f (x^2-y^2) %.4f; largest cross term %.1e\n",
                gain[0][0], gain[1][1], gain[2][2], gain[3][3], gain[4][4], gain[5][5], gain[6][6], gain[7][7],
                gain[8][8], offDiagonal);
    EXPECT_LT(offDiagonal, 1e-5);
    for (int i = 0; i < 4; ++i) EXPECT_NEAR(gain[i][i], 1.0, 1e-5) << i;  // the 2-band kernel's exact gains
    for (int i : {4, 5, 7}) EXPECT_NEAR(gain[i][i], 0.647, 1e-3) << i;
    for (int i : {6, 8}) EXPECT_NEAR(gain[i][i], 1.530, 1e-3) << i;  // above 1: unstable
}
