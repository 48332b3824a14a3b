// Paths to files that ship with the repository (environment maps, the toolkit's script):
// absolute paths as given, relative ones below the repository root compiled into the build; the
// LPV_DATA_DIR environment variable overrides that root (an installed or moved tree).
#pragma once

#include <string>

namespace lpv {

std::string resolveRepositoryPath(const std::string& path);

}  // namespace lpv
