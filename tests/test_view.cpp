// The interactive app's parts that run without a window: the config key table it builds its
// controls from, Renderer::reconfigure (a live change gives the frame of a renderer made with
// it), the camera controller, view scripts, camera files and the reference comparison. The
// window itself is tested under Xvfb (tests/python/test_view.py).
#include <cmath>
#include <filesystem>
#include <fstream>

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "app/cli.h"
#include "color/color.h"
#include "render_test_util.h"
#include "scene/camera_file.h"
#include "scene/gltf_loader.h"
#include "scene/scene_defaults.h"
#include "test_support.h"
#include "view/camera_controller.h"
#include "view/reference_comparison.h"
#include "view/view_script.h"

namespace lpv::test {
namespace {

namespace fs = std::filesystem;

fs::path scratchDir(const std::string& name) {
    fs::path dir = fs::temp_directory_path() / ("lpv_view_test_" + name);
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

void writeText(const fs::path& path, const std::string& text) { std::ofstream(path) << text; }

TEST(ConfigKeyTable, EveryKeyHasHelpARangeAndAScope) {
    const std::vector<ConfigKeyInfo> keys = configKeyInfos();
    ASSERT_EQ(keys.size(), configKeys().size());
    const std::string help = usageText();
    for (const ConfigKeyInfo& key : keys) {
        SCOPED_TRACE(key.name);
        EXPECT_FALSE(key.help.empty());
        EXPECT_NE(key.scope, KeyScope::None);
        if (key.type == ConfigKeyType::String) {
            EXPECT_EQ(key.range.empty(), key.allowed.empty());
        } else {
            EXPECT_FALSE(key.range.empty());
        }
        if (key.type == ConfigKeyType::Integer || key.type == ConfigKeyType::Float) {
            EXPECT_LT(key.minValue, key.maxValue);
        }
        EXPECT_NE(help.find(key.help), std::string::npos);  // --help prints the same line
    }
}

TEST(ConfigKeyTable, WidestChangeNamesWhatAChangeNeeds) {
    const Config base;
    auto changed = [&](const std::string& assignment) {
        Config next = base;
        applyOverride(next, assignment);
        return widestChange(base, next);
    };
    EXPECT_EQ(widestChange(base, base), KeyScope::None);
    EXPECT_EQ(changed("render.frames=4"), KeyScope::Run);
    EXPECT_EQ(changed("tonemap.exposure_ev=1.5"), KeyScope::Frame);
    EXPECT_EQ(changed("shadow.pcf_radius=2"), KeyScope::Frame);
    EXPECT_EQ(changed("lpv.cells=8"), KeyScope::Resources);
    EXPECT_EQ(changed("gi.method=ssdo"), KeyScope::Resources);
    EXPECT_EQ(changed("material.anisotropy=2"), KeyScope::Scene);
    EXPECT_EQ(changed("sun.elevation_deg=10"), KeyScope::Scene);
    Config two = base;
    applyOverride(two, "tonemap.exposure_ev=1");
    applyOverride(two, "lpv.cells=8");
    EXPECT_EQ(widestChange(base, two), KeyScope::Resources);  // the widest of the two
}

class Reconfigure : public GpuSuite {};

// A live change (the settings panel) gives, from the next frame on, the frame a renderer made
// with the new config gives: Frame keys without rebuilding the GI method, wider keys by
// rebuilding it; a Scene key is refused and changes nothing.
TEST_F(Reconfigure, EachChangeGivesTheFrameOfARendererMadeWithIt) {
    Config config;
    for (const char* o : {"render.width=48", "render.height=32", "gi.method=lpv"}) applyOverride(config, o);
    Scene scene = loadGltfScene(std::string(LPV_SCENES_DIR) + "/cornell_box.gltf");
    addDefaultCameraAndLights(scene, config, 48.0f / 32.0f);
    Renderer live(*ctx_, scene, config);
    live.renderFrame(false);

    struct Change {
        const char* assignment;
        bool rebuildsGi;
    };
    const std::string data = LPV_TEST_DATA_DIR;
    const std::string filmCurve = "tonemap.film_curve=" + data + "/film_curve_sigmoid.txt";
    const std::string lutA = "post.grading_lut=" + data + "/luts/sepia_contrast.cube";
    const std::string lutB = "post.grading_lut_b=" + data + "/luts/affine_warm.cube";
    // Every key a GI method reads per frame is a Frame key, so each of those is here once.
    for (const Change& change : {Change{"tonemap.exposure_ev=1.5", false}, Change{"render.debug_view=albedo", false},
                                 Change{"lpv.cells=8", true}, Change{"lpv.intensity=0.7", false},
                                 Change{"lpv.injection_offset=1", false}, Change{"lpv.grid_snap=false", false},
                                 Change{"gi.method=lpv+ssdo", true}, Change{"lpv.sample_offset=1.2", false},
                                 Change{"lpv.blend=0.4", false}, Change{"ssdo.radius=0.2", false},
                                 Change{"ssdo.bounce_strength=2", false}, Change{"ssdo.samples=8", false},
                                 Change{"render.debug_view=lpv_slice", false},
                                 Change{"lpv.debug_slice=0.3", false}, Change{"lpv.debug_coefficient=2", false},
                                 Change{"render.debug_view=final", false}, Change{"gi.method=radiance_hints", true},
                                 Change{"radiance_hints.sample_offset=0.5", false}, Change{"ambient.enabled=true", true},
                                 Change{"gi.method=ambient", true}, Change{"ambient.intensity=2.5", false},
                                 Change{"gi.method=ssdo", true}, Change{"ambient.intensity=0.5", false},
                                 Change{"ambient.reflections=false", true},
                                 Change{"gi.method=none", true}, Change{"tonemap.operator=drago", false},
                                 Change{"tonemap.key_mode=reinhard", false}, Change{"post.bloom=true", true},
                                 Change{"post.bloom_intensity=0.9", false}, Change{"tonemap.operator=reinhard_devlin", false},
                                 Change{"post.grain_seed=9", false}, Change{"post.grain=true", false},
                                 Change{"tonemap.operator=duiker", false}, Change{filmCurve.c_str(), true},
                                 Change{"post.grading=true", false}, Change{lutA.c_str(), true}, Change{lutB.c_str(), true},
                                 Change{"post.grading_blend=0.3", false}, Change{"post.levels_gamma=1.3", false},
                                 Change{"post.fxaa=true", false}, Change{"post.fxaa_subpixel=0.5", false}}) {
        SCOPED_TRACE(change.assignment);
        applyOverride(config, change.assignment);
        const IndirectLighting* before = live.gi();
        EXPECT_EQ(widestChange(live.config(), config) == KeyScope::Frame, !change.rebuildsGi);  // the table says so too
        live.reconfigure(config);
        EXPECT_EQ(live.config().giMethod, config.giMethod);
        if (!change.rebuildsGi) {
            EXPECT_EQ(live.gi(), before);
        }
        live.renderFrame(false);
        Renderer fresh(*ctx_, scene, config);
        fresh.renderFrame(false);
        EXPECT_EQ(live.readback("hdr").pixels, fresh.readback("hdr").pixels);
        EXPECT_EQ(live.readback("display").pixels, fresh.readback("display").pixels);
    }
    Config sceneChange = config;
    applyOverride(sceneChange, "material.anisotropy=2");
    EXPECT_NE(errorOf([&] { live.reconfigure(sceneChange); }).find("scene"), std::string::npos);
    EXPECT_EQ(live.config().textureAnisotropy, config.textureAnisotropy);
    Config invalid = config;
    invalid.lpvCells = 1000;  // written past the parser: validation still refuses it
    EXPECT_NE(errorOf([&] { live.reconfigure(invalid); }).find("lpv.cells"), std::string::npos);

    // A change whose resources cannot be made (a missing environment map) is refused after the
    // fact: the renderer goes back to the previous config and keeps rendering its frame.
    const HostImage last = live.readback("hdr");
    Config missingSky = config;
    for (const char* o : {"gi.method=ambient", "ambient.enabled=true", "ambient.environment=/nonexistent/sky.exr"})
        applyOverride(missingSky, o);
    EXPECT_NE(errorOf([&] { live.reconfigure(missingSky); }).find("sky.exr"), std::string::npos);
    EXPECT_EQ(live.config().giMethod, config.giMethod);
    live.renderFrame(false);
    EXPECT_EQ(live.readback("hdr").pixels, last.pixels);
}

Camera rolledCamera() {
    Camera camera;
    const glm::mat4 viewFromWorld = glm::lookAt(glm::vec3(1, 2, 5), glm::vec3(0, 1, 0), glm::normalize(glm::vec3(0.3f, 1, 0)));
    camera.worldFromView = glm::inverse(viewFromWorld);
    camera.yfov = 0.7f;
    return camera;
}

Aabb unitBounds() {
    Aabb bounds;
    bounds.extend(glm::vec3(-1, 0, -1));
    bounds.extend(glm::vec3(1, 2, 1));
    return bounds;
}

TEST(CameraControllerTest, AnUnmovedCameraIsTheStartCameraRollIncluded) {
    CameraController controller;
    const Camera start = rolledCamera();
    controller.reset(start, unitBounds());
    controller.update(CameraInput{.seconds = 0.1f});  // no input: no movement
    EXPECT_FALSE(controller.moved());
    EXPECT_EQ(controller.camera().worldFromView, start.worldFromView);
    EXPECT_EQ(controller.camera().zfar, start.zfar);
}

TEST(CameraControllerTest, FlyMovesAtTheSpeedAlongTheViewAndTurnsByThePixels) {
    CameraController controller;
    const Camera start = rolledCamera();
    controller.reset(start, unitBounds());
    const float radius = 0.5f * glm::length(glm::vec3(2, 2, 2));
    EXPECT_NEAR(controller.speed(), 0.2f * radius, 1e-6f);
    const glm::vec3 forward = start.viewDirection();
    controller.update(CameraInput{.move = {0, 0, 1}, .seconds = 2.0f});
    EXPECT_TRUE(controller.moved());
    const glm::vec3 moved = controller.camera().eye() - start.eye();
    EXPECT_NEAR(glm::length(moved), 2.0f * controller.speed(), 1e-4f);
    EXPECT_GT(glm::dot(glm::normalize(moved), forward), 0.9999f);
    // The moved camera looks where the start camera looked (its roll is gone, not its aim).
    EXPECT_GT(glm::dot(controller.camera().viewDirection(), forward), 0.9999f);

    const glm::vec3 before = controller.forward();
    controller.update(CameraInput{.look = {100, 0}, .seconds = 0.016f});
    const float turned = std::acos(std::clamp(glm::dot(glm::normalize(glm::vec2(before.x, before.z)),
                                                       glm::normalize(glm::vec2(controller.forward().x, controller.forward().z))),
                                              -1.0f, 1.0f));
    EXPECT_NEAR(turned, 100 * CameraController::kRadiansPerPixel, 1e-3f);
    const float speed = controller.speed();
    controller.update(CameraInput{.scroll = 2.0f});
    EXPECT_NEAR(controller.speed(), speed * CameraController::kWheelFactor * CameraController::kWheelFactor, 1e-5f);
    for (int i = 0; i < 10; ++i) controller.update(CameraInput{.look = {0, -10000}});  // straight up: clamped short of +Y
    EXPECT_LT(controller.forward().y, 1.0f);
    EXPECT_GT(controller.forward().y, 0.99f);
}

TEST(CameraControllerTest, OrbitTurnsAboutAFixedTarget) {
    CameraController controller;
    const Camera start = rolledCamera();
    controller.reset(start, unitBounds());
    controller.setMode(CameraController::Mode::Orbit);
    // The target: the point ahead of the camera nearest the bounds' centre (0, 1, 0).
    const glm::vec3 f = start.viewDirection();
    const glm::vec3 target = start.eye() + f * glm::dot(glm::vec3(0, 1, 0) - start.eye(), f);
    const float distance = glm::length(target - start.eye());
    controller.update(CameraInput{.look = {300, 80}});
    const glm::vec3 eye = controller.camera().eye();
    EXPECT_NEAR(glm::length(target - eye), distance, 1e-4f);
    EXPECT_GT(glm::dot(controller.camera().viewDirection(), glm::normalize(target - eye)), 0.9999f);
    EXPECT_GT(glm::length(eye - start.eye()), 0.1f * distance);
    controller.update(CameraInput{.scroll = 1.0f});  // closer by the wheel factor
    EXPECT_NEAR(glm::length(target - controller.camera().eye()), distance / CameraController::kWheelFactor, 1e-4f);
}

TEST(ViewScriptTest, ParsesEveryAction) {
    const nlohmann::json script = nlohmann::json::parse(R"({"description": "all of them", "steps": [
        {"frames": 3}, {"set": {"gi.method": "ssdo"}}, {"camera": {"move": [0, 0, 1], "look": [5, -2], "scroll": 1, "seconds": 0.5}},
        {"mode": "orbit"}, {"reset_camera": true}, {"load_camera": "c.json"}, {"save_camera": "d.json"},
        {"save_config": "e.json"}, {"screenshot": "shot"}, {"window_screenshot": "w.png"}, {"reference": "r.exr"},
        {"error_json": "err.json"}, {"compare": "heatmap"}, {"divider": 0.25}, {"panels": false},
        {"record_path": "p.json"}, {"stop_recording": true}, {"path_trace": 16}, {"tab": "Frame"}, {"vsync": false}]})");
    const std::vector<ViewStep> steps = parseViewScript(script, "s.json");
    ASSERT_EQ(steps.size(), 20u);
    EXPECT_EQ(steps[0].frames, 3u);
    EXPECT_EQ(steps[1].values["gi.method"], "ssdo");
    EXPECT_EQ(steps[2].camera.move, glm::vec3(0, 0, 1));
    EXPECT_EQ(steps[2].camera.look, glm::vec2(5, -2));
    EXPECT_EQ(steps[2].camera.seconds, 0.5f);
    EXPECT_EQ(steps[3].text, "orbit");
    EXPECT_EQ(steps[8].kind, ViewStep::Kind::Screenshot);
    EXPECT_EQ(steps[8].text, "shot");
    EXPECT_EQ(steps[12].text, "heatmap");
    EXPECT_EQ(steps[13].number, 0.25f);
    EXPECT_FALSE(steps[14].flag);
    EXPECT_EQ(steps[15].kind, ViewStep::Kind::RecordPath);
    EXPECT_EQ(steps[16].kind, ViewStep::Kind::StopRecording);
    EXPECT_EQ(steps[17].frames, 16u);  // samples per pixel
    EXPECT_EQ(steps[18].text, "Frame");
    EXPECT_EQ(steps[19].kind, ViewStep::Kind::Vsync);
    EXPECT_FALSE(steps[19].flag);
}

TEST(ViewScriptTest, MalformedScriptsNameTheStep) {
    auto error = [](const std::string& text) {
        return errorOf([&] { parseViewScript(nlohmann::json::parse(text), "s.json"); });
    };
    EXPECT_NE(error(R"([1, 2])").find("steps"), std::string::npos);
    EXPECT_NE(error(R"({"steps": [], "speed": 2})").find("unknown key 'speed'"), std::string::npos);
    EXPECT_NE(error(R"({"steps": [{"jump": 1}]})").find("step 0: unknown action 'jump'"), std::string::npos);
    EXPECT_NE(error(R"({"steps": [{"frames": 1, "mode": "fly"}]})").find("one action"), std::string::npos);
    EXPECT_NE(error(R"({"steps": [{"frames": 1}, {"frames": 0}]})").find("step 1.frames"), std::string::npos);
    EXPECT_NE(error(R"({"steps": [{"frames": 1.5}]})").find("integer"), std::string::npos);
    EXPECT_NE(error(R"({"steps": [{"mode": "walk"}]})").find("fly"), std::string::npos);
    EXPECT_NE(error(R"({"steps": [{"camera": {"move": [1, 2]}}]})").find("3 numbers"), std::string::npos);
    EXPECT_NE(error(R"({"steps": [{"camera": {"roll": 1}}]})").find("unknown key 'roll'"), std::string::npos);
    EXPECT_NE(error(R"({"steps": [{"camera": {"seconds": 1e39}}]})").find("finite"), std::string::npos);
    EXPECT_NE(error(R"({"steps": [{"screenshot": ""}]})").find("non-empty path"), std::string::npos);
    EXPECT_NE(error(R"({"steps": [{"divider": 2}]})").find("[0, 1]"), std::string::npos);
    EXPECT_NE(error(R"({"steps": [{"compare": "side"}]})").find("split"), std::string::npos);
    EXPECT_NE(error(R"({"steps": [{"set": 3}]})").find("config keys"), std::string::npos);
    EXPECT_NE(error(R"({"steps": [{"tab": "Help"}]})").find("Settings"), std::string::npos);
    EXPECT_NE(error(R"({"steps": [{"path_trace": 0}]})").find("[1, 10000]"), std::string::npos);
    EXPECT_NE(error(R"({"steps": [{"vsync": "off"}]})").find("true or false"), std::string::npos);

    const fs::path dir = scratchDir("script");
    EXPECT_NE(errorOf([&] { readViewScript((dir / "missing.json").string()); }).find("cannot open"), std::string::npos);
    writeText(dir / "deep.json", std::string(100000, '[') + std::string(100000, ']'));
    EXPECT_NE(errorOf([&] { readViewScript((dir / "deep.json").string()); }).find("nested"), std::string::npos);
    writeText(dir / "broken.json", "{\"steps\": [");
    EXPECT_NE(errorOf([&] { readViewScript((dir / "broken.json").string()); }).find("malformed"), std::string::npos);
}

TEST(CameraFileTest, RoundTripsAndRefusesWhatIsNotACamera) {
    const fs::path dir = scratchDir("camera");
    const Camera camera = rolledCamera();
    writeText(dir / "camera.json", cameraToJson(camera, 1.5f).dump());
    const Camera read = readCameraFile((dir / "camera.json").string());
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) EXPECT_FLOAT_EQ(read.worldFromView[c][r], camera.worldFromView[c][r]);
    EXPECT_FLOAT_EQ(read.yfov, camera.yfov);
    EXPECT_FLOAT_EQ(read.znear, camera.znear);

    auto error = [&](const std::string& text) {
        writeText(dir / "bad.json", text);
        return errorOf([&] { readCameraFile((dir / "bad.json").string()); });
    };
    nlohmann::json good = cameraToJson(camera, 1.5f);
    EXPECT_NE(error("{}").find("no \"camera\""), std::string::npos);
    nlohmann::json short15 = good;
    short15["camera"]["worldFromView"].erase(0);
    EXPECT_NE(error(short15.dump()).find("16 numbers"), std::string::npos);
    nlohmann::json flat = good;
    flat["camera"]["yfov"] = 0;
    EXPECT_NE(error(flat.dump()).find("yfov"), std::string::npos);
    nlohmann::json text = good;
    text["camera"]["znear"] = "near";
    EXPECT_NE(error(text.dump()).find("znear must be a finite number"), std::string::npos);
    nlohmann::json huge = good;
    huge["camera"]["worldFromView"][3] = 1e39;
    EXPECT_NE(error(huge.dump()).find("finite"), std::string::npos);
}

TEST(ReferenceComparisonTest, ScoresAsTheToolkitDoesAndShowsTheReferenceLikeTheFrame) {
    const fs::path dir = scratchDir("reference");
    // A 4x2 reference with a known mean, and a frame that is twice it plus one bright pixel.
    std::vector<float> reference(4 * 2 * 3);
    for (size_t i = 0; i < reference.size(); ++i) reference[i] = 0.1f + 0.05f * float(i % 5);
    writeExr((dir / "ref.exr").string(), 4, 2, reference.data(), 3);
    ReferenceComparison comparison;
    std::string why;
    EXPECT_FALSE(comparison.score(HostImage{4, 2, 3, {}}, why));
    EXPECT_EQ(why, "no reference loaded");
    comparison.load((dir / "ref.exr").string());
    ASSERT_TRUE(comparison.loaded());

    HostImage frame{4, 2, 3, {}};
    for (float v : reference) frame.pixels.push_back(2.0f * v);
    frame.pixels[5] += 1.0f;
    double mean = 0.0, sum = 0.0, squared = 0.0;
    for (size_t i = 0; i < reference.size(); ++i) {
        mean += reference[i];
        sum += frame.pixels[i];
        squared += std::pow(double(frame.pixels[i]) - reference[i], 2);
    }
    mean /= double(reference.size());
    const std::optional<ReferenceError> error = comparison.score(frame, why);
    ASSERT_TRUE(error);
    EXPECT_NEAR(error->energyRatio, sum / double(reference.size()) / mean, 1e-6);
    EXPECT_NEAR(error->nrmse, std::sqrt(squared / double(reference.size())) / mean, 1e-6);

    const DisplayMapping mapping{.exposureScale = 2.0f, .curve = gpu::makeToneCurve(tonemapOperatorId("filmic_hejl"), 11.2f, 1.0f)};
    const std::vector<uint8_t> split = comparison.overlay(CompareMode::Split, frame, mapping);
    ASSERT_EQ(split.size(), 4u * 2u * 4u);
    const glm::vec3 shown = gpu::tonemap(glm::vec3(reference[3], reference[4], reference[5]), TONEMAP_FILMIC_HEJL, 2.0f, 11.2f, 1.0f);
    EXPECT_EQ(split[4], uint8_t(std::lround(std::clamp(shown.x, 0.0f, 1.0f) * 255.0f)));
    const std::vector<uint8_t> heat = comparison.overlay(CompareMode::Heatmap, frame, mapping);
    EXPECT_EQ(heat[4 + 0], 255);  // the bright pixel's error is far above the reference's mean: white
    EXPECT_EQ(heat[4 + 2], 255);
    EXPECT_TRUE(comparison.overlay(CompareMode::Off, frame, mapping).empty());

    EXPECT_FALSE(comparison.score(HostImage{2, 2, 3, std::vector<float>(12, 0.0f)}, why));
    EXPECT_NE(why.find("the reference is 4x2, the frame 2x2"), std::string::npos);
    std::vector<float> negative = reference;
    negative[0] = -1.0f;
    writeExr((dir / "negative.exr").string(), 4, 2, negative.data(), 3);
    EXPECT_NE(errorOf([&] { comparison.load((dir / "negative.exr").string()); }).find("negative"), std::string::npos);
    EXPECT_EQ(comparison.path(), (dir / "ref.exr").string());  // the previous reference stays
    EXPECT_NE(errorOf([&] { comparison.load((dir / "missing.exr").string()); }).find("missing.exr"), std::string::npos);
}

}  // namespace
}  // namespace lpv::test
