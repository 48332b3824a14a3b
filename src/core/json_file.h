// Reads a small JSON document (camera files, view scripts) within the limits of json_limits.h:
// one InputError naming the file for a missing, oversized, too deeply nested or malformed file.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

namespace lpv {

nlohmann::json readSmallJsonFile(const std::string& path, const char* what);

}  // namespace lpv
