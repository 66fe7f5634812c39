#include "hskel/signature/conformal_factor.h"

#include <memory>
#include <vector>

#include "hskel/core/error.h"
#include "hskel/geometry/curvature.h"

namespace hskel {

Eigen::VectorXd conformal_factor(const Mesh& mesh, const MeshOperators& ops,
                                 const ConformalFactorOptions& options, const CholeskySolver* factored) {
  const int n = mesh.num_vertices();
  if (ops.L.rows() != n || ops.L.cols() != n || ops.vertex_area.size() != n)
    throw InvalidInput("conformal_factor: the operators have " + std::to_string(ops.L.rows()) +
                       " rows for a mesh of " + std::to_string(n) +
                       " vertices (build them with mesh_operators)");
  const Eigen::VectorXd defect = angle_defect(mesh);
  const std::vector<int>& component = mesh.vertex_component();
  const int components = mesh.num_components();
  std::vector<double> defect_sum(components, 0.0), area(components, 0.0);
  std::vector<int> pin(components, -1);
  for (int v = 0; v < n; ++v) {
    const int c = component[v];
    if (c < 0) continue;
    defect_sum[c] += defect[v];
    area[c] += ops.vertex_area[v];
    if (pin[c] < 0) pin[c] = v;
  }
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(n);
  for (int v = 0; v < n; ++v) {
    const int c = component[v];
    if (c >= 0 && area[c] > 0.0) rhs[v] = defect_sum[c] / area[c] * ops.vertex_area[v] - defect[v];
  }
  // Unreferenced vertices have no row in L: pinned too, so that the free system stays definite.
  std::vector<int> fixed;
  for (int c = 0; c < components; ++c)
    if (pin[c] >= 0) fixed.push_back(pin[c]);
  for (int v = 0; v < n; ++v)
    if (component[v] < 0) fixed.push_back(v);
  std::unique_ptr<CholeskySolver> own;
  if (factored) {
    if (factored->size() != n || factored->fixed() != fixed)
      throw InvalidInput(
          "conformal_factor: the given factorisation fixes other vertices than the first of each "
          "component and the unreferenced ones");
  } else {
    const Eigen::VectorXi* order = ops.elimination_order.size() == n ? &ops.elimination_order : nullptr;
    own = std::make_unique<CholeskySolver>(ops.L, fixed, options.solver, order);
    factored = own.get();
  }
  Eigen::VectorXd phi = factored->solve(rhs, Eigen::VectorXd::Zero(static_cast<int>(fixed.size())));
  std::vector<double> weighted(components, 0.0);
  for (int v = 0; v < n; ++v)
    if (component[v] >= 0) weighted[component[v]] += phi[v] * ops.vertex_area[v];
  for (int v = 0; v < n; ++v) {
    const int c = component[v];
    phi[v] = c < 0 ? 0.0 : phi[v] - (area[c] > 0.0 ? weighted[c] / area[c] : 0.0);
  }
  return phi;
}

}  // namespace hskel
