// Bounds-checked reading of glTF accessors (part of the glTF loader, gltf_loader.h).
// tinygltf parses the JSON and loads the buffers but does not check that an accessor stays
// inside its buffer view and buffer; everything here does, so that bad files give an
// InputError instead of an out-of-bounds read.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>

namespace tinygltf {
class Model;
}

namespace lpv {

// A resolved, validated accessor: element i starts at data + i * stride.
struct AccessorView {
    const uint8_t* data = nullptr;
    size_t count = 0;
    size_t stride = 0;
    int componentType = 0;  // TINYGLTF_COMPONENT_TYPE_*
    int components = 0;     // 1 (SCALAR) .. 4 (VEC4)
    bool normalized = false;
};

// Resolves accessor `index` and checks it: in range, not sparse, has a buffer view, a known
// component type, a type with `expectedComponents` components (0 = any of 1..4) and all its
// bytes inside the buffer view and the buffer. `what` names the use ("POSITION of mesh 'x'")
// in the error message. Throws InputError("<file>: <what>: ...").
AccessorView resolveAccessor(const tinygltf::Model& model, int index, int expectedComponents,
                             const std::string& file, const std::string& what);

// Reads component c of element i as float, applying the glTF normalisation rules for
// normalized integer components (unsigned: c / max, signed: max(c / max, -1)).
float readAccessorFloat(const AccessorView& view, size_t element, int component);

// Reads all elements as floats into `out` (count * n floats, n = min(view.components, n)).
// Components beyond the accessor's are left at `fill`.
void readAccessorFloats(const AccessorView& view, int n, float fill, std::vector<float>& out);

// Reads a SCALAR index accessor (unsigned byte, short or int) into `out`.
void readAccessorIndices(const AccessorView& view, const std::string& file, const std::string& what,
                         std::vector<uint32_t>& out);

}  // namespace lpv
