// Internal to src/io: bounds-checked reading of glTF accessors, shared by the mesh reader (read_gltf.cpp)
// and the skinned-animation reader (gltf_animation.cpp).
#pragma once

#include <tiny_gltf.h>

#include <cstddef>
#include <string>

namespace hskel::io_detail {

// Image decoding callback that skips images: only geometry is read.
bool gltf_skip_image(tinygltf::Image*, const int, std::string*, std::string*, int, int, const unsigned char*, int,
                     void*);

struct AccessorView {
  const unsigned char* data = nullptr;
  size_t count = 0;
  size_t stride = 0;
  int component_type = 0;
  int components = 0;
  bool normalized = false;
};

// The accessor `index`, checked against its bufferView and buffer; IoError (via fail) naming `what`.
AccessorView view_accessor(const tinygltf::Model& model, int index, const std::string& what);

// Component `component` of element `element`, converted to double (normalised integers mapped to [0,1]/[-1,1]).
double read_component(const AccessorView& v, size_t element, int component);

}  // namespace hskel::io_detail
