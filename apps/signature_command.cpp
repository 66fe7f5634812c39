// hskel signature MESH... -o DIR: the pose-invariant shape signature of each mesh (paper §4.4): NL and IGC of
// the harmonic field, the conformal-factor histogram, written as DIR/signatures.json and DIR/signatures.csv
// (docs/signature-format.md).
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>

#include "cli_support.h"
#include "hskel/core/error.h"
#include "hskel/io/read_mesh.h"
#include "hskel/io/write_signatures.h"

namespace hskel::cli {
namespace {

struct SignatureArgs {
  std::vector<std::string> meshes;
  std::string out;
  ShapeSignatureOptions options;
};

void run_signature(const SignatureArgs& a, const Reporter& reporter) {
  std::string why;
  if (!a.options.is_valid(&why)) throw InvalidInput("signature options: " + why);
  std::vector<std::string> names;
  std::vector<ShapeSignature> signatures;
  for (size_t i = 0; i < a.meshes.size(); ++i) {
    const Mesh mesh = read_mesh(a.meshes[i], {}, reporter);
    reporter.progress("signatures", static_cast<double>(i) / static_cast<double>(a.meshes.size()));
    signatures.push_back(shape_signature(mesh, a.options, reporter));
    names.push_back(std::filesystem::path(a.meshes[i]).filename().string());
    const ShapeSignature& s = signatures.back();
    std::printf("%s: %d faces, %zu extremities, %.3f s (source: %s)\n", a.meshes[i].c_str(), s.faces,
                s.extremities.size(), s.seconds_total, s.source_reason.c_str());
  }
  reporter.progress("signatures", 1.0);
  std::error_code ec;
  std::filesystem::create_directories(a.out, ec);
  if (ec) throw IoError(a.out + ": cannot create the output directory (" + ec.message() + ")");
  const auto json = (std::filesystem::path(a.out) / "signatures.json").string();
  const auto csv = (std::filesystem::path(a.out) / "signatures.csv").string();
  write_signatures(json, csv, names, signatures, a.options);
  std::printf("%zu signatures -> %s, %s\n", signatures.size(), json.c_str(), csv.c_str());
}

}  // namespace

Command add_signature_command(CLI::App& app, Context& ctx) {
  auto* cmd = app.add_subcommand(
      "signature",
      "Pose-invariant shape signature of each mesh (paper 4.4): NL and IGC histograms of the harmonic "
      "field, the conformal-factor histogram; DIR/signatures.json + DIR/signatures.csv");
  auto a = std::make_shared<SignatureArgs>();
  cmd->add_option("MESH", a->meshes, "Input meshes")->required();
  cmd->add_option("-o,--output", a->out, "Output directory")->required();
  add_signature_flags(cmd, a->options);
  return {cmd, [&ctx, a] { run_signature(*a, ctx.reporter); }};
}

}  // namespace hskel::cli
