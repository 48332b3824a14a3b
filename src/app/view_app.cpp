#include "app/view_app.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <deque>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <glm/gtc/matrix_transform.hpp>
#include <imgui.h>
#include <nlohmann/json.hpp>

#include "app/cli.h"
#include "app/frame_outputs.h"
#include "app/run_watchdog.h"
#include "app/stats_json.h"
#include "color/color.h"
#include "core/gpu_timer.h"
#include "core/repository_path.h"
#include "core/vk_check.h"
#include "core/vk_context.h"
#include "lpv/sh_environment.h"
#include "renderer/renderer.h"
#include "scene/camera_file.h"
#include "scene/gltf_loader.h"
#include "scene/scene_defaults.h"
#include "view/camera_controller.h"
#include "view/overlay_image.h"
#include "view/reference_comparison.h"
#include "view/settings_panel.h"
#include "view/toolkit_job.h"
#include "view/view_script.h"
#include "view/window_presenter.h"

namespace lpv {

namespace {

using Clock = std::chrono::steady_clock;

void writeJsonFile(const std::string& path, const nlohmann::json& document) {
    std::ofstream file(path);
    if (!(file << document.dump(2) << "\n")) throw InputError(path + ": cannot write");
}

class ViewApp {
public:
    explicit ViewApp(ViewOptions options)
        : options_(std::move(options)),
          config_(options_.render.config),
          editing_(config_),
          loaded_(loadGltfScene(options_.render.scenePath, {.strict = options_.render.strict})),
          window_(config_.width, config_.height, "lpv view: " + std::filesystem::path(options_.render.scenePath).filename().string()),
          ctx_(ContextOptions{.validation = options_.render.validate,
                              .device = options_.render.device,
                              .instanceExtensions = window_.instanceExtensions(),
                              .deviceExtensions = {VK_KHR_SWAPCHAIN_EXTENSION_NAME}}),
          presenter_(ctx_, window_, options_.vsync),
          overlay_(ctx_) {
        if (!options_.scriptPath.empty()) script_ = readViewScript(options_.scriptPath);
        if (!options_.referencePath.empty()) reference_.load(options_.referencePath);
        // The window may open at another size than asked for (a tiling window manager, a small
        // screen): the frame follows the window.
        uint32_t width = 0, height = 0;
        window_.framebufferSize(width, height);
        if (width > 0 && height > 0) config_.width = width, config_.height = height;
        editing_ = config_;
        rebuildScene(true);
        if (reference_.loaded() && (reference_.width() != config_.width || reference_.height() != config_.height))
            throw InputError("--reference " + reference_.path() + " is " + std::to_string(reference_.width()) + "x" +
                             std::to_string(reference_.height()) + " but the frame is " + std::to_string(config_.width) + "x" +
                             std::to_string(config_.height) + " (give --width and --height of the reference)");
    }

    int run();

private:
    void rebuildScene(bool resetCamera);
    void applySettings();
    void applySettingsNow();
    CameraInput pollInput(float seconds);
    void runScriptStep(CameraInput& input, bool& done);
    void animateLights(float seconds);
    void drawPanels(double frameMs);
    void dragDivider();
    void drawFrameTab(double frameMs, double fps);
    void drawCameraTab();
    void drawLightsTab();
    void drawReferenceTab();
    void screenshot(const std::string& stem);
    std::string outPath(const std::string& path) const;
    void setError(const std::string& text) { error_ = text; }
    std::string workPath(const std::string& name) const;
    std::vector<std::string> compareCommand(const HostImage& hdr, const std::string& stem) const;
    void updateFlip(const HostImage& hdr);
    static std::optional<double> parseFlip(const JobResult& result, std::string& why);
    void startReferenceJob();
    void startRecording(const std::string& path);
    void stopRecording();
    void pollReferenceJob();

    ViewOptions options_;
    Config config_;   // what the renderer runs with
    Config editing_;  // what the settings panel shows
    Scene loaded_;    // the scene as loaded, without defaults
    Scene scene_;     // loaded_ plus the default camera and sun; the renderer reads it
    GlfwWindow window_;
    VulkanContext ctx_;
    WindowPresenter presenter_;
    std::unique_ptr<Renderer> renderer_;
    CameraController camera_;
    Camera homeCamera_;  // the scene's (or --camera-json's) camera, where R returns to
    ReferenceComparison reference_;
    CompareMode compare_ = CompareMode::Off;
    float splitFraction_ = 0.5f;
    bool draggingDivider_ = false;
    OverlayImage overlay_;
    std::optional<ReferenceError> lastError_;
    std::string errorWhy_;
    // HDR-FLIP comes from the toolkit (lpvlab compare, the one FLIP implementation the sweeps
    // use), run in the background on a recent frame: it lags the frame by a second or two.
    ToolkitJob flipJob_;
    std::optional<double> lastFlip_;
    uint64_t flipFrame_ = 0;
    std::string flipError_;
    Clock::time_point lastFlipStart_{};
    ToolkitJob referenceJob_;  // a path-traced reference of the current view
    std::string referenceJobOut_;
    int referenceSpp_ = 64;
    // Camera path recording: the start and end poses, written as the stability tool's path file.
    std::string recordPath_;
    glm::vec3 recordEye_{0.0f}, recordTarget_{0.0f};
    uint64_t recordFrame_ = 0;
    char recordName_[512] = "recorded_path.json";
    std::string error_;  // the last failed action, shown in the settings panel
    std::vector<ViewStep> script_;
    size_t step_ = 0;
    uint32_t stepFramesLeft_ = 0;
    bool animate_ = false;
    bool hideUi_ = false;
    double lastApplyMs_ = 0.0;
    double renderMs_ = 0.0;  // this frame's render (and read-backs), wall clock  // how long the last settings change took to apply (a rebuild, if any)
    std::string selectTab_;  // a tab a script asked for, selected on the next frame
    float animateDegPerSecond_ = 20.0f;
    std::deque<float> frameTimes_;  // ms, the last kHistory frames
    std::vector<double> allFrameMs_;  // every frame, for the median printed on exit
    std::map<std::string, std::deque<float>> passHistory_;  // GPU ms per pass, the last kHistory frames
    static constexpr size_t kHistory = 240;
    uint64_t frame_ = 0;
    uint32_t screenshots_ = 0;
    bool captureWindow_ = false;
    std::string windowCapturePath_;
    glm::dvec2 lastCursor_{0.0};
    char cameraPath_[512] = "camera.json";
    char configPath_[512] = "view_config.json";
    char referencePath_[512] = "";
};

std::string ViewApp::outPath(const std::string& path) const {
    namespace fs = std::filesystem;
    fs::path p(path);
    if (p.is_absolute() || p.has_parent_path()) return path;  // a path the user chose
    std::error_code error;
    fs::create_directories(options_.render.outDir, error);
    return (fs::path(options_.render.outDir) / p).string();
}

void ViewApp::rebuildScene(bool resetCamera) {
    const Camera previous = camera_.camera();
    renderer_.reset();
    scene_ = loaded_;
    addDefaultCameraAndLights(scene_, config_, float(config_.width) / float(config_.height));
    if (size_t(config_.cameraIndex) >= scene_.cameras.size())
        throw InputError("render.camera = " + std::to_string(config_.cameraIndex) + " but the scene has " +
                         std::to_string(scene_.cameras.size()) + " camera(s)");
    Camera& active = scene_.cameras[size_t(config_.cameraIndex)];
    if (!options_.render.cameraJsonPath.empty()) active = readCameraFile(options_.render.cameraJsonPath);
    homeCamera_ = active;
    if (resetCamera) camera_.reset(active, scene_.bounds);
    else active = previous;
    renderer_ = std::make_unique<Renderer>(ctx_, scene_, config_);
}

// The settings panel's config, applied the cheapest way (config.h, KeyScope). A refused change
// leaves the renderer as it was and shows why.
void ViewApp::applySettings() {
    const Clock::time_point start = Clock::now();
    applySettingsNow();
    lastApplyMs_ = std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

void ViewApp::applySettingsNow() {
    Config next = editing_;
    // The window decides the frame's size: a new render.width / height resizes the window, and
    // the frame follows it on the next frame.
    if (next.width != config_.width || next.height != config_.height)
        glfwSetWindowSize(window_.handle(), int(next.width), int(next.height));
    next.width = config_.width, next.height = config_.height;
    try {
        validateConfig(next);
        const bool sceneChange = widestChange(config_, next) == KeyScope::Scene;
        const bool cameraChange = next.cameraIndex != config_.cameraIndex || next.fitFovDeg != config_.fitFovDeg;
        if (sceneChange) {
            const Config previous = config_;
            config_ = next;
            try {
                rebuildScene(cameraChange);
            } catch (const InputError&) {
                config_ = previous;
                rebuildScene(false);
                throw;
            }
        } else {
            renderer_->reconfigure(next);
            config_ = next;
        }
        error_.clear();
    } catch (const InputError& e) {
        error_ = e.text;
        editing_ = config_;
    }
}

CameraInput ViewApp::pollInput(float seconds) {
    GLFWwindow* w = window_.handle();
    CameraInput input;
    input.seconds = seconds;
    glm::dvec2 cursor;
    glfwGetCursorPos(w, &cursor.x, &cursor.y);
    const glm::dvec2 delta = cursor - lastCursor_;
    lastCursor_ = cursor;
    const ImGuiIO& io = ImGui::GetIO();
    if (!io.WantCaptureKeyboard) {
        auto key = [&](int k) { return glfwGetKey(w, k) == GLFW_PRESS ? 1.0f : 0.0f; };
        input.move = {key(GLFW_KEY_D) - key(GLFW_KEY_A), key(GLFW_KEY_E) - key(GLFW_KEY_Q), key(GLFW_KEY_W) - key(GLFW_KEY_S)};
        if (glfwGetKey(w, GLFW_KEY_LEFT_SHIFT) == GLFW_PRESS) input.move *= 4.0f;
    }
    const bool looking = glfwGetMouseButton(w, GLFW_MOUSE_BUTTON_RIGHT) == GLFW_PRESS ||
                         (glfwGetMouseButton(w, GLFW_MOUSE_BUTTON_LEFT) == GLFW_PRESS && !io.WantCaptureMouse &&
                          !draggingDivider_);
    if (looking) input.look = glm::vec2(delta);
    if (!io.WantCaptureMouse) input.scroll = io.MouseWheel;
    return input;
}

void ViewApp::runScriptStep(CameraInput& input, bool& done) {
    if (step_ >= script_.size()) {
        done = true;
        return;
    }
    const ViewStep& step = script_[step_];
    auto next = [&] { ++step_; };
    switch (step.kind) {
        case ViewStep::Kind::Frames:
            if (stepFramesLeft_ == 0) stepFramesLeft_ = step.frames;
            if (--stepFramesLeft_ == 0) next();
            return;
        case ViewStep::Kind::Set: {
            Config edited = editing_;
            applyConfigValues(edited, step.values, options_.scriptPath);
            editing_ = edited;
            applySettings();
            if (!error_.empty()) throw InputError(options_.scriptPath + ": step " + std::to_string(step_) + ": " + error_);
            std::printf("view: step %zu applied in %.1f ms\n", step_, lastApplyMs_);
            break;
        }
        case ViewStep::Kind::Camera: input = step.camera; break;
        case ViewStep::Kind::Mode:
            camera_.setMode(step.text == "orbit" ? CameraController::Mode::Orbit : CameraController::Mode::Fly);
            break;
        case ViewStep::Kind::ResetCamera: camera_.reset(homeCamera_, scene_.bounds); break;
        case ViewStep::Kind::LoadCamera: camera_.reset(readCameraFile(step.text), scene_.bounds); break;
        case ViewStep::Kind::SaveCamera:
            writeJsonFile(outPath(step.text), cameraToJson(camera_.camera(), float(config_.width) / float(config_.height)));
            break;
        case ViewStep::Kind::SaveConfig: writeJsonFile(outPath(step.text), configToJson(config_)); break;
        case ViewStep::Kind::Screenshot: screenshot(step.text); break;
        case ViewStep::Kind::WindowScreenshot:
            captureWindow_ = true;
            windowCapturePath_ = outPath(step.text);
            break;
        case ViewStep::Kind::Reference: reference_.load(step.text); break;
        case ViewStep::Kind::ErrorJson: {
            // What the error panel shows for the frame on screen; FLIP computed for this very
            // frame (a script waits for it; the window does not).
            nlohmann::json doc = {{"reference", reference_.path()}, {"frame", frame_}};
            if (lastError_) {
                doc["energy_ratio"] = lastError_->energyRatio, doc["nrmse"] = lastError_->nrmse;
                const std::string stem = "error_frame_" + std::to_string(frame_);
                const std::string frameExr = workPath(stem + ".exr");
                ToolkitJob job;
                job.start(compareCommand(renderer_->readback("hdr"), stem), workPath("error_compare.log"));
                std::string why;
                if (std::optional<double> flip = parseFlip(job.wait(), why)) doc["hdr_flip"] = *flip;
                else throw InputError(options_.scriptPath + ": " + why);
                doc["frame_exr"] = frameExr;
            } else {
                doc["why"] = errorWhy_;
            }
            writeJsonFile(outPath(step.text), doc);
            break;
        }
        case ViewStep::Kind::Compare: compare_ = parseCompareMode(step.text); break;
        case ViewStep::Kind::Divider: splitFraction_ = step.number; break;
        case ViewStep::Kind::Panels: hideUi_ = !step.flag; break;
        case ViewStep::Kind::Tab: selectTab_ = step.text; break;
        case ViewStep::Kind::Vsync: presenter_.setVsync(step.flag); break;
        case ViewStep::Kind::RecordPath: startRecording(outPath(step.text)); break;
        case ViewStep::Kind::StopRecording: stopRecording(); break;
        case ViewStep::Kind::PathTrace: {
            referenceSpp_ = int(step.frames);
            startReferenceJob();
            const JobResult done = referenceJob_.wait();
            if (done.exitCode != 0)
                throw InputError(options_.scriptPath + ": the reference failed: " + referenceJob_.lastLine());
            reference_.load(referenceJobOut_ + "/full.exr");
            break;
        }
    }
    next();
}

void ViewApp::animateLights(float seconds) {
    const glm::vec3 centre = scene_.bounds.center();
    const glm::mat4 turn = glm::translate(glm::mat4(1.0f), centre) *
                           glm::rotate(glm::mat4(1.0f), glm::radians(animateDegPerSecond_ * seconds), glm::vec3(0, 1, 0)) *
                           glm::translate(glm::mat4(1.0f), -centre);
    for (Light& light : scene_.lights) {
        light.position = glm::vec3(turn * glm::vec4(light.position, 1.0f));
        light.direction = glm::normalize(glm::vec3(turn * glm::vec4(light.direction, 0.0f)));
    }
}

// Files the app writes for the toolkit: out/view/ (never the user's own names).
std::string ViewApp::workPath(const std::string& name) const {
    namespace fs = std::filesystem;
    const fs::path dir = fs::path(options_.render.outDir) / "view";
    std::error_code error;
    fs::create_directories(dir, error);
    if (error) throw InputError(dir.string() + ": cannot create the folder (" + error.message() + ")");
    return (dir / name).string();
}

std::vector<std::string> ViewApp::compareCommand(const HostImage& hdr, const std::string& stem) const {
    const std::string frame = workPath(stem + ".exr");
    writeImageExr(frame, hdr);
    return {toolkitScript(), "compare", "--test", frame, "--ref", reference_.path()};
}

std::optional<double> ViewApp::parseFlip(const JobResult& result, std::string& why) {
    const size_t brace = result.output.find('{');
    nlohmann::json report =
        brace == std::string::npos ? nlohmann::json() : nlohmann::json::parse(result.output.substr(brace), nullptr, false);
    if (result.exitCode != 0 || !report.is_object() || !report.contains("full") || !report["full"].contains("hdr_flip") ||
        !report["full"]["hdr_flip"].is_number()) {
        const size_t end = result.output.find_last_not_of("\r\n ");
        const size_t begin = end == std::string::npos ? 0 : result.output.find_last_of('\n', end);
        why = "lpvlab compare failed: " +
              (end == std::string::npos ? std::string("no output")
                                        : result.output.substr(begin == std::string::npos ? 0 : begin + 1, end - begin));
        return std::nullopt;
    }
    why.clear();
    return report["full"]["hdr_flip"].get<double>();
}

// At most one compare at a time, the next one a second after the last started.
void ViewApp::updateFlip(const HostImage& hdr) {
    if (std::optional<JobResult> done = flipJob_.poll()) lastFlip_ = parseFlip(*done, flipError_);
    if (flipJob_.running() || !lastError_ || Clock::now() - lastFlipStart_ < std::chrono::seconds(1)) return;
    try {
        flipJob_.start(compareCommand(hdr, "flip_frame"), workPath("compare.log"));
        flipFrame_ = frame_;
        lastFlipStart_ = Clock::now();
    } catch (const InputError& e) {
        flipError_ = e.text;
    }
}

void ViewApp::startReferenceJob() {
    // The camera and the lights as they stand now (lights may have been moved in the app).
    nlohmann::json view = cameraToJson(camera_.camera(), float(config_.width) / float(config_.height));
    view["lights"] = lightsJson(scene_);
    const std::string viewPath = workPath("reference_view.json");
    writeJsonFile(viewPath, view);
    referenceJobOut_ = workPath("reference");
    std::vector<std::string> command = {toolkitScript(), "reference", "--scene", options_.render.scenePath, "--camera-json",
                                        viewPath, "--width", std::to_string(config_.width), "--height",
                                        std::to_string(config_.height), "--spp", std::to_string(referenceSpp_),
                                        "--images", "full", "--out", referenceJobOut_};
    if (config_.ambientEnabled) {  // the path tracer sees the same sky
        std::string environment = resolveRepositoryPath(config_.ambientEnvironment);
        if (config_.ambientEnvironmentEncoding != "float") {  // it reads EXR: hand over the decoded map
            const FloatRgbImage decoded =
                readEnvironmentMap(environment, config_.ambientEnvironmentEncoding, config_.ambientEnvironmentRange);
            environment = workPath("environment.exr");
            writeExr(environment, decoded.width, decoded.height, decoded.rgb.data(), 3);
        }
        command.insert(command.end(), {"--environment", environment, "--environment-scale", std::to_string(config_.ambientIntensity)});
    }
    referenceJob_.start(command, workPath("reference.log"));
}

void ViewApp::pollReferenceJob() {
    std::optional<JobResult> done = referenceJob_.poll();
    if (!done) return;
    if (done->exitCode != 0) {
        setError("the reference failed: " + referenceJob_.lastLine());
        return;
    }
    try {
        reference_.load(referenceJobOut_ + "/full.exr");
        std::snprintf(referencePath_, sizeof(referencePath_), "%s", reference_.path().c_str());
        if (compare_ == CompareMode::Off) compare_ = CompareMode::Split;
    } catch (const InputError& e) {
        setError(e.text);
    }
}

void ViewApp::startRecording(const std::string& path) {
    recordPath_ = path;
    recordEye_ = camera_.camera().eye();
    recordTarget_ = recordEye_ + camera_.camera().viewDirection();
    recordFrame_ = frame_;
}

// The stability tool's path format (scripts/lpvlab/stability.py) moves the camera linearly from
// one pose to another over `frames`: the recording keeps the first and the last pose, the frames
// in between and the settings (the keys the path file may fix; gi.method becomes the variants).
void ViewApp::stopRecording() {
    if (recordPath_.empty()) return;
    const glm::vec3 eye = camera_.camera().eye(), target = eye + camera_.camera().viewDirection();
    auto pair = [](glm::vec3 a, glm::vec3 b) { return nlohmann::json::array({{a.x, a.y, a.z}, {b.x, b.y, b.z}}); };
    const nlohmann::json defaults = configToJson(Config{}), current = configToJson(config_);
    nlohmann::json fixed = nlohmann::json::object();
    for (const ConfigKeyInfo& key : configKeyInfos()) {
        const bool reserved = key.scope == KeyScope::Run || key.name == "gi.method" || key.name == "render.width" ||
                              key.name == "render.height";
        if (!reserved && current[key.name] != defaults[key.name]) fixed[key.name] = current[key.name];
    }
    const nlohmann::json path = {
        {"description", "recorded in lpv view over " + std::to_string(frame_ - recordFrame_) + " frames"},
        {"scene", std::filesystem::absolute(options_.render.scenePath).string()},
        {"frames", std::clamp<uint64_t>(frame_ - recordFrame_, 2, 1000)},
        {"width", config_.width},
        {"height", config_.height},
        {"set", fixed},
        {"variants", {{"current", {{"gi.method", config_.giMethod}}}, {"none", {{"gi.method", "none"}}}}},
        {"camera", {{"position", pair(recordEye_, eye)}, {"target", pair(recordTarget_, target)}}}};
    writeJsonFile(recordPath_, path);
    std::printf("wrote %s\n", recordPath_.c_str());
    recordPath_.clear();
}

void ViewApp::screenshot(const std::string& stem) {
    const std::string base = outPath(stem);
    writeDisplayPng(base + ".png", renderer_->readback("display"));
    writeImageExr(base + ".exr", renderer_->readback("hdr"));
    std::printf("wrote %s.png\nwrote %s.exr\n", base.c_str(), base.c_str());
}

// The comparison's divider: a line over the frame that the left mouse button drags (it takes
// the press when the cursor is within a few pixels of the line, else the press looks around).
void ViewApp::dragDivider() {
    if (compare_ == CompareMode::Off || !overlay_.image()) {
        draggingDivider_ = false;
        return;
    }
    const ImGuiIO& io = ImGui::GetIO();
    const float x = splitFraction_ * float(config_.width);
    if (!io.WantCaptureMouse && ImGui::IsMouseClicked(ImGuiMouseButton_Left) && std::abs(io.MousePos.x - x) < 8.0f)
        draggingDivider_ = true;
    if (!ImGui::IsMouseDown(ImGuiMouseButton_Left)) draggingDivider_ = false;
    if (draggingDivider_) splitFraction_ = std::clamp(io.MousePos.x / float(config_.width), 0.0f, 1.0f);
    const float shown = splitFraction_ * float(config_.width);
    ImGui::GetBackgroundDrawList()->AddLine(ImVec2(shown, 0.0f), ImVec2(shown, float(config_.height)),
                                            draggingDivider_ ? IM_COL32(255, 255, 0, 255) : IM_COL32(255, 255, 255, 160), 2.0f);
}

void ViewApp::drawPanels(double frameMs) {
    const double fps = frameMs > 0.0 ? 1000.0 / frameMs : 0.0;
    // One panel with tabs at the left edge, over the frame (F1 hides it; screenshots never show it).
    if (hideUi_) return;
    ImGui::SetNextWindowPos(ImVec2(0, 0), ImGuiCond_FirstUseEver);
    ImGui::SetNextWindowSize(ImVec2(std::min(360.0f, 0.6f * float(config_.width)), std::min(float(config_.height), 640.0f)),
                             ImGuiCond_FirstUseEver);
    ImGui::SetNextWindowBgAlpha(0.8f);
    char title[96];
    std::snprintf(title, sizeof(title), "lpv  %.1f ms  %.1f fps###panel", frameMs, fps);
    auto tabFlags = [&](const char* name) { return selectTab_ == name ? ImGuiTabItemFlags_SetSelected : 0; };
    if (ImGui::Begin(title) && ImGui::BeginTabBar("tabs")) {
        if (ImGui::BeginTabItem("Settings", nullptr, tabFlags("Settings"))) {
            if (drawSettingsPanel(editing_, error_)) applySettings();
            ImGui::EndTabItem();
        }
        if (ImGui::BeginTabItem("Frame", nullptr, tabFlags("Frame"))) {
            drawFrameTab(frameMs, fps);
            ImGui::EndTabItem();
        }
        if (ImGui::BeginTabItem("Camera", nullptr, tabFlags("Camera"))) {
            drawCameraTab();
            ImGui::EndTabItem();
        }
        if (ImGui::BeginTabItem("Lights", nullptr, tabFlags("Lights"))) {
            drawLightsTab();
            ImGui::EndTabItem();
        }
        if (ImGui::BeginTabItem("Reference", nullptr, tabFlags("Reference"))) {
            drawReferenceTab();
            ImGui::EndTabItem();
        }
        ImGui::EndTabBar();
    }
    ImGui::End();
    selectTab_.clear();
}

void ViewApp::drawFrameTab(double frameMs, double fps) {
    ImGui::Text("%ux%u  %.1f ms  %.1f fps  (%s)", config_.width, config_.height, frameMs, fps, ctx_.deviceName.c_str());
    ImGui::Text("render %.1f ms of the frame's %.1f", renderMs_, frameMs);
    std::vector<float> history(frameTimes_.begin(), frameTimes_.end());
    if (!history.empty())
        ImGui::PlotLines("frame ms", history.data(), int(history.size()), 0, nullptr, 0.0f,
                         *std::max_element(history.begin(), history.end()) * 1.1f, ImVec2(0, 60));
    // Per pass: the last frame's GPU time and its recent history (a pass that jumps shows up).
    if (ImGui::BeginTable("passes", 3, ImGuiTableFlags_RowBg | ImGuiTableFlags_SizingFixedFit,
                          ImVec2(ImGui::GetContentRegionAvail().x, 0.0f))) {
        ImGui::TableSetupColumn("pass", ImGuiTableColumnFlags_WidthFixed, 140.0f);
        ImGui::TableSetupColumn("ms", ImGuiTableColumnFlags_WidthFixed, 72.0f);
        ImGui::TableSetupColumn("history", ImGuiTableColumnFlags_WidthStretch);
        for (const auto& [name, ms] : renderer_->timer().lastFrame()) {
            ImGui::TableNextRow();
            ImGui::TableNextColumn();
            ImGui::TextUnformatted(name.c_str());
            ImGui::TableNextColumn();
            ImGui::Text("%.2f ms", ms);
            ImGui::TableNextColumn();
            const std::deque<float>& history = passHistory_[name];
            const std::vector<float> values(history.begin(), history.end());
            if (!values.empty())
                ImGui::PlotLines(("##" + name).c_str(), values.data(), int(values.size()), 0, nullptr, 0.0f,
                                 *std::max_element(values.begin(), values.end()) * 1.1f + 1e-3f, ImVec2(ImGui::GetContentRegionAvail().x, 16));
        }
        ImGui::EndTable();
    }
    ImGui::Text("last settings change applied in %.1f ms", lastApplyMs_);
    bool vsync = presenter_.vsync();
    if (ImGui::Checkbox("vsync", &vsync)) presenter_.setVsync(vsync);
    ImGui::SameLine();
    if (ImGui::Button("screenshot (F12)")) screenshot("screenshot_" + std::to_string(screenshots_++));
    ImGui::InputText("config file", configPath_, sizeof(configPath_));
    if (ImGui::Button("save settings")) {
        try {
            writeJsonFile(outPath(configPath_), configToJson(config_));
        } catch (const InputError& e) {
            setError(e.text);
        }
    }
}

void ViewApp::drawCameraTab() {
    int mode = camera_.mode() == CameraController::Mode::Orbit ? 1 : 0;
    ImGui::RadioButton("fly", &mode, 0);
    ImGui::SameLine();
    ImGui::RadioButton("orbit (Tab)", &mode, 1);
    camera_.setMode(mode == 1 ? CameraController::Mode::Orbit : CameraController::Mode::Fly);
    const glm::vec3 eye = camera_.camera().eye();
    ImGui::Text("eye %.3f %.3f %.3f  speed %.3g m/s", eye.x, eye.y, eye.z, camera_.speed());
    if (recordPath_.empty()) {
        ImGui::InputText("path file", recordName_, sizeof(recordName_));
        if (ImGui::Button("record camera path")) startRecording(outPath(recordName_));
    } else {
        ImGui::Text("recording: %llu frames", static_cast<unsigned long long>(frame_ - recordFrame_));
        if (ImGui::Button("stop and write")) {
            try {
                stopRecording();
            } catch (const InputError& e) {
                setError(e.text);
            }
        }
    }
    if (ImGui::Button("reset camera (R)")) camera_.reset(homeCamera_, scene_.bounds);
    ImGui::InputText("camera file", cameraPath_, sizeof(cameraPath_));
    if (ImGui::Button("save camera")) {
        try {
            writeJsonFile(outPath(cameraPath_), cameraToJson(camera_.camera(), float(config_.width) / float(config_.height)));
        } catch (const InputError& e) {
            setError(e.text);
        }
    }
    ImGui::SameLine();
    if (ImGui::Button("load camera")) {
        try {
            camera_.reset(readCameraFile(cameraPath_), scene_.bounds);
        } catch (const InputError& e) {
            setError(e.text);
        }
    }
}

void ViewApp::drawLightsTab() {
    ImGui::Checkbox("animate lights", &animate_);
    ImGui::SameLine();
    ImGui::SliderFloat("deg/s", &animateDegPerSecond_, -90.0f, 90.0f);
    for (size_t i = 0; i < scene_.lights.size(); ++i) {
        Light& light = scene_.lights[i];
        ImGui::PushID(int(i));
        const char* type = light.type == LightType::Directional ? "directional" : light.type == LightType::Spot ? "spot" : "point";
        ImGui::Text("%s (%s)", light.name.c_str(), type);
        ImGui::DragFloat("intensity", &light.intensity, 0.01f * std::max(light.intensity, 1.0f), 0.0f, 1e6f, "%.4g");
        ImGui::ColorEdit3("colour", &light.color.x, ImGuiColorEditFlags_Float | ImGuiColorEditFlags_HDR);
        if (light.type != LightType::Point) {
            // Aim as elevation and azimuth of the direction towards the light.
            glm::vec3 towards = -light.direction;
            float elevation = glm::degrees(std::asin(std::clamp(towards.y, -1.0f, 1.0f)));
            float azimuth = glm::degrees(std::atan2(towards.x, towards.z));
            bool aimed = ImGui::SliderFloat("elevation", &elevation, -89.0f, 89.0f);
            aimed |= ImGui::SliderFloat("azimuth", &azimuth, -180.0f, 180.0f);
            if (aimed) {
                const float el = glm::radians(elevation), az = glm::radians(azimuth);
                light.direction = -glm::vec3(std::cos(el) * std::sin(az), std::sin(el), std::cos(el) * std::cos(az));
            }
        }
        if (light.type != LightType::Directional) {
            const float extent = glm::length(scene_.bounds.max - scene_.bounds.min);
            ImGui::DragFloat3("position", &light.position.x, 0.005f * extent);
        }
        ImGui::PopID();
    }
}

void ViewApp::drawReferenceTab() {
    ImGui::InputText("EXR", referencePath_, sizeof(referencePath_));
    ImGui::SameLine();
    if (ImGui::Button("load")) {
        try {
            reference_.load(referencePath_);
        } catch (const InputError& e) {
            setError(e.text);
        }
    }
    if (reference_.loaded()) {
        ImGui::TextWrapped("%s (%ux%u)", reference_.path().c_str(), reference_.width(), reference_.height());
        int m = int(compare_);
        const char* modes[] = {"off", "split", "difference", "heatmap"};
        if (ImGui::Combo("view", &m, modes, 4)) compare_ = CompareMode(m);
        if (compare_ != CompareMode::Off) ImGui::SliderFloat("divider (or drag it)", &splitFraction_, 0.0f, 1.0f);
        if (lastError_) {
            ImGui::Text("energy ratio %.4f", lastError_->energyRatio);
            ImGui::Text("NRMSE        %.4f", lastError_->nrmse);
            if (lastFlip_) ImGui::Text("HDR-FLIP     %.4f  (frame %llu)", *lastFlip_, static_cast<unsigned long long>(flipFrame_));
            else ImGui::TextDisabled("HDR-FLIP     %s", flipError_.empty() ? "(computing)" : flipError_.c_str());
        } else {
            ImGui::TextColored(ImVec4(1.0f, 0.6f, 0.3f, 1.0f), "%s", errorWhy_.c_str());
        }
    } else {
        ImGui::TextWrapped("Load a reference of this view, or path-trace one, to see the error.");
    }
    ImGui::Separator();
    if (referenceJob_.running()) {
        ImGui::Text("path tracing: %.0f s", referenceJob_.secondsRunning());
        ImGui::TextWrapped("%s", referenceJob_.lastLine().c_str());
    } else {
        ImGui::SliderInt("spp", &referenceSpp_, 4, 1024, "%d", ImGuiSliderFlags_Logarithmic);
        if (ImGui::Button("path-trace this view (Mitsuba 3, in the background)")) {
            try {
                startReferenceJob();
            } catch (const InputError& e) {
                setError(e.text);
            }
        }
    }
}

int ViewApp::run() {
    Clock::time_point last = Clock::now();
    double frameMs = 0.0;
    GLFWwindow* w = window_.handle();
    glfwGetCursorPos(w, &lastCursor_.x, &lastCursor_.y);
    bool done = false;
    while (!done && !window_.shouldClose()) {
        glfwPollEvents();
        uint32_t width = 0, height = 0;
        window_.framebufferSize(width, height);
        if (width == 0 || height == 0) {  // minimised: nothing to draw until restored
            glfwWaitEventsTimeout(0.1);
            continue;
        }
        if (width != config_.width || height != config_.height) {
            try {
                renderer_->resize(width, height);
                config_.width = editing_.width = width;
                config_.height = editing_.height = height;
            } catch (const InputError& e) {
                setError(e.text);
            }
        }
        const Clock::time_point now = Clock::now();
        const float seconds = std::chrono::duration<float>(now - last).count();
        last = now;

        presenter_.beginUi();
        CameraInput input;
        if (!script_.empty()) {
            runScriptStep(input, done);
        } else {
            input = pollInput(seconds);
            const ImGuiIO& io = ImGui::GetIO();
            if (!io.WantCaptureKeyboard) {
                if (ImGui::IsKeyPressed(GLFW_KEY_ESCAPE)) glfwSetWindowShouldClose(w, GLFW_TRUE);
                if (ImGui::IsKeyPressed(GLFW_KEY_R)) camera_.reset(homeCamera_, scene_.bounds);
                if (ImGui::IsKeyPressed(GLFW_KEY_TAB))
                    camera_.setMode(camera_.mode() == CameraController::Mode::Fly ? CameraController::Mode::Orbit
                                                                                  : CameraController::Mode::Fly);
                if (ImGui::IsKeyPressed(GLFW_KEY_F1)) hideUi_ = !hideUi_;
                if (ImGui::IsKeyPressed(GLFW_KEY_F12)) screenshot("screenshot_" + std::to_string(screenshots_++));
            }
        }
        camera_.update(input);
        scene_.cameras[size_t(config_.cameraIndex)] = camera_.camera();
        if (animate_) animateLights(seconds);

        renderer_->renderFrame(false);
        ++frame_;
        if (reference_.loaded()) {
            const HostImage hdr = renderer_->readback("hdr");
            lastError_ = reference_.score(hdr, errorWhy_);
            const gpu::LuminanceStats stats = renderer_->luminanceStats();
            const DisplayMapping mapping{.exposureScale = stats.exposureScale,
                                         .curve = gpu::toneCurveFromParams(renderer_->tonemapParams(), stats),
                                         .filmCurve = renderer_->filmCurve()};
            const std::vector<uint8_t> rgba = reference_.overlay(compare_, hdr, mapping);
            if (!rgba.empty()) overlay_.upload(hdr.width, hdr.height, rgba);
            else overlay_.release();
            if (script_.empty()) updateFlip(hdr);
        }
        pollReferenceJob();
        // The frame's period: from the previous frame's start to this one's, so presentation,
        // the panels and the error panel's read-backs all count (the first frame has none).
        renderMs_ = std::chrono::duration<double, std::milli>(Clock::now() - now).count();
        frameMs = frame_ > 1 ? 1000.0 * double(seconds) : renderMs_;
        frameTimes_.push_back(float(frameMs));
        if (frame_ > 1) allFrameMs_.push_back(frameMs);
        for (const auto& [name, ms] : renderer_->timer().lastFrame()) {
            std::deque<float>& history = passHistory_[name];
            history.push_back(float(ms));
            if (history.size() > kHistory) history.pop_front();
        }
        if (frameTimes_.size() > kHistory) frameTimes_.pop_front();
        dragDivider();
        drawPanels(frameMs);
        const Overlay overlay{.image = compare_ != CompareMode::Off ? overlay_.image() : nullptr, .splitFraction = splitFraction_};
        const bool capture = captureWindow_;
        if (presenter_.present(*renderer_, overlay, capture) && capture) {
            writeDisplayPng(windowCapturePath_, presenter_.lastCapture());
            std::printf("wrote %s\n", windowCapturePath_.c_str());
            captureWindow_ = false;
        }
        if (options_.maxFrames > 0 && frame_ >= options_.maxFrames) done = true;
    }
    vkDeviceWaitIdle(ctx_.device);
    if (!options_.screenshotStem.empty()) screenshot(options_.screenshotStem);
    if (!allFrameMs_.empty()) {
        // The window's frame period (wall clock), the first frame left out.
        const double ms = median(allFrameMs_);
        std::printf("view: %zu frames at %ux%u, median frame %.1f ms (%.1f fps)\n", allFrameMs_.size(), config_.width,
                    config_.height, ms, 1000.0 / ms);
    }
    if (ctx_.validationMessageCount() > 0) {
        std::fprintf(stderr, "error: %u Vulkan validation message(s)\n", ctx_.validationMessageCount());
        return 2;
    }
    return 0;
}

}  // namespace

int runView(const std::vector<std::string>& args) {
    ViewOptions options = parseViewArguments(args);
    RunWatchdog watchdog(options.render.timeoutSeconds);
    watchdog.setPhase("running the viewer");
    ViewApp app(std::move(options));
    return app.run();
}

}  // namespace lpv
