#include "cli/scenario_audio.h"

#include <cmath>

#include "cli/scenario.h"
#include "sim/acoustics/scene_room.h"

namespace kitchensim::cli {
namespace {

// dB SPL below this are "none" (sim::PascalFromDbSpl); the lower bound of the accepted range
constexpr double kSilentDbSpl = -200.0;

std::filesystem::path ExistingFile(const YamlNode& node) {
  const std::filesystem::path path = node.ResolvePath(node.AsString());
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    node.Fail("expected an existing file, found no file at '" + path.string() + "'");
  }
  return path;
}

// where a sound is: `position: [x, y, z]` or `node: name` (its origin at load time), not both
Eigen::Vector3d ReadSoundPosition(const YamlNode& sound, const sim::Scene& scene) {
  const std::optional<YamlNode> position = sound.Find("position");
  const std::optional<YamlNode> node = sound.Find("node");
  if (position.has_value() == node.has_value()) {
    sound.Fail("expected exactly one of 'position' ([x, y, z] in the world) and 'node'");
  }
  if (position) return position->AsVector3();
  const std::string name = node->AsString();
  const std::optional<int> index = scene.Find(name);
  if (!index) node->Fail("expected a node of the scene, found '" + name + "'");
  return scene.initial_world_poses()[*index].translation();
}

sim::AlarmSource ReadAlarm(const YamlNode& a, const sim::Scene& scene) {
  if (!a.IsMap()) a.Fail("expected a map with at least 'time' and 'position' or 'node'");
  a.ExpectKeys({"time", "position", "node", "frequency_hz", "harmonic_fraction", "beep_s", "gap_s",
                "beep_count", "amplitude_pa"});
  sim::AlarmSource alarm;
  alarm.start_time_s = a.Get("time").AsDoubleIn(0, 1e6);
  alarm.p_W = ReadSoundPosition(a, scene);
  if (auto f = a.Find("frequency_hz")) alarm.frequency_hz = f->AsDoubleIn(50, 20000);
  if (auto h = a.Find("harmonic_fraction")) alarm.harmonic_fraction = h->AsDoubleIn(0, 1);
  if (auto b = a.Find("beep_s")) alarm.beep_s = b->AsDoubleIn(0.01, 60);
  if (auto g = a.Find("gap_s")) alarm.gap_s = g->AsDoubleIn(0, 60);
  if (auto n = a.Find("beep_count")) {
    const std::int64_t count = n->AsInt();
    if (count < 1 || count > 1000) n->Fail("expected 1 to 1000 beeps");
    alarm.beep_count = static_cast<int>(count);
  }
  if (auto p = a.Find("amplitude_pa")) alarm.amplitude_pa = p->AsDoubleIn(0, 200);
  return alarm;
}

sim::UnknownSource ReadUnknown(const YamlNode& u, const sim::Scene& scene) {
  if (!u.IsMap()) u.Fail("expected a map with at least 'time' and 'position' or 'node'");
  u.ExpectKeys({"time", "position", "node", "kind", "duration_s", "amplitude_pa"});
  sim::UnknownSource source;
  source.start_time_s = u.Get("time").AsDoubleIn(0, 1e6);
  source.p_W = ReadSoundPosition(u, scene);
  if (auto k = u.Find("kind")) {
    const std::string kind = k->AsString();
    if (kind == "speech") {
      source.kind = sim::UnknownSource::Kind::kSpeech;
    } else if (kind == "clatter") {
      source.kind = sim::UnknownSource::Kind::kClatter;
    } else {
      k->Fail("expected speech or clatter, found '" + kind + "'");
    }
  }
  if (auto d = u.Find("duration_s")) source.duration_s = d->AsDoubleIn(0.01, 600);
  if (auto p = u.Find("amplitude_pa")) source.amplitude_pa = p->AsDoubleIn(0, 200);
  return source;
}

}  // namespace

namespace {

// The room's acoustics of an `audio:` map: reflections, background and self-noise.
void ReadAcoustics(const YamlNode& audio, sim::AcousticSceneConfig& acoustics) {
  if (auto o = audio.Find("reflection_order")) {
    const std::int64_t order = o->AsInt();
    if (order < 0 || order > 4) o->Fail("expected an image-source order of 0 to 4");
    acoustics.reflection_order = static_cast<int>(order);
  }
  if (auto b = audio.Find("background_level_db_spl")) {
    acoustics.background_level_db_spl = b->AsDoubleIn(kSilentDbSpl, 120);
  }
  if (auto c = audio.Find("background_coherence")) {
    acoustics.background_coherence = c->AsDoubleIn(0, 1);
  }
  if (auto s = audio.Find("self_noise_db_spl")) {
    acoustics.self_noise_db_spl = s->AsDoubleIn(kSilentDbSpl, 120);
  }
}

}  // namespace

ScenarioAudio ReadScenarioAudio(const YamlNode* audio, const sim::Scene& scene,
                                const ScenarioAudio* base) {
  ScenarioAudio out;
  // by default the first robot's microphone array, as its sensors file places it
  for (const sim::RobotPlacement& robot : scene.robots()) {
    if (robot.sensors.microphone_array.empty()) continue;
    out.array_node = robot.prefix + robot.sensors.microphone_array;
    out.array_file = robot.sensors.microphone_geometry;
    break;
  }
  out.classifier_file = AssetsDirectory() / "audio" / "sound_classifier.yaml";
  bool enabled = true;
  std::optional<YamlNode> array_node_key;
  std::optional<double> sample_rate_hz;
  if (audio) {
    if (!audio->IsMap()) audio->Fail("expected a map of audio settings");
    audio->ExpectKeys({"enabled", "sample_rate_hz", "reflection_order", "background_level_db_spl",
                       "background_coherence", "self_noise_db_spl", "array", "array_node",
                       "classifier", "sounds"});
    enabled = audio->GetBool("enabled", true);
    if (auto r = audio->Find("sample_rate_hz")) {
      sample_rate_hz = r->AsDoubleIn(8000, 192000);
      if (std::fmod(*sample_rate_hz, 100.0) != 0.0) {
        r->Fail("expected a multiple of 100 Hz (10 ms blocks of whole samples)");
      }
    }
    ReadAcoustics(*audio, out.acoustics);
    if (auto a = audio->Find("array")) out.array_file = ExistingFile(*a);
    if (auto n = audio->Find("array_node")) {
      out.array_node = n->AsString();
      array_node_key = n;
    }
    if (auto c = audio->Find("classifier")) out.classifier_file = ExistingFile(*c);
    if (auto sounds = audio->Find("sounds")) {
      for (const YamlNode& sound : sounds->Elements()) {
        if (!sound.IsMap() || sound.size() != 1) {
          sound.Fail("expected one of {alarm: {...}} and {unknown: {...}}");
        }
        sound.ExpectKeys({"alarm", "unknown"});
        if (auto a = sound.Find("alarm")) {
          out.sounds.emplace_back(ReadAlarm(*a, scene));
        } else {
          out.sounds.emplace_back(ReadUnknown(sound.Get("unknown"), scene));
        }
      }
    }
  }
  if (out.array_node.empty()) {
    if (audio && enabled) {
      audio->Fail(
          "expected an array_node and an array: the scene's robots have no microphone "
          "array in their sensors files");
    }
  } else if (const std::optional<int> node = scene.Find(out.array_node)) {
    out.array_node_index = *node;
  } else if (audio && enabled) {
    // the user asked for audio: a missing array node is their mistake, not a silent switch-off
    const YamlNode& at = array_node_key ? *array_node_key : *audio;
    at.Fail("expected the scene to have the array node '" + out.array_node + "'");
  }
  out.enabled = enabled && out.array_node_index >= 0;
  if (!out.enabled) return out;
  if (out.array_file.empty()) {
    audio->Fail("expected an array: the array node '" + out.array_node +
                "' is no robot's microphone array, so its geometry file must be given");
  }

  // the models: array geometry, classifier (shared with the base scenario when it is the same)
  out.array = perception::LoadMicrophoneArray(out.array_file);
  out.acoustics.sample_rate_hz = sample_rate_hz.value_or(out.array.sample_rate_hz);
  if (base && base->classifier && base->classifier_file == out.classifier_file) {
    out.classifier = base->classifier;
  } else {
    out.classifier = std::make_shared<const perception::SoundClassifier>(
        perception::LoadSoundClassifier(out.classifier_file));
  }
  out.acoustics.room = sim::RoomFromScene(scene).value_or(sim::StandardKitchenRoom());
  return out;
}

}  // namespace kitchensim::cli
