// Config: defaults, the shipped config files, --set parsing of every type, and every error
// path (the message must name the file and/or the key).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <string>

#include <nlohmann/json.hpp>

#include "config/config.h"
#include "core/json_limits.h"

#include "test_support.h"

using lpv::test::errorOf;

namespace {

// configs/ sits next to scenes/ at the repository root.
const std::filesystem::path kConfigsDir =
    (std::filesystem::path(LPV_SCENES_DIR) / "..").lexically_normal() / "configs";

class ConfigFileTest : public ::testing::Test {
protected:
    void SetUp() override {
        dir = std::filesystem::temp_directory_path() /
              ("lpv_config_test_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + "_" +
               ::testing::UnitTest::GetInstance()->current_test_info()->name());
        std::filesystem::create_directories(dir);
    }
    void TearDown() override { std::filesystem::remove_all(dir); }

    std::string write(const std::string& name, const std::string& text) {
        std::string path = (dir / name).string();
        std::ofstream(path) << text;
        return path;
    }

    std::filesystem::path dir;
};


bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

std::string overrideError(const std::string& keyEqualsValue) {
    lpv::Config config;
    return errorOf([&] { lpv::applyOverride(config, keyEqualsValue); });
}

}  // namespace

TEST(Config, KeysAreUniqueDottedAndInDeclarationOrder) {
    std::vector<std::string> keys = lpv::configKeys();
    EXPECT_EQ(keys.size(), 114u);
    EXPECT_EQ(keys.front(), "render.width");
    EXPECT_EQ(keys.back(), "lpv.debug_slice");
    std::set<std::string> unique(keys.begin(), keys.end());
    EXPECT_EQ(unique.size(), keys.size());
    for (const std::string& key : keys) {
        EXPECT_NE(key.find('.'), std::string::npos) << key;
    }
}

TEST(Config, ToJsonHasEveryKeyWithDefaults) {
    nlohmann::json json = lpv::configToJson(lpv::Config{});
    EXPECT_EQ(json.size(), lpv::configKeys().size());
    for (const std::string& key : lpv::configKeys()) {
        EXPECT_TRUE(json.contains(key)) << key;
    }
    EXPECT_EQ(json["render.width"], 640);
    EXPECT_EQ(json["render.frustum_culling"], true);
    EXPECT_EQ(json["tonemap.operator"], "filmic_hejl");
    // Floats serialise through their shortest decimal form.
    EXPECT_EQ(json["shadow.depth_bias"].dump(), "0.0015");
    EXPECT_EQ(json["sun.color"], nlohmann::json::array({1.0, 1.0, 1.0}));
    EXPECT_NO_THROW(lpv::validateConfig(lpv::Config{}));
}

TEST(Config, DefaultFileEqualsDefaultStruct) {
    const std::string path = (kConfigsDir / "default.json").string();
    // Every key is present in the file, and nothing else.
    nlohmann::json raw = nlohmann::json::parse(std::ifstream(path));
    std::set<std::string> fileKeys;
    for (const auto& item : raw.items()) {
        fileKeys.insert(item.key());
    }
    std::vector<std::string> keys = lpv::configKeys();
    EXPECT_EQ(fileKeys, std::set<std::string>(keys.begin(), keys.end()));

    // Loading it onto a config with every value changed must give back the defaults.
    lpv::Config changed;
    lpv::applyConfigFile(changed, (kConfigsDir / "quality.json").string());
    for (const char* set : {"render.frames=7", "render.warmup=3", "render.camera=2", "render.frustum_culling=false",
                            "render.debug_view=depth", "camera.fit_fov_deg=20", "sun.elevation_deg=1",
                            "sun.azimuth_deg=2", "sun.illuminance=3", "sun.color=0.5,0.5,0.5",
                            "shadow.depth_bias=0.5", "shadow.normal_offset=9", "tonemap.operator=linear",
                            "tonemap.exposure_mode=manual", "tonemap.exposure_ev=2", "tonemap.key=1",
                            "tonemap.white_point=2", "tonemap.saturation=0.5"}) {
        lpv::applyOverride(changed, set);
    }
    lpv::applyConfigFile(changed, path);
    EXPECT_EQ(lpv::configToJson(changed), lpv::configToJson(lpv::Config{}));
}

TEST(Config, PresetsLoadAndValidate) {
    lpv::Config preview;
    lpv::applyConfigFile(preview, (kConfigsDir / "preview.json").string());
    lpv::validateConfig(preview);
    EXPECT_EQ(preview.width, 320u);
    EXPECT_EQ(preview.height, 180u);
    lpv::Config quality;
    lpv::applyConfigFile(quality, (kConfigsDir / "quality.json").string());
    lpv::validateConfig(quality);
    EXPECT_LT(preview.shadowResolution, lpv::Config{}.shadowResolution);
    EXPECT_GT(quality.shadowResolution, lpv::Config{}.shadowResolution);
    EXPECT_GT(quality.shadowPcfRadius, lpv::Config{}.shadowPcfRadius);
}

TEST_F(ConfigFileTest, FileOverridesOnlyItsKeys) {
    lpv::Config config;
    lpv::applyConfigFile(config, write("a.json", R"({"render.width": 800, "sun.color": [0.5, 2, 3],
        "tonemap.operator": "reinhard", "render.frustum_culling": false, "sun.azimuth_deg": -45.5,
        "render.height": 600.0})"));
    EXPECT_EQ(config.width, 800u);
    EXPECT_EQ(config.height, 600u);  // integral float accepted for an integer key
    EXPECT_EQ(config.sunColor, glm::vec3(0.5f, 2.0f, 3.0f));
    EXPECT_EQ(config.tonemapOperator, "reinhard");
    EXPECT_FALSE(config.frustumCulling);
    EXPECT_FLOAT_EQ(config.sunAzimuthDeg, -45.5f);
    EXPECT_EQ(config.shadowResolution, 1024u);  // untouched
}

TEST(ConfigOverride, EveryType) {
    lpv::Config config;
    lpv::applyOverride(config, "render.width=1280");
    lpv::applyOverride(config, "render.camera=3");
    lpv::applyOverride(config, "shadow.depth_bias=0.25");
    lpv::applyOverride(config, "tonemap.exposure_ev=-2.5");
    lpv::applyOverride(config, "render.frustum_culling=false");
    lpv::applyOverride(config, "render.debug_view=normal");
    lpv::applyOverride(config, "sun.color=0.1,0.2,0.3");
    EXPECT_EQ(config.width, 1280u);
    EXPECT_EQ(config.cameraIndex, 3);
    EXPECT_FLOAT_EQ(config.shadowDepthBias, 0.25f);
    EXPECT_FLOAT_EQ(config.exposureEv, -2.5f);
    EXPECT_FALSE(config.frustumCulling);
    EXPECT_EQ(config.debugView, "normal");
    EXPECT_EQ(config.sunColor, glm::vec3(0.1f, 0.2f, 0.3f));
    lpv::applyOverride(config, "render.frustum_culling=1");
    EXPECT_TRUE(config.frustumCulling);
    lpv::applyOverride(config, "render.frustum_culling=0");
    EXPECT_FALSE(config.frustumCulling);
    lpv::applyOverride(config, "render.frustum_culling=true");
    EXPECT_TRUE(config.frustumCulling);
    lpv::applyOverride(config, "tonemap.white_point=0.01");  // the bound itself is inside
    EXPECT_NO_THROW(lpv::validateConfig(config));
}

// Uncharted 2's curve is positive for x > 0 only when E < C F: the keys are checked together.
TEST(Config, HableToeNumeratorMustStayBelowAngleTimesDenominator) {
    lpv::Config config;
    lpv::applyOverride(config, "tonemap.hable_toe_numerator=0.029");  // C F = 0.03
    EXPECT_NO_THROW(lpv::validateConfig(config));
    lpv::applyOverride(config, "tonemap.hable_toe_numerator=0.05");
    EXPECT_EQ(errorOf([&] { lpv::validateConfig(config); }),
              "tonemap.hable_toe_numerator = 0.05 must be below hable_linear_angle x hable_toe_denominator = 0.03 (else the "
              "Uncharted 2 curve is not positive)");
}

TEST_F(ConfigFileTest, UnreadableFile) {
    lpv::Config config;
    std::string missing = (dir / "missing.json").string();
    EXPECT_EQ(errorOf([&] { lpv::applyConfigFile(config, missing); }), missing + ": cannot open");
    EXPECT_EQ(errorOf([&] { lpv::applyConfigFile(config, dir.string()); }), dir.string() + ": cannot open");
}

TEST_F(ConfigFileTest, MalformedJsonNamesFileAndLine) {
    lpv::Config config;
    std::string path = write("bad.json", "{\n  \"render.width\": 800,\n  \"render.height\": \n}\n");
    std::string message = errorOf([&] { lpv::applyConfigFile(config, path); });
    EXPECT_TRUE(contains(message, path + ": malformed JSON at line 4: ")) << message;
    EXPECT_EQ(message.find('\n'), std::string::npos);
    EXPECT_EQ(config.width, 640u);
}

TEST_F(ConfigFileTest, TopLevelMustBeAnObject) {
    lpv::Config config;
    std::string path = write("array.json", "[1, 2]");
    std::string message = errorOf([&] { lpv::applyConfigFile(config, path); });
    EXPECT_TRUE(contains(message, path + ": expected a flat JSON object")) << message;
    std::string nested = write("nested.json", R"({"render": {"width": 10}})");
    message = errorOf([&] { lpv::applyConfigFile(config, nested); });
    EXPECT_TRUE(contains(message, nested + ": key 'render' holds an object")) << message;
}

TEST_F(ConfigFileTest, UnknownKeySuggestsClosest) {
    lpv::Config config;
    std::string path = write("typo.json", R"({"render.widht": 100})");
    EXPECT_EQ(errorOf([&] { lpv::applyConfigFile(config, path); }),
              path + ": unknown key 'render.widht' (did you mean 'render.width'?)");
    EXPECT_EQ(overrideError("shadow.pcf=2"), "--set: unknown key 'shadow.pcf' (did you mean 'shadow.pcf_radius'?)");
}

TEST_F(ConfigFileTest, WrongTypeNamesKey) {
    lpv::Config config;
    std::string path = write("type.json", R"({"render.width": "wide"})");
    EXPECT_EQ(errorOf([&] { lpv::applyConfigFile(config, path); }),
              path + ": render.width must be an integer, got \"wide\"");
    path = write("bool.json", R"({"render.frustum_culling": 1})");
    EXPECT_TRUE(contains(errorOf([&] { lpv::applyConfigFile(config, path); }), "render.frustum_culling must be a boolean"));
    path = write("vec.json", R"({"sun.color": [1, 2]})");
    EXPECT_TRUE(contains(errorOf([&] { lpv::applyConfigFile(config, path); }), "sun.color must be an array of 3 numbers"));
    path = write("str.json", R"({"tonemap.operator": 3})");
    EXPECT_TRUE(contains(errorOf([&] { lpv::applyConfigFile(config, path); }), "tonemap.operator must be a string"));
    path = write("float.json", R"({"tonemap.key": true})");
    EXPECT_TRUE(contains(errorOf([&] { lpv::applyConfigFile(config, path); }), "tonemap.key must be a number"));
}

TEST_F(ConfigFileTest, OutOfRangeNamesKeyAndRange) {
    lpv::Config config;
    std::string path = write("range.json", R"({"render.width": 20000})");
    EXPECT_EQ(errorOf([&] { lpv::applyConfigFile(config, path); }),
              path + ": render.width = 20000 is out of range [1, 16384]");
    path = write("color.json", R"({"sun.color": [1, 2000, 1]})");
    EXPECT_TRUE(contains(errorOf([&] { lpv::applyConfigFile(config, path); }), "sun.color = [1,2000,1] is out of range [0, 1000]"));
    EXPECT_EQ(overrideError("sun.illuminance=2e6"), "--set: sun.illuminance = 2000000.0 is out of range [0, 1000000]");
    EXPECT_EQ(overrideError("tonemap.key=0"), "--set: tonemap.key = 0 is out of range [0.001, 10]");
    // A bad file leaves the config as it was, even for keys before the bad one.
    path = write("partial.json", R"({"render.height": 100, "render.width": 0})");
    EXPECT_THROW(lpv::applyConfigFile(config, path), lpv::InputError);
    EXPECT_EQ(config.height, 360u);
}

TEST(ConfigOverride, IntegersRejectFractionsAndNegatives) {
    EXPECT_EQ(overrideError("render.width=-5"), "--set: render.width = -5 is out of range [1, 16384]");
    EXPECT_EQ(overrideError("render.warmup=-1"), "--set: render.warmup = -1 is out of range [0, 100000]");
    EXPECT_EQ(overrideError("render.width=1.5"), "--set: render.width = 1.5 is not an integer");
    EXPECT_EQ(overrideError("render.width=12abc"), "--set: render.width expects an integer, got '12abc'");
    EXPECT_EQ(overrideError("render.width=99999999999999999999"),
              "--set: render.width = 1e+20 is out of range [1, 16384]");
}

TEST(ConfigOverride, MalformedValues) {
    EXPECT_EQ(overrideError("render.width"), "--set 'render.width': expected key=value");
    EXPECT_EQ(overrideError("=5"), "--set '=5': expected key=value");
    EXPECT_TRUE(contains(overrideError("render.frustum_culling=yes"), "render.frustum_culling expects true, false, 1 or 0"));
    EXPECT_TRUE(contains(overrideError("sun.color=1,2"), "sun.color expects three numbers"));
    EXPECT_TRUE(contains(overrideError("sun.color=1,2,3,4"), "sun.color expects three numbers"));
    EXPECT_TRUE(contains(overrideError("sun.color=1,x,3"), "sun.color expects three numbers"));
    EXPECT_TRUE(contains(overrideError("tonemap.key=nan"), "tonemap.key expects a number"));
    EXPECT_TRUE(contains(overrideError("tonemap.key="), "tonemap.key expects a number"));
}

TEST(ConfigOverride, UnknownEnumListsAllowedValues) {
    EXPECT_EQ(overrideError("tonemap.exposure_mode=sometimes"),
              "--set: tonemap.exposure_mode = \"sometimes\" is not one of: auto, manual");
    std::string message = overrideError("render.debug_view=sparkles");
    EXPECT_TRUE(contains(message, "render.debug_view")) << message;
    EXPECT_TRUE(contains(message, "final, albedo, normal, depth, diffuse_light, specular_light")) << message;
}

TEST(Config, LowResolutionResolveIsRefusedWithTheBentCone) {
    lpv::Config config;
    lpv::applyOverride(config, "lpv.resolve_resolution=half");
    EXPECT_NO_THROW(lpv::validateConfig(config));
    lpv::applyOverride(config, "gi.method=lpv+ssdo+bentcone");
    try {
        lpv::validateConfig(config);
        ADD_FAILURE() << "lpv+ssdo+bentcone with a half-resolution resolve was accepted";
    } catch (const lpv::InputError& e) {
        EXPECT_NE(e.text.find("lpv.resolve_resolution"), std::string::npos) << e.text;
    }
    EXPECT_THROW(lpv::applyOverride(config, "lpv.resolve_resolution=eighth"), lpv::InputError);
}

TEST(ConfigGiMethod, EveryMethodNamesItsParts) {
    using lpv::GiOcclusion;
    EXPECT_FALSE(lpv::parseGiMethod("none").lpv);
    EXPECT_FALSE(lpv::parseGiMethod("none").ambient);
    EXPECT_TRUE(lpv::parseGiMethod("ambient").ambient);
    EXPECT_EQ(lpv::parseGiMethod("ambient").occlusion, GiOcclusion::None);
    EXPECT_EQ(lpv::parseGiMethod("ssao").occlusion, GiOcclusion::Ssao);
    EXPECT_FALSE(lpv::parseGiMethod("ssdo").lpv);
    EXPECT_FALSE(lpv::parseGiMethod("lpv").ambient);
    EXPECT_EQ(lpv::parseGiMethod("lpv+ssao").occlusion, GiOcclusion::Ssao);
    EXPECT_TRUE(lpv::parseGiMethod("lpv+ssdo").lpv);
    EXPECT_FALSE(lpv::parseGiMethod("lpv+ssdo").bentCone);
    EXPECT_TRUE(lpv::parseGiMethod("lpv+ssdo+bentcone").bentCone);
    EXPECT_EQ(lpv::parseGiMethod("lpv+ssdo+bentcone").occlusion, GiOcclusion::Ssdo);
    EXPECT_THROW(lpv::parseGiMethod("ssdo+lpv"), lpv::InputError);
    EXPECT_EQ(lpv::ssdoResolutionFactor("full"), 1u);
    EXPECT_EQ(lpv::ssdoResolutionFactor("half"), 2u);
    EXPECT_EQ(lpv::ssdoResolutionFactor("quarter"), 4u);
}

TEST(ConfigValidate, ChecksStoredValuesAgainstTheirKeys) {
    lpv::Config config;
    config.width = 0;
    EXPECT_EQ(errorOf([&] { lpv::validateConfig(config); }), "render.width = 0 is out of range [1, 16384]");
    config = lpv::Config{};
    config.tonemapOperator = "aces";
    EXPECT_TRUE(contains(errorOf([&] { lpv::validateConfig(config); }), "tonemap.operator"));
    config = lpv::Config{};
    config.width = 16384;
    config.height = 16384;
    EXPECT_NO_THROW(lpv::validateConfig(config));
}

// The GI method list lives in one place, the gi.method key: every name it allows is a method
// parseGiMethod knows (and `lpv methods` prints the same list; tests/python/test_sweep.py checks
// the sweep harness against it).
TEST(Config, EveryAllowedGiMethodParses) {
    const std::vector<std::string> methods = lpv::allowedValues("gi.method");
    ASSERT_GE(methods.size(), 9u);
    for (const std::string& name : methods) EXPECT_NO_THROW(lpv::parseGiMethod(name)) << name;
    EXPECT_THROW(lpv::parseGiMethod("not_a_method"), lpv::InputError);
    EXPECT_FALSE(lpv::allowedValues("render.debug_view").empty());
    EXPECT_TRUE(lpv::allowedValues("render.width").empty());
    EXPECT_THROW(lpv::allowedValues("no.such_key"), lpv::InputError);
}

// Brackets inside strings (escaped quotes included) do not count; the count stops past the limit.
TEST(Config, JsonNestingDepthCountsOnlyStructure) {
    EXPECT_EQ(lpv::jsonNestingDepth(R"({"a": [1, {"b": []}]})"), 4u);
    EXPECT_EQ(lpv::jsonNestingDepth(R"({"a": "[[[[{{{{", "b": "\"[["})"), 1u);
    EXPECT_EQ(lpv::jsonNestingDepth("1"), 0u);
    EXPECT_EQ(lpv::jsonNestingDepth(std::string(100000, '['), 512), 513u);
}

// lpv.multiple_bounces is "auto", "true" or "false"; files may also give a JSON boolean, as they
// did when the key was a boolean.
TEST_F(ConfigFileTest, MultipleBouncesTakesAutoOrABoolean) {
    lpv::Config config;
    EXPECT_EQ(config.lpvMultipleBounces, "auto");
    lpv::applyConfigFile(config, write("on.json", R"({"lpv.multiple_bounces": true})"));
    EXPECT_EQ(config.lpvMultipleBounces, "true");
    lpv::applyConfigFile(config, write("off.json", R"({"lpv.multiple_bounces": false})"));
    EXPECT_EQ(config.lpvMultipleBounces, "false");
    lpv::applyConfigFile(config, write("auto.json", R"({"lpv.multiple_bounces": "auto"})"));
    EXPECT_EQ(config.lpvMultipleBounces, "auto");
    lpv::applyOverride(config, "lpv.multiple_bounces=true");
    EXPECT_EQ(config.lpvMultipleBounces, "true");
    EXPECT_EQ(overrideError("lpv.multiple_bounces=sometimes"),
              "--set: lpv.multiple_bounces = \"sometimes\" is not one of: auto, true, false");
    std::string message = errorOf([&] { lpv::applyConfigFile(config, write("number.json", R"({"lpv.multiple_bounces": 1})")); });
    EXPECT_TRUE(contains(message, "a string or a boolean")) << message;
}

// Found by fuzzing (scripts/fuzz.sh config): a --set value with invalid UTF-8 ended in
// std::terminate when the error message showed it; it is shown with replacement characters.
TEST(ConfigOverride, InvalidUtf8ValueIsAnInputError) {
    const std::string value = "gi.method=lpv+ssdo\xdd";
    std::string message = overrideError(value);
    EXPECT_TRUE(contains(message, "gi.method")) << message;
    EXPECT_TRUE(contains(message, "is not one of")) << message;
}

TEST_F(ConfigFileTest, InvalidUtf8StringAndHugeNumberNameTheFile) {
    lpv::Config config;
    std::string utf8 = errorOf([&] { lpv::applyConfigFile(config, write("utf8.json", "{\"gi.method\": \"lpv\xdd\"}")); });
    EXPECT_TRUE(contains(utf8, "utf8.json")) << utf8;
    std::string huge = errorOf([&] { lpv::applyConfigFile(config, write("huge.json", R"({"render.width": 1e400})")); });
    EXPECT_TRUE(contains(huge, "huge.json")) << huge;
    EXPECT_TRUE(contains(huge, "out of range")) << huge;
}
