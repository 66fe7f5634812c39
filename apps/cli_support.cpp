#include "cli_support.h"

#include <spdlog/spdlog.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "hskel/core/error.h"
#include "hskel/io/write_mesh.h"
#include "hskel/io/write_signatures.h"
#include "hskel/io/write_skeleton.h"
#include "hskel/mesh/closest_point.h"
#include "hskel/skeleton/extract_skeleton.h"

namespace hskel::cli {

Reporter make_reporter(bool verbose) {
  Reporter r;
  r.on_log = [verbose](LogLevel level, const std::string& m) {
    switch (level) {
      case LogLevel::debug:
        if (verbose) spdlog::debug(m);
        break;
      case LogLevel::info:
        spdlog::info(m);
        break;
      case LogLevel::warning:
        spdlog::warn(m);
        break;
    }
  };
  r.on_progress = [verbose](const std::string& stage, double fraction) {
    if (verbose)
      spdlog::debug("[{}] {:.0f}%", stage, 100.0 * fraction);
    else if (fraction >= 1.0)
      spdlog::info("{}: done", stage);
  };
  return r;
}

Eigen::Vector3d parse_point(const std::string& s) {
  Eigen::Vector3d p;
  char c1 = 0, c2 = 0;
  std::istringstream in(s);
  if (!(in >> p.x() >> c1 >> p.y() >> c2 >> p.z()) || c1 != ',' || c2 != ',' || !p.allFinite())
    throw InvalidInput("--source expects X,Y,Z (three comma-separated numbers), got '" + s + "'");
  return p;
}

int resolve_source(const Mesh& mesh, const SourceArgs& s, const Reporter& reporter) {
  if (s.vertex >= 0) {
    if (s.vertex >= mesh.num_vertices())
      throw InvalidInput("--source-vertex " + std::to_string(s.vertex) + " is out of range: the mesh has " +
                         std::to_string(mesh.num_vertices()) + " vertices");
    return s.vertex;
  }
  if (!s.point.empty()) {
    const int v = ClosestPointQuery(mesh).nearest_vertex(parse_point(s.point));
    reporter.info("source point " + s.point + " snapped to vertex " + std::to_string(v));
    return v;
  }
  throw InvalidInput("give a source point: --source-vertex N or --source X,Y,Z");
}

void write_harmonic(const std::string& out, const Mesh& mesh, const HarmonicFieldResult& r) {
  Eigen::VectorXd constraint = Eigen::VectorXd::Constant(mesh.num_vertices(), -1.0);
  constraint[r.source] = 0.0;
  for (size_t k = 0; k < r.extremities.size(); ++k)
    constraint[r.extremities[k].vertex] = static_cast<double>(k + 1);
  write_mesh(out, mesh,
             {{"f", r.f},
              {"p", r.poisson},
              {"mean_curvature", r.operators.mean_curvature},
              {"gaussian_curvature", r.operators.gaussian_curvature},
              {"constraint", constraint}});
  const int n = static_cast<int>(r.extremities.size()) + 1;
  Eigen::MatrixX3d P(n, 3);
  Eigen::VectorXd vertex(n), value(n), group(n), geodesic(n);
  P.row(0) = mesh.V().row(r.source);
  vertex[0] = r.source, value[0] = 0.0, group[0] = -1.0, geodesic[0] = 0.0;
  for (int k = 1; k < n; ++k) {
    const auto& e = r.extremities[k - 1];
    P.row(k) = mesh.V().row(e.vertex);
    vertex[k] = e.vertex, value[k] = e.value, group[k] = e.symmetry_group, geodesic[k] = e.geodesic;
  }
  const std::filesystem::path p(out);
  const std::string boundary = (p.parent_path() / (p.stem().string() + ".boundary.ply")).string();
  write_points_ply(boundary, P,
                   {{"vertex", vertex}, {"value", value}, {"symmetry_group", group}, {"geodesic", geodesic}});
}

void write_text(const std::string& path, const std::string& text) {
  std::ofstream out(path);
  out << text;
  out.flush();
  if (!out) throw IoError(path + ": cannot write");
}

ExtractResult run_extract(const std::vector<std::string>& files, const std::vector<Mesh>& meshes, int source,
                 const ExtractOptions& opts, const std::string& out_dir, double read_seconds,
                 const Reporter& reporter) {
  std::vector<const Mesh*> ptr;
  for (const auto& m : meshes) ptr.push_back(&m);
  const auto r = extract_skeleton(ptr, source, opts, reporter);
  std::filesystem::create_directories(out_dir);
  write_skeleton_json((std::filesystem::path(out_dir) / "skeleton.json").string(), r, files, opts,
                      {{"read", read_seconds}});
  write_skeleton_inspection(out_dir, r);
  std::printf("skeleton of %zu poses -> %s/skeleton.json\n", files.size(), out_dir.c_str());
  std::printf("  %zu joints, %zu bones, %zu branches; %zu extremities\n", r.joints.size(),
              r.joints.empty() ? 0 : r.joints.size() - 1, r.branches.size(), r.constraints.size());
  for (size_t k = 0; k < r.poses.size(); ++k) {
    const auto& p = r.poses[k];
    std::printf("  pose %2zu: %6d faces, source %6d (%s, error %.3f), Reeb %d nodes/%d key, %d contracted\n",
                k, meshes[k].num_faces(), p.source_vertex, to_string(p.source_method), p.source_error,
                p.reeb_nodes, p.reeb_key_nodes, p.contracted_branches);
  }
  std::printf(
      "  bone-length spread across poses: %.3g (relative); optimiser: %s, cost %.4g -> %.4g in %d "
      "iterations\n",
      r.bone_length_spread, r.fit.converged ? "converged" : "stopped", r.fit.initial_cost, r.fit.final_cost,
      r.fit.iterations);
  std::printf(
      "  seconds: read %.3f  map source %.3f  harmonic %.3f  Reeb graph %.3f  joints %.3f  optimise %.3f  "
      "total "
      "%.3f\n",
      read_seconds, r.timings.map_source, r.timings.harmonic, r.timings.reeb, r.timings.joints,
      r.timings.optimise, r.timings.total);
  return r;
}

void add_signature_flags(CLI::App* cmd, ShapeSignatureOptions& o) {
  const std::map<std::string, FieldConstraints> constraints{{"centre", FieldConstraints::centre},
                                                            {"pipeline", FieldConstraints::pipeline},
                                                            {"diameter", FieldConstraints::diameter}};
  cmd->add_option(
         "--constraints", o.field.constraints,
         "Constraints of the harmonic field: diameter (f = 0 and 1 at the ends of the geodesic diameter), "
         "pipeline (choose_source's source and the Poisson maxima, as extract does), centre (the surface's "
         "centre and the Poisson maxima from it)")
      ->transform(CLI::CheckedTransformer(constraints, CLI::ignore_case))
      ->capture_default_str();
  cmd->add_option("--levels", o.isocurves.levels, "Isovalues of NL and IGC")->capture_default_str();
  const std::map<std::string, LengthScale> scales{{"sqrt-area", LengthScale::sqrt_area},
                                                  {"bbox-diagonal", LengthScale::bbox_diagonal}};
  cmd->add_option("--length-scale", o.isocurves.length_scale,
                  "NL's length scale: sqrt-area (intrinsic) or bbox-diagonal (the paper's)")
      ->transform(CLI::CheckedTransformer(scales, CLI::ignore_case))
      ->capture_default_str()
      ->group("Advanced");
  cmd->add_option("--curvature-smoothing", o.curvature_smoothing,
                  "Heat-smoothing radius of K before IGC / sqrt(area); 0: raw")
      ->capture_default_str()
      ->group("Advanced");
  cmd->add_option("--cf-bins", o.cf_bins, "Bins of the conformal-factor histogram")
      ->capture_default_str()
      ->group("Advanced");
  cmd->add_option("--cf-range", o.cf_range, "The conformal-factor histogram covers [-R, R]")
      ->capture_default_str()
      ->group("Advanced");
  cmd->add_option("--centre-samples", o.field.centre_samples,
                  "Farthest-point samples of the centre's centricity")
      ->capture_default_str()
      ->group("Advanced");
  cmd->add_option("--min-persistence", o.field.harmonic.min_persistence,
                  "Relative persistence of an extremity")
      ->capture_default_str()
      ->group("Advanced");
}

void add_retrieval_flags(CLI::App* cmd, RetrievalOptions& o) {
  add_signature_flags(cmd, o.signature);
  const std::map<std::string, HistogramDistance> distances{{"l1", HistogramDistance::l1},
                                                           {"l2", HistogramDistance::l2},
                                                           {"chi2", HistogramDistance::chi_squared},
                                                           {"emd", HistogramDistance::emd}};
  cmd->add_option("--distance", o.distance,
                  "Default histogram distance (every one is scored): l1, l2, chi2, emd")
      ->transform(CLI::CheckedTransformer(distances, CLI::ignore_case))
      ->capture_default_str();
  cmd->add_option("--threads", o.threads, "Signatures computed in parallel (0: every core)")
      ->capture_default_str();
}

void write_retrieval(const std::string& dir, const RetrievalReport& r, const RetrievalOptions& options,
                     const Reporter& reporter) {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw IoError(dir + ": cannot create the output directory (" + ec.message() + ")");
  const fs::path d(dir);
  write_text((d / "retrieval.md").string(), retrieval_markdown(r));
  write_text((d / "retrieval.json").string(), retrieval_json(r));
  write_signatures((d / "signatures.json").string(), (d / "signatures.csv").string(), r.names, r.signatures,
                   options.signature);
  nlohmann::json distances;
  distances["format"] = "hskel-distances";
  distances["version"] = 1;
  distances["distance"] = to_string(r.distance);
  distances["names"] = r.names;
  distances["classes"] = r.classes;
  for (Descriptor c : all_descriptors()) {
    const Eigen::MatrixXd D = signature_distances(r.signatures, c, r.distance);
    nlohmann::json rows = nlohmann::json::array();
    for (int i = 0; i < D.rows(); ++i)
      rows.push_back(std::vector<double>(D.row(i).data(), D.row(i).data() + D.cols()));
    distances["matrices"][to_string(c)] = rows;
  }
  write_text((d / "distances.json").string(), distances.dump() + "\n");
  const fs::path table = d / "precision_recall.dat", script = d / "precision_recall.gp",
                 image = d / "precision_recall.png";
  write_text(table.string(), precision_recall_table(r));
  write_text(script.string(), precision_recall_gnuplot(r, table.string(), image.string()));
  if (std::system("command -v gnuplot > /dev/null 2>&1") != 0) {
    reporter.warn("gnuplot is not installed: " + image.string() + " not drawn (the curves are in " +
                  table.string() + "; apt-get install gnuplot-nox, then gnuplot " + script.string() + ")");
    return;
  }
  const std::string command = "gnuplot '" + script.string() + "'";
  if (std::system(command.c_str()) != 0)
    reporter.warn("gnuplot failed on " + script.string() + ": " + image.string() + " not drawn");
}

}  // namespace hskel::cli
