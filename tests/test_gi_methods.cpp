// The GI method registry and the IndirectLighting interface: every gi.method value the config
// accepts has an entry, every entry but none a factory, and the renderer builds the modules the
// entry's parts name (no second list decides it). Frames render with the validation layer on.
#include <set>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "render_test_util.h"
#include "renderer/lpv_screen_space_gi.h"
#include "scene/gltf_loader.h"
#include "scene/scene_defaults.h"

namespace lpv::test {
namespace {

class GiMethods : public GpuSuite {};

TEST(GiRegistry, EveryMethodButNoneHasAFactoryAndAMemoryPlannerAndNamesAreUnique) {
    std::set<std::string> names;
    for (const GiMethodInfo& method : giMethods()) {
        EXPECT_TRUE(names.insert(std::string(method.name)).second) << method.name;
        EXPECT_EQ(method.create == nullptr, method.name == "none") << method.name;
        EXPECT_EQ(method.planMemory == nullptr, method.name == "none") << method.name;  // memory_plan.h
        EXPECT_FALSE(method.summary.empty()) << method.name;
        EXPECT_EQ(&findGiMethod(std::string(method.name)), &method);
    }
    EXPECT_THROW(findGiMethod("lpv+lpv"), InputError);
}

TEST_F(GiMethods, TheRendererBuildsWhatTheEntryNames) {
    const std::string cornell = std::string(LPV_SCENES_DIR) + "/cornell_box.gltf";
    for (const GiMethodInfo& method : giMethods()) {
        SCOPED_TRACE(std::string(method.name));
        const GiMethod parts = method.parts;
        renderSmallFrame(*ctx_, cornell, {"gi.method=" + std::string(method.name), "render.width=32", "render.height=24"},
                         [&](const Renderer& renderer) {
                             const IndirectLighting* gi = renderer.gi();
                             EXPECT_EQ(gi != nullptr, method.create != nullptr);
                             EXPECT_EQ(renderer.lpv() != nullptr, parts.lpv);
                             EXPECT_EQ(renderer.vplGather() != nullptr, parts.vplGather);
                             const bool screenSpace = parts.ambient || parts.occlusion != GiOcclusion::None;
                             EXPECT_EQ(dynamic_cast<const ScreenSpaceGi*>(gi) != nullptr, screenSpace && !parts.lpv);
                             EXPECT_EQ(dynamic_cast<const LpvScreenSpaceGi*>(gi) != nullptr, screenSpace && parts.lpv);
                             // The stats blocks come from the method: "lpv" with the LPV, "vpl_gather"
                             // with the gather, nothing otherwise.
                             nlohmann::json stats = {{"lpv", nullptr}, {"vpl_gather", nullptr}};
                             if (gi) gi->addStats(stats);
                             EXPECT_EQ(!stats["lpv"].is_null(), parts.lpv);
                             EXPECT_EQ(!stats["vpl_gather"].is_null(), parts.vplGather);
                             if (parts.lpv) {
                                 EXPECT_EQ(stats["lpv"]["transport"], parts.radianceHints ? "radiance_hints" : "propagation");
                             }
                         });
    }
}

// A resize rebuilds the targets, the passes bound to them and the method: the frame after it is
// the frame a renderer made at that size gives, for a grid and a screen-space method together.
TEST_F(GiMethods, ResizeGivesTheFrameOfARendererMadeAtThatSize) {
    Config config;
    applyOverride(config, "render.width=64");
    applyOverride(config, "render.height=48");
    applyOverride(config, "gi.method=lpv+ssdo");
    Scene scene = loadGltfScene(std::string(LPV_SCENES_DIR) + "/cornell_box.gltf");
    addDefaultCameraAndLights(scene, config, 64.0f / 48.0f);

    Renderer resized(*ctx_, scene, config, {"ao"});
    resized.renderFrame(false);
    const HostImage before = resized.readback("hdr");
    resized.resize(40, 30);
    resized.renderFrame(false);
    const HostImage after = resized.readback("hdr");
    const HostImage afterAo = resized.readback("ao");

    config.width = 40;
    config.height = 30;
    Renderer fresh(*ctx_, scene, config, {"ao"});
    fresh.renderFrame(false);
    const HostImage expected = fresh.readback("hdr");
    const HostImage expectedAo = fresh.readback("ao");

    EXPECT_EQ(before.width, 64u);
    ASSERT_EQ(after.width, 40u);
    ASSERT_EQ(after.height, 30u);
    EXPECT_EQ(after.pixels, expected.pixels);
    EXPECT_EQ(afterAo.pixels, expectedAo.pixels);
    double sum = 0.0;
    for (float v : after.pixels) sum += v;
    EXPECT_GT(sum, 0.0);  // a lit frame, not two empty ones
    EXPECT_THROW(resized.resize(0, 30), InputError);
}

}  // namespace
}  // namespace lpv::test
