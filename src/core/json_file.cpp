#include "core/json_file.h"

#include <filesystem>
#include <fstream>

#include "core/input_error.h"
#include "core/json_limits.h"

namespace lpv {

nlohmann::json readSmallJsonFile(const std::string& path, const char* what) {
    std::error_code error;
    std::ifstream in(path, std::ios::binary);
    if (!in || std::filesystem::is_directory(path, error)) throw InputError(path + ": cannot open");
    // Bounded read: a device such as /dev/zero would otherwise be read until memory runs out.
    std::string text(kMaxConfigFileBytes + 1, '\0');
    in.read(text.data(), std::streamsize(text.size()));
    text.resize(size_t(in.gcount()));
    if (text.size() > kMaxConfigFileBytes)
        throw InputError(path + ": larger than " + std::to_string(kMaxConfigFileBytes) + " bytes for " + what);
    // The depth is checked before parsing: the parser recurses once per level.
    if (jsonNestingDepth(text) > kMaxJsonNesting)
        throw InputError(path + ": JSON nested more than " + std::to_string(kMaxJsonNesting) + " levels deep");
    nlohmann::json document = nlohmann::json::parse(text, nullptr, false);
    if (document.is_discarded()) throw InputError(path + ": malformed JSON (expected " + what + ")");
    return document;
}

}  // namespace lpv
