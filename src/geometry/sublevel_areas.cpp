#include "hskel/geometry/sublevel_areas.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "hskel/core/error.h"

namespace hskel {

// Hand-written: a few lines of clipping that no available library offers for a scalar field on a mesh.
std::vector<double> sublevel_areas(const Mesh& mesh, const Eigen::VectorXd& face_area, const Eigen::VectorXd& field,
                                   const std::vector<double>& levels) {
  if (field.size() != mesh.num_vertices()) throw InvalidInput("sublevel_areas: field size != vertex count");
  if (face_area.size() != mesh.num_faces()) throw InvalidInput("sublevel_areas: face_area size != face count");
  double top = -std::numeric_limits<double>::infinity();
  for (double l : levels) {
    if (std::isnan(l)) throw InvalidInput("sublevel_areas: a level is NaN");
    top = std::max(top, l);
  }
  for (int v = 0; v < field.size(); ++v)
    if (std::isnan(field[v]) || field[v] == -std::numeric_limits<double>::infinity())
      throw InvalidInput("sublevel_areas: vertex " + std::to_string(v) + " has a NaN or -inf value");
  std::vector<double> area(levels.size(), 0.0);
  const auto& F = mesh.F();
  for (int f = 0; f < F.rows(); ++f) {
    double u[3] = {field[F(f, 0)], field[F(f, 1)], field[F(f, 2)]};
    if (std::min({u[0], u[1], u[2]}) > top) continue;  // the usual case: a small ball on a large mesh
    std::sort(u, u + 3);
    for (size_t i = 0; i < levels.size(); ++i) {
      const double l = levels[i];
      if (u[0] > l) continue;
      if (u[2] <= l) {
        area[i] += face_area[f];
        continue;
      }
      // Linear u over the triangle: the part below l is a corner triangle at u[0] (when u[1] > l), or the
      // complement of one at u[2]; its area is the face's times the product of the two edges' fractions.
      // An infinite value gives a zero fraction from that vertex's side.
      auto fraction = [](double from, double to, double at) {
        return std::isinf(to) ? 0.0 : std::clamp((at - from) / (to - from), 0.0, 1.0);
      };
      if (u[1] > l)
        area[i] += face_area[f] * fraction(u[0], u[1], l) * fraction(u[0], u[2], l);
      else
        area[i] += face_area[f] * (1.0 - (1.0 - fraction(u[0], u[2], l)) * (1.0 - fraction(u[1], u[2], l)));
    }
  }
  return area;
}

}  // namespace hskel
