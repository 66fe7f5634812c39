#include "hskel/eval/ground_truth.h"

#include <cmath>
#include <fstream>
#include <sstream>

#include "hskel/core/error.h"

namespace hskel {
namespace {

std::ifstream open(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw IoError(path + ": cannot open");
  return in;
}

}  // namespace

Skeleton read_tgf(const std::string& path) {
  std::ifstream in = open(path);
  std::vector<Eigen::Vector3d> joints;
  std::vector<int> ids;
  std::vector<std::pair<int, int>> bones;
  std::string line;
  int section = 0;
  int lineno = 0;
  while (std::getline(in, line)) {
    ++lineno;
    if (line.find('#') != std::string::npos) {
      ++section;
      continue;
    }
    std::istringstream ss(line);
    if (section == 0) {
      int id;
      Eigen::Vector3d p;
      if (!(ss >> id)) continue;  // blank line
      if (!(ss >> p.x() >> p.y() >> p.z()) || !p.allFinite())
        throw IoError(path + ":" + std::to_string(lineno) + ": joint line needs 'id x y z' with finite numbers");
      ids.push_back(id);
      joints.push_back(p);
    } else if (section == 1) {
      int a, b;
      if (!(ss >> a)) continue;
      if (!(ss >> b)) throw IoError(path + ":" + std::to_string(lineno) + ": bone line needs two joint ids");
      if (a < 1 || b < 1 || a > static_cast<int>(joints.size()) || b > static_cast<int>(joints.size()))
        throw IoError(path + ":" + std::to_string(lineno) + ": bone refers to a joint that does not exist");
      bones.emplace_back(a - 1, b - 1);
    }
  }
  if (joints.empty()) throw IoError(path + ": no joint found (empty or not a TGF file)");
  Skeleton s;
  s.joints.resize(joints.size(), 3);
  for (size_t i = 0; i < joints.size(); ++i) s.joints.row(i) = joints[i].transpose();
  s.bones = std::move(bones);
  return s;
}

std::vector<BoneTransform> read_tmat(const std::string& path) {
  std::ifstream in = open(path);
  std::vector<double> v;
  std::string tok;
  while (in >> tok) {
    try {
      size_t used = 0;
      v.push_back(std::stod(tok, &used));
      if (used != tok.size()) throw std::invalid_argument(tok);
    } catch (const std::exception&) {
      throw IoError(path + ": '" + tok + "' is not a number");
    }
  }
  if (v.empty() || v.size() % 12 != 0)
    throw IoError(path + ": expected a (4 x #bones) by 3 matrix, found " + std::to_string(v.size()) + " numbers");
  std::vector<BoneTransform> T(v.size() / 12);
  for (size_t b = 0; b < T.size(); ++b)
    for (int r = 0; r < 4; ++r)
      for (int c = 0; c < 3; ++c) T[b](r, c) = v[12 * b + 3 * r + c];
  return T;
}

Eigen::MatrixXd read_dmat(const std::string& path) {
  std::ifstream in = open(path);
  long cols = 0, rows = 0;
  if (!(in >> cols >> rows) || cols <= 0 || rows <= 0) throw IoError(path + ": missing 'cols rows' header");
  Eigen::MatrixXd W(rows, cols);
  for (long c = 0; c < cols; ++c)
    for (long r = 0; r < rows; ++r)
      if (!(in >> W(r, c))) throw IoError(path + ": truncated (expected " + std::to_string(rows * cols) + " values)");
  return W;
}

Eigen::MatrixX3d posed_joints(const Skeleton& rest, const std::vector<BoneTransform>& T) {
  if (T.size() != rest.bones.size())
    throw InvalidInput("posed_joints: " + std::to_string(T.size()) + " transforms for " +
                       std::to_string(rest.bones.size()) + " bones");
  Eigen::MatrixX3d out(rest.joints.rows(), 3);
  std::vector<bool> set(rest.joints.rows(), false);
  for (size_t b = 0; b < rest.bones.size(); ++b)
    for (int j : {rest.bones[b].first, rest.bones[b].second}) {
      if (set[j]) continue;
      Eigen::RowVector4d h;
      h << rest.joints.row(j), 1.0;
      out.row(j) = h * T[b];
      set[j] = true;
    }
  for (size_t j = 0; j < set.size(); ++j)
    if (!set[j]) throw InvalidInput("posed_joints: joint " + std::to_string(j) + " touches no bone");
  return out;
}

}  // namespace hskel
