// The CPU light propagation reference (src/lpv/lpv_reference.h) and the propagation table
// (shaders/shared/lpv_constants.h), checked against geometry, energy balance and closed forms.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <functional>
#include <numbers>
#include <random>

#include "lpv/lpv_reference.h"
#include "lpv_constants.h"
#include "sh.h"
#include "test_support.h"

namespace {

using lpv::test::integrateSphere;

constexpr double kPi = std::numbers::pi;
constexpr double kBand1Gain = 0.36864318;  // Kaplanyan's kernel, derived in the UniformField tests


// Solid angle of a unit square centred at `centre` with unit normal `normal` (an axis), seen from
// the origin: the integral of |normal . r| / |r|^3 over the square, midpoint rule in double.
double squareSolidAngle(glm::dvec3 centre, glm::dvec3 normal, int steps = 1000) {
    glm::dvec3 tangentA = std::abs(normal.x) > 0.5 ? glm::dvec3(0, 1, 0) : glm::dvec3(1, 0, 0);
    glm::dvec3 tangentB = glm::cross(normal, tangentA);
    double h = 1.0 / steps;
    double sum = 0.0;
    for (int i = 0; i < steps; ++i) {
        for (int j = 0; j < steps; ++j) {
            glm::dvec3 r = centre + tangentA * (-0.5 + (i + 0.5) * h) + tangentB * (-0.5 + (j + 0.5) * h);
            double length = glm::length(r);
            sum += std::abs(glm::dot(normal, r)) / (length * length * length);
        }
    }
    return sum * h * h;
}

using lpv::test::placement;

void fillUniform(lpv::ShGrid& grid, glm::vec4 coefficients) {
    for (int c = 0; c < 3; ++c) {
        for (glm::vec4& cell : grid.channels[c]) cell = coefficients * float(c + 1);
    }
}

// Flux of the cells with x >= firstX, per channel (sqrt(4 pi) c00, written out here).
glm::dvec3 fluxBeyondX(const lpv::ShGrid& grid, int firstX) {
    glm::dvec3 flux(0.0);
    int n = grid.placement.size;
    for (int z = 0; z < n; ++z)
        for (int y = 0; y < n; ++y)
            for (int x = firstX; x < n; ++x)
                for (int c = 0; c < 3; ++c) flux[c] += std::sqrt(4.0 * kPi) * grid.at(c, {x, y, z}).x;
    return flux;
}

// A wall across the plane between light cells x = wallX - 1 and x = wallX: geometry cells
// (wallX - 1, j, k), centred on that plane, each given `surfelsPerCell` surfels of one cell area
// facing +-x, blocking isotropically or by orientation.
lpv::GeometryGrid makeWall(const lpv::GridPlacement& p, int wallX, int surfelsPerCell, bool oriented) {
    lpv::GeometryGrid geometry(p, oriented);
    for (int k = 0; k < p.size; ++k) {
        for (int j = 0; j < p.size; ++j) {
            glm::vec3 centre = p.geometryCellCentreWorld({wallX - 1, j, k});
            for (int s = 0; s < surfelsPerCell; ++s) {
                float side = s % 2 == 0 ? 1.0f : -1.0f;  // front and back faces of a thin wall
                EXPECT_TRUE(lpv::injectSurfel(geometry, {centre, {side, 0, 0}, p.cellSize * p.cellSize}));
            }
        }
    }
    lpv::clampBlocking(geometry);
    return geometry;
}

lpv::Vpl vplInCell(const lpv::GridPlacement& p, glm::ivec3 cell, glm::vec3 normal, glm::vec3 flux) {
    // Placed half a cell behind the centre so the default offset lands it on the centre.
    glm::vec3 n = glm::normalize(normal);
    return {p.cellCentreWorld(cell) - n * (0.5f * p.cellSize), n, flux};
}

}  // namespace

// ---- the propagation table

TEST(LpvConstants, FaceSolidAnglesMatchIntegration) {
    for (int d = 0; d < gpu::LPV_DIRECTION_COUNT; ++d) {
        glm::dvec3 direction(gpu::LPV_DIRECTIONS[d]);
        double sum = 0.0;
        for (int f = 0; f < gpu::LPV_FACES_PER_DIRECTION; ++f) {
            int face = d * gpu::LPV_FACES_PER_DIRECTION + f;
            glm::dvec3 normal(gpu::LPV_FACE_NORMALS[face]);
            // Face centre relative to the neighbour's centre: far face 1.5 along the direction,
            // side faces 1 along it and 0.5 out along their normal.
            glm::dvec3 centre = f == 0 ? 1.5 * direction : direction + 0.5 * normal;
            if (f == 0) {
                EXPECT_EQ(normal, direction);
            } else {
                EXPECT_EQ(glm::dot(normal, direction), 0.0);
                EXPECT_EQ(glm::length(normal), 1.0);
            }
            glm::dvec3 eval(gpu::LPV_FACE_EVAL_DIRECTIONS[face]);
            EXPECT_NEAR(glm::distance(eval, glm::normalize(centre)), 0.0, 1e-7) << "face " << face;
            if (d == 0 || d == 3) {  // integrating two directions is enough; the others are rotations
                double omega = squareSolidAngle(centre, normal);
                EXPECT_NEAR(omega, gpu::lpvFaceSolidAngle(f), 2e-7) << "face " << face;
                sum += omega;
            }
        }
        if (d == 0 || d == 3) {
            EXPECT_NEAR(sum, 2.0 * kPi / 3.0, 1e-6);
        }
        for (int f = 1; f < gpu::LPV_FACES_PER_DIRECTION; ++f) {  // no side face listed twice
            for (int g = 1; g < f; ++g) {
                EXPECT_NE(gpu::LPV_FACE_NORMALS[d * 5 + f], gpu::LPV_FACE_NORMALS[d * 5 + g]);
            }
        }
    }
    EXPECT_NEAR(gpu::LPV_FAR_FACE_SOLID_ANGLE, 0.4006696846, 3e-8);  // float32 rounding
    EXPECT_NEAR(gpu::LPV_SIDE_FACE_SOLID_ANGLE, 0.4234313544, 3e-8);
    EXPECT_NEAR(gpu::LPV_FAR_FACE_SOLID_ANGLE + 4.0 * gpu::LPV_SIDE_FACE_SOLID_ANGLE, 2.0 * kPi / 3.0, 1e-7);
    // Closed form of a centred rectangle a x b at distance d: 4 asin(ab / sqrt((a^2 + 4d^2)(b^2 + 4d^2))).
    EXPECT_NEAR(4.0 * std::asin(1.0 / 10.0), 0.4006696846, 1e-10);
}

// ---- the uniform-field oracle

TEST(LpvReference, ClassicUniformFieldGainsMatchOracle) {
    // Derivation: on a uniform field I(w) = a + b.w, band 0 receives sum over the 30 faces of
    // omega_f a = 4 pi a: gain 1. Band 1 receives (1/2)(1/pi) sum omega_f (n_f . w_f) / 3 per
    // component (the 1/2 is Y1 * sqrt(pi/3)); n.w = 1 on far faces and 1/sqrt(5) on side faces.
    double far = 4.0 * std::asin(0.1);
    double side = (2.0 * kPi / 3.0 - far) / 4.0;
    double derived = 0.5 / kPi * 6.0 * (far + 4.0 * side / std::sqrt(5.0)) / 3.0;
    EXPECT_NEAR(derived, kBand1Gain, 1e-8);

    // A field with a negative lobe (|b| > a) too: the kernel is linear, so the gains hold.
    for (glm::vec4 field : {glm::vec4(1.0f, 0.3f, -0.2f, 0.1f), glm::vec4(0.2f, -0.9f, 0.5f, 0.7f)}) {
        lpv::ShGrid grid(placement(6));
        fillUniform(grid, field);
        lpv::ShGrid out = lpv::propagateStep(grid, nullptr, false, gpu::LPV_PROPAGATION_CLASSIC).output;
        for (int z = 1; z < 5; ++z)
            for (int y = 1; y < 5; ++y)
                for (int x = 1; x < 5; ++x)
                    for (int c = 0; c < 3; ++c) {
                        glm::vec4 in = grid.at(c, {x, y, z});
                        glm::vec4 o = out.at(c, {x, y, z});
                        EXPECT_NEAR(o.x / in.x, 1.0, 1e-5);
                        for (int i = 1; i < 4; ++i) EXPECT_NEAR(o[i] / in[i], kBand1Gain, 1e-5);
                    }
    }
}

TEST(LpvReference, ClassicUniformFieldGainsCompoundOverEightSteps) {
    // After k steps the centre of a 20^3 grid has not yet seen the border (9 or more cells away).
    const glm::vec4 field(1.0f, 0.5f, -0.25f, 0.75f);
    lpv::ShGrid grid(placement(20));
    fillUniform(grid, field);
    for (int step = 1; step <= 8; ++step) {
        grid = lpv::propagateStep(grid, nullptr, false, gpu::LPV_PROPAGATION_CLASSIC).output;
        glm::vec4 centre = grid.at(0, {10, 10, 10});
        EXPECT_NEAR(centre.x / field.x, 1.0, 1e-5) << "step " << step;
        double expected = std::pow(kBand1Gain, step);
        for (int i = 1; i < 4; ++i) EXPECT_NEAR(centre[i] / field[i], expected, 1e-5 * expected + 1e-7);
    }
    EXPECT_NEAR(grid.at(0, {10, 10, 10}).y / field.y, 3.4e-4, 0.05e-4);
}

// ---- energy

TEST(LpvReference, EnergyBalancesWithoutOcclusion) {
  for (int kernel : {gpu::LPV_PROPAGATION_CLASSIC, gpu::LPV_PROPAGATION_DIRECTIONAL}) {
    SCOPED_TRACE("kernel " + std::to_string(kernel));
    lpv::GridPlacement p = placement(8, 0.25f, {-1.0f, 0.5f, 2.0f});
    lpv::ShGrid grid(p);
    const glm::vec3 flux(1.0f, 2.0f, 0.5f);
    ASSERT_TRUE(lpv::injectVpl(grid, vplInCell(p, {2, 5, 3}, {0.3f, -0.6f, 0.7f}, flux)));
    glm::dvec3 left(0.0);
    for (int step = 1; step <= 12; ++step) {
        lpv::StepResult result = lpv::propagateStep(grid, nullptr, false, kernel);
        EXPECT_EQ(result.fluxAbsorbed, glm::dvec3(0.0));
        left += result.fluxLeft;
        grid = std::move(result.output);
        glm::dvec3 remaining = lpv::totalFlux(grid);
        for (int c = 0; c < 3; ++c) {
            EXPECT_NEAR(remaining[c] + left[c], flux[c], 1e-5 * flux[c]) << "step " << step;
        }
    }
    EXPECT_GT(left.x, 0.2 * flux.x);  // a good part has left an 8^3 grid after 12 steps
  }
}

TEST(LpvReference, EnergyBalancesWithOcclusion) {
  for (int kernel : {gpu::LPV_PROPAGATION_CLASSIC, gpu::LPV_PROPAGATION_DIRECTIONAL}) {
    SCOPED_TRACE("kernel " + std::to_string(kernel));
    lpv::GridPlacement p = placement(8);
    std::mt19937 rng(23);
    std::uniform_real_distribution<float> position(0.0f, 8.0f), area(0.0f, 1.5f), axis(-1.0f, 1.0f);
    lpv::GeometryGrid geometry(p);
    for (int i = 0; i < 300; ++i) {
        glm::vec3 n = glm::normalize(glm::vec3(axis(rng), axis(rng), axis(rng)) + 1e-3f);
        lpv::injectSurfel(geometry, {{position(rng), position(rng), position(rng)}, n, area(rng)});
    }
    lpv::clampBlocking(geometry);
    lpv::ShGrid grid(p);
    const glm::vec3 flux(3.0f, 1.0f, 2.0f);
    ASSERT_TRUE(lpv::injectVpl(grid, vplInCell(p, {4, 3, 4}, {0, 1, 0}, flux)));
    glm::dvec3 left(0.0), absorbed(0.0);
    for (int step = 1; step <= 10; ++step) {
        lpv::StepResult result = lpv::propagateStep(grid, &geometry, false, kernel);
        left += result.fluxLeft;
        absorbed += result.fluxAbsorbed;
        grid = std::move(result.output);
        glm::dvec3 remaining = lpv::totalFlux(grid);
        for (int c = 0; c < 3; ++c) {
            EXPECT_NEAR(remaining[c] + left[c] + absorbed[c], flux[c], 1e-5 * flux[c]) << "step " << step;
        }
    }
    EXPECT_GT(absorbed.x, 0.05 * flux.x);
  }
}

// ---- occlusion

TEST(LpvReference, SurfelBlockingMatchesProjection) {
    // Oriented: w^T Q w is the band 0-2 projection of min(1, k |n.w|); isotropic: band 0 alone.
    glm::vec3 n = glm::normalize(glm::vec3(0.2f, 0.9f, -0.4f));
    const glm::vec3 probes[] = {n, glm::normalize(glm::cross(n, glm::vec3(1, 0, 0))), glm::normalize(glm::vec3(1, 1, 1)),
                                glm::vec3(0, 0, 1)};
    for (float k : {0.3f, 1.0f, 2.5f}) {
        double projected[9];
        for (int i = 0; i < 9; ++i) {
            projected[i] = integrateSphere([&](glm::vec3 w) {
                return std::min(1.0, k * std::abs(double(glm::dot(n, w)))) * gpu::shBasis3(w).c[i];
            }, 2000, 800);
        }
        EXPECT_NEAR(projected[1], 0.0, 1e-4);  // band 1 vanishes: B is even
        gpu::LpvBlocking oriented = gpu::lpvSurfelBlocking(k, n, true);
        gpu::LpvBlocking isotropic = gpu::lpvSurfelBlocking(k, n, false);
        for (glm::vec3 w : probes) {
            gpu::SH9 y = gpu::shBasis3(w);
            double band0 = projected[0] * y.c[0], bands02 = band0;
            for (int i = 4; i < 9; ++i) bands02 += projected[i] * y.c[i];
            EXPECT_NEAR(gpu::lpvBlockingAt(oriented, w), bands02, 3e-4) << "k " << k;
            EXPECT_NEAR(gpu::lpvBlockingAt(isotropic, w), band0, 3e-4) << "k " << k;
        }
        EXPECT_NEAR(gpu::lpvBlockingMean(oriented), gpu::lpvBlockingMean(isotropic), 1e-6f);
    }
    // A surfel of one cell's area blocks half of every direction on average; oriented, 9/8 across
    // it and 3/16 along it (lpv_blocking.h).
    EXPECT_NEAR(gpu::lpvBlockingAt(gpu::lpvSurfelBlocking(1.0f, n, false), {0, 0, 1}), 0.5f, 1e-6f);
    EXPECT_NEAR(gpu::lpvBlockingAt(gpu::lpvSurfelBlocking(1.0f, n, true), n), 1.125f, 1e-6f);
    EXPECT_NEAR(gpu::lpvBlockingAt(gpu::lpvSurfelBlocking(1.0f, n, true), probes[1]), 0.1875f, 1e-6f);
}

TEST(LpvReference, ClampBoundsMeanBlockingAndKeepsItPositive) {
    std::mt19937 rng(29);
    std::uniform_real_distribution<float> area(0.0f, 3.0f);
    std::normal_distribution<float> gauss;
    auto randomUnit = [&] { return glm::normalize(glm::vec3(gauss(rng), gauss(rng), gauss(rng))); };
    for (bool oriented : {false, true}) {
        for (int trial = 0; trial < 200; ++trial) {
            gpu::LpvBlocking sum = gpu::lpvBlockingZero();
            for (int s = 0; s < 1 + trial % 5; ++s)
                sum = gpu::lpvBlockingAdd(sum, gpu::lpvSurfelBlocking(area(rng), randomUnit(), oriented));
            gpu::LpvBlocking clamped = gpu::lpvClampBlocking(sum);
            EXPECT_LE(gpu::lpvBlockingMean(clamped), 1.0f + 1e-6f);
            if (gpu::lpvBlockingMean(sum) <= 1.0f) {
                EXPECT_EQ(clamped.diagonal, sum.diagonal);
                EXPECT_EQ(clamped.offDiagonal, sum.offDiagonal);
            }
            for (int i = 0; i < 50; ++i) EXPECT_GE(gpu::lpvBlockingAt(clamped, randomUnit()), -1e-6f);
        }
    }
    EXPECT_EQ(gpu::lpvBlockingMean(gpu::lpvClampBlocking(gpu::lpvBlockingZero())), 0.0f);
}

TEST(LpvReference, SurfelsLandInHalfCellOffsetGeometryCells) {
    lpv::GridPlacement p = placement(4, 2.0f, {10.0f, 0.0f, 0.0f});
    // Geometry cell (0,0,0) is centred on the corner of light cells 0..1, at cell coords (1,1,1).
    EXPECT_EQ(p.geometryCellCentreWorld({0, 0, 0}), glm::vec3(12.0f, 2.0f, 2.0f));
    EXPECT_EQ(p.geometryCellContaining({12.0f, 2.0f, 2.0f}), glm::ivec3(0, 0, 0));
    EXPECT_EQ(p.geometryCellContaining({11.1f, 1.1f, 2.9f}), glm::ivec3(0, 0, 0));   // u = 0.55, 1.45
    EXPECT_EQ(p.geometryCellContaining({13.1f, 0.9f, 7.0f}), glm::ivec3(1, -1, 3));  // u = 1.55, 0.45, 3.5
    lpv::GeometryGrid geometry(p, false);
    EXPECT_FALSE(lpv::injectSurfel(geometry, {{13.1f, 0.9f, 7.0f}, {0, 1, 0}, 1.0f}));
    EXPECT_TRUE(lpv::injectSurfel(geometry, {{18.9f, 8.9f, 8.9f}, {0, 1, 0}, 4.0f}));  // max-side half cell
    EXPECT_NEAR(gpu::lpvBlockingAt(geometry.at({3, 3, 3}), {0, 1, 0}), 0.5f, 1e-6f);   // area = cell area
}

TEST(LpvReference, HalfBlockingWallHalvesCrossingFlux) {
    // One surfel of area s^2 per geometry cell: B = 1/2 in every direction (mean of min(1, |cos|)
    // over the sphere), so each face transfer through the wall keeps exactly 1 - 1/2 of its flux.
    lpv::GridPlacement p = placement(8);
    lpv::GeometryGrid wall = makeWall(p, 4, 1, false);
    lpv::ShGrid source(p);
    for (int k = 1; k < 7; ++k)
        for (int j = 1; j < 7; ++j)
            lpv::injectVpl(source, vplInCell(p, {3, j, k}, {1.0f, 0.2f * (j - 3), 0.1f * (k - 4)}, {1, 2, 3}));
    glm::dvec3 open = fluxBeyondX(lpv::propagateStep(source, nullptr).output, 4);
    glm::dvec3 blocked = fluxBeyondX(lpv::propagateStep(source, &wall).output, 4);
    for (int c = 0; c < 3; ++c) {
        EXPECT_GT(open[c], 0.1);
        EXPECT_NEAR(blocked[c], 0.5 * open[c], 1e-6 * open[c]);
    }
}

TEST(LpvReference, SolidWallBlocksFromTheSecondStep) {
    // Two surfels per cell (both faces of a thin wall) saturate B at 1: nothing crosses once
    // occlusion is on. The first step ignores occlusion, so light injected right at the wall leaks.
    lpv::GridPlacement p = placement(8);
    for (bool oriented : {false, true}) {
    SCOPED_TRACE(oriented ? "oriented" : "isotropic");
    lpv::GeometryGrid wall = makeWall(p, 4, 2, oriented);
    const glm::vec3 flux(1.0f);

    lpv::ShGrid far(p);  // two cells before the wall
    ASSERT_TRUE(lpv::injectVpl(far, vplInCell(p, {2, 4, 4}, {1, 0, 0}, flux)));
    glm::dvec3 openFar = fluxBeyondX(lpv::propagate(far, nullptr, 3), 4);
    glm::dvec3 blockedFar = fluxBeyondX(lpv::propagate(far, &wall, 3, 1), 4);
    EXPECT_GT(openFar.x, 0.05);
    EXPECT_NEAR(blockedFar.x, 0.0, 1e-6);

    lpv::ShGrid near(p);  // in the cell touching the wall
    ASSERT_TRUE(lpv::injectVpl(near, vplInCell(p, {3, 4, 4}, {1, 0, 0}, flux)));
    glm::dvec3 openStep1 = fluxBeyondX(lpv::propagate(near, nullptr, 1), 4);
    glm::dvec3 skippedStep1 = fluxBeyondX(lpv::propagate(near, &wall, 1, 2), 4);
    glm::dvec3 blockedStep1 = fluxBeyondX(lpv::propagate(near, &wall, 1, 1), 4);
    EXPECT_GT(openStep1.x, 0.3);
    EXPECT_EQ(skippedStep1, openStep1);
    EXPECT_NEAR(blockedStep1.x, 0.0, 1e-6);
    // From the second step on nothing crosses: keep only the near side of step 1's output and
    // run step 2 with the wall.
    lpv::ShGrid nearSide = lpv::propagateStep(near, nullptr).output;
    for (int c = 0; c < 3; ++c)
        for (int z = 0; z < 8; ++z)
            for (int y = 0; y < 8; ++y)
                for (int x = 4; x < 8; ++x) nearSide.at(c, {x, y, z}) = glm::vec4(0.0f);
    EXPECT_GT(fluxBeyondX(lpv::propagateStep(nearSide, nullptr).output, 4).x, 0.05);
    EXPECT_NEAR(fluxBeyondX(lpv::propagateStep(nearSide, &wall).output, 4).x, 0.0, 1e-6);
    }
}

TEST(LpvReference, OrientedWallBlocksLightCrossingItAndPassesLightAlongIt) {
    // One surfel of a cell's area per geometry cell, facing +-x. Isotropic: B = 1/2 in every
    // direction. Oriented: B(w) = 3/16 + 15/16 w_x^2, so the far face across the wall blocks all
    // (9/8 clamped to 1), the side faces 0.8 * 9/8 + 0.2 * 3/16 = 0.9375. Light running along the
    // wall in the cells beside it crosses faces whose samples are half wall: blocked 3/32 through
    // the far face instead of 1/4, 3/16 or 3/32 through the side faces instead of 1/4, so about
    // 1.16x as much gets through.
    lpv::GridPlacement p = placement(8);
    auto beyond = [&](bool oriented, glm::vec3 normal, int (*pick)(glm::ivec3)) {
        lpv::GeometryGrid wall = makeWall(p, 4, 1, oriented);
        lpv::ShGrid source(p);
        for (int k = 1; k < 7; ++k)
            for (int j = 1; j < 7; ++j) lpv::injectVpl(source, vplInCell(p, {3, j, k}, normal, {1, 1, 1}));
        lpv::ShGrid out = lpv::propagateStep(source, &wall).output;
        double sum = 0.0;
        for (int z = 0; z < 8; ++z)
            for (int y = 0; y < 8; ++y)
                for (int x = 0; x < 8; ++x)
                    if (pick({x, y, z})) sum += out.at(0, {x, y, z}).x;
        return sum;
    };
    auto crossed = [](glm::ivec3 c) { return int(c.x >= 4); };
    auto alongWall = [](glm::ivec3 c) { return int(c.x == 3 && c.y == 7); };
    double crossIsotropic = beyond(false, {1, 0, 0}, crossed), crossOriented = beyond(true, {1, 0, 0}, crossed);
    double alongIsotropic = beyond(false, {0, 1, 0}, alongWall), alongOriented = beyond(true, {0, 1, 0}, alongWall);
    std::printf("wall of one surfel per cell: light crossing it isotropic %.4f oriented %.4f; along it isotropic %.4f "
                "oriented %.4f\n", crossIsotropic, crossOriented, alongIsotropic, alongOriented);
    EXPECT_LT(crossOriented, 0.2 * crossIsotropic);
    EXPECT_GT(alongOriented, 1.1 * alongIsotropic);
}

// ---- injection

TEST(LpvReference, VplLobeIntegratesToItsFlux) {
    lpv::GridPlacement p = placement(4, 0.5f);
    lpv::ShGrid grid(p);
    const glm::vec3 flux(2.0f, 0.5f, 7.0f);
    glm::vec3 n = glm::normalize(glm::vec3(-0.3f, 0.8f, 0.5f));
    ASSERT_TRUE(lpv::injectVpl(grid, vplInCell(p, {1, 2, 1}, n, flux)));
    for (int c = 0; c < 3; ++c) {
        glm::vec4 cell = grid.at(c, {1, 2, 1});
        // Phi / pi * (sqrt(pi)/2, sqrt(pi/3) n.y, sqrt(pi/3) n.z, sqrt(pi/3) n.x).
        double scale = flux[c] / kPi;
        EXPECT_NEAR(cell.x, scale * std::sqrt(kPi) / 2.0, 1e-6 * flux[c]);
        EXPECT_NEAR(cell.y, scale * std::sqrt(kPi / 3.0) * n.y, 1e-6 * flux[c]);
        EXPECT_NEAR(cell.w, scale * std::sqrt(kPi / 3.0) * n.x, 1e-6 * flux[c]);
        double integral = integrateSphere([&](glm::vec3 w) { return gpu::shEvaluate2(cell, w); });
        EXPECT_NEAR(integral, flux[c], 1e-5 * flux[c]);
    }
    glm::dvec3 total = lpv::totalFlux(grid);
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(total[c], flux[c], 1e-6 * flux[c]);
}

TEST(LpvReference, VplOffsetLandsInExpectedCell) {
    lpv::GridPlacement p = placement(8, 0.5f, {-2.0f, 0.0f, 1.0f});
    // On the face between cells x = 3 and x = 4 (world x = -2 + 4 * 0.5), centred in y and z of cell 2.
    glm::vec3 onFace(0.0f, 1.25f, 2.25f);
    EXPECT_EQ(lpv::vplInjectionCell(p, {onFace, {1, 0, 0}, glm::vec3(1)}), glm::ivec3(4, 2, 2));
    EXPECT_EQ(lpv::vplInjectionCell(p, {onFace, {-1, 0, 0}, glm::vec3(1)}), glm::ivec3(3, 2, 2));
    EXPECT_EQ(lpv::vplInjectionCell(p, {onFace, {-1, 0, 0}, glm::vec3(1)}, 0.0f), glm::ivec3(4, 2, 2));
    // 0.2 cells inside cell 2 in y, facing -Y: half a cell moves it into cell 1.
    glm::vec3 nearBottom(0.1f, 1.1f, 2.25f);
    EXPECT_EQ(lpv::vplInjectionCell(p, {nearBottom, {0, -1, 0}, glm::vec3(1)}), glm::ivec3(4, 1, 2));
    EXPECT_EQ(lpv::vplInjectionCell(p, {nearBottom, {0, -1, 0}, glm::vec3(1)}, 0.1f), glm::ivec3(4, 2, 2));

    lpv::ShGrid grid(p);
    glm::vec3 topFace(0.1f, 4.0f, 2.25f);  // the grid's max y face
    EXPECT_FALSE(lpv::injectVpl(grid, {topFace, {0, 1, 0}, glm::vec3(1)}));
    EXPECT_EQ(lpv::totalFlux(grid), glm::dvec3(0.0));
    EXPECT_TRUE(lpv::injectVpl(grid, {topFace, {0, -1, 0}, glm::vec3(1)}));
    EXPECT_NE(grid.at(0, {4, 7, 2}), glm::vec4(0.0f));
}

// ---- lookup

TEST(LpvReference, UniformFieldGivesPiIntensityOverCellArea) {
    // Isotropic intensity I0 per cell of size s is radiance I0 / s^2 in every direction: E = pi I0 / s^2.
    const float cellSize = 0.4f;
    const float intensity = 2.5f;
    lpv::GridPlacement p = placement(4, cellSize, {1.0f, -1.0f, 0.0f});
    lpv::ShGrid grid(p);
    fillUniform(grid, glm::vec4(intensity * std::sqrt(4.0f * float(kPi)), 0.0f, 0.0f, 0.0f));
    std::mt19937 rng(31);
    std::uniform_real_distribution<float> inside(0.0f, 1.0f);
    std::normal_distribution<float> gauss;
    for (int i = 0; i < 50; ++i) {
        glm::vec3 world = p.worldFromCell(glm::vec3(inside(rng), inside(rng), inside(rng)) * 4.0f);
        glm::vec3 n = glm::normalize(glm::vec3(gauss(rng), gauss(rng), gauss(rng)));
        glm::vec3 e = lpv::irradianceAt(grid, world, n);
        for (int c = 0; c < 3; ++c) {
            EXPECT_NEAR(e[c], kPi * intensity * (c + 1) / (cellSize * cellSize), 1e-5 * e[c]);
        }
    }
}

TEST(LpvReference, IrradianceMatchesIntegrationAndInterpolates) {
    const float cellSize = 0.5f;
    lpv::GridPlacement p = placement(2, cellSize);
    lpv::ShGrid grid(p);
    glm::vec4 lobe = gpu::shClampedCosine2(glm::vec3(0, 1, 0));  // light travelling up
    grid.at(0, {0, 0, 0}) = lobe;
    for (glm::vec3 n : {glm::vec3(0, -1, 0), glm::normalize(glm::vec3(0.5f, -1, 0.2f)), glm::vec3(0, 1, 0)}) {
        double integral = integrateSphere([&](glm::vec3 w) {
            return gpu::shEvaluate2(lobe, w) * std::max(0.0, -double(glm::dot(n, w)));
        });
        glm::vec3 e = lpv::irradianceAt(grid, p.cellCentreWorld({0, 0, 0}), n);
        EXPECT_NEAR(e.x, integral / (cellSize * cellSize), 1e-3);
        EXPECT_EQ(e.y, 0.0f);
    }
    // Half way between the centres of cell (0,0,0) and (1,0,0) the sample is half the lobe.
    glm::vec3 halfway = p.worldFromCell({1.0f, 0.5f, 0.5f});
    EXPECT_NEAR(lpv::irradianceAt(grid, halfway, {0, -1, 0}).x,
                0.5f * lpv::irradianceAt(grid, p.cellCentreWorld({0, 0, 0}), {0, -1, 0}).x, 1e-6);
}

// ---- determinism

TEST(LpvReference, SameInputGivesBitIdenticalOutput) {
    auto run = [] {
        lpv::GridPlacement p = placement(8, 0.3f, {-1.2f, 0.1f, 0.7f});
        lpv::GeometryGrid geometry(p);
        lpv::ShGrid grid(p);
        std::mt19937 rng(37);
        std::uniform_real_distribution<float> u(0.0f, 1.0f);
        for (int i = 0; i < 64; ++i) {
            glm::vec3 position = p.worldFromCell(glm::vec3(u(rng), u(rng), u(rng)) * 8.0f);
            glm::vec3 normal = glm::normalize(glm::vec3(u(rng), u(rng), u(rng)) - 0.5f);
            lpv::injectVpl(grid, {position, normal, {u(rng), u(rng), u(rng)}});
            lpv::injectSurfel(geometry, {position, normal, 0.05f});
        }
        lpv::clampBlocking(geometry);
        return lpv::propagate(grid, &geometry, 6);
    };
    lpv::ShGrid a = run();
    lpv::ShGrid b = run();
    for (int c = 0; c < 3; ++c) {
        ASSERT_EQ(a.channels[c].size(), b.channels[c].size());
        EXPECT_EQ(std::memcmp(a.channels[c].data(), b.channels[c].data(), a.channels[c].size() * sizeof(glm::vec4)), 0);
    }
    EXPECT_GT(lpv::totalFlux(a).x, 0.0);
}
