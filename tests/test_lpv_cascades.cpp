// The cascade planner (src/lpv/lpv_cascades.h): nesting, snapping to whole cells, and the auto
// rule's choices on scenes of known size.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <initializer_list>

#include "lpv/lpv_cascades.h"
#include "scene/scene_enclosure.h"

namespace {

lpv::Aabb box(glm::vec3 lo, glm::vec3 hi) {
    lpv::Aabb b;
    b.extend(lo);
    b.extend(hi);
    return b;
}

lpv::Config manual(uint32_t cascades, float extent, uint32_t cells = 32) {
    lpv::Config c;
    c.lpvMode = "manual";
    c.lpvCascades = cascades;
    c.lpvExtent = extent;
    c.lpvCells = cells;
    return c;
}

bool sameGrid(const lpv::GridPlacement& a, const lpv::GridPlacement& b) {
    return a.origin == b.origin && a.cellSize == b.cellSize && a.size == b.size;
}

const glm::vec3 kForward{0.0f, 0.0f, -1.0f};

}  // namespace

TEST(LpvCascades, ManualCascadesDoubleAndNest) {
    lpv::Aabb scene = box(glm::vec3(-50.0f), glm::vec3(50.0f));
    lpv::LpvPlan plan = lpv::planLpvCascades(manual(3, 8.0f), scene, {1.3f, 2.1f, -0.7f}, kForward);
    ASSERT_EQ(plan.cascades.size(), 3u);
    for (size_t i = 0; i < 3; ++i) {
        const lpv::GridPlacement& p = plan.cascades[i].placement;
        EXPECT_FLOAT_EQ(p.cellSize * float(p.size), 8.0f * std::exp2(float(i)));
        EXPECT_EQ(plan.cascades[i].iterations, 8);
        // Snapped: the origin is a whole number of cells.
        glm::vec3 inCells = p.origin / p.cellSize;
        EXPECT_EQ(inCells, glm::round(inCells));
        if (i == 0) continue;
        // Nested: the inner cascade lies inside the outer one.
        const lpv::GridPlacement& inner = plan.cascades[i - 1].placement;
        glm::vec3 innerMax = inner.origin + inner.cellSize * float(inner.size);
        glm::vec3 outerMax = p.origin + p.cellSize * float(p.size);
        EXPECT_TRUE(glm::all(glm::greaterThanEqual(inner.origin, p.origin)));
        EXPECT_TRUE(glm::all(glm::lessThanEqual(innerMax, outerMax)));
    }
}

TEST(LpvCascades, SubCellCameraMoveKeepsEveryCascadeAndOneCellMoveShiftsIt) {
    lpv::Aabb scene = box(glm::vec3(-50.0f), glm::vec3(50.0f));
    lpv::Config config = manual(3, 8.0f);
    const float cell = 8.0f / 32.0f;
    glm::vec3 eye = glm::vec3(3.0f, 1.0f, -2.0f) * cell + 0.1f * cell;  // just inside a cell
    lpv::LpvPlan a = lpv::planLpvCascades(config, scene, eye, kForward);
    lpv::LpvPlan b = lpv::planLpvCascades(config, scene, eye + glm::vec3(0.7f, 0.5f, 0.8f) * cell, kForward);
    lpv::LpvPlan c = lpv::planLpvCascades(config, scene, eye + glm::vec3(1.0f, 0.0f, 0.0f) * cell, kForward);
    for (size_t i = 0; i < 3; ++i) EXPECT_TRUE(sameGrid(a.cascades[i].placement, b.cascades[i].placement)) << i;
    EXPECT_FALSE(sameGrid(a.cascades[0].placement, c.cascades[0].placement));
    EXPECT_FLOAT_EQ(c.cascades[0].placement.origin.x - a.cascades[0].placement.origin.x, cell);
}

TEST(LpvCascades, WithoutSnappingTheCascadesFollowTheCameraExactly) {
    lpv::Aabb scene = box(glm::vec3(-50.0f), glm::vec3(50.0f));
    lpv::Config config = manual(2, 8.0f);
    config.lpvGridSnap = false;
    const glm::vec3 eye(0.31f, 1.07f, -2.2f);
    lpv::LpvPlan a = lpv::planLpvCascades(config, scene, eye, kForward);
    lpv::LpvPlan b = lpv::planLpvCascades(config, scene, eye + glm::vec3(0.01f, 0.0f, 0.0f), kForward);
    for (size_t i = 0; i < 2; ++i) {
        const lpv::GridPlacement& p = a.cascades[i].placement;
        glm::vec3 centre = p.origin + 0.5f * p.cellSize * float(p.size);
        EXPECT_NEAR(glm::length(centre - eye), 0.0f, 1e-5f) << i;
        EXPECT_FALSE(sameGrid(p, b.cascades[i].placement)) << i;  // a 1 cm move moves every cascade
    }
}

TEST(LpvCascades, ViewOffsetPushesCascadesAhead) {
    lpv::Aabb scene = box(glm::vec3(-50.0f), glm::vec3(50.0f));
    lpv::Config config = manual(2, 8.0f);
    config.lpvViewOffset = 0.25f;
    lpv::LpvPlan plan = lpv::planLpvCascades(config, scene, glm::vec3(0.0f), kForward);
    for (size_t i = 0; i < 2; ++i) {
        const lpv::GridPlacement& p = plan.cascades[i].placement;
        glm::vec3 centre = p.origin + 0.5f * p.cellSize * float(p.size);
        float extent = p.cellSize * float(p.size);
        EXPECT_NEAR(centre.z, -0.25f * extent, p.cellSize) << i;  // ahead along -Z, to a cell
    }
}

TEST(LpvCascades, AutoGivesASmallSceneSeenFromOutsideOneCascadeThatCrossesIt) {
    // A Cornell-box-sized room (0.55 m) seen from 1 m away.
    lpv::Aabb room = box(glm::vec3(-0.28f, 0.0f, -0.56f), glm::vec3(0.28f, 0.55f, 0.0f));
    lpv::Config config;  // auto, the default cells
    const float n = float(config.lpvCells);
    lpv::LpvPlan plan = lpv::planLpvCascades(config, room, {0.0f, 0.27f, 1.0f}, kForward);
    ASSERT_EQ(plan.cascades.size(), 1u);
    EXPECT_TRUE(plan.sceneCentred);
    const lpv::GridPlacement& p = plan.cascades[0].placement;
    // Covers the room, with the room's largest edge (0.56 m) in about N - 2 cells.
    EXPECT_TRUE(glm::all(glm::lessThanEqual(p.origin, room.min)));
    EXPECT_TRUE(glm::all(glm::greaterThanEqual(p.origin + p.cellSize * n, room.max)));
    EXPECT_NEAR(p.cellSize, 0.56f / (n - 2.0f), 1e-4f);
    // Iterations: the room's largest edge in cells, so light crosses it once.
    EXPECT_EQ(plan.cascades[0].iterations, int(std::ceil(0.56f / p.cellSize - 1e-3f)));
}

TEST(LpvCascades, AutoAddsCascadesForALargeSceneSeenFromInside) {
    lpv::Aabb town = box(glm::vec3(-200.0f, 0.0f, -200.0f), glm::vec3(200.0f, 30.0f, 200.0f));
    glm::vec3 eye(10.0f, 2.0f, 5.0f);
    lpv::Config config;
    const float n = float(config.lpvCells);
    lpv::LpvPlan plan = lpv::planLpvCascades(config, town, eye, kForward);
    ASSERT_GT(plan.cascades.size(), 1u);
    EXPECT_LE(plan.cascades.size(), size_t(lpv::kMaxLpvCascades));
    EXPECT_TRUE(plan.sceneCentred);
    // The innermost holds what is around the camera: at least twice the distance to the scene
    // centre, less than four times.
    const float e0 = 2.0f * glm::length(eye - town.center());
    const lpv::GridPlacement& inner = plan.cascades.front().placement;
    EXPECT_GE(inner.cellSize * n, e0 - 1e-3f);
    EXPECT_LT(inner.cellSize * n, 2.0f * e0);
    // Extents double outwards; the outermost is fixed on the scene and covers every corner.
    for (size_t i = 1; i < plan.cascades.size(); ++i)
        EXPECT_NEAR(plan.cascades[i].placement.cellSize, 2.0f * plan.cascades[i - 1].placement.cellSize, 1e-4f);
    const lpv::GridPlacement& outer = plan.cascades.back().placement;
    EXPECT_TRUE(glm::all(glm::lessThanEqual(outer.origin, town.min)));
    EXPECT_TRUE(glm::all(glm::greaterThanEqual(outer.origin + outer.cellSize * n, town.max)));
    EXPECT_NEAR(glm::length(outer.origin + outer.cellSize * 0.5f * n - town.center()), 0.0f, 1e-3f);
    for (const lpv::LpvCascade& c : plan.cascades) {
        EXPECT_GE(c.iterations, 1);
        EXPECT_LE(c.iterations, int(n));
    }
}

TEST(LpvCascades, AutoGivesAScenePartlyOutsideTheViewOneCascadeWhenItFits) {
    // A camera just outside a hall whose largest edge (30 m, cover 32 m) is a little more than twice
    // its distance to the centre: one scene-fixed cascade (camera cascades would add little).
    lpv::Aabb hall = box(glm::vec3(-15.0f, 0.0f, -8.0f), glm::vec3(15.0f, 12.0f, 8.0f));
    lpv::Config config;
    lpv::LpvPlan plan = lpv::planLpvCascades(config, hall, {0.0f, 6.0f, 14.0f}, kForward);  // E_0 = 28 m < cover
    EXPECT_EQ(plan.cascades.size(), 1u);
    EXPECT_TRUE(plan.sceneCentred);
}

TEST(LpvCascades, AutoIterationsFollowTheCellCount) {
    lpv::Aabb room = box(glm::vec3(0.0f), glm::vec3(4.0f, 3.0f, 4.0f));
    lpv::Config coarse, fine;
    coarse.lpvCells = 16;
    fine.lpvCells = 64;
    int coarseSteps = lpv::planLpvCascades(coarse, room, {2.0f, 1.5f, 12.0f}, kForward).cascades[0].iterations;
    int fineSteps = lpv::planLpvCascades(fine, room, {2.0f, 1.5f, 12.0f}, kForward).cascades[0].iterations;
    EXPECT_EQ(coarseSteps, 14);  // 4 m in cells of 4 * 16/14 / 16 m
    EXPECT_EQ(fineSteps, 62);
}

TEST(LpvCascades, EmptySceneIsAnInputError) {
    lpv::Config config;
    EXPECT_THROW(lpv::planLpvCascades(config, lpv::Aabb{}, glm::vec3(0.0f), kForward), lpv::InputError);
}

// ---- multiple bounces by enclosure (lpv.multiple_bounces = auto)

namespace {

// A scene of axis-aligned unit-cube faces (indices into kCubeFaces: -x, +x, -y, +y, -z, +z).
lpv::Scene cubeFaces(std::initializer_list<int> faces) {
    lpv::Scene scene;
    for (int face : faces) {
        int axis = face / 2;
        float at = face % 2 == 0 ? -1.0f : 1.0f;
        uint32_t base = uint32_t(scene.vertices.size());
        for (int corner = 0; corner < 4; ++corner) {
            glm::vec3 p(0.0f);
            p[axis] = at;
            p[(axis + 1) % 3] = (corner & 1) ? 1.0f : -1.0f;
            p[(axis + 2) % 3] = (corner & 2) ? 1.0f : -1.0f;
            gpu::Vertex v{};
            v.position = p;
            scene.vertices.push_back(v);
            scene.bounds.extend(p);
        }
        for (uint32_t i : {0u, 1u, 2u, 1u, 3u, 2u}) scene.indices.push_back(base + i);
    }
    scene.worldFromObject.push_back(glm::mat4(1.0f));
    scene.draws.push_back({.firstIndex = 0, .indexCount = uint32_t(scene.indices.size())});
    return scene;
}

}  // namespace

TEST(LpvCascades, EnclosureOfClosedOpenAndFlatScenes) {
    const float closed = lpv::sceneEnclosure(cubeFaces({0, 1, 2, 3, 4, 5}));
    const float noLid = lpv::sceneEnclosure(cubeFaces({0, 1, 2, 4, 5}));
    const float floorAndWall = lpv::sceneEnclosure(cubeFaces({2, 0}));
    const float floorOnly = lpv::sceneEnclosure(cubeFaces({2}));
    std::printf("enclosure: closed cube %.3f, without its lid %.3f, floor and one wall %.3f, floor alone %.3f\n", closed,
                noLid, floorAndWall, floorOnly);
    EXPECT_EQ(closed, 1.0f);
    // From the centre the lid subtends 1/6 of the sphere; the probes above and below see more or
    // less of it.
    EXPECT_GT(noLid, 0.7f);
    EXPECT_LT(noLid, 0.9f);
    EXPECT_LT(floorAndWall, noLid);
    EXPECT_GT(floorAndWall, 0.2f);
    EXPECT_EQ(floorOnly, 0.0f);  // every probe lies in the plane: a lone plane encloses nothing
    EXPECT_EQ(lpv::sceneEnclosure(lpv::Scene{}), 0.0f);
}

// The probe rays' mean free path is the scene's feature scale: about 0.6 of a closed cube's side
// from inside, and set by the width, not the length, of a long hall.
TEST(LpvCascades, MeanFreePathFollowsTheRoomsWidth) {
    const lpv::SceneRays cube = lpv::sceneRays(cubeFaces({0, 1, 2, 3, 4, 5}));
    lpv::Scene hall = cubeFaces({0, 1, 2, 3, 4, 5});
    for (gpu::Vertex& v : hall.vertices) v.position.z *= 8.0f;  // 2 x 2 x 16
    hall.bounds = lpv::Aabb{};
    for (const gpu::Vertex& v : hall.vertices) hall.bounds.extend(v.position);
    const lpv::SceneRays longHall = lpv::sceneRays(hall);
    std::printf("mean free path: closed cube of side 2 %.3f, hall 2 x 2 x 16 %.3f\n", cube.meanFreePath, longHall.meanFreePath);
    EXPECT_GT(cube.meanFreePath, 1.0f);
    EXPECT_LT(cube.meanFreePath, 1.4f);
    EXPECT_EQ(longHall.enclosure, 1.0f);
    EXPECT_LT(longHall.meanFreePath, 2.0f * cube.meanFreePath);  // 8x the length, not 8x the path
    EXPECT_EQ(lpv::sceneRays(lpv::Scene{}).meanFreePath, 0.0f);
}

TEST(LpvCascades, AutoBouncesFollowTheEnclosure) {
    lpv::Config config;
    EXPECT_EQ(config.lpvMultipleBounces, "auto");
    EXPECT_TRUE(lpv::lpvMultipleBounces(config, 1.0f));
    EXPECT_TRUE(lpv::lpvMultipleBounces(config, lpv::kAutoBouncesEnclosure));
    EXPECT_FALSE(lpv::lpvMultipleBounces(config, 0.5f));
    config.lpvMultipleBounces = "false";
    EXPECT_FALSE(lpv::lpvMultipleBounces(config, 1.0f));
    config.lpvMultipleBounces = "true";
    EXPECT_TRUE(lpv::lpvMultipleBounces(config, 0.0f));
}
