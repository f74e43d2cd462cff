#include "cli/commands/export_command.h"

#include <memory>

#include "cli/asset_argument.h"
#include "cli/episode_view.h"
#include "cli/load_warnings.h"
#include "cli/option_checks.h"
#include "common/csv.h"
#include "common/input_error.h"
#include "sim/scene/gltf_export.h"

namespace kitchensim::cli {
namespace {

struct ExportOptions {
  std::string file;
  std::string out;
  std::optional<double> time_s;
  std::optional<std::uint64_t> seed;
  bool animation = false;
};

// The scenario's cameras whose mount is in the scene.
std::vector<sim::GltfCamera> SceneCameras(const EpisodeView& view) {
  std::vector<sim::GltfCamera> out;
  if (!view.scenario()) return out;
  for (const sim::CameraSpec& c : view.scenario()->cameras) {
    if (const auto mount = view.scene().Find(c.mount)) out.push_back({c.name, *mount, c.model});
  }
  return out;
}

void Run(const ExportOptions& o, CommandContext& context) {
  // the format follows the name: nothing but glTF is written, and never under another name
  if (!sim::GltfFormatForPath(o.out)) {
    throw InputError(
        "<command line>", 0, "--out",
        "expected a .glb (binary glTF) or .gltf (text glTF) file name, found '" + o.out + "'");
  }
  const bool run_folder = std::filesystem::is_directory(o.file);
  // a run folder is animated unless a time is asked for; a scenario when asked to
  const bool animate = o.animation || (run_folder && !o.time_s);
  if (o.animation && o.time_s) {
    throw InputError("<command line>", 0, "--animation",
                     "an animation covers the whole episode: give --time or --animation");
  }
  sim::MeshCache meshes;
  // an animation of a scenario simulates its whole duration
  const std::optional<double> until_s =
      animate ? std::nullopt : std::optional<double>(o.time_s.value_or(0.0));
  const std::unique_ptr<EpisodeView> view = EpisodeView::Open(o.file, until_s, o.seed, meshes);
  PrintUrdfWarnings(view->scene(), context.err);
  if (animate && !view->states()) {
    throw InputError(
        "<command line>", 0, "--animation",
        "expected a scenario or a run folder to animate, found the " + view->description());
  }

  sim::GltfContent content;
  content.scene = &view->scene();
  content.cameras = SceneCameras(*view);
  std::string what;
  if (animate) {
    TraceStates& states = *view->states();
    sim::GltfAnimation animation;
    for (std::size_t row = 0; row < states.rows(); ++row) {
      WorldState s = states.At(row);
      animation.times_s.push_back(s.time_s);
      animation.X_WN.push_back(std::move(s.X_WN));
    }
    content.X_WN = animation.X_WN.front();
    what = std::to_string(animation.times_s.size()) +
           " keys from t = " + FormatDouble(animation.times_s.front()) + " to " +
           FormatDouble(animation.times_s.back()) + " s";
    content.animation = std::move(animation);
  } else {
    const WorldState s = view->At(*until_s);
    content.X_WN = s.X_WN;
    what = "t = " + FormatDouble(s.time_s) + " s";
  }
  sim::ExportGltf(content, o.out);
  context.out << "wrote " << o.out << " (" << view->description() << ", "
              << view->scene().nodes().size() << " nodes, " << content.cameras.size()
              << " cameras, " << what << ")\n";
}

}  // namespace

void AddExportCommand(CLI::App& app, CommandContext& context) {
  auto options = std::make_shared<ExportOptions>();
  CLI::App* cmd = app.add_subcommand(
      "export",
      "Export an episode as glTF 2.0 (.glb binary or .gltf text, by --out's extension):\n"
      "the scene's geometry, the scenario's cameras as glTF cameras, and either the world at\n"
      "time T or, for a run folder (or a scenario with --animation), the whole episode as an\n"
      "animation: one translation and rotation track per moving node, keyed at every control\n"
      "tick of trace.csv. A run folder's states come from its trace.csv; a scenario is\n"
      "simulated with its task; a bare scene is its bodies under gravity.\n"
      "Exit codes: 0 written (whatever the task's outcome), 2 invalid input or an unwritable\n"
      "output, 1 internal error.");
  cmd->add_option("file", options->file,
                  "A run folder (trace.csv, run.json), a scenario file or a scene file (YAML)")
      ->required()
      ->transform(AssetArgument());
  cmd->add_option("--out", options->out, "Output .glb or .gltf file")->required();
  cmd->add_option("--time", options->time_s,
                  "Export the world at this time of the episode [s] (a still)")
      ->check(NumberIn("--time", 0, kMaxDurationS, "s"));
  cmd->add_flag("--animation", options->animation,
                "For a scenario: simulate its whole episode and export it as an animation");
  cmd->add_option("--seed", options->seed, "Episode seed (overrides the scenario's or run.json's)")
      ->check(SeedValue("--seed"));
  cmd->callback([options, &context] { Run(*options, context); });
}

}  // namespace kitchensim::cli
