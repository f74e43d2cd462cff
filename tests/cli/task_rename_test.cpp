// The task layer is data: renaming every place, transition and skill of the shipped case study
// consistently, programmatically, changes nothing but the names. Whole episodes (label
// `scenario`).

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "common/atomic_file.h"
#include "tests/cli/case_study_support.h"
#include "tests/cli/cli_runner.h"

namespace kitchensim::cli {
namespace {

namespace fs = std::filesystem;
using testing_support::TestDir;
using testing_support::Transitions;

const fs::path kAssets = fs::path(KITCHENSIM_SOURCE_DIR) / "assets";

// A new name that keeps nothing of the old one but its position in the file.
std::string Renamed(const std::string& kind, int index) {
  return kind + "_" + std::to_string(index) + "_renamed";
}

class Renaming {
 public:
  // Writes the shipped task `task` (a file of assets/tasks) with every place, transition and
  // skill renamed to `dir`.
  Renaming(const fs::path& dir, const std::string& task) {
    fs::create_directories(dir / "skills");
    YAML::Node net = YAML::LoadFile((kAssets / "tasks" / task).string());
    // skills: the files the net lists (a folder: each of its files)
    for (const YAML::Node& entry : net["skills"]) {
      const fs::path path = (kAssets / "tasks" / entry.as<std::string>()).lexically_normal();
      if (!fs::is_directory(path)) {
        files_.insert(path);
        continue;
      }
      for (const auto& file : fs::directory_iterator(path)) {
        if (file.path().extension() == ".yaml") files_.insert(file.path());
      }
    }
    // the `skill:` of each file, rule bases made absolute
    int k = 0;
    for (const fs::path& file : files_) {
      YAML::Node skill = YAML::LoadFile(file.string());
      const std::string name = skill["skill"].as<std::string>();
      skills_[name] = Renamed("skill", k++);
      skill["skill"] = skills_[name];
      for (YAML::Node column : skill["resources"]) {
        for (YAML::Node r : column["cooperative"]) {
          if (r["rule_base"]) {
            r["rule_base"] =
                (file.parent_path() / r["rule_base"].as<std::string>()).lexically_normal().string();
          }
        }
      }
      Write(dir / "skills" / file.filename(), skill);
    }
    // the net: places, transitions, skills, goals
    int p = 0;
    for (YAML::Node place : net["places"]) {
      const std::string name =
          place.IsScalar() ? place.as<std::string>() : place["name"].as<std::string>();
      places_[name] = Renamed("place", p++);
    }
    for (std::size_t i = 0; i < net["places"].size(); ++i) {
      YAML::Node place = net["places"][i];
      if (place.IsScalar()) {
        net["places"][i] = places_.at(place.as<std::string>());
      } else {
        place["name"] = places_.at(place["name"].as<std::string>());
        if (place["skill"]) place["skill"] = skills_.at(place["skill"].as<std::string>());
      }
    }
    for (YAML::Node process : net["processes"]) {
      process["goal"] = places_.at(process["goal"].as<std::string>());
    }
    int t = 0;
    for (YAML::Node transition : net["transitions"]) {
      const std::string name = transition["name"].as<std::string>();
      transitions_[Renamed("transition", t)] = name;
      transition["name"] = Renamed("transition", t++);
      for (const char* arcs : {"from", "to", "inhibitors"}) {
        for (std::size_t a = 0; transition[arcs] && a < transition[arcs].size(); ++a) {
          YAML::Node arc = transition[arcs][a];
          if (arc.IsScalar()) {
            transition[arcs][a] = places_.at(arc.as<std::string>());
          } else {
            arc["place"] = places_.at(arc["place"].as<std::string>());
          }
        }
      }
    }
    net["skills"] = YAML::Node(YAML::NodeType::Sequence);
    net["skills"].push_back((dir / "skills").string());
    Write(dir / "task.yaml", net);
    task_ = dir / "task.yaml";
  }

  const fs::path& task() const { return task_; }
  // A renamed transition's original name.
  std::string Original(const std::string& renamed) const { return transitions_.at(renamed); }

 private:
  static void Write(const fs::path& path, const YAML::Node& node) {
    YAML::Emitter out;
    out << node;
    WriteFileAtomically(path, std::string(out.c_str()) + "\n");
  }

  std::set<fs::path> files_;
  std::map<std::string, std::string> skills_, places_, transitions_;
  fs::path task_;
};

// A scenario of assets/scenarios run as shipped or with its task file replaced.
struct Episode {
  std::string outcome;  // the summary's outcome and task lines
  std::vector<std::string> transitions;
};

Episode RunScenario(const std::string& file, const std::string& task_name, const fs::path& dir,
                    const fs::path* task) {
  std::string text = ReadFile(kAssets / "scenarios" / file);
  const std::string scene = "scene: ../scenes/";
  text.replace(text.find(scene), scene.size(), "scene: " + (kAssets / "scenes").string() + "/");
  const std::string shipped = "file: ../tasks/" + task_name;
  text.replace(text.find(shipped), shipped.size(),
               "file: " + (task ? task->string() : (kAssets / "tasks" / task_name).string()));
  WriteFileAtomically(dir / file, text);
  std::string out;
  EXPECT_EQ(RunCli({"run", (dir / file).string(), "--out", (dir / "run").string()}, &out), 0)
      << out;
  Episode r;
  std::istringstream lines(out);
  for (std::string line; std::getline(lines, line);) {
    // the wall-time line differs from run to run
    if (line.find("outcome:") != std::string::npos || line.find("task:") != std::string::npos) {
      r.outcome += line + "\n";
    }
  }
  r.transitions = Transitions(dir / "run" / "events.csv");
  return r;
}

// Runs `scenarios` with the shipped task and with it renamed: the same outcome and the same
// transitions under their new names.
void ExpectSameEpisodes(const std::string& task, const std::vector<std::string>& scenarios,
                        std::size_t min_transitions) {
  const fs::path dir = TestDir();
  const Renaming renamed(dir / "renamed", task);
  for (const std::string& scenario : scenarios) {
    fs::create_directories(dir / "shipped");
    fs::create_directories(dir / "other");
    const Episode shipped = RunScenario(scenario, task, dir / "shipped", nullptr);
    const fs::path file = renamed.task();
    const Episode other = RunScenario(scenario, task, dir / "other", &file);
    EXPECT_EQ(other.outcome, shipped.outcome) << scenario;
    std::vector<std::string> back;
    for (const std::string& t : other.transitions) back.push_back(renamed.Original(t));
    EXPECT_EQ(back, shipped.transitions) << scenario;
    EXPECT_GE(shipped.transitions.size(), min_transitions) << scenario;
  }
}

// 06 renames the place `search` the consistency check once looked for by name: with its name
// gone, the episode once failed in the approach after 3 transitions, with no error at load. 05
// picks a second object after T2 (next_object) and 09 localises by touch.
TEST(TaskRenameTest, RenamingEveryPlaceTransitionAndSkillChangesNothingButTheNames) {
  ExpectSameEpisodes("case_study.yaml", {"06_nothing_found.yaml", "05_other_object_fell.yaml"}, 10);
}

// The second task through its global branch (the cell dark: carry steadily, place by feel).
TEST(TaskRenameTest, TheAssemblyRenamedTakesTheSameBranch) {
  ExpectSameEpisodes("assembly.yaml", {"assembly_03_cell_dark.yaml"}, 8);
}

}  // namespace
}  // namespace kitchensim::cli
