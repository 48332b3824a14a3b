#include "render_test_util.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "config/config.h"
#include "core/vk_context.h"
#include "scene/camera.h"
#include "scene/gltf_loader.h"
#include "scene/scene_defaults.h"

namespace lpv::test {

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

fs::path testOutputDirectory() { return fs::path(LPV_BINARY_DIR) / "test_output"; }

Rgba8Image toRgba8(const HostImage& display) {
    Rgba8Image image{display.width, display.height, std::vector<uint8_t>(display.pixels.size())};
    for (size_t i = 0; i < display.pixels.size(); ++i)
        image.rgba[i] = uint8_t(std::lround(std::clamp(display.pixels[i], 0.0f, 1.0f) * 255.0f));
    return image;
}

std::string percent(double fraction) {
    char text[32];
    std::snprintf(text, sizeof(text), "%.3f %%", 100.0 * fraction);
    return text;
}

bool blessRequested() {
    const char* value = std::getenv("LPV_BLESS_GOLDENS");
    return value != nullptr && std::string(value) == "1";
}

glm::ivec2 clampedPixel(const HostImage& image, glm::vec2 pixel) {
    return glm::clamp(glm::ivec2(glm::floor(pixel)), glm::ivec2(0), glm::ivec2(int(image.width) - 1, int(image.height) - 1));
}

// glTF node matrix (column-major) of a frame whose local -Z looks along `forward`.
json lookAtMatrix(const glm::vec3& eye, const glm::vec3& forward, const glm::vec3& up) {
    glm::vec3 z = -glm::normalize(forward);
    glm::vec3 x = glm::normalize(glm::cross(up, z));
    glm::vec3 y = glm::cross(z, x);
    return json::array({x.x, x.y, x.z, 0.0f, y.x, y.y, y.z, 0.0f, z.x, z.y, z.z, 0.0f, eye.x, eye.y, eye.z, 1.0f});
}

json cameraJson(const TestCamera& camera) {
    return {{"type", "perspective"},
            {"perspective", {{"yfov", camera.yfov}, {"znear", camera.znear}, {"zfar", camera.zfar}}}};
}

// Any unit vector not parallel to `direction`, as the "up" of a light's frame.
glm::vec3 someUpFor(const glm::vec3& direction) {
    return std::fabs(glm::normalize(direction).y) > 0.9f ? glm::vec3(0.0f, 0.0f, -1.0f) : glm::vec3(0.0f, 1.0f, 0.0f);
}

template <typename T>
uint32_t appendBytes(std::vector<uint8_t>& bin, const std::vector<T>& values) {
    while (bin.size() % 4 != 0) bin.push_back(0);
    uint32_t offset = uint32_t(bin.size());
    const auto* bytes = reinterpret_cast<const uint8_t*>(values.data());
    bin.insert(bin.end(), bytes, bytes + values.size() * sizeof(T));
    return offset;
}

}  // namespace

RenderedFrame renderSceneForTest(const std::string& scenePath, uint32_t width, uint32_t height,
                                 const std::vector<std::string>& overrides) {
    Config config;
    applyOverride(config, "render.width=" + std::to_string(width));
    applyOverride(config, "render.height=" + std::to_string(height));
    for (const std::string& o : overrides) applyOverride(config, o);
    validateConfig(config);

    Scene scene = loadGltfScene(scenePath);
    addDefaultCameraAndLights(scene, config, float(config.width) / float(config.height));
    if (size_t(config.cameraIndex) >= scene.cameras.size())
        throw InputError("render.camera = " + std::to_string(config.cameraIndex) + " but " + scenePath + " has " +
                         std::to_string(scene.cameras.size()) + " camera(s)");

    VulkanContext ctx(testContextOptions());
    // A zero message count only means something when the layer is really listening.
    if (!ctx.validationEnabled()) throw std::runtime_error("renderSceneForTest: the validation layer is not active");

    RenderedFrame frame;
    {
        const bool occlusion = parseGiMethod(config.giMethod).occlusion != GiOcclusion::None;
        std::vector<std::string> extra;
        if (occlusion) extra = {"ssdo_direct", "ssdo_bounce"};
        Renderer renderer(ctx, scene, config, extra);
        for (uint32_t i = 0; i < config.warmup + config.frames; ++i) renderer.renderFrame(i >= config.warmup);
        if (occlusion) {
            frame.ao = renderer.readback("ao");
            frame.bentNormal = renderer.readback("bent_normal");
            frame.ssdoDirect = renderer.readback("ssdo_direct");
            frame.ssdoBounce = renderer.readback("ssdo_bounce");
        }
        frame.display = toRgba8(renderer.readback("display"));
        frame.hdr = renderer.readback("hdr");
        frame.direct = renderer.readback("direct");
        frame.indirect = renderer.readback("indirect");
        frame.albedo = renderer.readback("albedo");
        frame.normal = renderer.readback("normal");
        frame.depth = renderer.readback("depth");
        frame.camera = renderer.camera();
    }  // the renderer's teardown is validated too
    frame.validationMessages = ctx.validationMessageCount();
    frame.sceneWarnings = scene.warnings;
    return frame;
}

ProjectedPoint projectWorldPoint(const RenderedFrame& frame, const glm::vec3& worldPoint) {
    const CameraState& cam = frame.camera;
    glm::mat4 clipFromWorld = clipFromViewPerspective(cam.yfov, cam.aspect, cam.znear, cam.zfar) *
                              glm::inverse(cam.worldFromView);
    glm::vec4 clip = clipFromWorld * glm::vec4(worldPoint, 1.0f);
    glm::vec4 view = glm::inverse(cam.worldFromView) * glm::vec4(worldPoint, 1.0f);
    ProjectedPoint p;
    p.viewDepth = -view.z;
    if (clip.w <= 0.0f) return p;
    glm::vec2 ndc = glm::vec2(clip) / clip.w;
    // Clip y = -1 is the top row (camera.h), so no flip here.
    p.pixel = (ndc * 0.5f + 0.5f) * glm::vec2(float(frame.display.width), float(frame.display.height));
    p.onScreen = p.pixel.x >= 0.0f && p.pixel.y >= 0.0f && p.pixel.x < float(frame.display.width) &&
                 p.pixel.y < float(frame.display.height);
    return p;
}

glm::vec3 meanRgb(const HostImage& image, glm::vec2 pixel, int radius) {
    glm::ivec2 centre = clampedPixel(image, pixel);
    glm::vec3 sum(0.0f);
    int count = 0;
    for (int y = centre.y - radius; y <= centre.y + radius; ++y) {
        for (int x = centre.x - radius; x <= centre.x + radius; ++x) {
            if (x < 0 || y < 0 || x >= int(image.width) || y >= int(image.height)) continue;
            const float* p = &image.pixels[(size_t(y) * image.width + size_t(x)) * image.channels];
            sum += glm::vec3(p[0], p[1], p[2]);
            ++count;
        }
    }
    return count > 0 ? sum / float(count) : sum;
}

float sampleScalar(const HostImage& image, glm::vec2 pixel) {
    glm::ivec2 p = clampedPixel(image, pixel);
    return image.pixels[(size_t(p.y) * image.width + size_t(p.x)) * image.channels];
}

::testing::AssertionResult showsSurface(const RenderedFrame& frame, const glm::vec3& worldPoint,
                                        const glm::vec3& expectedNormal, float depthTolerance) {
    ProjectedPoint p = projectWorldPoint(frame, worldPoint);
    std::ostringstream where;
    where << "world point (" << worldPoint.x << ", " << worldPoint.y << ", " << worldPoint.z << ") at pixel ("
          << p.pixel.x << ", " << p.pixel.y << ")";
    if (!p.onScreen) return ::testing::AssertionFailure() << where.str() << " is off screen";
    float depth = sampleScalar(frame.depth, p.pixel);
    if (std::fabs(depth - p.viewDepth) > depthTolerance * p.viewDepth)
        return ::testing::AssertionFailure() << where.str() << ": depth AOV " << depth << " but the point is at "
                                             << p.viewDepth << " (occluded or misprojected)";
    glm::vec3 n = meanRgb(frame.normal, p.pixel, 0);
    if (glm::length(n - expectedNormal) > 0.1f)
        return ::testing::AssertionFailure() << where.str() << ": normal AOV (" << n.x << ", " << n.y << ", " << n.z
                                             << "), expected (" << expectedNormal.x << ", " << expectedNormal.y
                                             << ", " << expectedNormal.z << ")";
    return ::testing::AssertionSuccess();
}

fs::path goldenPath(const std::string& name) {
    return fs::path(LPV_TEST_DATA_DIR).parent_path() / "goldens" / (name + ".png");
}

::testing::AssertionResult matchesGolden(const Rgba8Image& actual, const std::string& name,
                                         const GoldenTolerance& tolerance) {
    fs::path golden = goldenPath(name);
    if (blessRequested()) {
        fs::create_directories(golden.parent_path());
        writePng(golden.string(), actual.width, actual.height, actual.rgba.data());
        std::printf("blessed golden %s\n", golden.string().c_str());
        return ::testing::AssertionSuccess();
    }
    fs::create_directories(testOutputDirectory());
    fs::path actualPath = testOutputDirectory() / (name + ".actual.png");
    fs::path diffPath = testOutputDirectory() / (name + ".diff.png");
    const std::string rebless = " (if the change is intended, re-bless with scripts/bless_goldens.sh)";
    if (!fs::exists(golden)) {
        writePng(actualPath.string(), actual.width, actual.height, actual.rgba.data());
        return ::testing::AssertionFailure() << "golden " << golden << " is missing; actual image: " << actualPath
                                             << "; create it with LPV_BLESS_GOLDENS=1" << rebless;
    }
    Rgba8Image expected = readPng(golden.string());
    if (expected.width != actual.width || expected.height != actual.height) {
        writePng(actualPath.string(), actual.width, actual.height, actual.rgba.data());
        return ::testing::AssertionFailure() << "golden " << golden << " is " << expected.width << "x"
                                             << expected.height << " but the image is " << actual.width << "x"
                                             << actual.height << "; actual image: " << actualPath << rebless;
    }

    size_t pixels = size_t(actual.width) * actual.height, failing = 0;
    int maxDifference = 0;
    std::vector<uint8_t> diff(pixels * 4);
    for (size_t i = 0; i < pixels; ++i) {
        int pixelMax = 0;
        for (size_t c = 0; c < 4; ++c) {
            int d = std::abs(int(actual.rgba[i * 4 + c]) - int(expected.rgba[i * 4 + c]));
            pixelMax = std::max(pixelMax, d);
            // Amplified so that differences of a few levels are visible; alpha stays opaque.
            diff[i * 4 + c] = c == 3 ? 255 : uint8_t(std::min(255, d * 16));
        }
        maxDifference = std::max(maxDifference, pixelMax);
        if (pixelMax > tolerance.maxChannelDifference) ++failing;
    }
    double fraction = double(failing) / double(pixels);
    if (fraction <= tolerance.maxFailingFraction) {
        // Leftovers of an earlier failure would only mislead whoever looks at test_output/.
        fs::remove(actualPath);
        fs::remove(diffPath);
        return ::testing::AssertionSuccess() << failing << " pixels over tolerance, max difference " << maxDifference;
    }

    writePng(actualPath.string(), actual.width, actual.height, actual.rgba.data());
    writePng(diffPath.string(), actual.width, actual.height, diff.data());
    return ::testing::AssertionFailure() << "image differs from golden " << golden << ": " << failing << " of "
                                         << pixels << " pixels (" << percent(fraction) << ", allowed "
                                         << percent(tolerance.maxFailingFraction) << ") differ by more than "
                                         << tolerance.maxChannelDifference << "/255, max difference "
                                         << maxDifference << "/255; actual: " << actualPath
                                         << "; difference x16: " << diffPath << rebless;
}

ContextOptions testContextOptions() {
    // Goldens are pinned to lavapipe; LPV_TEST_DEVICE lets someone run the suite elsewhere.
    ContextOptions options;
    options.validation = true;
    const char* device = std::getenv("LPV_TEST_DEVICE");
    options.device = device != nullptr ? device : "llvmpipe";
    return options;
}

std::unique_ptr<VulkanContext> GpuSuite::ctx_;
std::unique_ptr<ResourceSync> GpuSuite::sync_;

void GpuSuite::SetUpTestSuite() { ctx_ = std::make_unique<VulkanContext>(testContextOptions()); }

void GpuSuite::TearDownTestSuite() {
    sync_.reset();
    ctx_.reset();
}

void GpuSuite::SetUp() { sync_ = std::make_unique<ResourceSync>(); }

void GpuSuite::TearDown() { EXPECT_EQ(ctx_->validationMessageCount(), 0u); }

void GpuSuite::record(const std::function<void(const PassRecorder&)>& commands) {
    if (!sync_) sync_ = std::make_unique<ResourceSync>();
    ctx_->submitAndWait([&](VkCommandBuffer cmd) { commands(PassRecorder(cmd, *sync_)); });
}

fs::path scratchDirectory(const std::string& name) {
    fs::path dir = testOutputDirectory() / "scratch" / name;
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

fs::path writeTestScene(const fs::path& dir, const std::string& name, const TestScene& scene) {
    std::vector<uint8_t> bin;
    json doc = {{"asset", {{"version", "2.0"}, {"generator", "lpv tests"}}}};
    json nodes = json::array(), meshes = json::array(), materials = json::array(), accessors = json::array(),
         views = json::array(), images = json::array(), textures = json::array();
    auto addView = [&](uint32_t offset, size_t bytes, int target) {
        views.push_back({{"buffer", 0}, {"byteOffset", offset}, {"byteLength", bytes}, {"target", target}});
        return views.size() - 1;
    };
    for (const TestQuad& quad : scene.quads) {
        glm::vec3 n = glm::normalize(glm::cross(quad.corners[1] - quad.corners[0], quad.corners[2] - quad.corners[0]));
        std::vector<float> positions, normals, uvs = {0, 0, 1, 0, 1, 1, 0, 1};
        glm::vec3 lo(1e30f), hi(-1e30f);
        for (const glm::vec3& c : quad.corners) {
            positions.insert(positions.end(), {c.x, c.y, c.z});
            normals.insert(normals.end(), {n.x, n.y, n.z});
            lo = glm::min(lo, c);
            hi = glm::max(hi, c);
        }
        std::vector<uint16_t> indices = {0, 1, 2, 0, 2, 3};
        size_t first = accessors.size();
        accessors.push_back({{"bufferView", addView(appendBytes(bin, positions), positions.size() * 4, 34962)},
                             {"componentType", 5126}, {"count", 4}, {"type", "VEC3"},
                             {"min", {lo.x, lo.y, lo.z}}, {"max", {hi.x, hi.y, hi.z}}});
        accessors.push_back({{"bufferView", addView(appendBytes(bin, normals), normals.size() * 4, 34962)},
                             {"componentType", 5126}, {"count", 4}, {"type", "VEC3"}});
        accessors.push_back({{"bufferView", addView(appendBytes(bin, uvs), uvs.size() * 4, 34962)},
                             {"componentType", 5126}, {"count", 4}, {"type", "VEC2"}});
        accessors.push_back({{"bufferView", addView(appendBytes(bin, indices), indices.size() * 2, 34963)},
                             {"componentType", 5123}, {"count", 6}, {"type", "SCALAR"}});
        json pbr = {{"baseColorFactor", {quad.baseColor.r, quad.baseColor.g, quad.baseColor.b, 1.0f}},
                    {"metallicFactor", quad.metallic}, {"roughnessFactor", quad.roughness}};
        if (!quad.baseColorTextureUri.empty()) {
            images.push_back({{"uri", quad.baseColorTextureUri}});
            textures.push_back({{"source", images.size() - 1}});
            pbr["baseColorTexture"] = {{"index", textures.size() - 1}};
        }
        materials.push_back({{"pbrMetallicRoughness", pbr}});
        meshes.push_back({{"primitives", json::array({{{"attributes", {{"POSITION", first}, {"NORMAL", first + 1},
                                                                       {"TEXCOORD_0", first + 2}}},
                                                       {"indices", first + 3},
                                                       {"material", materials.size() - 1}}})}});
        nodes.push_back({{"mesh", meshes.size() - 1}});
    }
    json lights = json::array();
    for (const TestLight& light : scene.lights) {
        json l = {{"type", light.type == LightType::Directional ? "directional"
                           : light.type == LightType::Spot      ? "spot"
                                                                 : "point"},
                  {"color", {light.color.r, light.color.g, light.color.b}},
                  {"intensity", light.intensity}};
        if (light.type == LightType::Spot)
            l["spot"] = {{"innerConeAngle", light.innerConeAngle}, {"outerConeAngle", light.outerConeAngle}};
        lights.push_back(l);
        nodes.push_back({{"matrix", lookAtMatrix(light.position, light.direction, someUpFor(light.direction))},
                         {"extensions", {{"KHR_lights_punctual", {{"light", lights.size() - 1}}}}}});
    }
    json cameras = json::array();
    for (const TestCamera& camera : scene.cameras) {
        cameras.push_back(cameraJson(camera));
        nodes.push_back({{"matrix", lookAtMatrix(camera.eye, camera.forward, camera.up)}, {"camera", cameras.size() - 1}});
    }
    json roots = json::array();
    for (size_t i = 0; i < nodes.size(); ++i) roots.push_back(i);

    doc["nodes"] = nodes;
    doc["meshes"] = meshes;
    doc["materials"] = materials;
    doc["accessors"] = accessors;
    doc["bufferViews"] = views;
    if (!images.empty()) {
        doc["images"] = images;
        doc["textures"] = textures;
    }
    if (!cameras.empty()) doc["cameras"] = cameras;
    if (!lights.empty()) {
        doc["extensionsUsed"] = {"KHR_lights_punctual"};
        doc["extensions"] = {{"KHR_lights_punctual", {{"lights", lights}}}};
    }
    doc["scenes"] = json::array({{{"nodes", roots}}});
    doc["scene"] = 0;
    doc["buffers"] = json::array({{{"byteLength", bin.size()}, {"uri", name + ".bin"}}});

    std::ofstream(dir / (name + ".bin"), std::ios::binary).write(reinterpret_cast<const char*>(bin.data()),
                                                                  std::streamsize(bin.size()));
    fs::path gltf = dir / (name + ".gltf");
    std::ofstream(gltf) << doc.dump(1) << "\n";
    return gltf;
}

fs::path copySceneWithExtraCamera(const fs::path& scenePath, const fs::path& dir, const TestCamera& camera) {
    json doc = json::parse(std::ifstream(scenePath));
    for (const char* list : {"buffers", "images"}) {
        if (!doc.contains(list)) continue;
        for (const json& item : doc[list]) {
            std::string uri = item.value("uri", "");
            if (uri.empty() || uri.rfind("data:", 0) == 0) continue;
            fs::copy_file(scenePath.parent_path() / uri, dir / uri, fs::copy_options::overwrite_existing);
        }
    }
    doc["cameras"].push_back(cameraJson(camera));
    doc["nodes"].push_back({{"matrix", lookAtMatrix(camera.eye, camera.forward, camera.up)},
                            {"camera", doc["cameras"].size() - 1}});
    size_t sceneIndex = doc.value("scene", 0);
    doc["scenes"][sceneIndex]["nodes"].push_back(doc["nodes"].size() - 1);
    fs::path copy = dir / scenePath.filename();
    std::ofstream(copy) << doc.dump(1) << "\n";
    return copy;
}

std::unique_ptr<CornellBoxRenderer> makeCornellBoxRenderer(VulkanContext& ctx, uint32_t width, uint32_t height,
                                                           const std::vector<std::string>& overrides) {
    auto box = std::make_unique<CornellBoxRenderer>();
    applyOverride(box->config, "render.width=" + std::to_string(width));
    applyOverride(box->config, "render.height=" + std::to_string(height));
    applyOverride(box->config, "gi.method=none");
    for (const std::string& o : overrides) applyOverride(box->config, o);
    validateConfig(box->config);
    box->scene = loadGltfScene(std::string(LPV_SCENES_DIR) + "/cornell_box.gltf");
    addDefaultCameraAndLights(box->scene, box->config, float(width) / float(height));
    box->renderer = std::make_unique<Renderer>(ctx, box->scene, box->config);
    return box;
}

RenderedFrame renderSmallFrame(VulkanContext& ctx, const std::filesystem::path& file, const std::vector<std::string>& overrides,
                               const std::function<void(const Renderer&)>& inspect) {
    Config config;
    applyOverride(config, "render.width=64");
    applyOverride(config, "render.height=48");
    for (const std::string& o : overrides) applyOverride(config, o);
    validateConfig(config);
    Scene scene = loadGltfScene(file.string());
    addDefaultCameraAndLights(scene, config, float(config.width) / float(config.height));
    Renderer renderer(ctx, scene, config);
    renderer.renderFrame(true);
    RenderedFrame frame;
    frame.indirect = renderer.readback("indirect");
    frame.direct = renderer.readback("direct");
    frame.display = Rgba8Image{config.width, config.height, {}};
    frame.camera = renderer.camera();
    if (inspect) inspect(renderer);
    return frame;
}

}  // namespace lpv::test
