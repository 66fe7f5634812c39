#include "hskel/rig/reroot_skeleton.h"

#include <limits>
#include <queue>

#include "hskel/core/error.h"

namespace hskel {

std::vector<std::vector<int>> RigSkeleton::children() const {
  std::vector<std::vector<int>> out(parent.size());
  for (int j = 0; j < num_joints(); ++j)
    if (parent[j] >= 0) out[parent[j]].push_back(j);
  return out;
}

namespace {

// Undirected neighbours of every joint.
std::vector<std::vector<int>> neighbours(const RigSkeleton& s) {
  std::vector<std::vector<int>> out(s.parent.size());
  for (int j = 0; j < s.num_joints(); ++j)
    if (s.parent[j] >= 0) out[j].push_back(s.parent[j]), out[s.parent[j]].push_back(j);
  return out;
}

}  // namespace

int rig_root(const RigSkeleton& s, int reference, const std::string& name) {
  const int J = s.num_joints();
  if (J == 0) throw InvalidInput("rig_root: the skeleton has no joint");
  if (!name.empty()) {
    for (int j = 0; j < J; ++j)
      if (s.names[j] == name) return j;
    std::string known;
    for (const auto& n : s.names) known += (known.empty() ? "" : ", ") + n;
    throw InvalidInput("no joint is named '" + name + "'; the skeleton's joints are: " + known);
  }
  if (reference < 0 || reference >= s.num_poses()) throw InvalidInput("rig_root: no pose " + std::to_string(reference));
  const Eigen::MatrixX3d& P = s.joints[reference];
  const auto nb = neighbours(s);
  // Summed tree distance from each joint to all others: one traversal per joint (skeletons have tens of joints).
  auto total_distance = [&](int from) {
    std::vector<double> d(J, -1.0);
    std::vector<int> stack{from};
    d[from] = 0.0;
    double sum = 0.0;
    while (!stack.empty()) {
      const int a = stack.back();
      stack.pop_back();
      sum += d[a];
      for (int b : nb[a])
        if (d[b] < 0.0) d[b] = d[a] + (P.row(a) - P.row(b)).norm(), stack.push_back(b);
    }
    return sum;
  };
  int best = -1, best_any = 0;
  double best_sum = std::numeric_limits<double>::infinity(), best_any_sum = best_sum;
  for (int j = 0; j < J; ++j) {
    const double sum = total_distance(j);
    if (sum < best_any_sum) best_any_sum = sum, best_any = j;
    if (nb[j].size() >= 3 && sum < best_sum) best_sum = sum, best = j;
  }
  return best >= 0 ? best : best_any;
}

RigSkeleton reroot_skeleton(const RigSkeleton& s, int root) {
  if (root < 0 || root >= s.num_joints()) throw InvalidInput("reroot_skeleton: root " + std::to_string(root) + " is out of range");
  RigSkeleton out = s;
  const auto nb = neighbours(s);
  std::vector<bool> seen(s.parent.size(), false);
  std::queue<int> q;
  q.push(root);
  seen[root] = true;
  out.parent[root] = -1;
  while (!q.empty()) {
    const int a = q.front();
    q.pop();
    for (int b : nb[a])
      if (!seen[b]) seen[b] = true, out.parent[b] = a, q.push(b);
  }
  return out;
}

std::vector<int> breadth_first_order(const RigSkeleton& s) {
  const auto ch = s.children();
  std::vector<int> order;
  for (int j = 0; j < s.num_joints(); ++j)
    if (s.parent[j] < 0) order.push_back(j);
  for (size_t i = 0; i < order.size(); ++i)
    for (int c : ch[order[i]]) order.push_back(c);
  return order;
}

}  // namespace hskel
