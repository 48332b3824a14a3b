#include "core/repository_path.h"

#include <cstdlib>
#include <filesystem>

namespace lpv {

std::string resolveRepositoryPath(const std::string& configured) {
    std::filesystem::path path(configured);
    if (path.is_absolute()) return configured;
    const char* root = std::getenv("LPV_DATA_DIR");
    return (std::filesystem::path(root && *root ? root : LPV_SOURCE_DIR) / path).lexically_normal().string();
}

}  // namespace lpv
