// Triangle mesh with an immutable topology built once and validated on construction (STYLE.md "Types at
// the boundary"). Each pose is its own Mesh: poses never share connectivity.
//
// Conventions
//   V   #V by 3 vertex positions
//   F   #F by 3 vertex indices per triangle (counter-clockwise seen from outside = outward normal)
//   E   #E by 2 undirected edges, E(e,0) < E(e,1)
//   FE  #F by 3 edge index of the side from corner k to corner (k+1)%3 of each face
//   EF  #E by 2 faces on each side of an edge (-1 where there is none: boundary); for a non-manifold edge the
//       first two faces found are kept and the edge is listed in non_manifold_edges()
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

namespace hskel {

// Counts describing the quality of a mesh, filled on construction. None of these is an error by itself;
// readers log them as warnings and algorithms state which they require.
struct MeshReport {
  int boundary_loops = 0;
  int non_manifold_edges = 0;      // edges with more than two incident faces
  int non_manifold_vertices = 0;   // vertices whose incident faces form more than one fan
  int components = 0;              // connected components (by shared edges/vertices of faces)
  int degenerate_faces = 0;        // faces of (numerically) zero area
  int unreferenced_vertices = 0;   // vertices in no face
  int euler_characteristic = 0;    // V - E + F over referenced vertices

  // One line per non-zero count, e.g. "2 boundary loops (holes)".
  std::vector<std::string> describe() const;
};

class Mesh {
 public:
  Mesh() = default;
  // Builds the topology. Throws InvalidInput when F is empty, an index is out of range, a face repeats a
  // vertex, or a coordinate is not finite.
  Mesh(Eigen::MatrixX3d V, Eigen::MatrixX3i F);

  const Eigen::MatrixX3d& V() const { return V_; }
  const Eigen::MatrixX3i& F() const { return F_; }
  const Eigen::MatrixX2i& E() const { return E_; }
  const Eigen::MatrixX3i& FE() const { return FE_; }
  const Eigen::MatrixX2i& EF() const { return EF_; }

  int num_vertices() const { return static_cast<int>(V_.rows()); }
  int num_faces() const { return static_cast<int>(F_.rows()); }
  int num_edges() const { return static_cast<int>(E_.rows()); }

  // Vertex-to-face and vertex-to-vertex adjacency in compressed form: the faces of vertex v are
  // vf_index()[vf_offset()[v] .. vf_offset()[v+1]); likewise for neighbours with vv_*.
  const std::vector<int>& vf_offset() const { return vf_offset_; }
  const std::vector<int>& vf_index() const { return vf_index_; }
  const std::vector<int>& vv_offset() const { return vv_offset_; }
  const std::vector<int>& vv_index() const { return vv_index_; }

  bool is_boundary_edge(int e) const { return EF_(e, 1) < 0; }
  // True for vertices on a boundary loop.
  const std::vector<bool>& boundary_vertex() const { return boundary_vertex_; }
  // Boundary loops as ordered vertex cycles.
  const std::vector<std::vector<int>>& boundary_loops() const { return boundary_loops_; }
  const std::vector<int>& non_manifold_edges() const { return non_manifold_edges_; }

  // Connected component id per vertex (0..num_components-1, largest component first by face count;
  // unreferenced vertices get -1) and per face.
  const std::vector<int>& vertex_component() const { return vertex_component_; }
  const std::vector<int>& face_component() const { return face_component_; }
  int num_components() const { return report_.components; }

  // Edge between a and b, or -1.
  int find_edge(int a, int b) const;

  const MeshReport& report() const { return report_; }

  // Length of the bounding-box diagonal.
  double bbox_diagonal() const;
  // Mean edge length.
  double mean_edge_length() const;
  // Total surface area.
  double area() const;

 private:
  void build_topology();

  Eigen::MatrixX3d V_;
  Eigen::MatrixX3i F_;
  Eigen::MatrixX2i E_;
  Eigen::MatrixX3i FE_;
  Eigen::MatrixX2i EF_;
  std::vector<int> vf_offset_, vf_index_, vv_offset_, vv_index_;
  std::vector<bool> boundary_vertex_;
  std::vector<std::vector<int>> boundary_loops_;
  std::vector<int> non_manifold_edges_;
  std::vector<int> vertex_component_, face_component_;
  MeshReport report_;
};

// The sub-mesh made of the faces of one component, with its vertices renumbered. `vertex_map` (optional)
// receives, for each new vertex, its index in `mesh`.
Mesh extract_component(const Mesh& mesh, int component, std::vector<int>* vertex_map = nullptr);

}  // namespace hskel
