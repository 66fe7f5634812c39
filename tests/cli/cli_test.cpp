// The hskel command-line tool, run as a user runs it (the built binary, HSKEL_CLI_PATH): its help, a synth ->
// extract -> eval session, the options that flags give, and errors as one line on stderr with a non-zero
// exit. Everything is written to a temporary folder.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "hskel/io/gltf_animation.h"
#include "hskel/io/read_skeleton.h"
#include "hskel/io/write_mesh.h"
#include "signature/signature_shapes.h"
#include "test_support.h"

namespace hskel {
namespace {

struct CliRun {
  int status = -1;  // the exit status
  std::string out, err;
  std::vector<std::string> err_lines() const {
    std::vector<std::string> lines;
    std::istringstream in(err);
    for (std::string line; std::getline(in, line);) lines.push_back(line);
    return lines;
  }
};

std::string quoted(const std::string& s) { return "'" + s + "'"; }

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// Runs `hskel ARGS` (each argument quoted), its output captured in `dir`.
CliRun hskel(const test::TempDir& dir, const std::vector<std::string>& args) {
  std::string command = quoted(HSKEL_CLI_PATH);
  for (const auto& a : args) command += " " + quoted(a);
  const std::string out = dir.file("stdout.txt"), err = dir.file("stderr.txt");
  const int raw = std::system((command + " > " + quoted(out) + " 2> " + quoted(err)).c_str());
  CliRun r;
  r.status = raw != -1 && WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  r.out = read_text(out);
  r.err = read_text(err);
  return r;
}

// One synthetic figure of three poses for every test, made by `hskel synth`.
class Cli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new test::TempDir("hskel_cli");
    const CliRun r =
        hskel(*dir_, {"synth", "-o", dir_->file("figure"), "--poses", "3", "--cell-size", "0.04"});
    ASSERT_EQ(r.status, 0) << r.err;
    for (int k = 0; k < 3; ++k) poses_.push_back(dir_->file("figure/pose_0" + std::to_string(k) + ".obj"));
  }
  static void TearDownTestSuite() {
    delete dir_;
    dir_ = nullptr;
    poses_.clear();
  }
  // extract on the figure's poses into DIR/name, with further flags.
  static CliRun extract(const std::string& name, const std::vector<std::string>& flags) {
    std::vector<std::string> args{"extract"};
    args.insert(args.end(), poses_.begin(), poses_.end());
    args.insert(args.end(), {"-o", dir_->file(name)});
    args.insert(args.end(), flags.begin(), flags.end());
    return hskel(*dir_, args);
  }
  static test::TempDir* dir_;
  static std::vector<std::string> poses_;
};

test::TempDir* Cli::dir_ = nullptr;
std::vector<std::string> Cli::poses_;

TEST_F(Cli, HelpListsTheAdvancedGroup) {
  const CliRun top = hskel(*dir_, {"--help"});
  EXPECT_EQ(top.status, 0);
  EXPECT_NE(top.out.find("extract"), std::string::npos);
  EXPECT_NE(top.out.find("\"Advanced\""), std::string::npos);

  const CliRun x = hskel(*dir_, {"extract", "--help"});
  EXPECT_EQ(x.status, 0);
  const size_t advanced = x.out.find("\nAdvanced:\n");
  ASSERT_NE(advanced, std::string::npos) << x.out;
  // The everyday flags first, the tuning ones under "Advanced".
  for (const char* flag : {"--output", "--source-vertex", "--source ", "--reference", "--pose-sources",
                           "--no-refine", "--threads", "--paper"}) {
    const size_t at = x.out.find(flag);
    ASSERT_NE(at, std::string::npos) << flag;
    EXPECT_LT(at, advanced) << flag;
  }
  for (const char* flag : {"--levels", "--min-persistence", "--end-margin", "--curvature-change",
                           "--kink-reach", "--junction-merge", "--angle-threshold", "--lambda",
                           "--articulation-weight", "--no-source-retry", "--no-source-side"})
    EXPECT_GT(x.out.find(flag), advanced) << flag;
}

TEST_F(Cli, SynthExtractEval) {
  const CliRun x = extract("run", {});
  ASSERT_EQ(x.status, 0) << x.err;
  // "  16 joints, 15 bones, 6 branches; 4 extremities"
  std::smatch m;
  ASSERT_TRUE(std::regex_search(x.out, m, std::regex(R"(\n  (\d+) joints, (\d+) bones)"))) << x.out;
  const size_t joints = std::stoul(m[1]);
  const SkeletonFile s = read_skeleton_json(dir_->file("run"));
  EXPECT_EQ(s.joints.size(), joints);
  EXPECT_GT(joints, 8u);
  EXPECT_EQ(s.poses, poses_);
  ASSERT_EQ(s.positions.size(), 3u);
  ASSERT_TRUE(s.options.has_value());
  test::expect_same_options(*s.options, ExtractOptions{});

  // The figure's truth at rest (pose 0) as a TGF rig, to score the result against.
  std::ifstream truth_in(dir_->file("figure/skeleton_truth.json"));
  const auto truth = nlohmann::json::parse(truth_in);
  std::ofstream tgf(dir_->file("truth.tgf"));
  const auto& tj = truth.at("joints");
  for (size_t i = 0; i < tj.size(); ++i) {
    const auto& p = tj[i]["positions"][0];
    tgf << i + 1 << " " << p[0].get<double>() << " " << p[1].get<double>() << " " << p[2].get<double>()
        << "\n";
  }
  tgf << "#\n";
  for (size_t i = 0; i < tj.size(); ++i)
    if (tj[i]["parent"].get<int>() >= 0) tgf << tj[i]["parent"].get<int>() + 1 << " " << i + 1 << "\n";
  tgf << "#\n";
  tgf.close();
  const CliRun e = hskel(*dir_, {"eval", dir_->file("run"), "--tgf", dir_->file("truth.tgf"), "--tmat",
                                 "rest", "rest", "rest", "--json", dir_->file("scores.json")});
  ASSERT_EQ(e.status, 0) << e.err;
  EXPECT_NE(
      e.out.find("3 poses, " + std::to_string(joints) + " joints (truth " + std::to_string(tj.size()) + ")"),
      std::string::npos)
      << e.out;
  EXPECT_NE(e.out.find("CD-J2J"), std::string::npos);
  std::ifstream scores_in(dir_->file("scores.json"));
  const auto scores = nlohmann::json::parse(scores_in);
  EXPECT_EQ(scores.at("poses").get<int>(), 3);
  EXPECT_GE(scores.at("cd_j2j").get<double>(), 0.0);
  EXPECT_LT(scores.at("cd_j2j").get<double>(), 0.1);  // pose 0 is the rest pose; the others bend a little
}

TEST_F(Cli, PaperIsTheBaseOtherFlagsOverride) {
  const CliRun x = extract("paper", {"--paper", "--levels", "100"});
  ASSERT_EQ(x.status, 0) << x.err;
  ExtractOptions expected = ExtractOptions::paper();
  expected.reeb.num_levels = 100;
  const SkeletonFile s = read_skeleton_json(dir_->file("paper"));
  ASSERT_TRUE(s.options.has_value());
  test::expect_same_options(*s.options, expected);
}

TEST_F(Cli, FlagsReachTheOptions) {
  const CliRun x = extract("flags", {"--threads", "1", "--articulation-weight", "0.5", "--no-source-retry",
                                     "--no-source-side", "--no-refine", "--curvature-change", "largest"});
  ASSERT_EQ(x.status, 0) << x.err;
  ExtractOptions expected;
  expected.threads = 1;
  expected.score.articulation_weight = 0.5;
  expected.source.retry = false;
  expected.source.correct_side = false;
  expected.refine.enabled = false;
  expected.score.curvature_change = CurvatureChange::largest;
  const SkeletonFile s = read_skeleton_json(dir_->file("flags"));
  ASSERT_TRUE(s.options.has_value());
  test::expect_same_options(*s.options, expected);
}

// An error is one line on stderr, and nothing on stdout, with exit status 1.
void expect_one_line_error(const CliRun& r, const std::string& message) {
  EXPECT_EQ(r.status, 1);
  EXPECT_EQ(r.out, "");
  const auto lines = r.err_lines();
  ASSERT_EQ(lines.size(), 1u) << r.err;
  EXPECT_EQ(lines[0].rfind("[error] ", 0), 0u) << lines[0];
  EXPECT_NE(lines[0].find(message), std::string::npos) << lines[0];
}

TEST_F(Cli, SignatureAndRetrieve) {
  // The figure's three poses and two cups meshed on two grids, labelled by class.
  std::vector<std::string> meshes = poses_;
  for (int k = 0; k < 2; ++k) {
    meshes.push_back(dir_->file("cup_" + std::to_string(k) + ".obj"));
    write_mesh(meshes.back(), test::implicit_shape("cup", k == 0 ? 0.04 : 0.047, {0.5 * k, 0.2, 0.1}));
  }
  std::ofstream labels(dir_->file("labels.txt"));
  labels << "# file class\npose_00.obj figure\npose_01.obj figure\npose_02.obj figure\ncup_0.obj cup\n"
         << dir_->file("cup_1.obj") << "  cup\n";
  labels.close();

  std::vector<std::string> args{"signature"};
  args.insert(args.end(), meshes.begin(), meshes.end());
  args.insert(args.end(), {"-o", dir_->file("sig"), "--levels", "32"});
  const CliRun s = hskel(*dir_, args);
  ASSERT_EQ(s.status, 0) << s.err;
  const auto sig = nlohmann::json::parse(read_text(dir_->file("sig/signatures.json")));
  ASSERT_EQ(sig["shapes"].size(), 5u);
  EXPECT_EQ(sig["shapes"][0]["name"], "pose_00.obj");
  EXPECT_EQ(sig["shapes"][0]["nl"].size(), 32u);
  EXPECT_NE(read_text(dir_->file("sig/signatures.csv")).find("pose_02.obj,IGC,31,"), std::string::npos);

  args = {"retrieve", "--labels", dir_->file("labels.txt")};
  args.insert(args.end(), meshes.begin(), meshes.end());
  args.insert(args.end(), {"-o", dir_->file("ret"), "--distance", "chi2", "--threads", "1"});
  const CliRun r = hskel(*dir_, args);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("| **CF** | chi2 |"), std::string::npos) << r.out;
  for (const char* f : {"retrieval.md", "retrieval.json", "signatures.json", "signatures.csv",
                        "distances.json", "precision_recall.dat", "precision_recall.gp"})
    EXPECT_TRUE(std::ifstream(dir_->file(std::string("ret/") + f)).good()) << f;
  const auto j = nlohmann::json::parse(read_text(dir_->file("ret/retrieval.json")));
  EXPECT_EQ(j["default_distance"], "chi2");
  EXPECT_EQ(j["shapes"][4]["class"], "cup");
  if (std::system("command -v gnuplot > /dev/null 2>&1") == 0)
    EXPECT_TRUE(std::ifstream(dir_->file("ret/precision_recall.png")).good());
  else
    EXPECT_NE(r.err.find("gnuplot is not installed"), std::string::npos) << r.err;

  // A mesh without a label: one line naming it and the labels file, exit 1.
  std::ofstream partial(dir_->file("partial.txt"));
  partial << "pose_00.obj figure\n";
  partial.close();
  const CliRun bad = hskel(*dir_, {"retrieve", "--labels", dir_->file("partial.txt"), poses_[0], poses_[1],
                                   "-o", dir_->file("bad")});
  EXPECT_EQ(bad.status, 1);
  ASSERT_EQ(bad.err_lines().size(), 1u) << bad.err;
  EXPECT_NE(bad.err.find("pose_01.obj"), std::string::npos);
  EXPECT_NE(bad.err.find("partial.txt"), std::string::npos);
}

TEST_F(Cli, ErrorsAreOneLineAndANonZeroExit) {
  const std::string missing = dir_->file("no_such_pose.obj");
  expect_one_line_error(hskel(*dir_, {"extract", missing, poses_[1], "-o", dir_->file("e1")}), missing);
  expect_one_line_error(extract("e2", {"--reference", "9"}), "--reference 9 is not a pose index");
  expect_one_line_error(extract("e3", {"--source", "1,2"}), "--source expects X,Y,Z");
  expect_one_line_error(extract("e4", {"--levels", "1"}), "extract options: reeb:");
  expect_one_line_error(hskel(*dir_, {"eval", dir_->file("nothing"), "--tgf", dir_->file("truth.tgf")}),
                        "cannot open");
  // A malformed command line is CLI11's message (and its usage hint), with a non-zero status.
  const CliRun bad = hskel(*dir_, {"extract", poses_[0], "-o", dir_->file("e5")});
  EXPECT_NE(bad.status, 0);
  EXPECT_NE(bad.err.find("POSES"), std::string::npos) << bad.err;
}

// hskel rig writes the exports it is asked for, hskel export re-roots a rig read from disk and writes them again
// (their content is tested in tests/io/rig_exports_test.cpp and by tests/consumers), and its bad input is one line.
TEST_F(Cli, RigExportsAndExportErrors) {
  const std::string rig = dir_->file("rig");
  const CliRun r = hskel(*dir_, {"rig", poses_[0], poses_[1], poses_[2], "-o", rig, "--glb", dir_->file("r.glb"),
                                 "--bvh", dir_->file("r.bvh"), "--rignet", dir_->file("r.txt")});
  ASSERT_EQ(r.status, 0) << r.err;
  for (const char* f : {"r.glb", "r.bvh", "r.txt"}) EXPECT_TRUE(std::filesystem::exists(dir_->file(f))) << f;
  EXPECT_NE(r.out.find("GLB: "), std::string::npos) << r.out;
  const CliRun e = hskel(*dir_, {"export", rig, "--glb", dir_->file("e.glb"), "--root", "tip_0"});
  ASSERT_EQ(e.status, 0) << e.err;
  EXPECT_NE(e.out.find("root tip_0"), std::string::npos) << e.out;
  const GltfSkinnedMesh g = read_gltf_skin(dir_->file("e.glb"));
  EXPECT_EQ(g.joint_names.at(0), "tip_0");  // the root is the skin's first joint
  EXPECT_EQ(g.joint_parent.at(0), -1);
  expect_one_line_error(hskel(*dir_, {"export", rig}), "give --glb, --bvh or --rignet");
  expect_one_line_error(hskel(*dir_, {"export", dir_->file("no_rig"), "--glb", dir_->file("x.glb")}), "rig.json");
  expect_one_line_error(hskel(*dir_, {"export", rig, "--glb", dir_->file("no/dir/x.glb")}), "does not exist");
  expect_one_line_error(hskel(*dir_, {"export", rig, "--glb", dir_->file("x.glb"), "--root", "nobody"}),
                        "no joint is named 'nobody'");
  expect_one_line_error(hskel(*dir_, {"export", rig, "--bvh", dir_->file("x.bvh"), "--fps", "0"}), "--fps");
}

}  // namespace
}  // namespace hskel
