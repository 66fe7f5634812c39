#include "detect_joints.h"

#include <cmath>
#include <map>
#include <set>

namespace hskel {
namespace {

BranchChain make_chain(const PipelinePoses& p, const Correspondence& corr,
                       const std::vector<BranchProfile>& profiles, std::vector<int> members) {
  BranchChain ch;
  ch.members = std::move(members);
  ch.limb = corr.limb[ch.members[0]];
  // Combined score over the members at the uniform indices they all have; arc length of the first member.
  std::map<int, double> combined, arc_of;
  std::map<int, int> count, ok;
  std::vector<std::map<int, int>> t_of(ch.members.size());  // per member, uniform index -> its curve
  for (size_t i = 0; i < ch.members.size(); ++i) {
    const int m = ch.members[i];
    for (size_t t = 0; t < corr.branch[m].size(); ++t) {
      const int u = corr.branch[m][t].uniform_index;
      t_of[i][u] = static_cast<int>(t);
      combined[u] = std::max(combined[u], profiles[m].score[t]);
      if (m == ch.members[0]) arc_of[u] = profiles[m].arc[t];
      ++count[u];
      ok[u] += profiles[m].margin[t] > 0.0;
    }
  }
  for (const auto& [u, d] : combined)
    if (count[u] == static_cast<int>(ch.members.size()))
      ch.levels.push_back(u), ch.score.push_back(d), ch.arc.push_back(arc_of[u]),
          ch.allowed.push_back(ok[u] == count[u]);
  const std::vector<CorrespondingCurve>& first = corr.branch[ch.members[0]];
  for (int u : ch.levels) ch.radius.push_back(first[t_of[0].at(u)].curve[p.R]->length / (2.0 * M_PI));
  for (size_t i = 0; i < ch.members.size(); ++i)
    for (int k = 0; k < p.N; ++k) {
      std::vector<Eigen::Vector3d> path;
      for (int u : ch.levels) path.push_back(corr.branch[ch.members[i]][t_of[i].at(u)].curve[k]->center);
      ch.paths.push_back(std::move(path));
    }
  return ch;
}

}  // namespace

std::vector<BranchChain> branch_chains(const PipelinePoses& p, const Correspondence& corr,
                                       const std::vector<BranchProfile>& profiles) {
  const int NB = static_cast<int>(corr.branch.size());
  const std::vector<int>& cls = corr.symmetry_class;
  std::vector<BranchChain> out;
  std::set<int> done_class;
  for (int b = 0; b < NB; ++b) {
    std::vector<int> members{b};
    if (cls[b] >= 0) {
      if (done_class.count(cls[b])) continue;
      done_class.insert(cls[b]);
      members.clear();
      for (int c = 0; c < NB; ++c)
        if (cls[c] == cls[b]) members.push_back(c);
    }
    out.push_back(make_chain(p, corr, profiles, std::move(members)));
  }
  return out;
}

std::vector<int> local_maxima(const std::vector<double>& S, const std::vector<double>& s,
                              const std::vector<bool>& allowed, double suppression, double threshold) {
  std::vector<int> out;
  const int T = static_cast<int>(S.size());
  for (int t = 0; t < T; ++t) {
    if (!allowed[t] || !(S[t] >= threshold) || S[t] <= 0.0) continue;
    bool is_max = true;
    for (int u = 0; u < T && is_max; ++u)
      if (allowed[u] && std::abs(s[u] - s[t]) <= suppression && (S[u] > S[t] || (S[u] == S[t] && u < t)))
        is_max = false;
    if (is_max) out.push_back(t);
  }
  return out;
}

}  // namespace hskel
