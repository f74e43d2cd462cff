#include "cli/task_config.h"

#include <algorithm>
#include <cmath>

#include "cli/scenario.h"
#include "common/input_error.h"
#include "common/message_text.h"
#include "control/task/vocabulary.h"
#include "sim/scene/pose_yaml.h"

namespace kitchensim::cli {
namespace {

std::filesystem::path ExistingPath(const YamlNode& node, const std::optional<YamlNode>& key,
                                   const std::filesystem::path& fallback) {
  const std::filesystem::path p = key ? key->ResolvePath(key->AsString()) : fallback;
  std::error_code ec;
  if (!std::filesystem::exists(p, ec)) {
    (key ? *key : node).Fail("'" + p.string() + "' not found");
  }
  return std::filesystem::weakly_canonical(p, ec);
}

// The spec's geometry and the episode's knowledge of where things are.
control::TaskSpec ReadSpec(const YamlNode& node, const sim::Scene& scene,
                           const perception::ObjectAppearance& look,
                           const std::optional<Eigen::Isometry3d>& X_WO_start, int object) {
  control::TaskSpec spec;
  spec.object = look.name;
  spec.object_width_m = look.size_m;
  // the object's height from its shape in the scene; the pads hold it 3.5 cm below its top (half
  // way up, if it is shorter than 7 cm), where the palm stays clear of its rim
  const sim::SceneNode& n = scene.node(object);
  if (n.shape && n.shape->Height() > 0.0) {
    spec.object_height_m = n.shape->Height();
    spec.grasp_height_m = std::max(spec.object_height_m - 0.035, 0.5 * spec.object_height_m);
  }
  if (const auto z = node.Find("surface_z_m")) spec.surface_z_m = z->AsDoubleIn(0.0, 3.0);
  if (const auto search = node.Find("search")) {
    spec.p_W_search = sim::ReadPosition(*search);
  } else if (X_WO_start) {
    spec.p_W_search = X_WO_start->translation();
  } else {
    spec.p_W_search = scene.node(object).X_PN.translation();
  }
  // B as [x, y] on the surface, or [x, y, z] on a support of its own height (a fixture)
  const YamlNode place = node.Get("place");
  if (!place.IsSequence() || (place.size() != 2 && place.size() != 3)) {
    place.Fail(
        "expected [x, y] on the surface or [x, y, z] on a support of that height [m], found " +
        (place.IsSequence() ? "a list of " + std::to_string(place.size())
                            : std::string("no list")));
  }
  const std::vector<double> p = place.AsDoubles(place.size());
  if (std::abs(p[0]) > sim::kMaxPositionM || std::abs(p[1]) > sim::kMaxPositionM) {
    place.Fail("expected x and y in " + FormatRange(-sim::kMaxPositionM, sim::kMaxPositionM, "m") +
               ", found " + FormatNumber(p[0]) + ", " + FormatNumber(p[1]));
  }
  spec.p_W_place = {p[0], p[1], p.size() == 3 ? p[2] : spec.surface_z_m};
  if (p.size() == 3 && (p[2] < 0.0 || p[2] > 3.0)) {
    place.Fail("expected the support's height z in [0, 3] m, found " + FormatNumber(p[2]));
  }
  if (const auto h = node.Find("carry_height_m")) spec.carry_height_m = h->AsDoubleIn(0.1, 0.5);
  if (const auto step = node.Find("place_step")) {
    const std::vector<double> d = step->AsDoubles(2);
    spec.place_step_W = {d[0], d[1]};
  }
  if (const auto h = node.Find("switch_hysteresis"))
    spec.switch_hysteresis = h->AsDoubleIn(0.0, 1.0);
  return spec;
}

}  // namespace

TaskConfig ReadTaskConfig(const YamlNode& node, const sim::Scene& scene, const TaskConfig* base) {
  if (!node.IsMap()) node.Fail("expected a task map with at least 'file', 'object' and 'place'");
  node.ExpectKeys({"file", "objects", "object", "look", "start", "search", "place", "place_step",
                   "carry_height_m", "surface_z_m", "policy", "robot_start", "switch_hysteresis",
                   "collision_force_n"});
  if (scene.robots().empty()) node.Fail("the task needs a robot in the scene (robots:)");
  TaskConfig c;
  c.file = ExistingPath(node, node.Get("file"), {});
  c.catalogue_file =
      ExistingPath(node, node.Find("objects"), AssetsDirectory() / "perception/objects.yaml");

  // the model part: shared with the base when it is the same task on the same robot
  std::shared_ptr<const control::TaskDefinition> definition;
  std::shared_ptr<const control::KinematicModel> kinematics;
  if (base && base->file == c.file && base->model) definition = base->model->shared_definition();
  if (!definition)
    definition = control::TaskDefinition::Load(c.file, control::StandardVocabulary());
  const auto& robot = scene.robots().front().description;
  if (base && base->model && base->robot == robot) kinematics = base->model->shared_kinematics();
  if (!kinematics) {
    kinematics = std::make_shared<const control::KinematicModel>(*robot);
  }
  c.catalogue = base && base->catalogue_file == c.catalogue_file
                    ? base->catalogue
                    : std::make_shared<const perception::ObjectCatalogue>(
                          perception::ObjectCatalogue::Load(c.catalogue_file));

  const YamlNode object = node.Get("object");
  c.object_node = object.AsString();
  const auto object_index = scene.Find(c.object_node);
  if (!object_index) object.Fail("no scene node '" + c.object_node + "'");
  const std::string look_name = node.GetString("look", c.object_node);
  const perception::ObjectAppearance* look = nullptr;
  try {
    look = &c.catalogue->Find(look_name);
  } catch (const InputError&) {
    if (const auto l = node.Find("look"))
      l->Fail("'" + look_name + "' is not in the object catalogue");
    throw;
  }
  if (const auto start = node.Find("start")) c.X_WO_start = sim::ReadPose(*start);
  c.robot = robot;
  c.model = std::make_shared<const control::TaskModel>(
      definition, kinematics, ReadSpec(node, scene, *look, c.X_WO_start, *object_index));
  if (const auto p = node.Find("policy")) {
    c.policy = p->AsString();
    if (!definition->FindPolicy(c.policy)) {
      std::string known;
      for (const std::string& n : definition->policy_names())
        known += (known.empty() ? "" : ", ") + n;
      p->Fail("expected one of " + known + ", found '" + c.policy + "'");
    }
  }
  if (const auto f = node.Find("collision_force_n")) c.collision_force_N = f->AsDoubleIn(0.1, 1e4);
  if (const auto s = node.Find("robot_start")) c.p_WE_start = sim::ReadPose(*s).translation();
  return c;
}

}  // namespace kitchensim::cli
