#include "hskel/eval/count_wrong_sides.h"

#include <memory>

#include "hskel/core/error.h"
#include "hskel/mesh/closest_point.h"
#include "hskel/skeleton/pose_geometry.h"

namespace hskel {

SideCount count_wrong_sides(const std::vector<Mesh>& given, const std::vector<Mesh>& remeshed,
                            const std::vector<std::vector<int>>& extremities, int reference, double max_distance) {
  const size_t n = given.size();
  if (remeshed.size() != n || extremities.size() != n || reference < 0 || reference >= static_cast<int>(n))
    throw InvalidInput("count_wrong_sides: one given mesh, one remeshed mesh and one extremity list per pose");
  for (size_t k = 0; k < n; ++k) {
    if (!same_connectivity(given[k], given[reference]))
      throw InvalidInput("count_wrong_sides: the given poses do not share one triangulation");
    if (extremities[k].size() != extremities[reference].size())
      throw InvalidInput("count_wrong_sides: every pose needs as many extremities as the reference");
    for (int v : extremities[k])
      if (v < 0 || v >= remeshed[k].num_vertices())
        throw InvalidInput("count_wrong_sides: extremity vertex " + std::to_string(v) + " out of range");
  }
  // The given pose's vertex nearest remeshed pose k's extremity e: a material point, by index.
  std::vector<std::unique_ptr<ClosestPointQuery>> query;
  for (const Mesh& m : given) query.push_back(std::make_unique<ClosestPointQuery>(m));
  auto material_point = [&](size_t k, size_t e) {
    return query[k]->nearest_vertex(remeshed[k].V().row(extremities[k][e]).transpose());
  };
  SideCount out;
  for (size_t e = 0; e < extremities[reference].size(); ++e) {
    const int point = material_point(reference, e);
    for (size_t k = 0; k < n; ++k) {
      if (static_cast<int>(k) == reference) continue;
      const Mesh& m = given[k];
      ++out.checks;
      if ((m.V().row(material_point(k, e)) - m.V().row(point)).norm() > max_distance * m.bbox_diagonal()) ++out.wrong;
    }
  }
  return out;
}

}  // namespace hskel
