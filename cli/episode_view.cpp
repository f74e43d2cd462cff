#include "cli/episode_view.h"

#include "cli/physics_fault_record.h"
#include "common/atomic_file.h"
#include "common/input_error.h"
#include "common/yaml_node.h"
#include "sim/physics/physics_world.h"
#include "sim/scene/scene_loader.h"

namespace kitchensim::cli {
namespace fs = std::filesystem;

std::unique_ptr<EpisodeView> EpisodeView::Open(const fs::path& file, std::optional<double> until_s,
                                               std::optional<std::uint64_t> seed,
                                               sim::MeshCache& meshes) {
  std::unique_ptr<EpisodeView> view(new EpisodeView());
  std::error_code ec;
  if (fs::is_directory(file, ec)) {
    // a run folder: run.json names the scenario and the seed, trace.csv holds the states
    const fs::path manifest = file / "run.json";
    const fs::path trace = file / "trace.csv";
    for (const fs::path& needed : {manifest, trace}) {
      if (!fs::is_regular_file(needed, ec)) {
        throw InputError(needed.string(), 0, "",
                         "expected a run folder with run.json and trace.csv (as `run` writes "
                         "it), found no " +
                             needed.filename().string());
      }
    }
    const YamlNode run = YamlNode::LoadFile(manifest);  // JSON is YAML
    const YamlNode scenario_path = run.Get("scenario");
    view->scenario_ = std::make_unique<Scenario>(LoadScenario(scenario_path.AsString(), meshes));
    view->seed_ = seed.value_or(static_cast<std::uint64_t>(run.Get("seed").AsInt()));
    view->description_ = "run folder " + file.string();
    view->states_ = std::make_unique<TraceStates>(*view->scenario_, view->seed_,
                                                  ParseCsvTable(ReadFile(trace), trace.string()),
                                                  trace.string());
  } else {
    // a scenario names its scene; a scene has nodes
    const YamlNode root = YamlNode::LoadFile(file);
    if (root.IsMap() && root.Has("scene")) {
      view->scenario_ = std::make_unique<Scenario>(LoadScenario(file, meshes));
      view->seed_ = seed.value_or(view->scenario_->seed);
      view->description_ = "scenario " + file.string() + " with its task";
      view->states_ = std::make_unique<TraceStates>(
          *view->scenario_, view->seed_,
          SimulateTrace(*view->scenario_, until_s.value_or(view->scenario_->duration_s),
                        view->seed_),
          file.string() + " (simulated)");
    } else {
      view->scene_ = std::make_shared<const sim::Scene>(sim::LoadScene(file, meshes));
      view->description_ = "scene " + file.string();
      view->file_ = file.string();
    }
  }
  if (view->scenario_) view->scene_ = view->scenario_->scene;
  return view;
}

EpisodeView::~EpisodeView() = default;

WorldState EpisodeView::At(double t_s) {
  if (states_) return states_->At(states_->RowAt(t_s));
  // a bare scene: its bodies under gravity, nothing else
  sim::PhysicsWorld world(*scene_, sim::PhysicsConfig{});
  sim::PhysicsMonitor monitor(world);
  while (world.time() < t_s - 1e-9) {
    world.Step();
    StopOnPhysicsFault(monitor, file_);
  }
  WorldState state;
  state.time_s = world.time();
  state.X_WN = world.world_poses();
  state.visible.assign(scene_->nodes().size(), true);
  return state;
}

}  // namespace kitchensim::cli
