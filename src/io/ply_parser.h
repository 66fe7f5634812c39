// Internal to src/io: a PLY parser (ascii, binary little- and big-endian) shared by read_mesh() and
// read_ply_vertex_properties(). It checks the declared element counts against the file size before reading,
// so a truncated or corrupt file fails with IoError instead of a huge allocation or a read past the end.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace hskel::io_detail {

struct PlyContent {
  int num_vertices = 0;
  // Scalar properties of the `vertex` element, in header order (x, y, z always present).
  std::vector<std::string> vertex_property_names;
  std::vector<std::vector<double>> vertex_columns;  // [property][vertex]
  // Polygons of the `face` element (property `vertex_indices` or `vertex_index`) in compressed form:
  // polygon p is face_indices[face_offsets[p] .. face_offsets[p+1]).
  bool has_face_element = false;
  std::vector<int> face_offsets{0};
  std::vector<int> face_indices;
  std::vector<std::string> notes;
};

// Throws IoError (without the file name) when `bytes` is not a valid PLY file. With `all_vertex_properties`
// false only x, y, z are kept; with `read_faces` false the face data is validated but not stored.
PlyContent parse_ply(std::string_view bytes, bool all_vertex_properties, bool read_faces);

}  // namespace hskel::io_detail
