#include "hskel/remesh/isotropic_remesh.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/border.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/remesh.h>
#include <CGAL/Polygon_mesh_processing/triangulate_hole.h>
#include <CGAL/Surface_mesh.h>

#include <array>
#include <vector>

#include "hskel/core/error.h"

namespace hskel {
namespace {
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using SurfaceMesh = CGAL::Surface_mesh<Kernel::Point_3>;
namespace PMP = CGAL::Polygon_mesh_processing;
}  // namespace

bool IsotropicRemeshOptions::is_valid(std::string* why) const {
  auto fail = [&](const char* m) {
    if (why) *why = m;
    return false;
  };
  if (target_edge_length <= 0.0 && !(relative_edge_length > 0.0 && relative_edge_length < 1.0))
    return fail("relative_edge_length must be in (0, 1) when target_edge_length is not given");
  if (iterations < 1 || iterations > 100) return fail("iterations must be in [1, 100]");
  return true;
}

Mesh isotropic_remesh(const Mesh& mesh, const IsotropicRemeshOptions& options, const Reporter& reporter) {
  std::string why;
  if (!options.is_valid(&why)) throw InvalidInput("isotropic remesh options: " + why);
  if (mesh.report().non_manifold_edges > 0 || mesh.report().non_manifold_vertices > 0)
    throw InvalidInput("isotropic remeshing needs a manifold mesh; this one has " +
                       std::to_string(mesh.report().non_manifold_edges) + " non-manifold edges and " +
                       std::to_string(mesh.report().non_manifold_vertices) + " non-manifold vertices");
  std::vector<Kernel::Point_3> points(mesh.num_vertices());
  for (int i = 0; i < mesh.num_vertices(); ++i) points[i] = {mesh.V()(i, 0), mesh.V()(i, 1), mesh.V()(i, 2)};
  std::vector<std::array<std::size_t, 3>> polygons(mesh.num_faces());
  for (int f = 0; f < mesh.num_faces(); ++f)
    polygons[f] = {static_cast<std::size_t>(mesh.F()(f, 0)), static_cast<std::size_t>(mesh.F()(f, 1)),
                static_cast<std::size_t>(mesh.F()(f, 2))};
  SurfaceMesh sm;
  if (!PMP::is_polygon_soup_a_polygon_mesh(polygons))
    throw InvalidInput("isotropic remeshing: the faces do not form a valid oriented polygon mesh");
  PMP::polygon_soup_to_polygon_mesh(points, polygons, sm);

  const double length =
      options.target_edge_length > 0.0 ? options.target_edge_length : options.relative_edge_length * mesh.bbox_diagonal();
  reporter.info("remeshing " + std::to_string(mesh.num_faces()) + " faces to target edge length " +
                std::to_string(length));
  if (options.fill_holes) {
    // One hole at a time: filling one changes the halfedge range, so the border is looked for again.
    for (bool filled = true; filled;) {
      filled = false;
      for (auto h : sm.halfedges())
        if (sm.is_border(h)) {
          std::vector<SurfaceMesh::Face_index> patch;
          std::vector<SurfaceMesh::Vertex_index> added;
          try {
            PMP::triangulate_refine_and_fair_hole(sm, h, std::back_inserter(patch), std::back_inserter(added));
          } catch (const std::exception& e) {
            throw SolverFailure(std::string("CGAL hole filling failed: ") + e.what());
          }
          filled = !patch.empty();
          break;
        }
    }
    if (!CGAL::is_closed(sm)) throw SolverFailure("isotropic remeshing: a hole could not be filled");
    reporter.debug("holes filled before remeshing");
  }
  try {
    std::vector<SurfaceMesh::Halfedge_index> border;
    PMP::border_halfedges(faces(sm), sm, std::back_inserter(border));
    auto constrained = sm.add_property_map<SurfaceMesh::Edge_index, bool>("e:constrained", false).first;
    if (options.protect_boundaries)
      for (auto h : border) constrained[sm.edge(h)] = true;
    PMP::isotropic_remeshing(sm.faces(), length, sm,
                             CGAL::parameters::number_of_iterations(options.iterations)
                                 .edge_is_constrained_map(constrained)
                                 .protect_constraints(false));
  } catch (const std::exception& e) {
    throw SolverFailure(std::string("CGAL isotropic remeshing failed: ") + e.what());
  }
  sm.collect_garbage();
  Eigen::MatrixX3d V(sm.number_of_vertices(), 3);
  std::vector<int> index(sm.num_vertices(), -1);
  int k = 0;
  for (auto v : sm.vertices()) {
    const auto& p = sm.point(v);
    V.row(k) << p.x(), p.y(), p.z();
    index[v.idx()] = k++;
  }
  Eigen::MatrixX3i F(sm.number_of_faces(), 3);
  k = 0;
  for (auto f : sm.faces()) {
    int c = 0;
    for (auto v : vertices_around_face(sm.halfedge(f), sm)) F(k, c++) = index[v.idx()];
    ++k;
  }
  return Mesh(std::move(V), std::move(F));
}

}  // namespace hskel
