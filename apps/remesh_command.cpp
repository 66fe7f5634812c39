// hskel remesh IN OUT: isotropic remeshing (CGAL, the optional GPL target), to give a pose its own
// triangulation. Built only with CGAL.
#include <chrono>
#include <cstdio>
#include <memory>

#include "cli_support.h"
#include "hskel/io/read_mesh.h"
#include "hskel/io/write_mesh.h"
#include "hskel/remesh/isotropic_remesh.h"

namespace hskel::cli {
namespace {

struct RemeshArgs {
  std::string in, out;
  IsotropicRemeshOptions options;
};

void run_remesh(const RemeshArgs& a, const Reporter& reporter) {
  const Mesh mesh = read_mesh(a.in, {}, reporter);
  const auto t0 = std::chrono::steady_clock::now();
  const Mesh out = isotropic_remesh(mesh, a.options, reporter);
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  write_mesh(a.out, out);
  std::printf("%s (%d vertices, %d faces) -> %s (%d vertices, %d faces) in %.3f s\n", a.in.c_str(),
              mesh.num_vertices(), mesh.num_faces(), a.out.c_str(), out.num_vertices(), out.num_faces(), s);
}

}  // namespace

Command add_remesh_command(CLI::App& app, Context& ctx) {
  auto* cmd = app.add_subcommand("remesh", "Isotropic remeshing (CGAL) to give a pose its own triangulation");
  auto a = std::make_shared<RemeshArgs>();
  IsotropicRemeshOptions& o = a->options;
  cmd->add_option("IN", a->in, "Input mesh")->required();
  cmd->add_option("OUT", a->out, "Output mesh (.obj or .ply)")->required();
  cmd->add_option("--target-edge-length", o.target_edge_length, "Target edge length (mesh units)");
  cmd->add_option("--relative-edge-length", o.relative_edge_length, "Target edge length / bbox diagonal")
      ->capture_default_str();
  cmd->add_option("--iterations", o.iterations, "Remeshing iterations")->capture_default_str();
  return {cmd, [&ctx, a] { run_remesh(*a, ctx.reporter); }};
}

}  // namespace hskel::cli
