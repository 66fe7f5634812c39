#include "plateau_centres.h"

#include <cmath>
#include <string>

#include "hskel/core/error.h"

namespace hskel {

std::vector<int> plateau_centres(const std::vector<int>& maxima, const std::vector<double>& score,
                                 const std::vector<double>& arc, const std::vector<bool>& allowed,
                                 double fraction) {
  const int T = static_cast<int>(score.size());
  if (arc.size() != score.size() || allowed.size() != score.size())
    throw InvalidInput("plateau_centres: " + std::to_string(score.size()) + " scores, " +
                       std::to_string(arc.size()) + " arc lengths and " + std::to_string(allowed.size()) +
                       " allowed flags");
  if (!(fraction >= 0.0 && fraction < 1.0)) throw InvalidInput("plateau_centres: the fraction must be in [0, 1)");
  for (size_t q = 0; q < maxima.size(); ++q) {
    const int t = maxima[q];
    if (t < 0 || t >= T || !allowed[t] || (q > 0 && t <= maxima[q - 1]))
      throw InvalidInput("plateau_centres: the maxima must be increasing allowed indices (maximum " +
                         std::to_string(q) + " is " + std::to_string(t) + ")");
  }
  if (fraction == 0.0) return maxima;
  const int n = static_cast<int>(maxima.size());
  std::vector<int> out;
  out.reserve(maxima.size());
  for (int q = 0; q < n; ++q) {
    const int t = maxima[q];
    // Half the way to each neighbour: from the first index past the midpoint with the previous maximum to the last
    // before the midpoint with the next, so that two neighbours' runs never share an index and the result stays
    // increasing.
    const int first = q > 0 ? (maxima[q - 1] + t) / 2 + 1 : 0;
    const int last = q + 1 < n ? (t + maxima[q + 1] + 1) / 2 - 1 : T - 1;
    const double level = (1.0 - fraction) * score[t];
    int a = t, c = t;
    while (a - 1 >= first && allowed[a - 1] && score[a - 1] >= level) --a;
    while (c + 1 <= last && allowed[c + 1] && score[c + 1] >= level) ++c;
    double centre = 0.0;
    for (int u = a; u <= c; ++u) centre += arc[u];
    centre /= static_cast<double>(c - a + 1);
    int best = t;
    for (int u = a; u <= c; ++u)
      if (std::abs(arc[u] - centre) < std::abs(arc[best] - centre)) best = u;
    out.push_back(best);
  }
  return out;
}

}  // namespace hskel
