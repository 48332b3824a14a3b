// The up-front memory plan (renderer/memory_plan.h): it counts what a Renderer then really
// allocates (every GI method at its defaults, and settings that size each planned item), and a scene or config the device cannot hold is refused with one error line before
// the first allocation.
#include <cstdio>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "config/config.h"
#include "core/input_error.h"
#include "core/vk_resources.h"
#include "render_test_util.h"
#include "renderer/memory_plan.h"
#include "renderer/renderer.h"
#include "scene/gltf_loader.h"
#include "scene/scene_defaults.h"

namespace lpv::test {
namespace {

class MemoryPlanTest : public GpuSuite {};

Scene loadWithDefaults(const std::string& path, Config& config, const std::vector<std::string>& overrides) {
    for (const std::string& o : overrides) applyOverride(config, o);
    validateConfig(config);
    Scene scene = loadGltfScene(path);
    addDefaultCameraAndLights(scene, config, float(config.width) / float(config.height));
    return scene;
}

std::filesystem::path pointLightScene(const std::string& name, int lights) {
    TestScene scene;
    scene.quads.push_back({.corners = {glm::vec3(-2, 0, 2), glm::vec3(2, 0, 2), glm::vec3(2, 0, -2), glm::vec3(-2, 0, -2)}});
    scene.quads.push_back({.corners = {glm::vec3(-2, 0, -2), glm::vec3(2, 0, -2), glm::vec3(2, 2, -2), glm::vec3(-2, 2, -2)},
                           .baseColor = glm::vec3(0.8f, 0.3f, 0.1f)});
    for (int i = 0; i < lights; ++i)
        scene.lights.push_back({.type = LightType::Point, .position = glm::vec3(-1.5f + 3.0f * i / std::max(lights - 1, 1), 1.0f, 0.0f),
                                .intensity = 2.0f});
    scene.cameras.push_back({.eye = {0.0f, 1.5f, 3.0f}, .forward = glm::normalize(glm::vec3(0.0f, -0.4f, -1.0f)), .up = {0, 1, 0}});
    return writeTestScene(scratchDirectory(name), name, scene);
}

TEST_F(MemoryPlanTest, ThePlanCountsWhatTheRendererAllocates) {
    const std::string cornell = std::string(LPV_SCENES_DIR) + "/cornell_box.gltf";
    const std::string textured = std::string(LPV_SCENES_DIR) + "/textured_mask.gltf";
    const std::string points = pointLightScene("memory_plan_points", 3).string();
    struct Case {
        std::string scene;
        std::vector<std::string> overrides;
    };
    std::vector<Case> cases;
    for (const GiMethodInfo& method : giMethods())  // every method at its defaults
        cases.push_back({cornell, {"render.width=96", "render.height=72", "gi.method=" + std::string(method.name)}});
    const std::vector<Case> settings = {
        {cornell, {"render.width=320", "render.height=240"}},
        {cornell, {"render.width=160", "render.height=120", "gi.method=lpv", "lpv.mode=manual", "lpv.cascades=3",
                   "lpv.cells=32", "lpv.rsm_resolution=128", "post.bloom=true", "post.fxaa=true"}},
        {cornell, {"render.width=160", "render.height=120", "gi.method=lpv+ssdo+bentcone", "ssdo.resolution=half",
                   "ssdo.temporal=true"}},
        {cornell, {"render.width=160", "render.height=120", "gi.method=lpv+hbao", "lpv.resolve_resolution=quarter"}},
        {cornell, {"render.width=128", "render.height=96", "gi.method=vpl_gather", "vpl_gather.rsm_resolution=64"}},
        {cornell, {"render.width=128", "render.height=96", "gi.method=radiance_hints"}},
        {cornell, {"render.width=128", "render.height=96", "gi.method=hbao", "shadow.resolution=2048"}},
        {textured, {"render.width=128", "render.height=96", "gi.method=lpv"}},
        {points, {"render.width=128", "render.height=96", "gi.method=lpv", "shadow.point_resolution=512"}},
    };
    cases.insert(cases.end(), settings.begin(), settings.end());
    for (const Case& c : cases) {
        Config config;
        Scene scene = loadWithDefaults(c.scene, config, c.overrides);
        const uint64_t before = liveDeviceLocalBytes();
        Renderer renderer(*ctx_, scene, config);
        const uint64_t allocated = liveDeviceLocalBytes() - before;
        const uint64_t planned = renderer.plannedMemoryBytes();
        std::string label = c.scene.substr(c.scene.find_last_of('/') + 1);
        for (const std::string& o : c.overrides) label += " " + o;
        const double ratio = double(planned) / double(allocated);
        std::printf("[ plan     ] %-100s planned %10llu allocated %10llu ratio %.4f\n", label.c_str(),
                    (unsigned long long)planned, (unsigned long long)allocated, ratio);
        // What the plan leaves out (small uniform-size buffers, the 1x1 placeholders, the
        // driver's alignment) is under 1 % (0.03 % on these cases); it never counts more than is made.
        EXPECT_LE(planned, allocated) << label;
        EXPECT_GT(ratio, 0.99) << label << ": planned " << planned << " bytes, allocated " << allocated;
    }
}

TEST_F(MemoryPlanTest, AFrameLargerThanTheDeviceHeapIsRefusedBeforeAnyAllocation) {
    Config config;
    Scene scene = loadWithDefaults(std::string(LPV_SCENES_DIR) + "/cornell_box.gltf", config,
                                   {"render.width=16384", "render.height=16384", "gi.method=none"});
    const MemoryPlan plan = planRendererMemory(scene, config, {});
    uint64_t heap = 0;
    for (uint32_t i = 0; i < ctx_->memoryProperties.memoryHeapCount; ++i)
        if (ctx_->memoryProperties.memoryHeaps[i].flags & VK_MEMORY_HEAP_DEVICE_LOCAL_BIT)
            heap = std::max<uint64_t>(heap, ctx_->memoryProperties.memoryHeaps[i].size);
    // 16384^2 render targets alone are 15 GiB: more than lavapipe's 2 GiB heap, the device these
    // tests run on (a device with a larger heap fails here, not silently).
    ASSERT_GT(plan.total(), heap) << "this test needs a device-local heap under " << plan.total() << " bytes";
    const uint64_t allocations = liveDeviceAllocations();
    try {
        Renderer renderer(*ctx_, scene, config);
        FAIL() << "a " << plan.total() << "-byte frame was accepted on a " << heap << "-byte heap";
    } catch (const InputError& e) {
        const std::string message = e.what();
        EXPECT_NE(message.find("of device memory, more than the device's"), std::string::npos) << message;
        EXPECT_NE(message.find("render.width x render.height"), std::string::npos) << message;
        EXPECT_EQ(message.find('\n'), std::string::npos) << message;
    }
    EXPECT_EQ(liveDeviceAllocations(), allocations) << "allocations were made before the refusal";
}

TEST_F(MemoryPlanTest, TooManyPointLightsAreRefusedBeforeAnyAllocation) {
    // 342 point lights: 2052 cube faces in one array, over lavapipe's 2048 array layers.
    Config config;
    Scene scene = loadWithDefaults(pointLightScene("memory_plan_many_points", 342).string(), config,
                                   {"render.width=64", "render.height=48", "shadow.point_resolution=64"});
    const uint64_t allocations = liveDeviceAllocations();
    ASSERT_LT(ctx_->properties.limits.maxImageArrayLayers, 2052u);
    try {
        Renderer renderer(*ctx_, scene, config);
        FAIL() << "342 point lights were accepted";
    } catch (const InputError& e) {
        const std::string message = e.what();
        EXPECT_NE(message.find("point-light shadow cube maps"), std::string::npos) << message;
        EXPECT_NE(message.find("2052 array layers"), std::string::npos) << message;
    }
    EXPECT_EQ(liveDeviceAllocations(), allocations) << "allocations were made before the refusal";
}

TEST_F(MemoryPlanTest, ReconfiguringPastTheHeapChangesNothing) {
    Config config;
    Scene scene = loadWithDefaults(std::string(LPV_SCENES_DIR) + "/cornell_box.gltf", config,
                                   {"render.width=64", "render.height=48", "gi.method=none"});
    Renderer renderer(*ctx_, scene, config);
    const uint64_t planned = renderer.plannedMemoryBytes();
    const uint64_t allocations = liveDeviceAllocations();
    Config huge = config;
    huge.width = huge.height = 16384;
    EXPECT_THROW(renderer.reconfigure(huge), InputError);
    EXPECT_EQ(liveDeviceAllocations(), allocations);
    EXPECT_EQ(renderer.plannedMemoryBytes(), planned);
    EXPECT_EQ(renderer.config().width, 64u);
}

}  // namespace
}  // namespace lpv::test
