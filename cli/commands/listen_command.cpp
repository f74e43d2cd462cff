#include "cli/commands/listen_command.h"

#include <cstdio>
#include <memory>

#include "cli/asset_argument.h"
#include "cli/episode.h"
#include "cli/load_warnings.h"
#include "cli/option_checks.h"
#include "cli/output_format.h"
#include "cli/scenario.h"
#include "common/input_error.h"

namespace kitchensim::cli {
namespace {

struct ListenOptions {
  std::string scenario;
  std::string out;
  std::optional<std::uint64_t> seed;
  std::optional<double> duration_s;
  std::string format = "float";
};

void RunListen(const ListenOptions& options, CommandContext& context) {
  CheckOutputExtension(options.out, "--out", {".wav"}, "WAV");
  const std::filesystem::path path =
      options.scenario.empty() ? DefaultScenarioPath() : std::filesystem::path(options.scenario);
  sim::MeshCache meshes;
  const Scenario scenario = LoadScenario(path, meshes);
  PrintUrdfWarnings(*scenario.scene, context.err);
  if (!scenario.audio.enabled) {
    throw InputError(
        scenario.file.string(), 0, "audio",
        "expected a scenario with a microphone array, found " +
            std::string(scenario.audio.array_node_index < 0
                            ? "no node '" + scenario.audio.array_node + "' in its scene"
                            : "audio disabled"));
  }
  EpisodeOutputs outputs;  // no folder: only the recording
  outputs.wav = options.out;
  outputs.wav_format = options.format == "pcm16" ? perception::WavSampleFormat::kPcm16
                                                 : perception::WavSampleFormat::kFloat32;
  EpisodeOverrides overrides;
  overrides.seed = options.seed;
  overrides.duration_s = options.duration_s;
  const EpisodeSummary s = RunEpisode(scenario, overrides, outputs);

  char line[256];
  std::snprintf(line, sizeof(line), "kitchensim listen: %s (seed %llu), %.2f s simulated\n",
                scenario.name.c_str(), static_cast<unsigned long long>(s.seed), s.sim_time_s);
  context.out << line;
  std::snprintf(line, sizeof(line), "  wrote %s: %zu channels at %.0f Hz (%s), %zu impacts\n",
                options.out.c_str(), scenario.audio.array.p_MMic.size(),
                scenario.audio.acoustics.sample_rate_hz, options.format.c_str(), s.impacts);
  context.out << line;
  // the recording is what was asked for; the task's outcome is reported, not an error
  if (!s.failure_reason.empty())
    context.out << "  task: " << s.outcome << " (" << s.failure_reason << ")\n";
}

}  // namespace

void AddListenCommand(CLI::App& app, CommandContext& context) {
  auto options = std::make_shared<ListenOptions>();
  CLI::App* command = app.add_subcommand(
      "listen",
      "Run an episode and write what its microphone array heard as a multichannel WAV file\n"
      "(one channel per microphone, full scale 20 Pa, channel mask 0); `localize` reads it\n"
      "back.\n"
      "Exit codes: 0 written (whatever the task's outcome), 2 invalid input or an unwritable\n"
      "output, 1 internal error.");
  command
      ->add_option("scenario", options->scenario,
                   "Scenario file (YAML); without it the default scenario shipped in assets")
      ->transform(AssetArgument());
  command->add_option("--out", options->out, "the WAV file to write (.wav)")->required();
  command->add_option("--seed", options->seed, "Episode seed (overrides the scenario's)")
      ->check(SeedValue("--seed"));
  command->add_option("--duration", options->duration_s, "Simulated duration in seconds")
      ->check(NumberIn("--duration", 1e-3, kMaxDurationS, "s"));
  command->add_option("--format", options->format, "Sample format: float (exact) or pcm16")
      ->check(CLI::IsMember({"float", "pcm16"}))
      ->capture_default_str();
  command->callback([options, &context] { RunListen(*options, context); });
}

}  // namespace kitchensim::cli
