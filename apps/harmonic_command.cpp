// hskel harmonic MESH -o OUT.ply: the harmonic field of one pose (SPEC stages 2-3).
#include <cstdio>
#include <memory>

#include "cli_support.h"
#include "hskel/io/read_mesh.h"

namespace hskel::cli {
namespace {

struct HarmonicArgs {
  std::string in, out;
  SourceArgs source;
  HarmonicFieldOptions options;
};

void print_summary(const Mesh& mesh, const HarmonicFieldResult& r) {
  std::printf("  %d vertices, %d faces; source vertex %d\n", mesh.num_vertices(), mesh.num_faces(), r.source);
  std::printf("  %zu extremities (vertex  value  group  geodesic-to-source):\n", r.extremities.size());
  for (const auto& e : r.extremities)
    std::printf("    %7d  %.4f  %d  %.4g\n", e.vertex, e.value, e.symmetry_group, e.geodesic);
  std::printf("  seconds: operators %.4f  poisson %.4f  extremities %.4f  harmonic %.4f  total %.4f\n",
              r.seconds_operators, r.seconds_poisson, r.seconds_extremities, r.seconds_harmonic,
              r.seconds_operators + r.seconds_poisson + r.seconds_extremities + r.seconds_harmonic);
}

void run_harmonic(const HarmonicArgs& a, const Reporter& reporter) {
  const Mesh mesh = read_mesh(a.in, {}, reporter);
  const int source = resolve_source(mesh, a.source, reporter);
  const auto r = harmonic_field(mesh, source, a.options, reporter);
  write_harmonic(a.out, mesh, r);
  std::printf("harmonic field of %s -> %s\n", a.in.c_str(), a.out.c_str());
  print_summary(mesh, r);
}

}  // namespace

Command add_harmonic_command(CLI::App& app, Context& ctx) {
  auto* cmd = app.add_subcommand("harmonic", "Harmonic field of one pose (SPEC stages 2-3)");
  auto a = std::make_shared<HarmonicArgs>();
  HarmonicFieldOptions& o = a->options;
  cmd->add_option("MESH", a->in, "Input mesh")->required();
  cmd->add_option("-o,--output", a->out, "Output PLY with per-vertex f (and p, H, K, constraint)")
      ->required();
  cmd->add_option("--source-vertex", a->source.vertex, "Source vertex index");
  cmd->add_option("--source", a->source.point, "Source point X,Y,Z (snapped to the nearest vertex)");
  // The tuning options, with their defaults shown, under "Advanced".
  auto advanced = [cmd](const std::string& name, double& value, const std::string& help) {
    cmd->add_option(name, value, help)->capture_default_str()->group("Advanced");
  };
  advanced("--min-persistence", o.min_persistence, "Relative persistence of an extremity");
  advanced("--cluster-radius", o.cluster_radius, "Cluster radius / sqrt(area)");
  advanced("--symmetry-tolerance", o.symmetry_tolerance,
           "Relative geodesic-distance tolerance for shared boundary values");
  advanced("--constraint-radius", o.constraint_radius,
           "Radius of the constraint discs / sqrt(area); 0: single vertices");
  advanced("--constraint-max-edge", o.constraint_max_edge,
           "Longest edge near a constraint disc when f is solved / disc radius (finer there); 0: off");
  return {cmd, [&ctx, a] { run_harmonic(*a, ctx.reporter); }};
}

}  // namespace hskel::cli
