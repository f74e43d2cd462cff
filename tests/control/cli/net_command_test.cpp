#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>

#include "cli/app.h"
#include "common/atomic_file.h"

namespace kitchensim::cli {
namespace {

const std::string kTasks = std::string(KITCHENSIM_SOURCE_DIR) + "/assets/tasks/";

int RunCli(std::vector<std::string> args, std::string* out = nullptr, std::string* err = nullptr) {
  args.insert(args.begin(), "kitchensim");
  std::ostringstream o, e;
  const int code = RunCommandLine(args, o, e);
  if (out) *out = o.str();
  if (err) *err = e.str();
  return code;
}

std::filesystem::path WriteNet(const std::string& name, const std::string& text) {
  const auto dir = std::filesystem::temp_directory_path() / "kitchensim_control_net_cli";
  std::filesystem::create_directories(dir);
  WriteFileAtomically(dir / name, text);
  return dir / name;
}

TEST(NetCommandTest, TextListsTheNetItsConflictsAndDeadEnds) {
  std::string out;
  ASSERT_EQ(RunCli({"net", kTasks + "global_vs_local.yaml"}, &out), 0);
  EXPECT_NE(out.find("net global_vs_local (6 places, 6 transitions)"), std::string::npos);
  EXPECT_NE(out.find("  start: to_a to_b\n"), std::string::npos) << out;
  EXPECT_NE(out.find("dead ends (goal unreachable): none"), std::string::npos) << out;
}

TEST(NetCommandTest, DotAndPnmlFormats) {
  std::string out;
  ASSERT_EQ(RunCli({"net", kTasks + "case_study.yaml", "--format", "dot"}, &out), 0);
  EXPECT_NE(out.find("// conflict at localise_object: located_head located_hand"),
            std::string::npos);
  EXPECT_NE(out.find("digraph \"case_study\""), std::string::npos);
  ASSERT_EQ(RunCli({"net", kTasks + "case_study.yaml", "--format", "pnml"}, &out), 0);
  EXPECT_EQ(out.rfind("<?xml", 0), 0u);
  EXPECT_NE(out.find("<!-- conflict at"), std::string::npos);
  EXPECT_EQ(RunCli({"net", kTasks + "case_study.yaml", "--format", "svg"}), 2);
}

TEST(NetCommandTest, TheOutputsNameCarriesItsFormat) {
  const auto dir = std::filesystem::temp_directory_path() / "kitchensim_net_out";
  std::filesystem::remove_all(dir);
  std::string err;
  // DOT under a PNG's name is refused, and nothing is written
  EXPECT_EQ(RunCli({"net", kTasks + "case_study.yaml", "--format", "dot", "--out",
                    (dir / "net.png").string()},
                   nullptr, &err),
            2);
  EXPECT_NE(err.find("expected a .dot or .gv file name"), std::string::npos) << err;
  EXPECT_FALSE(std::filesystem::exists(dir / "net.png"));
  EXPECT_EQ(RunCli({"net", kTasks + "case_study.yaml", "--format", "pnml", "--out",
                    (dir / "net.pnml").string()}),
            0);
  EXPECT_TRUE(std::filesystem::exists(dir / "net.pnml"));
  std::filesystem::remove_all(dir);
}

TEST(NetCommandTest, BadNetsExitWithCode2AndNameFileAndLine) {
  const std::string head = "net: bad\ngoal: done\nplaces: [{name: start, tokens: 1}, done]\n";
  std::string err;
  const auto unknown =
      WriteNet("unknown.yaml", head + "transitions:\n  - {name: t, from: [start], to: [dne]}\n");
  EXPECT_EQ(RunCli({"net", unknown.string()}, nullptr, &err), 2);
  EXPECT_NE(err.find(unknown.string() + ":5: "), std::string::npos) << err;
  EXPECT_NE(err.find("unknown place 'dne'"), std::string::npos) << err;

  const auto no_input =
      WriteNet("no_input.yaml", head + "transitions:\n  - {name: t, from: [], to: [done]}\n");
  EXPECT_EQ(RunCli({"net", no_input.string()}, nullptr, &err), 2);
  EXPECT_NE(err.find("at least one input place"), std::string::npos) << err;

  const auto unreachable = WriteNet(
      "unreachable.yaml", head + "transitions:\n  - {name: t, from: [done], to: [start]}\n");
  EXPECT_EQ(RunCli({"net", unreachable.string()}, nullptr, &err), 2);
  EXPECT_NE(err.find("cannot be reached"), std::string::npos) << err;

  // once reported as a net with "no conflicts, no dead ends"
  const auto unmarked = WriteNet("unmarked.yaml",
                                 "net: bad\ngoal: done\nplaces: [start, done]\n"
                                 "transitions:\n  - {name: t, from: [start], to: "
                                 "[done]}\n");
  EXPECT_EQ(RunCli({"net", unmarked.string(), "--format", "dot"}, nullptr, &err), 2);
  EXPECT_NE(err.find(unmarked.string() + ":3: places: no place holds a token"), std::string::npos)
      << err;
}

TEST(NetCommandTest, TheReportNamesTheInitialMarking) {
  std::string out;
  ASSERT_EQ(
      RunCli({"net", std::string(KITCHENSIM_SOURCE_DIR) + "/assets/tasks/global_vs_local.yaml",
              "--format", "dot"},
             &out),
      0);
  EXPECT_NE(out.find("// initial marking: start(1); every goal reachable from it"),
            std::string::npos)
      << out;
}

}  // namespace
}  // namespace kitchensim::cli
