#include "view/view_script.h"

#include <cmath>
#include <map>

#include "core/input_error.h"
#include "core/json_file.h"

namespace lpv {

namespace {

float finiteNumber(const nlohmann::json& value, const std::string& where) {
    if (!value.is_number() || !std::isfinite(value.get<double>()) || !std::isfinite(value.get<float>()))
        throw InputError(where + " must be a finite number");
    return value.get<float>();
}

template <int N>
glm::vec<N, float> vector(const nlohmann::json& value, const std::string& where) {
    if (!value.is_array() || value.size() != N) throw InputError(where + " must be " + std::to_string(N) + " numbers");
    glm::vec<N, float> v;
    for (int i = 0; i < N; ++i) v[i] = finiteNumber(value[size_t(i)], where);
    return v;
}

std::string pathValue(const nlohmann::json& value, const std::string& where) {
    if (!value.is_string() || value.get<std::string>().empty()) throw InputError(where + " must be a non-empty path");
    return value.get<std::string>();
}

}  // namespace

std::vector<ViewStep> parseViewScript(const nlohmann::json& document, const std::string& where) {
    if (!document.is_object() || !document.contains("steps") || !document["steps"].is_array())
        throw InputError(where + ": expected {\"steps\": [...]}");
    for (const auto& [key, value] : document.items())
        if (key != "steps" && key != "description") throw InputError(where + ": unknown key '" + key + "' (steps, description)");
    static const std::map<std::string, ViewStep::Kind> kinds = {
        {"frames", ViewStep::Kind::Frames},          {"set", ViewStep::Kind::Set},
        {"camera", ViewStep::Kind::Camera},          {"mode", ViewStep::Kind::Mode},
        {"reset_camera", ViewStep::Kind::ResetCamera}, {"load_camera", ViewStep::Kind::LoadCamera},
        {"save_camera", ViewStep::Kind::SaveCamera}, {"save_config", ViewStep::Kind::SaveConfig},
        {"screenshot", ViewStep::Kind::Screenshot},  {"window_screenshot", ViewStep::Kind::WindowScreenshot},
        {"reference", ViewStep::Kind::Reference},    {"error_json", ViewStep::Kind::ErrorJson},
        {"compare", ViewStep::Kind::Compare},        {"divider", ViewStep::Kind::Divider},
        {"panels", ViewStep::Kind::Panels},          {"record_path", ViewStep::Kind::RecordPath},
        {"stop_recording", ViewStep::Kind::StopRecording}, {"path_trace", ViewStep::Kind::PathTrace},
        {"tab", ViewStep::Kind::Tab},                {"vsync", ViewStep::Kind::Vsync},
    };
    std::vector<ViewStep> steps;
    size_t index = 0;
    for (const nlohmann::json& entry : document["steps"]) {
        const std::string at = where + ": step " + std::to_string(index++);
        if (!entry.is_object() || entry.size() != 1) throw InputError(at + " must be an object with one action");
        // (Not a structured binding over items(): its proxy would not outlive the statement.)
        const auto action = entry.begin();
        const std::string name = action.key();
        const nlohmann::json& value = action.value();
        auto kind = kinds.find(name);
        if (kind == kinds.end()) throw InputError(at + ": unknown action '" + name + "'");
        ViewStep step{.kind = kind->second};
        const std::string here = at + "." + name;
        switch (step.kind) {
            case ViewStep::Kind::Frames:
            case ViewStep::Kind::PathTrace: {  // frames, or samples per pixel
                if (!value.is_number_integer() || value.get<int64_t>() < 1 || value.get<int64_t>() > 10000)
                    throw InputError(here + " must be an integer in [1, 10000]");
                step.frames = uint32_t(value.get<int64_t>());
                break;
            }
            case ViewStep::Kind::Set:
                if (!value.is_object()) throw InputError(here + " must be an object of config keys");
                step.values = value;
                break;
            case ViewStep::Kind::Camera: {
                if (!value.is_object()) throw InputError(here + " must be an object");
                for (const auto& [key, v] : value.items()) {
                    if (key == "move") step.camera.move = vector<3>(v, here + ".move");
                    else if (key == "look") step.camera.look = vector<2>(v, here + ".look");
                    else if (key == "scroll") step.camera.scroll = finiteNumber(v, here + ".scroll");
                    else if (key == "seconds") step.camera.seconds = finiteNumber(v, here + ".seconds");
                    else throw InputError(here + ": unknown key '" + key + "' (move, look, scroll, seconds)");
                }
                if (std::abs(step.camera.seconds) > 3600.0f || std::abs(step.camera.scroll) > 100.0f)
                    throw InputError(here + ": seconds must be within an hour and scroll within 100 clicks");
                break;
            }
            case ViewStep::Kind::Mode:
                if (value != "fly" && value != "orbit") throw InputError(here + " must be \"fly\" or \"orbit\"");
                step.text = value.get<std::string>();
                break;
            case ViewStep::Kind::Divider:
                step.number = finiteNumber(value, here);
                if (step.number < 0.0f || step.number > 1.0f) throw InputError(here + " must be in [0, 1]");
                break;
            case ViewStep::Kind::Panels:
            case ViewStep::Kind::Vsync:
                if (!value.is_boolean()) throw InputError(here + " must be true or false");
                step.flag = value.get<bool>();
                break;
            case ViewStep::Kind::ResetCamera:
            case ViewStep::Kind::StopRecording:
                if (value != true) throw InputError(here + " must be true");
                break;
            case ViewStep::Kind::Tab:
                if (value != "Settings" && value != "Frame" && value != "Camera" && value != "Lights" && value != "Reference")
                    throw InputError(here + " must be one of Settings, Frame, Camera, Lights, Reference");
                step.text = value.get<std::string>();
                break;
            case ViewStep::Kind::Compare:
                if (value != "split" && value != "difference" && value != "heatmap" && value != "off")
                    throw InputError(here + " must be one of split, difference, heatmap, off");
                step.text = value.get<std::string>();
                break;
            default:
                step.text = pathValue(value, here);
        }
        steps.push_back(std::move(step));
    }
    return steps;
}

std::vector<ViewStep> readViewScript(const std::string& path) {
    return parseViewScript(readSmallJsonFile(path, "a view script"), path);
}

}  // namespace lpv
