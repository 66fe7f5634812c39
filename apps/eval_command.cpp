// hskel eval RESULT --tgf rest.tgf [--tmat ...]: score a skeleton.json against a ground-truth rig.
#include <cstdio>
#include <memory>
#include <nlohmann/json.hpp>

#include "cli_support.h"
#include "hskel/core/error.h"
#include "hskel/eval/ground_truth.h"
#include "hskel/eval/skeleton_metrics.h"
#include "hskel/io/read_mesh.h"
#include "hskel/io/read_skeleton.h"

namespace hskel::cli {
namespace {

struct EvalArgs {
  std::string in, tgf, json;
  std::vector<std::string> tmat;
  double tolerance = 0.05;
};

void run_eval(const EvalArgs& a) {
  const SkeletonFile s = read_skeleton_json(a.in);
  const size_t N = s.poses.size();
  if (!a.tmat.empty() && a.tmat.size() != N)
    throw InvalidInput("--tmat needs one entry per pose of the result (" + std::to_string(N) + ")");
  std::vector<int> parent;
  for (const auto& joint : s.joints) parent.push_back(joint.parent);
  const Skeleton rest = read_tgf(a.tgf);
  std::vector<Skeleton> pred, truth;
  std::vector<double> diag;
  for (size_t k = 0; k < N; ++k) {
    pred.push_back(skeleton_from_parents(s.positions[k], parent));
    Skeleton t = rest;
    if (!a.tmat.empty() && a.tmat[k] != "rest") t.joints = posed_joints(rest, read_tmat(a.tmat[k]));
    truth.push_back(t);
    diag.push_back(read_mesh(s.poses[k]).bbox_diagonal());
  }
  const SkeletonScore sc = score_skeletons(pred, truth, diag, a.tolerance);
  std::printf("%s: %zu poses, %zu joints (truth %ld)\n", s.path.c_str(), N, parent.size(),
              static_cast<long>(rest.joints.rows()));
  std::printf("  CD-J2J %.4f  CD-J2B %.4f  CD-B2B %.4f  (fractions of the bbox diagonal)\n", sc.cd_j2j,
              sc.cd_j2b, sc.cd_b2b);
  std::printf("  CD-J2J by direction: truth -> ours %.4f, ours -> truth %.4f\n", sc.j2j_truth_to_predicted,
              sc.j2j_predicted_to_truth);
  std::printf("  precision %.3f  recall %.3f  matched error %.4f  (tolerance %.3f)\n", sc.precision,
              sc.recall, sc.matched_error, a.tolerance);
  if (!a.json.empty())
    write_text(a.json, nlohmann::json{{"result", s.path},
                                      {"truth", a.tgf},
                                      {"poses", N},
                                      {"cd_j2j", sc.cd_j2j},
                                      {"cd_j2b", sc.cd_j2b},
                                      {"cd_b2b", sc.cd_b2b},
                                      {"j2j_truth_to_predicted", sc.j2j_truth_to_predicted},
                                      {"j2j_predicted_to_truth", sc.j2j_predicted_to_truth},
                                      {"precision", sc.precision},
                                      {"recall", sc.recall},
                                      {"matched_error", sc.matched_error},
                                      {"tolerance", a.tolerance}}
                               .dump(1) +
                           "\n");
}

}  // namespace

Command add_eval_command(CLI::App& app, Context&) {
  auto* cmd =
      app.add_subcommand("eval", "Score a skeleton.json against a ground-truth TGF rig (CD-J2J, J2B, B2B)");
  auto a = std::make_shared<EvalArgs>();
  cmd->add_option("RESULT", a->in, "skeleton.json, or the directory holding it")->required();
  cmd->add_option("--tgf", a->tgf, "Ground-truth skeleton (libigl TGF) in the rest pose")->required();
  cmd->add_option(
      "--tmat", a->tmat,
      "Per pose of the result, its bone transforms (.Tmat), or 'rest' for the rest pose (default: all "
      "rest)");
  cmd->add_option("--tolerance", a->tolerance, "Matching tolerance / bbox diagonal, for precision and recall")
      ->capture_default_str();
  cmd->add_option("--json", a->json, "Also write the scores to this JSON file");
  return {cmd, [a] { run_eval(*a); }};
}

}  // namespace hskel::cli
