// The GI method registry and the IndirectLighting interface: every gi.method value the config
// accepts has an entry, every entry but none a factory, and the renderer builds the modules the
// entry's parts name (no second list decides it). Frames render with the validation layer on.
#include <set>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "render_test_util.h"
#include "renderer/lpv_screen_space_gi.h"

namespace lpv::test {
namespace {

class GiMethods : public GpuSuite {};

TEST(GiRegistry, EveryMethodButNoneHasAFactoryAndNamesAreUnique) {
    std::set<std::string> names;
    for (const GiMethodInfo& method : giMethods()) {
        EXPECT_TRUE(names.insert(std::string(method.name)).second) << method.name;
        EXPECT_EQ(method.create == nullptr, method.name == "none") << method.name;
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

}  // namespace
}  // namespace lpv::test
