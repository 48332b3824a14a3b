// libFuzzer target: the config reader and the --set parser. The input is a config file; each of
// its lines is also applied as a --set override, then the result is validated.
#include "fuzz_input.h"

#include <sstream>

#include "config/config.h"
#include "core/input_error.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const std::string path = lpv::fuzz::writeInput(data, size, ".json");
    lpv::Config config;
    try {
        lpv::applyConfigFile(config, path);
    } catch (const lpv::InputError&) {
    }
    std::istringstream lines(std::string(reinterpret_cast<const char*>(data), size));
    for (std::string line; std::getline(lines, line);) {
        try {
            lpv::applyOverride(config, line);
        } catch (const lpv::InputError&) {
        }
    }
    try {
        lpv::validateConfig(config);
    } catch (const lpv::InputError&) {
    }
    return 0;
}
