// gltf_accessor.cpp: see gltf_accessor.h.
#include "gltf_accessor.h"

#include <algorithm>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <string>

#include <tiny_gltf.h>

namespace bvhsim::scene::gltf {

namespace {

/// Where an accessor's elements are in memory, after every range check.
struct ElementSpan {
    const unsigned char* first = nullptr;  ///< nullptr: no bufferView, all zeros (spec §3.6.2.1)
    std::size_t stride = 0;
    std::size_t count = 0;
    int component_type = 0;
    int component_size = 0;
    int components = 0;
    bool normalized = false;
};

[[noreturn]] void fail(int accessor_index, const std::string& problem) {
    throw std::runtime_error("accessor " + std::to_string(accessor_index) + " " + problem);
}

const tinygltf::Accessor& find_accessor(const tinygltf::Model& model, int accessor_index) {
    if (accessor_index < 0 || static_cast<std::size_t>(accessor_index) >= model.accessors.size())
        throw std::runtime_error("accessor index " + std::to_string(accessor_index) +
                                 " out of range (" + std::to_string(model.accessors.size()) +
                                 " accessors)");
    return model.accessors[accessor_index];
}

ElementSpan locate(const tinygltf::Model& model, int accessor_index) {
    const tinygltf::Accessor& accessor = find_accessor(model, accessor_index);
    ElementSpan span;
    span.component_type = accessor.componentType;
    span.component_size = tinygltf::GetComponentSizeInBytes(accessor.componentType);
    span.components = tinygltf::GetNumComponentsInType(accessor.type);
    span.normalized = accessor.normalized;
    span.count = accessor.count;
    if (span.component_size <= 0) fail(accessor_index, "has an invalid componentType");
    if (span.components <= 0) fail(accessor_index, "has an invalid type");
    if (accessor.sparse.isSparse) fail(accessor_index, "is sparse (not supported)");
    if (accessor.count > std::numeric_limits<std::uint32_t>::max())
        fail(accessor_index, "has an impossible count");
    const std::size_t element_size =
        static_cast<std::size_t>(span.component_size) * span.components;
    if (accessor.bufferView < 0) return span;  // zeros

    if (static_cast<std::size_t>(accessor.bufferView) >= model.bufferViews.size())
        fail(accessor_index, "refers to bufferView " + std::to_string(accessor.bufferView) +
                                 " which does not exist");
    const tinygltf::BufferView& view = model.bufferViews[accessor.bufferView];
    if (view.buffer < 0 || static_cast<std::size_t>(view.buffer) >= model.buffers.size())
        fail(accessor_index, "uses bufferView " + std::to_string(accessor.bufferView) +
                                 " whose buffer " + std::to_string(view.buffer) +
                                 " does not exist");
    const std::vector<unsigned char>& data = model.buffers[view.buffer].data;
    if (view.byteOffset > data.size() || view.byteLength > data.size() - view.byteOffset)
        fail(accessor_index, "uses bufferView " + std::to_string(accessor.bufferView) +
                                 " which extends past the end of buffer " +
                                 std::to_string(view.buffer) + " (" + std::to_string(data.size()) +
                                 " bytes; missing or short .bin?)");
    span.stride = view.byteStride != 0 ? view.byteStride : element_size;
    if (span.stride < element_size) fail(accessor_index, "has a byteStride below its element size");
    if (span.count == 0) return span;
    // All in 64 bits: count < 2^32 and stride <= 252 (spec), so nothing overflows.
    const std::uint64_t end = static_cast<std::uint64_t>(accessor.byteOffset) +
                              static_cast<std::uint64_t>(span.stride) * (span.count - 1) +
                              element_size;
    if (accessor.byteOffset > view.byteLength || end > view.byteLength)
        fail(accessor_index,
             "extends past the end of bufferView " + std::to_string(accessor.bufferView));
    span.first = data.data() + view.byteOffset + accessor.byteOffset;
    return span;
}

template <typename T>
T load(const unsigned char* bytes) {
    T value;
    std::memcpy(&value, bytes, sizeof value);
    return value;
}

/// One component as float; normalized integers per glTF 2.0 spec §3.11.
float component_as_float(const ElementSpan& span, const unsigned char* bytes) {
    switch (span.component_type) {
        case TINYGLTF_COMPONENT_TYPE_FLOAT:
            return load<float>(bytes);
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: {
            const float v = load<std::uint8_t>(bytes);
            return span.normalized ? v / 255.0f : v;
        }
        case TINYGLTF_COMPONENT_TYPE_BYTE: {
            const float v = load<std::int8_t>(bytes);
            return span.normalized ? std::max(v / 127.0f, -1.0f) : v;
        }
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
            const float v = load<std::uint16_t>(bytes);
            return span.normalized ? v / 65535.0f : v;
        }
        case TINYGLTF_COMPONENT_TYPE_SHORT: {
            const float v = load<std::int16_t>(bytes);
            return span.normalized ? std::max(v / 32767.0f, -1.0f) : v;
        }
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
            return static_cast<float>(load<std::uint32_t>(bytes));
        case TINYGLTF_COMPONENT_TYPE_INT:
            return static_cast<float>(load<std::int32_t>(bytes));
        default:
            return 0.0f;  // DOUBLE is not a glTF component type; locate() accepts it only
    }
}

}  // namespace

std::vector<float> read_floats(const tinygltf::Model& model, int accessor_index, int components) {
    const ElementSpan span = locate(model, accessor_index);
    if (span.components != components)
        fail(accessor_index, "has " + std::to_string(span.components) +
                                 " components per element, expected " + std::to_string(components));
    if (span.component_type == TINYGLTF_COMPONENT_TYPE_DOUBLE)
        fail(accessor_index, "has the non-glTF componentType DOUBLE");
    std::vector<float> values(span.count * components, 0.0f);
    if (span.first == nullptr) return values;
    for (std::size_t e = 0; e < span.count; ++e) {
        const unsigned char* element = span.first + e * span.stride;
        for (int c = 0; c < components; ++c)
            values[e * components + c] =
                component_as_float(span, element + c * span.component_size);
    }
    return values;
}

std::vector<std::uint32_t> read_indices(const tinygltf::Model& model, int accessor_index) {
    const ElementSpan span = locate(model, accessor_index);
    if (span.components != 1) fail(accessor_index, "of indices is not SCALAR");
    const int type = span.component_type;
    if (type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE &&
        type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
        type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT)
        fail(accessor_index, "of indices has a componentType other than an unsigned integer");
    std::vector<std::uint32_t> indices(span.count, 0);
    if (span.first == nullptr) return indices;
    for (std::size_t e = 0; e < span.count; ++e) {
        const unsigned char* element = span.first + e * span.stride;
        indices[e] = type == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE ? load<std::uint8_t>(element)
                     : type == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT
                         ? load<std::uint16_t>(element)
                         : load<std::uint32_t>(element);
    }
    return indices;
}

}  // namespace bvhsim::scene::gltf
