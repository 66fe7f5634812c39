// hskel retrieve --labels FILE MESH... -o DIR: shape retrieval on a labelled collection (paper §4.4, Fig.
// 17): the signature of every mesh, the distances of every descriptor under every histogram distance, the
// SHREC scores, a markdown table, JSON, and the precision/recall plot (cli_support.h, write_retrieval).
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <sstream>

#include "cli_support.h"
#include "hskel/core/error.h"
#include "hskel/io/read_mesh.h"

namespace hskel::cli {
namespace {

struct RetrieveArgs {
  std::string labels, out;
  std::vector<std::string> meshes;
  RetrievalOptions options;
};

// "<file name> <class>" per line: the class is the last word, the file name everything before it (so it may
// hold spaces); blank lines and lines starting with '#' are skipped.
std::map<std::string, std::string> read_labels(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw IoError(path + ": cannot open the labels file");
  std::map<std::string, std::string> labels;
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    const auto first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos || line[first] == '#') continue;
    const auto last = line.find_last_not_of(" \t\r");
    line = line.substr(first, last - first + 1);
    const auto gap = line.find_last_of(" \t");
    if (gap == std::string::npos)
      throw IoError(path + ":" + std::to_string(number) + ": expected '<file name> <class>', got '" + line +
                    "'");
    const std::string name = line.substr(0, line.find_last_not_of(" \t", gap) + 1);
    labels[name] = line.substr(gap + 1);
  }
  return labels;
}

void run_retrieve(const RetrieveArgs& a, const Reporter& reporter) {
  std::string why;
  if (!a.options.is_valid(&why)) throw InvalidInput("retrieval options: " + why);
  const auto labels = read_labels(a.labels);
  std::vector<std::string> names, classes;
  for (const auto& m : a.meshes) {
    // A mesh is found in the labels by its path as given or by its file name.
    const std::string file = std::filesystem::path(m).filename().string();
    auto it = labels.find(m);
    if (it == labels.end()) it = labels.find(file);
    if (it == labels.end())
      throw InvalidInput(m + ": no line for '" + file + "' in the labels file " + a.labels +
                         " (one line '<file name> <class>' per mesh)");
    names.push_back(file);
    classes.push_back(it->second);
  }
  std::vector<Mesh> meshes;
  for (const auto& m : a.meshes) meshes.push_back(read_mesh(m, {}, reporter));
  const RetrievalReport r = retrieve(meshes, names, classes, a.options, reporter);
  write_retrieval(a.out, r, a.options, reporter);
  std::printf("%s\nretrieval of %zu shapes -> %s\n", retrieval_markdown(r).c_str(), meshes.size(),
              a.out.c_str());
}

}  // namespace

Command add_retrieve_command(CLI::App& app, Context& ctx) {
  auto* cmd = app.add_subcommand(
      "retrieve",
      "Shape retrieval on labelled meshes (paper 4.4): SHREC scores (NN, FT, ST, E, DCG) of "
      "NL, IGC, NL+IGC and the conformal factor, precision/recall plot");
  auto a = std::make_shared<RetrieveArgs>();
  cmd->add_option("--labels", a->labels, "Labels file: one line '<file name> <class>' per mesh")->required();
  cmd->add_option("MESH", a->meshes, "Input meshes")->required();
  cmd->add_option("-o,--output", a->out, "Output directory")->required();
  add_retrieval_flags(cmd, a->options);
  return {cmd, [&ctx, a] { run_retrieve(*a, ctx.reporter); }};
}

}  // namespace hskel::cli
