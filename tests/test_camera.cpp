// Tests of the projection conventions (src/scene/camera.h) and of the fitted default camera and
// sun (src/scene/scene_defaults.h). Expected values follow from the conventions, not the code.
#include <gtest/gtest.h>

#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

#include "scene/camera.h"
#include "scene/scene_defaults.h"

namespace {

glm::vec3 ndc(const glm::mat4& clipFromView, const glm::vec3& viewPoint) {
    const glm::vec4 clip = clipFromView * glm::vec4(viewPoint, 1.0f);
    EXPECT_GT(clip.w, 0.0f);
    return glm::vec3(clip) / clip.w;
}

constexpr float kYfov = 0.8f, kAspect = 16.0f / 9.0f, kNear = 0.1f, kFar = 100.0f;

TEST(Camera, OpticalAxisProjectsToImageCentre) {
    const glm::mat4 p = lpv::clipFromViewPerspective(kYfov, kAspect, kNear, kFar);
    for (float d : {0.5f, 3.0f, 50.0f}) {
        const glm::vec3 n = ndc(p, {0, 0, -d});  // glTF: the view looks down -Z
        EXPECT_NEAR(n.x, 0.0f, 1e-6f);
        EXPECT_NEAR(n.y, 0.0f, 1e-6f);
    }
}

TEST(Camera, VerticalFovReachesTopEdgeWithVulkanYDown) {
    const glm::mat4 p = lpv::clipFromViewPerspective(kYfov, kAspect, kNear, kFar);
    const float d = 7.0f, h = d * std::tan(0.5f * kYfov);
    // Vulkan: y/w = -1 is the top row of the image, so a point above the axis gets y/w = -1.
    EXPECT_NEAR(ndc(p, {0, h, -d}).y, -1.0f, 1e-5f);
    EXPECT_NEAR(ndc(p, {0, -h, -d}).y, 1.0f, 1e-5f);
    // Horizontal half-angle: tan(hfov / 2) = aspect * tan(yfov / 2); +X is the right edge.
    EXPECT_NEAR(ndc(p, {h * kAspect, 0, -d}).x, 1.0f, 1e-5f);
    EXPECT_NEAR(ndc(p, {-h * kAspect, 0, -d}).x, -1.0f, 1e-5f);
}

TEST(Camera, DepthIsZeroAtNearAndOneAtFar) {
    const glm::mat4 p = lpv::clipFromViewPerspective(kYfov, kAspect, kNear, kFar);
    EXPECT_NEAR(ndc(p, {0, 0, -kNear}).z, 0.0f, 1e-6f);
    EXPECT_NEAR(ndc(p, {0, 0, -kFar}).z, 1.0f, 1e-6f);
    const float mid = ndc(p, {0, 0, -1.0f}).z;
    EXPECT_GT(mid, 0.0f);
    EXPECT_LT(mid, 1.0f);
    // Infinite far plane: depth 0 at near, approaching 1 far away.
    const glm::mat4 inf = lpv::clipFromViewPerspective(kYfov, kAspect, kNear, 0.0f);
    EXPECT_NEAR(ndc(inf, {0, 0, -kNear}).z, 0.0f, 1e-6f);
    EXPECT_NEAR(ndc(inf, {0, 0, -1e5f}).z, 1.0f, 1e-5f);
    EXPECT_LT(ndc(inf, {0, 0, -1e5f}).z, 1.0f);
}

TEST(Camera, OrthographicMapsBoxToClipVolume) {
    const glm::mat4 p = lpv::clipFromViewOrthographic(-2.0f, 6.0f, -1.0f, 3.0f, 0.5f, 20.0f);
    const glm::vec3 topRightNear = ndc(p, {6, 3, -0.5f});
    EXPECT_NEAR(topRightNear.x, 1.0f, 1e-6f);
    EXPECT_NEAR(topRightNear.y, -1.0f, 1e-6f);  // top = -1, as for the perspective
    EXPECT_NEAR(topRightNear.z, 0.0f, 1e-6f);
    const glm::vec3 bottomLeftFar = ndc(p, {-2, -1, -20.0f});
    EXPECT_NEAR(bottomLeftFar.x, -1.0f, 1e-6f);
    EXPECT_NEAR(bottomLeftFar.y, 1.0f, 1e-6f);
    EXPECT_NEAR(bottomLeftFar.z, 1.0f, 1e-6f);
}

TEST(Camera, SphereFrustumCulling) {
    // A camera at (5, 2, 0) turned 90 degrees left (about +Y): it looks down world -X.
    const glm::mat4 worldFromView =
        glm::rotate(glm::translate(glm::mat4(1.0f), {5, 2, 0}), glm::radians(90.0f), glm::vec3(0, 1, 0));
    const glm::mat4 clipFromWorld =
        lpv::clipFromViewPerspective(kYfov, 1.0f, kNear, kFar) * glm::inverse(worldFromView);
    const lpv::Frustum f = lpv::extractFrustumPlanes(clipFromWorld);
    EXPECT_TRUE(lpv::sphereInFrustum(f, {-5, 2, 0}, 0.5f));    // 10 m ahead
    EXPECT_FALSE(lpv::sphereInFrustum(f, {15, 2, 0}, 0.5f));   // 10 m behind
    EXPECT_TRUE(lpv::sphereInFrustum(f, {5, 2, 0}, 0.5f));     // straddles the near plane
    EXPECT_FALSE(lpv::sphereInFrustum(f, {-100, 2, 0}, 0.5f)); // beyond the far plane (105 m)
    EXPECT_TRUE(lpv::sphereInFrustum(f, {-100, 2, 0}, 6.0f));  // ... but reaching into it
    // 10 m ahead the half-height of the view is 10 tan(0.4) = 4.23 m.
    EXPECT_FALSE(lpv::sphereInFrustum(f, {-5, 2 + 6.0f, 0}, 1.0f));  // above the top plane
    EXPECT_TRUE(lpv::sphereInFrustum(f, {-5, 2 + 4.8f, 0}, 1.0f));   // overlaps the top plane
    EXPECT_FALSE(lpv::sphereInFrustum(f, {-5, 2, 6.0f}, 1.0f));      // off to the side
    // Plane normals are unit length, so distances are metres.
    for (const glm::vec4& plane : f.planes) EXPECT_NEAR(glm::length(glm::vec3(plane)), 1.0f, 1e-4f);
}

TEST(Camera, InfiniteFarPlaneAcceptsDistantSpheres) {
    const lpv::Frustum f = lpv::extractFrustumPlanes(lpv::clipFromViewPerspective(kYfov, 1.0f, kNear, 0.0f));
    EXPECT_TRUE(lpv::sphereInFrustum(f, {0, 0, -1e6f}, 1.0f));
    EXPECT_FALSE(lpv::sphereInFrustum(f, {0, 0, 10.0f}, 1.0f));
}

lpv::Scene boxScene() {
    lpv::Scene scene;
    scene.sourcePath = "box.gltf";
    scene.bounds.extend(glm::vec3(-3, -1, -2));
    scene.bounds.extend(glm::vec3(5, 4, 1));
    return scene;
}

TEST(SceneDefaults, FittedCameraSeesEveryCornerOfTheBounds) {
    for (float aspect : {16.0f / 9.0f, 1.0f, 0.5f}) {
        SCOPED_TRACE(aspect);
        lpv::Scene scene = boxScene();
        lpv::Config config;
        lpv::addDefaultCameraAndLights(scene, config, aspect);
        ASSERT_EQ(scene.cameras.size(), 1u);
        const lpv::Camera& camera = scene.cameras[0];
        EXPECT_NEAR(camera.yfov, glm::radians(config.fitFovDeg), 1e-6f);
        const glm::mat4 clipFromWorld = lpv::clipFromViewPerspective(camera.yfov, aspect, camera.znear, camera.zfar) *
                                        glm::inverse(camera.worldFromView);
        for (int i = 0; i < 8; ++i) {
            const glm::vec3 corner((i & 1) ? 5 : -3, (i & 2) ? 4 : -1, (i & 4) ? 1 : -2);
            const glm::vec4 clip = clipFromWorld * glm::vec4(corner, 1.0f);
            ASSERT_GT(clip.w, 0.0f);
            EXPECT_LE(std::fabs(clip.x / clip.w), 1.0f) << i;
            EXPECT_LE(std::fabs(clip.y / clip.w), 1.0f) << i;
            EXPECT_GE(clip.z / clip.w, 0.0f) << i;
            EXPECT_LE(clip.z / clip.w, 1.0f) << i;
        }
        // It looks at the centre, from in front (+Z) and slightly above, with +Y up.
        const glm::vec4 centre = clipFromWorld * glm::vec4(scene.bounds.center(), 1.0f);
        EXPECT_NEAR(centre.x / centre.w, 0.0f, 1e-4f);
        EXPECT_NEAR(centre.y / centre.w, 0.0f, 1e-4f);
        const glm::vec3 eye(camera.worldFromView[3]);
        EXPECT_GT(eye.z, scene.bounds.max.z);
        EXPECT_GT(eye.y, scene.bounds.center().y);
        EXPECT_GT(camera.worldFromView[1].y, 0.9f);
        EXPECT_EQ(scene.warnings.size(), 2u);  // one for the camera, one for the sun
    }
}

TEST(SceneDefaults, SunDirectionFromElevationAndAzimuth) {
    struct Case {
        float elevation, azimuth;
        glm::vec3 direction;  // from the sun to the scene
    };
    for (const Case& c : {Case{90, 0, {0, -1, 0}}, Case{0, 0, {0, 0, -1}}, Case{0, 90, {-1, 0, 0}},
                          Case{45, 180, {0, -std::sqrt(0.5f), std::sqrt(0.5f)}}}) {
        lpv::Scene scene = boxScene();
        lpv::Config config;
        config.sunElevationDeg = c.elevation;
        config.sunAzimuthDeg = c.azimuth;
        config.sunIlluminance = 7.5f;
        config.sunColor = {1.0f, 0.9f, 0.8f};
        lpv::addDefaultCameraAndLights(scene, config, 1.0f);
        ASSERT_EQ(scene.lights.size(), 1u);
        const lpv::Light& sun = scene.lights[0];
        EXPECT_EQ(sun.type, lpv::LightType::Directional);
        EXPECT_NEAR(glm::length(sun.direction - c.direction), 0.0f, 1e-5f) << c.elevation << " " << c.azimuth;
        EXPECT_FLOAT_EQ(sun.intensity, 7.5f);
        EXPECT_EQ(sun.color, glm::vec3(1.0f, 0.9f, 0.8f));
    }
}

TEST(SceneDefaults, ExistingCameraAndLightsAreKept) {
    lpv::Scene scene = boxScene();
    scene.cameras.push_back(lpv::Camera{});
    scene.lights.push_back(lpv::Light{});
    lpv::addDefaultCameraAndLights(scene, lpv::Config{}, 1.0f);
    EXPECT_EQ(scene.cameras.size(), 1u);
    EXPECT_EQ(scene.lights.size(), 1u);
    EXPECT_TRUE(scene.warnings.empty());
}

}  // namespace
