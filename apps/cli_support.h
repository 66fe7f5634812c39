// The hskel command-line tool's shared parts: how main() (main.cpp) and the subcommands (one *_command.cpp
// each) meet, and the helpers several subcommands use. The apps parse arguments, render the library's log and
// progress lines and print results; every algorithm is in the library.
#pragma once

#include <CLI/CLI.hpp>
#include <Eigen/Core>
#include <functional>
#include <string>
#include <vector>

#include "hskel/core/reporter.h"
#include "hskel/harmonic/harmonic_field.h"
#include "hskel/mesh/mesh.h"
#include "hskel/signature/retrieve.h"
#include "hskel/signature/shape_signature.h"
#include "hskel/skeleton/extract_options.h"
#include "hskel/skeleton/extract_skeleton.h"

namespace hskel::cli {

// What every subcommand sees. main() sets `args` before the parse, the parse sets `verbose`, and main() sets
// `reporter` after it, before any command runs.
struct Context {
  std::vector<std::string> args;  // the command line after the program's name
  bool verbose = false;           // -v,--verbose
  Reporter reporter;              // renders the library's log and progress lines through spdlog
};

// A subcommand and what runs it once it is parsed. `run` throws hskel::Error or another std::exception on
// failure, which main() turns into a one-line message and exit status 1 or 2.
struct Command {
  CLI::App* app = nullptr;
  std::function<void()> run;
};

// Each adds its subcommand to `app`, with its flags; `ctx` must outlive the returned command.
Command add_info_command(CLI::App& app, Context& ctx);
Command add_harmonic_command(CLI::App& app, Context& ctx);
Command add_extract_command(CLI::App& app, Context& ctx);
Command add_eval_command(CLI::App& app, Context& ctx);
Command add_synth_command(CLI::App& app, Context& ctx);
Command add_example_command(CLI::App& app, Context& ctx);
Command add_pose_gltf_command(CLI::App& app, Context& ctx);
Command add_benchmark_command(CLI::App& app, Context& ctx);
Command add_rig_command(CLI::App& app, Context& ctx);
Command add_segment_command(CLI::App& app, Context& ctx);
Command add_signature_command(CLI::App& app, Context& ctx);
Command add_retrieve_command(CLI::App& app, Context& ctx);
Command add_export_command(CLI::App& app, Context& ctx);
#ifdef HSKEL_HAVE_CGAL
Command add_remesh_command(CLI::App& app, Context& ctx);
Command add_mcf_skeleton_command(CLI::App& app, Context& ctx);
Command add_retrieve_benchmark_command(CLI::App& app, Context& ctx);
#endif

// Log lines at their spdlog level (debug ones only when verbose); progress as debug lines when verbose, else
// one "STAGE: done" info line per stage.
Reporter make_reporter(bool verbose);

// Parses "X,Y,Z"; InvalidInput naming --source otherwise.
Eigen::Vector3d parse_point(const std::string& s);

// A source point given as --source-vertex N or --source X,Y,Z.
struct SourceArgs {
  int vertex = -1;
  std::string point;
};

// The vertex of `mesh` that `s` names (a point is snapped to its nearest vertex, with an info line). Throws
// InvalidInput for a vertex out of range, a malformed point, or neither given.
int resolve_source(const Mesh& mesh, const SourceArgs& s, const Reporter& reporter);

// Writes the harmonic field of one pose: OUT (mesh with per-vertex f, p, H, K and a constraint flag) and
// OUT's stem + ".boundary.ply" (source and extremity points with their values). Throws IoError.
void write_harmonic(const std::string& out, const Mesh& mesh, const HarmonicFieldResult& r);

// Writes `text` to `path`; throws IoError naming the file when it cannot be written.
void write_text(const std::string& path, const std::string& text);

// Runs the extraction on poses already read, writes `out_dir` (skeleton.json and the inspection files) and
// prints the one-screen summary; returns the result. source: on the reference pose, or -1 for the automatic choice.
ExtractResult run_extract(const std::vector<std::string>& files, const std::vector<Mesh>& meshes, int source,
                 const ExtractOptions& options, const std::string& out_dir, double read_seconds,
                 const Reporter& reporter);

// The shape-signature flags shared by signature, retrieve and retrieve-benchmark (the field's constraints,
// the levels, the length scale, the conformal-factor histogram), the tuning ones under "Advanced".
void add_signature_flags(CLI::App* cmd, ShapeSignatureOptions& options);
// retrieve's and retrieve-benchmark's flags on top of those: the default distance and the threads.
void add_retrieval_flags(CLI::App* cmd, RetrievalOptions& options);

// Writes a retrieval report to `dir` (created): retrieval.md, retrieval.json, signatures.json,
// signatures.csv, distances.json (every descriptor's matrix under the default distance), precision_recall.dat
// and .gp, and precision_recall.png drawn by gnuplot when it is installed (one warning line otherwise).
// Throws IoError.
void write_retrieval(const std::string& dir, const RetrievalReport& report, const RetrievalOptions& options,
                     const Reporter& reporter);

}  // namespace hskel::cli
