// libFuzzer target: the glTF loader on arbitrary bytes, as a .gltf (JSON) file; inputs that start
// with the GLB magic go through the binary path (the loader looks at the bytes, not the name).
#include "fuzz_input.h"

#include "core/input_error.h"
#include "scene/gltf_loader.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const std::string path = lpv::fuzz::writeInput(data, size, ".gltf");
    try {
        lpv::loadGltfScene(path);
    } catch (const lpv::InputError&) {
    }
    return 0;
}
