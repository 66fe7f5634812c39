#include "hskel/eval/run_benchmark.h"

#include "hskel/eval/rig_metrics.h"
#include "hskel/rig/segment_by_bones.h"

#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>
#include <utility>

#include "hskel/core/error.h"
#include "hskel/core/peak_memory.h"
#include "hskel/eval/count_wrong_sides.h"
#include "hskel/io/write_mesh.h"
#include "hskel/io/write_skeleton.h"
#include "hskel/mesh/closest_point.h"
#include "hskel/skeleton/pose_geometry.h"

namespace hskel {

bool BenchmarkOptions::is_valid(std::string* why) const {
  auto fail = [&](const std::string& m) {
    if (why) *why = m;
    return false;
  };
  if (!(edge_jitter >= 0.0 && edge_jitter < 1.0)) return fail("edge_jitter must be in [0, 1)");
  if (!(tolerance > 0.0)) return fail("tolerance must be positive");
  std::string sub;
  if (rig && !rig_options.is_valid(&sub)) return fail("rig_options: " + sub);
  return extract.is_valid(why);
}

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

std::vector<int> joint_parents(const ExtractResult& r) {
  std::vector<int> parent;
  for (const auto& j : r.joints) parent.push_back(j.parent);
  return parent;
}

// The paper row's options: the paper's method, on the reference and threads the other runs use.
ExtractOptions paper_options(const ExtractOptions& extract) {
  ExtractOptions o = ExtractOptions::paper();
  o.reference = extract.reference;
  o.threads = extract.threads;
  return o;
}

// Extracts and scores one set of poses. `source` < 0: automatic.
BenchmarkRun extract_run(const std::vector<Mesh>& poses, int source, const std::vector<Skeleton>& truth,
                         const ExtractOptions& extract, double tolerance, const Reporter& reporter,
                         ExtractResult* result) {
  BenchmarkRun run;
  run.poses = static_cast<int>(poses.size());
  for (const auto& m : poses) run.faces += m.num_faces();
  run.faces /= static_cast<double>(poses.size());
  try {
    std::vector<const Mesh*> ptr;
    for (const auto& m : poses) ptr.push_back(&m);
    const bool reset = reset_peak_memory();
    const double base_mb = resident_memory_mb();
    *result = extract_skeleton(ptr, source, extract, reporter);
    if (reset) run.peak_mb = peak_memory_mb() - base_mb;
    run.ran = true;
    run.joints = static_cast<int>(result->joints.size());
    run.timings = result->timings;
    run.length_spread = result->bone_length_spread;
    if (!truth.empty()) {
      const auto parent = joint_parents(*result);
      std::vector<Skeleton> pred;
      std::vector<double> diag;
      for (size_t k = 0; k < poses.size(); ++k) {
        pred.push_back(skeleton_from_parents(result->positions[k], parent));
        diag.push_back(poses[k].bbox_diagonal());
      }
      run.score = score_skeletons(pred, truth, diag, tolerance);
      run.scored = true;
    }
  } catch (const Error& e) {
    run.error = e.what();
  }
  return run;
}

// FNV-1a of the name: fixed across platforms, unlike std::hash.
unsigned name_hash(const std::string& name) {
  std::uint32_t h = 2166136261u;
  for (const unsigned char c : name) h = (h ^ c) * 16777619u;
  return h;
}

// Uniform in [-1, 1] from the generator's raw output (std::uniform_real_distribution is not specified
// bit-for-bit across standard libraries; this is, so the seed fixes the triangulations everywhere).
double unit_jitter(std::mt19937& rng) { return 2.0 * (static_cast<double>(rng()) / 4294967295.0) - 1.0; }

// The rig on the remeshed poses and its scores against the poses as given, which share one triangulation.
RigRun rig_run(const BenchmarkDataset& d, const std::vector<Mesh>& poses, const ExtractResult& skeleton,
               const BenchmarkOptions& options, const Reporter& reporter) {
  RigRun run;
  try {
    std::vector<const Mesh*> rigged, given;
    for (const Mesh& m : poses) rigged.push_back(&m);
    for (const Mesh& m : d.poses) given.push_back(&m);
    RigOptions o = options.rig_options;
    o.threads = options.extract.threads;
    const bool reset = reset_peak_memory();
    const double base_mb = resident_memory_mb();
    const auto t0 = Clock::now();
    const Rig rig = build_rig(rigged, skeleton, o);
    run.seconds = seconds_since(t0);
    if (reset) run.peak_mb = peak_memory_mb() - base_mb;
    const int R = rig.reference;
    const auto truth = true_correspondence(given, *rigged[R], R);
    std::vector<double> diag;
    for (const Mesh& m : d.poses) diag.push_back(m.bbox_diagonal());
    const RigScore heat = reconstruction_score(rig, *rigged[R], truth, diag, true);
    const RigScore fitted = reconstruction_score(rig, *rigged[R], truth, diag);
    run.heat_rmse = heat.rmse, run.heat_max = heat.max;
    run.fitted_rmse = fitted.rmse, run.fitted_max = fitted.max;
    if (options.rig_leave_one_out) {
      const RigScore loo = leave_one_out_score(rig, rigged, truth, diag, o);
      run.loo_rmse = loo.rmse, run.loo_max = loo.max;
    }
    run.correspondence = correspondence_error(rig, truth, diag);
    run.segmentation = segmentation_agreement(rig, segment_by_bones(rig).label, given, rigged);
    run.ran = true;
    reporter.info(d.name + ": rig in " + std::to_string(run.seconds) + " s, LBS RMSE fitted " +
                  std::to_string(run.fitted_rmse) + ", bone heat " + std::to_string(run.heat_rmse) +
                  " of the diagonal");
  } catch (const Error& e) {
    run.error = e.what();
  }
  return run;
}

}  // namespace

std::vector<double> benchmark_edge_factors(const std::string& set_name, size_t poses, unsigned seed,
                                           double edge_jitter) {
  if (!(edge_jitter >= 0.0 && edge_jitter < 1.0))
    throw InvalidInput("benchmark_edge_factors: edge_jitter must be in [0, 1)");
  std::mt19937 rng(seed * 1000003u + name_hash(set_name));
  std::vector<double> factors;
  factors.reserve(poses);
  for (size_t k = 0; k < poses; ++k) factors.push_back(1.0 + edge_jitter * unit_jitter(rng));
  return factors;
}

std::vector<BenchmarkRow> run_benchmark(const std::vector<BenchmarkDataset>& datasets, const BenchmarkHooks& hooks,
                                        const BenchmarkOptions& options, const Reporter& reporter) {
  std::string why;
  if (!options.is_valid(&why)) throw InvalidInput("benchmark options: " + why);
  for (const auto& d : datasets) {
    if (d.poses.size() < 2) throw InvalidInput("benchmark data set '" + d.name + "' needs at least 2 poses");
    if (!d.truth.empty() && d.truth.size() != d.poses.size())
      throw InvalidInput("benchmark data set '" + d.name + "': " + std::to_string(d.truth.size()) +
                         " ground-truth skeletons for " + std::to_string(d.poses.size()) + " poses");
    if (options.extract.reference >= static_cast<int>(d.poses.size()))
      throw InvalidInput("benchmark data set '" + d.name + "' has no pose " +
                         std::to_string(options.extract.reference) + " (the reference)");
    if (d.source_vertex >= d.poses[options.extract.reference].num_vertices())
      throw InvalidInput("benchmark data set '" + d.name + "': source vertex " + std::to_string(d.source_vertex) +
                         " is out of range");
  }
  std::vector<BenchmarkRow> rows;
  for (size_t s = 0; s < datasets.size(); ++s) {
    const BenchmarkDataset& d = datasets[s];
    reporter.progress("benchmark", static_cast<double>(s) / static_cast<double>(datasets.size()));
    BenchmarkRow row;
    row.name = d.name;
    row.source_note = d.source_note;
    row.paper_seconds = d.paper_seconds;
    row.truth_joints = d.truth.empty() ? 0 : static_cast<int>(d.truth[0].joints.rows());
    row.peer_name = hooks.peer_name;
    const Mesh& ref = d.poses[options.extract.reference];

    ExtractResult given, remeshed;
    row.given =
        extract_run(d.poses, d.source_vertex, d.truth, options.extract, options.tolerance, reporter, &given);
    reporter.info(d.name + ": " + std::to_string(d.poses.size()) + " poses as given: " +
                  (row.given.ran ? std::to_string(row.given.joints) + " joints in " +
                                       std::to_string(row.given.timings.total) + " s"
                                 : "failed: " + row.given.error));

    if (hooks.remesh) {
      const std::vector<double> factors =
          benchmark_edge_factors(d.name, d.poses.size(), options.seed, options.edge_jitter);
      const int target_faces = d.remesh_faces > 0 ? d.remesh_faces : ref.num_faces();
      std::vector<Mesh> poses;
      const auto t0 = Clock::now();
      try {
        for (size_t k = 0; k < d.poses.size(); ++k) {
          const Mesh& m = d.poses[k];
          // Edge length of equilateral triangles tiling the area with target_faces, x 1.08: CGAL's isotropic
          // remeshing leaves edges shorter than its target (measured: 14-23% more faces than this estimate).
          const double base = 1.08 * std::sqrt(4.0 * m.area() / (std::sqrt(3.0) * target_faces));
          poses.push_back(hooks.remesh(m, base * factors[k]));
        }
        row.remesh_seconds = seconds_since(t0);
      } catch (const Error& e) {
        row.remeshed.error = std::string("remeshing failed: ") + e.what();
      }
      std::vector<std::string> remeshed_files;
      if (row.remeshed.error.empty()) {
        if (!options.remeshed_dir.empty()) {
          std::filesystem::create_directories(options.remeshed_dir);
          for (size_t k = 0; k < poses.size(); ++k) {
            const auto file = std::filesystem::path(options.remeshed_dir) / (d.name + "_" + std::to_string(k) + ".obj");
            write_mesh(file.string(), poses[k]);
            remeshed_files.push_back(file.string());
          }
        }
        int source = -1;
        if (d.source_vertex >= 0)
          source = ClosestPointQuery(poses[options.extract.reference])
                       .nearest_vertex(ref.V().row(d.source_vertex).transpose());
        ExtractOptions remeshed_options = options.extract;
        remeshed_options.keep_geometry = options.rig;
        row.remeshed =
            extract_run(poses, source, d.truth, remeshed_options, options.tolerance, reporter, &remeshed);
        if (options.paper_row) {
          ExtractResult paper;
          row.paper = extract_run(poses, source, d.truth, paper_options(options.extract), options.tolerance,
                                  reporter, &paper);
        }
      } else if (options.paper_row) {
        row.paper.error = row.remeshed.error;
      }
      reporter.info(d.name + ": remeshed to " + std::to_string(static_cast<int>(row.remeshed.faces)) +
                    " faces/pose: " +
                    (row.remeshed.ran ? std::to_string(row.remeshed.joints) + " joints in " +
                                            std::to_string(row.remeshed.timings.total) + " s"
                                      : "failed: " + row.remeshed.error));
      if (options.paper_row && row.paper.ran)
        reporter.info(d.name + ": the paper's method on the remeshed poses: " +
                      std::to_string(row.paper.joints) + " joints in " +
                      std::to_string(row.paper.timings.total) + " s");
      else if (options.paper_row)
        reporter.info(d.name + ": the paper's method on the remeshed poses failed: " + row.paper.error);
      if (row.given.ran && row.remeshed.ran) {
        double sum = 0.0;
        for (size_t k = 0; k < d.poses.size(); ++k)
          sum += chamfer_joint_to_joint(given.positions[k], remeshed.positions[k]) / d.poses[k].bbox_diagonal();
        row.invariance_cd_j2j = sum / static_cast<double>(d.poses.size());
        double error_sum = 0.0, worst = 0.0;
        for (size_t k = 0; k < d.poses.size(); ++k) {
          const double e = (poses[k].V().row(remeshed.poses[k].source_vertex) -
                            d.poses[k].V().row(given.poses[k].source_vertex))
                               .norm() /
                           d.poses[k].bbox_diagonal();
          error_sum += e;
          worst = std::max(worst, e);
        }
        row.source_error_mean = error_sum / static_cast<double>(d.poses.size());
        row.source_error_max = worst;
        if (!options.remeshed_dir.empty()) {
          // Both skeletons beside the remeshed poses, so that the invariance can be inspected joint by joint.
          const std::filesystem::path dir(options.remeshed_dir);
          std::vector<std::string> given_files = d.files;
          given_files.resize(d.poses.size());
          write_skeleton_json((dir / (d.name + "_given.json")).string(), given, given_files, options.extract);
          write_skeleton_json((dir / (d.name + "_remeshed.json")).string(), remeshed, remeshed_files, options.extract);
        }
      }
      bool shared = row.remeshed.ran;
      for (size_t k = 0; k < d.poses.size() && shared; ++k) shared = same_connectivity(d.poses[k], ref);
      if (shared) {
        std::vector<std::vector<int>> extremities;
        for (const PoseReport& p : remeshed.poses) extremities.push_back(p.extremity_vertices);
        const SideCount sides =
            count_wrong_sides(d.poses, poses, extremities, options.extract.reference, 2.0 * options.tolerance);
        row.wrong_sides = sides.wrong, row.side_checks = sides.checks;
        if (options.rig) row.rig = rig_run(d, poses, remeshed, options, reporter);
      }
    }

    if (hooks.peer) {
      BenchmarkRun& p = row.peer;
      p.poses = 1;
      p.faces = ref.num_faces();
      try {
        const bool reset = reset_peak_memory();
        const double base_mb = resident_memory_mb();
        const auto t0 = Clock::now();
        const Skeleton sk = hooks.peer(ref);
        p.timings.total = seconds_since(t0);
        if (reset) p.peak_mb = peak_memory_mb() - base_mb;
        p.ran = true;
        p.joints = static_cast<int>(sk.joints.rows());
        if (!d.truth.empty()) {
          p.score = score_skeletons({sk}, {d.truth[options.extract.reference]}, {ref.bbox_diagonal()},
                                    options.tolerance);
          p.scored = true;
        }
      } catch (const Error& e) {
        p.error = e.what();
      }
    }
    rows.push_back(std::move(row));
  }
  reporter.progress("benchmark", 1.0);
  return rows;
}

namespace {

std::string num(double v, const char* fmt = "%.3f") {
  if (!std::isfinite(v)) return "–";
  char buf[64];
  std::snprintf(buf, sizeof buf, fmt, v);
  return buf;
}

// CD-J2J's two directions, "truth->ours / ours->truth".
std::string directions(const SkeletonScore& s) {
  return num(s.j2j_truth_to_predicted) + " / " + num(s.j2j_predicted_to_truth);
}

void markdown_line(std::ostringstream& out, const std::vector<std::string>& cells) {
  out << "|";
  for (const auto& c : cells) out << " " << c << " |";
  out << "\n";
}

}  // namespace

std::string benchmark_markdown(const std::vector<BenchmarkRow>& rows) {
  std::ostringstream out;
  const std::vector<std::string> head{"data set", "method", "poses", "triangles/pose", "map source", "harmonic",
                                      "Reeb graph", "joints", "optimise", "total s", "paper / ours", "peak MB",
                                      "joints (truth)", "CD-J2J", "truth->ours / ours->truth", "CD-J2B",
                                      "CD-B2B", "precision", "recall",
                                      "length spread", "invariance", "source error", "wrong sides"};
  markdown_line(out, head);
  markdown_line(out, std::vector<std::string>(head.size(), "---"));
  for (const auto& r : rows) {
    // The remeshed run first (the headline), the paper's method on the same poses, the poses as given, the
    // peer. Invariance, source error and wrong sides compare the headline run with the given poses' run.
    const std::pair<const BenchmarkRun*, const char*> runs[] = {{&r.remeshed, "hskel (remeshed)"},
                                                                {&r.paper, "hskel-paper (remeshed)"},
                                                                {&r.given, "hskel (as given)"}};
    for (const auto& [run, label] : runs) {
      const BenchmarkRun& m = *run;
      if (!m.ran && m.error.empty()) continue;  // not attempted (no remesher, or no paper row)
      const bool headline = run == &r.remeshed, remeshed = run != &r.given;
      std::vector<std::string> c{r.name, label};
      if (!m.ran) {
        c.push_back(std::to_string(m.poses));
        c.push_back("failed: " + m.error);
        c.resize(head.size(), "–");
        markdown_line(out, c);
        continue;
      }
      const auto& t = m.timings;
      c.insert(c.end(), {std::to_string(m.poses), num(m.faces, "%.0f"), num(t.map_source), num(t.harmonic),
                         num(t.reeb), num(t.joints), num(t.optimise), "**" + num(t.total) + "**",
                         r.paper_seconds > 0 && remeshed ? num(r.paper_seconds / t.total, "%.0fx") : "–",
                         num(m.peak_mb, "%.0f"),
                         std::to_string(m.joints) + (r.truth_joints ? " (" + std::to_string(r.truth_joints) + ")" : ""),
                         m.scored ? num(m.score.cd_j2j) : "–", m.scored ? directions(m.score) : "–",
                         m.scored ? num(m.score.cd_j2b) : "–",
                         m.scored ? num(m.score.cd_b2b) : "–", m.scored ? num(m.score.precision, "%.2f") : "–",
                         m.scored ? num(m.score.recall, "%.2f") : "–", num(m.length_spread, "%.1e"),
                         headline ? num(r.invariance_cd_j2j) : "–",
                         headline && std::isfinite(r.source_error_mean)
                             ? num(r.source_error_mean) + " / " + num(r.source_error_max)
                             : "–",
                         headline && r.wrong_sides >= 0
                             ? std::to_string(r.wrong_sides) + " / " + std::to_string(r.side_checks)
                             : "–"});
      markdown_line(out, c);
    }
    if (r.peer.ran || !r.peer.error.empty()) {
      const BenchmarkRun& p = r.peer;
      std::vector<std::string> q{r.name, r.peer_name + " (pose 0)"};
      if (!p.ran) {
        q.push_back("1");
        q.push_back("failed: " + p.error);
        q.resize(head.size(), "–");
      } else {
        q.insert(q.end(), {"1", num(p.faces, "%.0f"), "–", "–", "–", "–", "–", num(p.timings.total), "–",
                           num(p.peak_mb, "%.0f"),
                           std::to_string(p.joints) + (r.truth_joints ? " (" + std::to_string(r.truth_joints) + ")" : ""),
                           p.scored ? num(p.score.cd_j2j) : "–", p.scored ? directions(p.score) : "–",
                           p.scored ? num(p.score.cd_j2b) : "–",
                           p.scored ? num(p.score.cd_b2b) : "–", p.scored ? num(p.score.precision, "%.2f") : "–",
                           p.scored ? num(p.score.recall, "%.2f") : "–", "–", "–", "–", "–"});
      }
      markdown_line(out, q);
    }
  }
  bool any_paper = false;
  for (const auto& r : rows) any_paper = any_paper || r.paper.ran || !r.paper.error.empty();
  out << "\n";
  if (any_paper)
    out << "\"hskel-paper\" is the paper's method (ExtractOptions::paper(): every hskel addition off) on the "
           "same remeshed poses. ";
  out << "Stage columns are seconds of the extraction (remeshing itself not included); "
         "\"peak MB\" is the resident memory the run added at its peak; \"paper / ours\" divides the paper's Table 1 total for the same setting by ours. CD columns are "
         "fractions of each pose's bounding-box diagonal, averaged over the poses; CD-J2J is the mean of the two "
         "directions shown next to it: truth->ours is high where a rig joint has none of ours near it, "
         "ours->truth where we have joints the rig has none near (a limb it leaves out); precision and recall count "
         "joints matched one-to-one within the tolerance. \"length spread\" is the largest relative difference of "
         "a bone's length across poses; \"invariance\" is CD-J2J between the joints from the poses as given and "
         "from the remeshed poses; \"source error\" is the distance, mean / largest over the poses, between each "
         "remeshed pose's source and that pose's source as given; \"wrong sides\" counts the remeshed poses' "
         "extremities that lie on another limb "
         "than the reference's (a swapped left and right), where the poses as given share one triangulation. "
         "\n";
  bool any_rig = false;
  for (const auto& r : rows) any_rig = any_rig || r.rig.ran || !r.rig.error.empty();
  if (any_rig) {
    out << "\nThe rig on the remeshed poses (hskel rig), scored against the true material correspondence of the poses "
           "as given:\n\n";
    const std::vector<std::string> rig_head{"data set", "rig s", "peak MB", "bone heat RMSE / max",
                                            "fitted RMSE / max", "leave-one-out RMSE / max", "correspondence",
                                            "segmentation agreement"};
    markdown_line(out, rig_head);
    markdown_line(out, std::vector<std::string>(rig_head.size(), "---"));
    for (const auto& r : rows) {
      const RigRun& g = r.rig;
      if (!g.ran && g.error.empty()) continue;
      std::vector<std::string> c{r.name};
      if (!g.ran) {
        c.push_back("failed: " + g.error);
        c.resize(rig_head.size(), "–");
      } else {
        auto pair = [](double a, double b) { return num(a, "%.4f") + " / " + num(b, "%.4f"); };
        c.insert(c.end(), {num(g.seconds), num(g.peak_mb, "%.0f"), pair(g.heat_rmse, g.heat_max),
                           "**" + pair(g.fitted_rmse, g.fitted_max) + "**",
                           std::isfinite(g.loo_rmse) ? pair(g.loo_rmse, g.loo_max) : "–",
                           num(g.correspondence, "%.4f"), num(g.segmentation, "%.3f")});
      }
      markdown_line(out, c);
    }
    out << "\nLBS errors are distances from each skinned reference vertex to its true position in the pose, over "
           "the pose's diagonal: the RMSE is the mean over the poses but the reference, the max the largest vertex "
           "error. Leave-one-out fits the weights without the pose it reconstructs (from that pose's own bone "
           "transforms). \"correspondence\" is the RMSE of the rig's corresponding points against the truth; "
           "\"segmentation agreement\" the fraction of the remeshed poses' vertices whose carried label is the "
           "label at their true point on the reference.\n";
  }
  bool any_source = false;
  for (const auto& r : rows) any_source = any_source || !r.source_note.empty();
  if (any_source) {
    out << "\nSources: ";
    for (size_t i = 0; i < rows.size(); ++i)
      out << (i ? "; " : "") << rows[i].name << " " << (rows[i].source_note.empty() ? "?" : rows[i].source_note);
    out << ".\n";
  }
  return out.str();
}

namespace {

nlohmann::json finite_or_null(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

nlohmann::json run_json(const BenchmarkRun& r) {
  nlohmann::json j{{"ran", r.ran}, {"poses", r.poses}, {"faces_per_pose", r.faces}};
  if (!r.error.empty()) j["error"] = r.error;
  if (!r.ran) return j;
  j["joints"] = r.joints;
  j["seconds"] = {{"map_source", r.timings.map_source}, {"harmonic", r.timings.harmonic},
                  {"reeb", r.timings.reeb},             {"joints", r.timings.joints},
                  {"optimise", r.timings.optimise},     {"total", r.timings.total}};
  j["peak_mb"] = finite_or_null(r.peak_mb);
  j["length_spread"] = finite_or_null(r.length_spread);
  if (r.scored)
    j["score"] = {{"cd_j2j", r.score.cd_j2j},
                  {"j2j_truth_to_predicted", r.score.j2j_truth_to_predicted},
                  {"j2j_predicted_to_truth", r.score.j2j_predicted_to_truth},
                  {"cd_j2b", r.score.cd_j2b},       {"cd_b2b", r.score.cd_b2b},
                  {"precision", r.score.precision}, {"recall", r.score.recall},       {"matched_error", r.score.matched_error}};
  return j;
}

}  // namespace

std::string benchmark_json(const std::vector<BenchmarkRow>& rows, const BenchmarkOptions& options) {
  nlohmann::json j{{"format", "hskel-benchmark"},
                   {"version", 1},
                   {"seed", options.seed},
                   {"edge_jitter", options.edge_jitter},
                   {"tolerance", options.tolerance}};
  j["rows"] = nlohmann::json::array();
  for (const auto& r : rows) {
    nlohmann::json row{{"name", r.name},
                       {"source", r.source_note},
                       {"truth_joints", r.truth_joints},
                       {"paper_seconds", r.paper_seconds > 0 ? nlohmann::json(r.paper_seconds) : nlohmann::json(nullptr)},
                       {"remesh_seconds", finite_or_null(r.remesh_seconds)},
                       {"given", run_json(r.given)},
                       {"remeshed", run_json(r.remeshed)},
                       {"paper", run_json(r.paper)},
                       {"invariance_cd_j2j", finite_or_null(r.invariance_cd_j2j)},
                       {"source_error", {{"mean", finite_or_null(r.source_error_mean)},
                                         {"max", finite_or_null(r.source_error_max)}}},
                       {"wrong_sides", r.wrong_sides >= 0 ? nlohmann::json(r.wrong_sides) : nlohmann::json(nullptr)},
                       {"side_checks", r.side_checks}};
    {
      const RigRun& g = r.rig;
      nlohmann::json rig{{"ran", g.ran}};
      if (!g.error.empty()) rig["error"] = g.error;
      if (g.ran)
        rig.update({{"seconds", g.seconds},
                    {"peak_mb", finite_or_null(g.peak_mb)},
                    {"heat", {{"rmse", g.heat_rmse}, {"max", g.heat_max}}},
                    {"fitted", {{"rmse", g.fitted_rmse}, {"max", g.fitted_max}}},
                    {"leave_one_out", {{"rmse", finite_or_null(g.loo_rmse)}, {"max", finite_or_null(g.loo_max)}}},
                    {"correspondence_rmse", g.correspondence},
                    {"segmentation_agreement", g.segmentation}});
      row["rig"] = rig;
    }
    if (r.paper_seconds > 0 && r.remeshed.ran) row["paper_over_ours"] = r.paper_seconds / r.remeshed.timings.total;
    if (r.peer.ran || !r.peer.error.empty()) {
      row["peer"] = run_json(r.peer);
      row["peer"]["name"] = r.peer_name;
    }
    j["rows"].push_back(std::move(row));
  }
  return j.dump(1) + "\n";
}

}  // namespace hskel
