#include "hskel/signature/value_histogram.h"

#include <cmath>
#include <limits>
#include <vector>

#include "hskel/core/error.h"
#include "hskel/geometry/mass_matrix.h"
#include "hskel/geometry/sublevel_areas.h"

namespace hskel {

Eigen::VectorXd value_histogram(const Mesh& mesh, const Eigen::VectorXd& field, double lo, double hi,
                                int bins) {
  if (bins < 1) throw InvalidInput("value_histogram: bins must be >= 1");
  if (!(lo < hi)) throw InvalidInput("value_histogram: the range needs lo < hi");
  if (field.size() != mesh.num_vertices())
    throw InvalidInput("value_histogram: the field needs one value per vertex");
  // sublevel_areas takes +inf as "above every level": faces with an undefined corner are given +inf there and
  // their area removed from the total by the last (infinite) level.
  Eigen::VectorXd face_area = face_areas(mesh);
  Eigen::VectorXd u = field;
  for (int v = 0; v < u.size(); ++v)
    if (!std::isfinite(u[v])) u[v] = std::numeric_limits<double>::infinity();
  for (int f = 0; f < mesh.num_faces(); ++f)
    for (int k = 0; k < 3; ++k)
      if (!std::isfinite(u[mesh.F()(f, k)])) face_area[f] = 0.0;
  std::vector<double> edges(bins - 1);
  for (int k = 1; k < bins; ++k) edges[k - 1] = lo + (hi - lo) * k / bins;
  const std::vector<double> below = sublevel_areas(mesh, face_area, u, edges);
  const double total = face_area.sum();
  if (!(total > 0.0)) throw InvalidInput("value_histogram: the field is defined on no face");
  Eigen::VectorXd h(bins);
  double previous = 0.0;
  for (int k = 0; k < bins - 1; ++k) {
    h[k] = (below[k] - previous) / total;
    previous = below[k];
  }
  h[bins - 1] = (total - previous) / total;
  return h;
}

}  // namespace hskel
