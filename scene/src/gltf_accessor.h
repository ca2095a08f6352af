// gltf_accessor.h: bounds-checked reading of glTF accessors (glTF 2.0 spec §3.6).
//
// tinygltf parses the JSON and the buffers but does not check that an accessor's elements lie
// inside its bufferView and buffer; these readers do, and throw std::runtime_error with a
// one-line reason ("accessor 3 extends past bufferView 1") instead of reading out of bounds.
#pragma once

#include <cstdint>
#include <vector>

namespace tinygltf {
class Model;
}

namespace bvhsim::scene::gltf {

/// The accessor's elements as `components` floats each (normalized integers mapped per spec
/// §3.11, other integers converted). Throws when the accessor index, its type (must have
/// exactly `components` components), its bufferView or its byte range are invalid.
std::vector<float> read_floats(const tinygltf::Model& model, int accessor_index, int components);

/// A SCALAR accessor of UNSIGNED_BYTE / UNSIGNED_SHORT / UNSIGNED_INT (spec §3.7.2.1).
std::vector<std::uint32_t> read_indices(const tinygltf::Model& model, int accessor_index);

}  // namespace bvhsim::scene::gltf
