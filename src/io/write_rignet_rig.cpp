#include "hskel/io/write_rignet_rig.h"

#include <algorithm>
#include <cstdio>

#include "atomic_file.h"
#include "hskel/core/error.h"
#include "hskel/io/rig_export.h"
#include "hskel/rig/reroot_skeleton.h"

namespace hskel {

std::string rignet_rig_text(const Rig& rig, const RigNetOptions& options) {
  check_exportable_rig(rig);
  const RigSkeleton& s = rig.skeleton;
  const int J = s.num_joints();
  const auto children = s.children();
  const std::vector<std::string> names = token_names(s.names);
  const Eigen::MatrixX3d& J0 = s.joints[rig.reference];
  // The bone ending at c is bound to its parent joint p, or to p's duplicate for c when p has several
  // children.
  std::vector<std::string> head(J);  // per child joint c, the name of the joint its bone is bound to
  struct Line {
    std::string name;
    Eigen::Vector3d position;
  };
  std::vector<Line> joints;
  std::vector<std::pair<std::string, std::string>> hier;
  std::vector<std::string> known;  // every name written, to keep the duplicates' names unique
  for (const auto& n : names) known.push_back(n);
  auto unique = [&](std::string n) {
    while (std::find(known.begin(), known.end(), n) != known.end()) n += "_";
    known.push_back(n);
    return n;
  };
  for (int j = 0; j < J; ++j) joints.push_back({names[j], J0.row(j).transpose()});
  for (int p : breadth_first_order(s)) {
    const auto& ch = children[p];
    for (size_t i = 0; i < ch.size(); ++i) {
      if (ch.size() == 1) {
        head[ch[i]] = names[p];
        hier.push_back({names[p], names[ch[i]]});
        continue;
      }
      const std::string dup = unique(names[p] + "_dup_" + std::to_string(i));
      joints.push_back({dup, J0.row(p).transpose()});
      hier.push_back({names[p], dup});
      hier.push_back({dup, names[ch[i]]});
      head[ch[i]] = dup;
    }
  }
  // Breadth first as RigNet writes it: hier lines of one level before the next. The duplicates sit between p
  // and its children, so order the pairs by the depth of their child.
  std::vector<std::pair<int, std::pair<std::string, std::string>>> ordered;
  {
    std::vector<std::pair<std::string, int>> depth{{names[rig.root], 0}};
    auto depth_of = [&](const std::string& n) {
      for (const auto& d : depth)
        if (d.first == n) return d.second;
      return 0;
    };
    for (const auto& h : hier) {
      const int d = depth_of(h.first) + 1;
      depth.push_back({h.second, d});
      ordered.push_back({d, h});
    }
    std::stable_sort(ordered.begin(), ordered.end(),
                     [](const auto& a, const auto& b) { return a.first < b.first; });
  }
  std::string text;
  char line[256];
  for (const Line& l : joints) {
    std::snprintf(line, sizeof line, " %.8f %.8f %.8f\n", l.position.x(), l.position.y(), l.position.z());
    text += "joints " + l.name + line;
  }
  text += "root " + names[rig.root] + "\n";
  const SkinWeights& W = options.heat_weights ? rig.heat_weights : rig.weights;
  for (int v = 0; v < W.num_vertices(); ++v) {
    text += "skin " + std::to_string(v);
    for (int c = 0; c < SkinWeights::kMaxInfluences; ++c) {
      const int b = W.influence(v, c);
      if (b < 0 || !(W.weight(v, c) > 0.0)) continue;
      if (b >= static_cast<int>(rig.bone_joint.size()))
        throw InvalidInput("RigNet export: vertex " + std::to_string(v) + " has a weight on no bone");
      std::snprintf(line, sizeof line, " %.6f", W.weight(v, c));
      text += " " + head[rig.bone_joint[b]] + line;
    }
    text += "\n";
  }
  for (const auto& o : ordered) text += "hier " + o.second.first + " " + o.second.second + "\n";
  return text;
}

void write_rignet_rig(const std::string& path, const Rig& rig, const RigNetOptions& options) {
  io_detail::write_file_atomically(path, rignet_rig_text(rig, options));
}

}  // namespace hskel
