#include "cli/task_config.h"

#include "cli/scenario.h"
#include "common/input_error.h"
#include "control/petri/net_loader.h"
#include "sim/scene/pose_yaml.h"

namespace kitchensim::cli {

TaskConfig ReadTaskConfig(const YamlNode& node, const sim::Scene& scene) {
  if (!node.IsMap()) node.Fail("expected a task map with at least 'object' and 'place'");
  node.ExpectKeys({"net", "skills", "objects", "object", "look", "start", "search", "place",
                   "place_step", "carry_height_m", "surface_z_m", "policy", "robot_start",
                   "switch_hysteresis", "collision_force_n"});
  TaskConfig c;
  auto path = [&](const char* key, const char* fallback) {
    const auto n = node.Find(key);
    const std::filesystem::path p =
        n ? n->ResolvePath(n->AsString()) : AssetsDirectory() / fallback;
    std::error_code ec;
    if (!std::filesystem::exists(p, ec)) {
      (n ? *n : node).Fail(std::string("'") + p.string() + "' not found");
    }
    return p;
  };
  c.net = std::make_shared<const control::petri::PetriNet>(
      control::petri::LoadNetFile(path("net", "tasks/case_study.yaml")));
  c.skills = std::make_shared<const control::SkillLibrary>(
      control::SkillLibrary::LoadDirectory(path("skills", "skills")));
  c.catalogue = std::make_shared<const perception::ObjectCatalogue>(
      perception::ObjectCatalogue::Load(path("objects", "perception/objects.yaml")));

  const YamlNode object = node.Get("object");
  c.object_node = object.AsString();
  const auto object_index = scene.Find(c.object_node);
  if (!object_index) object.Fail("no scene node '" + c.object_node + "'");
  c.spec.object = node.GetString("look", c.object_node);
  if (const auto look = node.Find("look")) {
    try {
      c.catalogue->Find(c.spec.object);
    } catch (const InputError&) {
      look->Fail("'" + c.spec.object + "' is not in the object catalogue");
    }
  } else {
    c.catalogue->Find(c.spec.object);
  }
  c.spec.object_width_m = c.catalogue->Find(c.spec.object).size_m;
  if (scene.robots().empty()) node.Fail("the task needs a robot in the scene (robots:)");
  c.model = std::make_shared<const control::KinematicModel>(*scene.robots().front().description);

  if (const auto start = node.Find("start")) c.X_WO_start = sim::ReadPose(*start);
  if (const auto z = node.Find("surface_z_m")) c.spec.surface_z_m = z->AsDoubleIn(0.0, 3.0);
  if (const auto search = node.Find("search")) {
    c.spec.p_W_search = search->AsVector3();
  } else if (c.X_WO_start) {
    c.spec.p_W_search = c.X_WO_start->translation();
  } else {
    c.spec.p_W_search = scene.node(*object_index).X_PN.translation();
  }
  const YamlNode place = node.Get("place");
  const std::vector<double> xy = place.AsDoubles(2);
  c.spec.p_W_place = {xy[0], xy[1], c.spec.surface_z_m};
  if (const auto h = node.Find("carry_height_m")) c.spec.carry_height_m = h->AsDoubleIn(0.1, 0.5);
  if (const auto step = node.Find("place_step")) {
    const std::vector<double> d = step->AsDoubles(2);
    c.spec.place_step_W = {d[0], d[1]};
  }
  if (const auto p = node.Find("policy")) {
    c.policy = p->AsString();
    if (!control::TaskPolicyFromName(c.policy)) {
      p->Fail("expected global, local, head-only, hand-only or random, found '" + c.policy + "'");
    }
  }
  if (const auto h = node.Find("switch_hysteresis")) {
    c.spec.switch_hysteresis = h->AsDoubleIn(0.0, 1.0);
  }
  if (const auto f = node.Find("collision_force_n")) c.collision_force_N = f->AsDoubleIn(0.1, 1e4);
  if (const auto s = node.Find("robot_start")) c.p_WE_start = sim::ReadPose(*s).translation();
  return c;
}

}  // namespace kitchensim::cli
