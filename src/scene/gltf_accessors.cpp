#include "scene/gltf_accessors.h"

#include <algorithm>
#include <cstring>

#include <tiny_gltf.h>

#include "core/input_error.h"

namespace lpv {

namespace {

int componentSize(int componentType) {
    switch (componentType) {
        case TINYGLTF_COMPONENT_TYPE_BYTE:
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return 1;
        case TINYGLTF_COMPONENT_TYPE_SHORT:
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return 2;
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
        case TINYGLTF_COMPONENT_TYPE_FLOAT: return 4;
        default: return 0;  // INT and DOUBLE are not valid glTF accessor component types
    }
}

int componentCount(int type) {
    switch (type) {
        case TINYGLTF_TYPE_SCALAR: return 1;
        case TINYGLTF_TYPE_VEC2: return 2;
        case TINYGLTF_TYPE_VEC3: return 3;
        case TINYGLTF_TYPE_VEC4: return 4;
        default: return 0;  // matrices are never vertex attributes or indices
    }
}

template <typename T>
T loadUnaligned(const uint8_t* p) {
    T value;
    std::memcpy(&value, p, sizeof(T));
    return value;
}

[[noreturn]] void fail(const std::string& file, const std::string& what, const std::string& text) {
    throw InputError(file + ": " + what + ": " + text);
}

}  // namespace

AccessorView resolveAccessor(const tinygltf::Model& model, int index, int expectedComponents,
                             const std::string& file, const std::string& what) {
    if (index < 0 || size_t(index) >= model.accessors.size())
        fail(file, what, "accessor index " + std::to_string(index) + " out of range");
    const tinygltf::Accessor& accessor = model.accessors[size_t(index)];
    const std::string name = "accessor " + std::to_string(index);
    if (accessor.sparse.isSparse) fail(file, what, name + " is sparse (sparse accessors are not supported)");
    if (accessor.bufferView < 0) fail(file, what, name + " has no bufferView (not supported)");
    if (size_t(accessor.bufferView) >= model.bufferViews.size())
        fail(file, what, name + " refers to missing bufferView " + std::to_string(accessor.bufferView));
    const tinygltf::BufferView& bufferView = model.bufferViews[size_t(accessor.bufferView)];
    if (bufferView.buffer < 0 || size_t(bufferView.buffer) >= model.buffers.size())
        fail(file, what, "bufferView " + std::to_string(accessor.bufferView) + " refers to missing buffer " +
                             std::to_string(bufferView.buffer));
    const tinygltf::Buffer& buffer = model.buffers[size_t(bufferView.buffer)];

    const int size = componentSize(accessor.componentType);
    const int components = componentCount(accessor.type);
    if (size == 0) fail(file, what, name + " has unsupported componentType " + std::to_string(accessor.componentType));
    if (components == 0) fail(file, what, name + " has an unsupported type (matrix or unknown)");
    if (expectedComponents != 0 && components != expectedComponents)
        fail(file, what, name + " has " + std::to_string(components) + " components, expected " +
                             std::to_string(expectedComponents));

    // All arithmetic in 64 bits with explicit overflow guards: counts come from the file.
    const uint64_t elementSize = uint64_t(size) * uint64_t(components);
    const uint64_t stride = bufferView.byteStride != 0 ? uint64_t(bufferView.byteStride) : elementSize;
    if (stride < elementSize)
        fail(file, what, "bufferView " + std::to_string(accessor.bufferView) + " byteStride " +
                             std::to_string(stride) + " is smaller than the element size " + std::to_string(elementSize));
    if (accessor.count == 0) fail(file, what, name + " has count 0");
    if (uint64_t(accessor.count) > (uint64_t(1) << 32)) fail(file, what, name + " has an absurd count");
    if (uint64_t(bufferView.byteOffset) > buffer.data.size() ||
        uint64_t(bufferView.byteLength) > buffer.data.size() - uint64_t(bufferView.byteOffset))
        fail(file, what, "bufferView " + std::to_string(accessor.bufferView) + " (offset " +
                             std::to_string(bufferView.byteOffset) + ", length " + std::to_string(bufferView.byteLength) +
                             ") is outside buffer " + std::to_string(bufferView.buffer) + " (" +
                             std::to_string(buffer.data.size()) + " bytes)");
    const uint64_t lastByte = uint64_t(accessor.byteOffset) + (uint64_t(accessor.count) - 1) * stride + elementSize;
    if (lastByte > uint64_t(bufferView.byteLength))
        fail(file, what, name + " (offset " + std::to_string(accessor.byteOffset) + ", count " +
                             std::to_string(accessor.count) + ") reads past the end of bufferView " +
                             std::to_string(accessor.bufferView) + " (" + std::to_string(bufferView.byteLength) + " bytes)");

    AccessorView view;
    view.data = buffer.data.data() + bufferView.byteOffset + accessor.byteOffset;
    view.count = accessor.count;
    view.stride = size_t(stride);
    view.componentType = accessor.componentType;
    view.components = components;
    view.normalized = accessor.normalized;
    return view;
}

float readAccessorFloat(const AccessorView& view, size_t element, int component) {
    const uint8_t* p = view.data + element * view.stride;
    switch (view.componentType) {
        case TINYGLTF_COMPONENT_TYPE_FLOAT: return loadUnaligned<float>(p + 4 * component);
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: {
            const float c = float(p[component]);
            return view.normalized ? c / 255.0f : c;
        }
        case TINYGLTF_COMPONENT_TYPE_BYTE: {
            const float c = float(int8_t(p[component]));
            return view.normalized ? std::max(c / 127.0f, -1.0f) : c;
        }
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
            const float c = float(loadUnaligned<uint16_t>(p + 2 * component));
            return view.normalized ? c / 65535.0f : c;
        }
        case TINYGLTF_COMPONENT_TYPE_SHORT: {
            const float c = float(loadUnaligned<int16_t>(p + 2 * component));
            return view.normalized ? std::max(c / 32767.0f, -1.0f) : c;
        }
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: {
            const float c = float(loadUnaligned<uint32_t>(p + 4 * component));
            return view.normalized ? c / 4294967295.0f : c;
        }
        default: return 0.0f;  // rejected by resolveAccessor
    }
}

void readAccessorFloats(const AccessorView& view, int n, float fill, std::vector<float>& out) {
    out.assign(view.count * size_t(n), fill);
    const int used = std::min(view.components, n);
    if (view.componentType == TINYGLTF_COMPONENT_TYPE_FLOAT) {
        // Fast path for the common case: plain floats, possibly interleaved.
        for (size_t i = 0; i < view.count; ++i)
            std::memcpy(&out[i * size_t(n)], view.data + i * view.stride, sizeof(float) * size_t(used));
        return;
    }
    for (size_t i = 0; i < view.count; ++i)
        for (int c = 0; c < used; ++c) out[i * size_t(n) + size_t(c)] = readAccessorFloat(view, i, c);
}

void readAccessorIndices(const AccessorView& view, const std::string& file, const std::string& what,
                         std::vector<uint32_t>& out) {
    if (view.components != 1) fail(file, what, "indices must be SCALAR");
    out.resize(view.count);
    switch (view.componentType) {
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
            for (size_t i = 0; i < view.count; ++i) out[i] = view.data[i * view.stride];
            break;
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
            for (size_t i = 0; i < view.count; ++i) out[i] = loadUnaligned<uint16_t>(view.data + i * view.stride);
            break;
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
            for (size_t i = 0; i < view.count; ++i) out[i] = loadUnaligned<uint32_t>(view.data + i * view.stride);
            break;
        default: fail(file, what, "indices must be unsigned byte, short or int");
    }
}

}  // namespace lpv
