// hskel info MESH: read a mesh and report its topology and defects.
#include <cstdio>
#include <memory>

#include "cli_support.h"
#include "hskel/io/read_mesh.h"

namespace hskel::cli {

namespace {

void run_info(const std::string& in, const Reporter& reporter) {
  const Mesh mesh = read_mesh(in, {}, reporter);
  std::printf("%s: %d vertices, %d faces, %d edges, %d component(s), Euler characteristic %d\n", in.c_str(),
              mesh.num_vertices(), mesh.num_faces(), mesh.num_edges(), mesh.num_components(),
              mesh.report().euler_characteristic);
  std::printf("  bbox diagonal %.6g, area %.6g, mean edge length %.6g\n", mesh.bbox_diagonal(), mesh.area(),
              mesh.mean_edge_length());
  for (const auto& line : mesh.report().describe()) std::printf("  %s\n", line.c_str());
}

}  // namespace

Command add_info_command(CLI::App& app, Context& ctx) {
  auto* cmd = app.add_subcommand("info", "Read a mesh and report its topology and defects");
  auto in = std::make_shared<std::string>();
  cmd->add_option("MESH", *in, "Mesh file (obj, ply, off, stl, gltf, glb, fbx, dae)")->required();
  return {cmd, [&ctx, in] { run_info(*in, ctx.reporter); }};
}

}  // namespace hskel::cli
