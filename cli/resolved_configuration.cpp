#include "cli/resolved_configuration.h"

#include <cmath>
#include <cstdlib>
#include <set>
#include <variant>

#include "common/sha256.h"

namespace kitchensim::cli {
namespace {

namespace fs = std::filesystem;

// A file named relative to the scenario's folder (lexically, symlinks kept). A scenario named
// without a folder is in the working directory (its parent_path is empty, which fs::absolute
// rejects).
std::string RelativeName(const fs::path& file, const fs::path& base) {
  const fs::path absolute = fs::absolute(file).lexically_normal();
  const fs::path folder = fs::absolute(base.empty() ? fs::path(".") : base).lexically_normal();
  const fs::path relative = absolute.lexically_relative(folder);
  return (relative.empty() ? absolute : relative).generic_string();
}

void WriteVector(JsonWriter& w, const Eigen::Vector3d& v) {
  w.BeginArray().Number(v.x()).Number(v.y()).Number(v.z()).EndArray();
}

void WritePose(JsonWriter& w, const Eigen::Isometry3d& X) {
  const Eigen::Quaterniond q(X.linear());
  w.BeginObject().Key("xyz");
  WriteVector(w, X.translation());
  w.Key("quat").BeginArray().Number(q.w()).Number(q.x()).Number(q.y()).Number(q.z()).EndArray();
  w.EndObject();
}

void WriteRandom(JsonWriter& w, const sim::RandomScalar& r) {
  using Kind = sim::RandomScalar::Kind;
  if (r.kind == Kind::kFixed) {
    w.Number(r.a);
    return;
  }
  w.BeginObject().Key(r.kind == Kind::kUniform ? "uniform" : "normal");
  w.BeginArray().Number(r.a).Number(r.b).EndArray().EndObject();
}

void WriteRandom3(JsonWriter& w, const std::array<sim::RandomScalar, 3>& v) {
  w.BeginArray();
  for (const auto& r : v) WriteRandom(w, r);
  w.EndArray();
}

void WriteRandomPose(JsonWriter& w, const sim::RandomPose& p) {
  w.BeginObject().Key("xyz");
  WriteRandom3(w, p.xyz);
  w.Key("rpy");
  WriteRandom3(w, p.rpy);
  w.EndObject();
}

void WritePhysics(JsonWriter& w, const Scenario& s) {
  w.Key("physics").BeginObject();
  w.Key("rate_hz").Number(s.physics.rate_hz);
  w.Key("solver_iterations").Integer(s.physics.solver_iterations);
  w.Key("impact_threshold_Ns").Number(s.physics.impact_threshold_Ns);
  w.Key("impact_rise_factor").Number(s.physics.impact_rise_factor);
  w.Key("impact_refractory_s").Number(s.physics.impact_refractory_s);
  w.Key("impact_min_speed_mps").Number(s.physics.impact_min_speed_mps);
  w.Key("collision_margin_m").Number(s.physics.collision_margin_m);
  w.EndObject();
  w.Key("control").BeginObject().Key("rate_hz").Number(s.control_rate_hz).EndObject();
}

void WriteScene(JsonWriter& w, const Scenario& s, const fs::path& base) {
  const sim::Scene& scene = *s.scene;
  w.Key("scene").BeginObject();
  w.Key("file").String(RelativeName(s.scene_file, base));
  w.Key("name").String(scene.name());
  w.Key("gravity_mps2");
  WriteVector(w, scene.gravity());
  w.Key("nodes").Integer(static_cast<long long>(scene.nodes().size()));
  w.Key("robots").BeginArray();
  for (const sim::RobotPlacement& r : scene.robots()) {
    w.BeginObject().Key("name").String(r.name).Key("urdf").String(RelativeName(r.urdf, base));
    w.Key("prefix").String(r.prefix).Key("X_WB");
    WritePose(w, r.X_WB);
    w.EndObject();
  }
  w.EndArray().EndObject();
}

void WriteCameras(JsonWriter& w, const Scenario& s) {
  w.Key("cameras").BeginArray();
  for (const sim::CameraSpec& c : s.cameras) {
    w.BeginObject().Key("name").String(c.name).Key("mount").String(c.mount);
    w.Key("width_px").Integer(c.model.width_px).Key("height_px").Integer(c.model.height_px);
    w.Key("camera_matrix").BeginArray();
    for (int i = 0; i < 9; ++i) w.Number(c.model.K.val[i]);
    w.EndArray().Key("distortion_coefficients").BeginArray();
    for (const double d : c.model.dist.val) w.Number(d);
    w.EndArray();
    w.Key("rate_hz").Number(c.rate_hz).Key("exposure").Number(c.exposure);
    w.Key("read_noise").Number(c.read_noise).Key("shot_noise").Number(c.shot_noise);
    w.Key("latency_s").Number(c.latency_s);
    w.Key("good_range_m").BeginArray().Number(c.good_range_near_m).Number(c.good_range_far_m);
    w.EndArray().EndObject();
  }
  w.EndArray();
}

void WriteDisturbances(JsonWriter& w, const Scenario& s, const EpisodeIdentity& e) {
  const sim::DisturbanceSpecs& d = s.disturbances;
  const sim::Scene& scene = *s.scene;
  w.Key("disturbances").BeginObject();
  w.Key("drops").BeginArray();
  for (const auto& drop : d.drops) {
    w.BeginObject().Key("node").String(scene.node(drop.node).name);
    w.Key("spawn").Bool(drop.spawn).Key("time_s");
    WriteRandom(w, drop.time);
    w.Key("pose");
    WriteRandomPose(w, drop.pose);
    w.Key("velocity_mps");
    WriteRandom3(w, drop.velocity);
    w.Key("angular_velocity_radps");
    WriteRandom3(w, drop.angular_velocity);
    w.EndObject();
  }
  w.EndArray().Key("moves").BeginArray();
  for (const auto& move : d.moves) {
    w.BeginObject().Key("node").String(scene.node(move.node).name).Key("waypoints").BeginArray();
    for (const auto& p : move.waypoints) {
      w.BeginObject().Key("time_s");
      WriteRandom(w, p.time);
      w.Key("pose");
      WriteRandomPose(w, p.pose);
      w.EndObject();
    }
    w.EndArray().EndObject();
  }
  w.EndArray().Key("light").BeginArray();
  for (const auto& key : d.light) {
    w.BeginObject().Key("time_s");
    WriteRandom(w, key.time);
    w.Key("level");
    WriteRandom(w, key.level);
    w.EndObject();
  }
  w.EndArray().Key("sensor_off").BeginArray();
  for (const auto& off : d.sensor_off) {
    w.BeginObject().Key("sensor").String(off.sensor).Key("from_s");
    WriteRandom(w, off.from);
    w.Key("to_s");
    WriteRandom(w, off.to);
    w.EndObject();
  }
  w.EndArray().Key("sensor_drop").BeginArray();
  for (const auto& drop : d.sensor_drop) {
    w.BeginObject().Key("sensor").String(drop.sensor).Key("probability");
    WriteRandom(w, drop.probability);
    w.Key("from_s");
    WriteRandom(w, drop.from);
    w.Key("to_s");
    WriteRandom(w, drop.to);
    w.EndObject();
  }
  w.EndArray();
  // what this episode's draws were
  w.Key("draws").BeginObject();
  for (const auto& [name, value] : e.draws) w.Key(name).Number(value);
  w.EndObject().EndObject();
}

// A YAML value as written (set-points, gains, parameters): maps, lists, numbers and strings.
void WriteYaml(JsonWriter& w, const YamlNode& node) {
  if (node.IsMap()) {
    w.BeginObject();
    for (const std::string& key : node.Keys()) {
      w.Key(key);
      WriteYaml(w, node.Get(key));
    }
    w.EndObject();
  } else if (node.IsSequence()) {
    w.BeginArray();
    for (const YamlNode& element : node.Elements()) WriteYaml(w, element);
    w.EndArray();
  } else if (node.IsNull()) {
    w.Null();
  } else {
    // a number stays a number (JSON's), anything else is the text as written
    const std::string text = node.AsString();
    char* end = nullptr;
    const double value = std::strtod(text.c_str(), &end);
    if (!text.empty() && end == text.c_str() + text.size() && std::isfinite(value)) {
      w.Number(value);
    } else {
      w.String(text);
    }
  }
}

void WriteOptionalYaml(JsonWriter& w, const char* key, const std::optional<YamlNode>& node) {
  w.Key(key);
  if (node) {
    WriteYaml(w, *node);
  } else {
    w.Null();
  }
}

void WriteSkill(JsonWriter& w, const control::Skill& skill, const fs::path& base) {
  w.BeginObject().Key("name").String(skill.name).Key("file").String(RelativeName(skill.file, base));
  w.Key("goals").BeginArray();
  for (const std::string& g : skill.goals) w.String(g);
  w.EndArray().Key("comparison").BeginObject();
  w.Key("kind").String(control::ToString(skill.comparison.kind));
  w.Key("value").Number(skill.comparison.value).Key("gain").Number(skill.comparison.gain);
  w.EndObject();
  if (skill.affinity_override) w.Key("affinity").Number(*skill.affinity_override);
  w.Key("resources").BeginArray();
  for (const control::ResourceColumn& column : skill.resources) {
    w.BeginObject().Key("column").String(column.name).Key("cooperative").BeginArray();
    for (const control::SkillResource& r : column.cooperative) {
      w.BeginObject().Key("id").String(r.id);
      if (r.rule_base) {
        w.Key("rule_base").String(RelativeName(r.rule_base_path, base));
      } else {
        w.Key("quality").Number(r.quality);
      }
      w.EndObject();
    }
    w.EndArray().EndObject();
  }
  w.EndArray();
  const control::HybridMotion& hm = skill.hybrid_motion;
  w.Key("hybrid_motion").BeginObject().Key("controller").String(hm.controller);
  w.Key("control_frame").String(hm.control_frame);
  WriteOptionalYaml(w, "set_points", hm.set_points);
  WriteOptionalYaml(w, "gains", hm.gains);
  w.EndObject();
  w.Key("leave_condition").BeginObject().Key("condition").String(skill.leave_condition.condition);
  WriteOptionalYaml(w, "parameters", skill.leave_condition.parameters);
  w.EndObject().Key("commands").BeginArray();
  for (const control::SkillCommand& c : skill.commands) w.String(c.verb + " " + c.resource);
  w.EndArray();
  const control::MemoryFactorConfig& m = skill.memory;
  w.Key("memory_factor").BeginObject().Key("initial").Number(m.initial);
  w.Key("minimum").Number(m.minimum).Key("maximum").Number(m.maximum);
  w.Key("abort_step").Number(m.abort_step).Key("success_step").Number(m.success_step);
  w.EndObject();
  w.Key("timeout_s");
  if (skill.timeout_s) {
    w.Number(*skill.timeout_s);
  } else {
    w.Null();
  }
  w.EndObject();
}

// The task file's own sections: resources, the robot's names, hearing, association, policies.
void WriteTaskDefinition(JsonWriter& w, const control::TaskDefinition& d) {
  w.Key("resources").BeginArray();
  for (const control::TaskResource& r : d.resources().all()) {
    w.BeginObject().Key("id").String(r.id).Key("sensors").BeginArray();
    for (const std::string& sensor : r.sensors) w.String(sensor);
    w.EndArray().Key("fresh_frames").Integer(r.fresh_frames);
    w.Key("occlusion_frames").Integer(r.occlusion_frames);
    w.Key("noise_N").Number(r.noise_N).Key("range_N").Number(r.range_N).EndObject();
  }
  w.EndArray();
  const control::TaskRobotNames& robot = d.robot();
  w.Key("robot").BeginObject().Key("tcp").String(robot.tcp);
  w.Key("head_camera").String(robot.head_camera).Key("posture_link").String(robot.posture_link);
  w.Key("reach_m").Number(robot.reach_m).Key("max_tcp_speed_mps").Number(robot.max_tcp_speed_mps);
  w.Key("head_gain").Number(robot.head_gain);
  w.Key("gripper_open_width_m").Number(robot.gripper_open_width_m);
  w.Key("start_ik_seeds").Integer(robot.start_ik_seeds).EndObject();
  const control::HearingOptions& h = d.hearing();
  w.Key("hearing").BeginObject().Key("match_deg").Number(h.match_deg);
  w.Key("blunt_sharpness").Number(h.blunt_sharpness).Key("sharp_peak").Number(h.sharp_peak);
  w.Key("contact_before_s").Number(h.contact_before_s);
  w.Key("contact_after_s").Number(h.contact_after_s).Key("memory_s").Number(h.memory_s);
  w.Key("hand_history_s").Number(h.hand_history_s).EndObject();
  const control::AssociationOptions& a = d.association();
  w.Key("association").BeginObject().Key("target_radius_m").Number(a.target_radius_m);
  w.Key("hand_radius_m").Number(a.hand_radius_m);
  w.Key("search_radius_m").Number(a.search_radius_m).EndObject();
  w.Key("policies").BeginArray();
  for (const control::TaskPolicy& p : d.policies()) {
    w.BeginObject().Key("name").String(p.name);
    w.Key("decision")
        .String(p.decision == control::decision::DecisionPolicy::kGlobal ? "global" : "local");
    w.Key("random").Bool(p.random).Key("random_period_s").Number(p.random_period_s);
    w.Key("ignore").BeginArray();
    for (const int r : p.ignored_resources) w.String(d.resources()[r].id);
    w.EndArray().EndObject();
  }
  w.EndArray();
}

void WriteTask(JsonWriter& w, const Scenario& s, const fs::path& base) {
  if (!s.task) return;
  const TaskConfig& t = *s.task;
  const control::TaskModel& model = *t.model;
  const control::TaskSpec& spec = model.spec();
  w.Key("task").BeginObject();
  w.Key("file").String(RelativeName(t.file, base)).Key("net_name").String(model.net().name());
  w.Key("objects").String(RelativeName(t.catalogue_file, base));
  w.Key("object").String(t.object_node).Key("look").String(spec.object);
  w.Key("policy").String(t.policy).Key("collision_force_N").Number(t.collision_force_N);
  if (t.X_WO_start) {
    w.Key("start");
    WritePose(w, *t.X_WO_start);
  }
  w.Key("robot_start_m");
  WriteVector(w, t.p_WE_start);
  w.Key("search_m");
  WriteVector(w, spec.p_W_search);
  w.Key("place_m");
  WriteVector(w, spec.p_W_place);
  w.Key("place_step_m").BeginArray().Number(spec.place_step_W.x()).Number(spec.place_step_W.y());
  w.EndArray();
  w.Key("object_height_m").Number(spec.object_height_m);
  w.Key("object_width_m").Number(spec.object_width_m);
  w.Key("surface_z_m").Number(spec.surface_z_m).Key("grasp_height_m").Number(spec.grasp_height_m);
  w.Key("carry_height_m").Number(spec.carry_height_m);
  w.Key("switch_hysteresis").Number(spec.switch_hysteresis);
  WriteTaskDefinition(w, model.definition());
  w.Key("skills").BeginArray();
  for (const control::Skill& skill : model.library().skills()) WriteSkill(w, skill, base);
  w.EndArray().EndObject();
}

void WriteAudio(JsonWriter& w, const Scenario& s, const fs::path& base) {
  const ScenarioAudio& a = s.audio;
  w.Key("audio").BeginObject().Key("enabled").Bool(a.enabled);
  if (a.enabled) {
    const sim::AcousticSceneConfig& c = a.acoustics;
    w.Key("array").String(RelativeName(a.array_file, base)).Key("array_node").String(a.array_node);
    w.Key("classifier").String(RelativeName(a.classifier_file, base));
    w.Key("sample_rate_hz").Number(c.sample_rate_hz);
    w.Key("speed_of_sound_mps").Number(c.speed_of_sound_mps);
    w.Key("reflection_order").Integer(c.reflection_order);
    w.Key("background_level_db_spl").Number(c.background_level_db_spl);
    w.Key("background_coherence").Number(c.background_coherence);
    w.Key("background_wave_count").Integer(c.background_wave_count);
    w.Key("self_noise_db_spl").Number(c.self_noise_db_spl);
    w.Key("max_impact_duration_s").Number(c.max_impact_duration_s);
    w.Key("fractional_delay_taps").Integer(c.fractional_delay_taps);
    w.Key("sounds").BeginArray();
    for (const ScenarioSound& sound : a.sounds) {
      w.BeginObject();
      if (const auto* alarm = std::get_if<sim::AlarmSource>(&sound)) {
        w.Key("alarm").BeginObject().Key("time_s").Number(alarm->start_time_s).Key("p_W");
        WriteVector(w, alarm->p_W);
        w.Key("frequency_hz").Number(alarm->frequency_hz);
        w.Key("harmonic_fraction").Number(alarm->harmonic_fraction);
        w.Key("beep_s").Number(alarm->beep_s).Key("gap_s").Number(alarm->gap_s);
        w.Key("beep_count").Integer(alarm->beep_count);
        w.Key("amplitude_pa").Number(alarm->amplitude_pa).EndObject();
      } else if (const auto* unknown = std::get_if<sim::UnknownSource>(&sound)) {
        w.Key("unknown").BeginObject().Key("time_s").Number(unknown->start_time_s).Key("p_W");
        WriteVector(w, unknown->p_W);
        w.Key("kind").String(unknown->kind == sim::UnknownSource::Kind::kSpeech ? "speech"
                                                                                : "clatter");
        w.Key("duration_s").Number(unknown->duration_s);
        w.Key("amplitude_pa").Number(unknown->amplitude_pa).EndObject();
      }
      w.EndObject();
    }
    w.EndArray();
  }
  w.EndObject();
}

}  // namespace

std::string ResolvedPolicy(const Scenario& scenario, const std::string& requested) {
  if (!requested.empty() && requested != "none") return requested;
  return scenario.task ? scenario.task->policy : "none";
}

std::vector<fs::path> ScenarioInputFiles(const Scenario& s) {
  std::set<fs::path> files;
  auto add = [&files](const fs::path& p) {
    if (!p.empty()) files.insert(fs::absolute(p).lexically_normal());
  };
  add(s.file);
  add(s.scene_file);
  for (const sim::SceneNode& n : s.scene->nodes()) {
    if (n.robot < 0) add(n.file);  // an included scene file; robot links name their URDF
    if (n.shape) add(n.shape->mesh_file);
    add(n.look.texture);
  }
  for (const sim::RobotPlacement& r : s.scene->robots()) {
    add(r.urdf);
    for (const LinkDescription& link : r.description->links) {
      for (const VisualDescription& v : link.visuals) add(v.geometry.mesh_file);
      for (const GeometryDescription& c : link.collisions) add(c.mesh_file);
    }
  }
  if (s.task) {
    add(s.task->file);
    add(s.task->catalogue_file);
    for (const control::Skill& skill : s.task->model->library().skills()) {
      add(skill.file);
      for (const control::ResourceColumn& column : skill.resources) {
        for (const control::SkillResource& r : column.cooperative) add(r.rule_base_path);
      }
    }
  }
  if (s.audio.enabled) {
    add(s.audio.array_file);
    add(s.audio.classifier_file);
  }
  std::vector<fs::path> out;
  for (const fs::path& p : files) {
    std::error_code ec;
    if (fs::is_regular_file(p, ec)) out.push_back(p);
  }
  return out;
}

void WriteResolvedConfiguration(JsonWriter& w, const Scenario& s, const EpisodeIdentity& e) {
  const fs::path base = s.file.parent_path();
  w.BeginObject();
  w.Key("name").String(s.name);
  w.Key("file").String(RelativeName(s.file, base));
  w.Key("seed").Integer(static_cast<long long>(e.seed));
  w.Key("policy").String(e.policy);
  w.Key("duration_s").Number(e.duration_s);
  WritePhysics(w, s);
  WriteScene(w, s, base);
  WriteCameras(w, s);
  WriteDisturbances(w, s, e);
  WriteTask(w, s, base);
  WriteAudio(w, s, base);
  w.Key("inputs").BeginArray();
  for (const fs::path& file : ScenarioInputFiles(s)) {
    w.BeginObject().Key("file").String(RelativeName(file, base));
    w.Key("sha256").String(Sha256HexOfFile(file)).EndObject();
  }
  w.EndArray();
  w.EndObject();
}

std::string ConfigurationHash(const Scenario& scenario, const EpisodeIdentity& episode) {
  JsonWriter w;
  WriteResolvedConfiguration(w, scenario, episode);
  return Sha256Hex(w.str());
}

}  // namespace kitchensim::cli
