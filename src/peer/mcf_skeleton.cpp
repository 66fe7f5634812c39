#include "hskel/peer/mcf_skeleton.h"

#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Polygon_mesh_processing/border.h>
#include <CGAL/Polygon_mesh_processing/triangulate_hole.h>
#include <CGAL/extract_mean_curvature_flow_skeleton.h>

#include <boost/graph/graph_traits.hpp>
#include <vector>

#include "hskel/core/error.h"

namespace hskel {
namespace {
using Kernel = CGAL::Simple_cartesian<double>;
using SurfaceMesh = CGAL::Surface_mesh<Kernel::Point_3>;
using Skeletonization = CGAL::Mean_curvature_flow_skeletonization<SurfaceMesh>;
}  // namespace

Skeleton mcf_skeleton(const Mesh& input) {
  const Mesh mesh = input.num_components() > 1 ? extract_component(input, 0) : input;
  if (mesh.report().non_manifold_edges > 0 || mesh.report().non_manifold_vertices > 0)
    throw InvalidInput("mean-curvature-flow skeleton: the mesh is not manifold");
  SurfaceMesh sm;
  std::vector<SurfaceMesh::Vertex_index> vi(mesh.num_vertices());
  for (int i = 0; i < mesh.num_vertices(); ++i)
    vi[i] = sm.add_vertex(Kernel::Point_3(mesh.V()(i, 0), mesh.V()(i, 1), mesh.V()(i, 2)));
  for (int f = 0; f < mesh.num_faces(); ++f)
    if (sm.add_face(vi[mesh.F()(f, 0)], vi[mesh.F()(f, 1)], vi[mesh.F()(f, 2)]) == SurfaceMesh::null_face())
      throw InvalidInput("mean-curvature-flow skeleton: face " + std::to_string(f) + " breaks the surface's orientation");
  // Holes are filled first (CGAL's hole triangulation), as a user of the peer would: MCF needs a closed surface.
  for (bool filled = true; filled;) {
    filled = false;
    for (auto h : sm.halfedges())
      if (sm.is_border(h)) {
        std::vector<SurfaceMesh::Face_index> patch;
        CGAL::Polygon_mesh_processing::triangulate_hole(sm, h, std::back_inserter(patch));
        filled = !patch.empty();
        break;  // the halfedge range changed: look again
      }
  }
  if (!CGAL::is_closed(sm)) throw InvalidInput("mean-curvature-flow skeleton: the holes could not be closed");
  Skeletonization::Skeleton skeleton;
  try {
    CGAL::extract_mean_curvature_flow_skeleton(sm, skeleton);
  } catch (const std::exception& e) {
    throw SolverFailure(std::string("CGAL mean-curvature-flow skeletonization failed: ") + e.what());
  }
  Skeleton out;
  const auto n = boost::num_vertices(skeleton);
  out.joints.resize(static_cast<Eigen::Index>(n), 3);
  for (auto v : CGAL::make_range(vertices(skeleton))) {
    const auto& p = skeleton[v].point;
    out.joints.row(static_cast<Eigen::Index>(v)) << p.x(), p.y(), p.z();
  }
  for (auto e : CGAL::make_range(edges(skeleton)))
    out.bones.emplace_back(static_cast<int>(source(e, skeleton)), static_cast<int>(target(e, skeleton)));
  if (n == 0) throw SolverFailure("CGAL mean-curvature-flow skeletonization returned an empty skeleton");
  return out;
}

}  // namespace hskel
