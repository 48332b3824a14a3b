#include "view/settings_panel.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include <imgui.h>
#include <nlohmann/json.hpp>

namespace lpv {

namespace {

// One key's control over its JSON value. Returns true when the value changed this frame and
// `released` when the control was let go after a change (or the change was one click).
bool drawKey(const ConfigKeyInfo& key, nlohmann::json& value, bool& released) {
    const char* label = key.name.c_str();
    bool changed = false;
    switch (key.type) {
        case ConfigKeyType::Boolean: {
            bool v = value.get<bool>();
            changed = ImGui::Checkbox(label, &v);
            value = v;
            break;
        }
        case ConfigKeyType::Integer: {
            int v = value.get<int>();
            const int lo = int(key.minValue), hi = int(std::min(key.maxValue, 1e9));
            const float speed = std::max(0.05f, float(hi - lo) / 400.0f);
            changed = ImGui::DragInt(label, &v, speed, lo, hi, "%d", ImGuiSliderFlags_AlwaysClamp);
            value = v;
            break;
        }
        case ConfigKeyType::Float: {
            float v = value.get<float>();
            const float lo = float(key.minValue), hi = float(key.maxValue);
            // Wide positive ranges (intensities, extents) are easier to steer on a log scale.
            const bool logarithmic = lo > 0.0f && hi / lo > 1000.0f;
            changed = ImGui::SliderFloat(label, &v, lo, hi, "%.4g",
                                         ImGuiSliderFlags_AlwaysClamp | (logarithmic ? ImGuiSliderFlags_Logarithmic : 0));
            value = v;
            break;
        }
        case ConfigKeyType::Colour: {
            float v[3] = {value[0].get<float>(), value[1].get<float>(), value[2].get<float>()};
            changed = ImGui::DragFloat3(label, v, 0.01f, float(key.minValue), float(key.maxValue), "%.3g",
                                        ImGuiSliderFlags_AlwaysClamp);
            value = nlohmann::json::array({v[0], v[1], v[2]});
            break;
        }
        case ConfigKeyType::String: {
            const std::string current = value.get<std::string>();
            if (key.allowed.empty()) {
                char buffer[1024];
                std::snprintf(buffer, sizeof(buffer), "%s", current.c_str());
                ImGui::InputText(label, buffer, sizeof(buffer));
                if (ImGui::IsItemDeactivatedAfterEdit()) {
                    value = std::string(buffer);
                    changed = released = true;
                }
                break;
            }
            if (ImGui::BeginCombo(label, current.c_str())) {
                for (const std::string& option : key.allowed) {
                    if (ImGui::Selectable(option.c_str(), option == current) && option != current) {
                        value = option;
                        changed = released = true;
                    }
                }
                ImGui::EndCombo();
            }
            break;
        }
    }
    if (key.type != ConfigKeyType::String) released = ImGui::IsItemDeactivatedAfterEdit() || (changed && !ImGui::IsItemActive());
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s\n%s", key.help.c_str(), key.range.c_str());
    return changed;
}

}  // namespace

bool drawSettingsPanel(Config& editing, const std::string& error) {
    static const std::vector<ConfigKeyInfo> keys = configKeyInfos();
    nlohmann::json values = configToJson(editing);
    bool apply = false;
    if (!error.empty()) ImGui::TextColored(ImVec4(1.0f, 0.35f, 0.3f, 1.0f), "%s", error.c_str());
    std::string group;
    bool open = false;
    ImGui::PushItemWidth(ImGui::GetWindowWidth() * 0.42f);  // the rest of the row is the key's name
    for (const ConfigKeyInfo& key : keys) {
        if (key.scope == KeyScope::Run) continue;
        const std::string prefix = key.name.substr(0, key.name.find('.'));
        if (prefix != group) {
            group = prefix;
            const bool startOpen = group == "gi" || group == "render" || group == "tonemap";
            open = ImGui::CollapsingHeader(group.c_str(), startOpen ? ImGuiTreeNodeFlags_DefaultOpen : 0);
        }
        if (!open) continue;
        nlohmann::json value = values[key.name];
        bool released = false;
        const bool changed = drawKey(key, value, released);
        if (changed) {
            try {
                applyConfigValues(editing, nlohmann::json{{key.name, value}}, "settings");
            } catch (const InputError&) {
                // The controls clamp to the key's range and list only allowed strings; a path
                // may still be refused, and then the shown value stays.
            }
        }
        // Frame keys apply while dragged; wider ones once the control is let go (the value
        // shown follows the drag meanwhile).
        if ((changed && key.scope == KeyScope::Frame) || released) apply = true;
    }
    ImGui::PopItemWidth();
    return apply;
}

}  // namespace lpv
