// libFuzzer target: the EXR readers and the environment projection (ambient.environment) on
// arbitrary bytes.
#include "fuzz_input.h"

#include "core/input_error.h"
#include "io/image_io.h"
#include "lpv/sh_environment.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const std::string path = lpv::fuzz::writeInput(data, size, ".exr");
    try {
        lpv::readExr(path);
    } catch (const lpv::InputError&) {
    }
    try {
        lpv::loadEnvironmentSh(path);
    } catch (const lpv::InputError&) {
    }
    return 0;
}
