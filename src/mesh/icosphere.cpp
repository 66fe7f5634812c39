#include "hskel/mesh/icosphere.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <utility>
#include <vector>

#include "hskel/core/error.h"

namespace hskel {

Mesh icosphere(int subdivisions, double radius) {
  if (subdivisions < 0 || subdivisions > 9) throw InvalidInput("icosphere: subdivisions must be in [0, 9]");
  if (!(radius > 0.0)) throw InvalidInput("icosphere: the radius must be positive");
  const double t = (1.0 + std::sqrt(5.0)) / 2.0;
  std::vector<Eigen::Vector3d> v = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0}, {0, -1, t}, {0, 1, t},
                                    {0, -1, -t}, {0, 1, -t}, {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
  std::vector<Eigen::Vector3i> f = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
                                    {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                                    {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
                                    {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
  for (auto& p : v) p.normalize();
  for (int s = 0; s < subdivisions; ++s) {
    std::map<std::pair<int, int>, int> mid;
    auto midpoint = [&](int a, int b) {
      auto key = std::minmax(a, b);
      auto it = mid.find(key);
      if (it != mid.end()) return it->second;
      v.push_back((v[a] + v[b]).normalized());
      return mid[key] = static_cast<int>(v.size()) - 1;
    };
    std::vector<Eigen::Vector3i> nf;
    for (const auto& tri : f) {
      const int a = midpoint(tri[0], tri[1]), b = midpoint(tri[1], tri[2]), c = midpoint(tri[2], tri[0]);
      nf.push_back({tri[0], a, c});
      nf.push_back({tri[1], b, a});
      nf.push_back({tri[2], c, b});
      nf.push_back({a, b, c});
    }
    f = std::move(nf);
  }
  Eigen::MatrixX3d V(v.size(), 3);
  for (size_t i = 0; i < v.size(); ++i) V.row(i) = radius * v[i].transpose();
  Eigen::MatrixX3i F(f.size(), 3);
  for (size_t i = 0; i < f.size(); ++i) F.row(i) = f[i].transpose();
  return Mesh(V, F);
}

}  // namespace hskel
