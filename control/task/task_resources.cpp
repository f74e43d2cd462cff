#include "control/task/task_resources.h"

#include "control/task/parameters.h"

namespace kitchensim::control {
namespace {

const std::vector<std::string>& KindNames() {
  static const std::vector<std::string> kNames = {
      "camera", "stereo_camera", "microphone_array", "force_torque", "gripper", "arm"};
  return kNames;
}

// How many sensors each kind names.
std::size_t SensorCount(ResourceKind kind) {
  switch (kind) {
    case ResourceKind::kStereoCamera:
      return 2;
    case ResourceKind::kArm:
      return 0;
    default:
      return 1;
  }
}

Schema<TaskResource> CameraSchema() {
  Schema<TaskResource> s;
  s.Integer("fresh_frames", "", 1, 100,
            "frame slots a detection stays fresh (the availability of eq. 5)",
            &TaskResource::fresh_frames)
      .Integer("occlusion_frames", "", 1, 100,
               "frames in a row missing an object the camera still points at that are an "
               "occlusion",
               &TaskResource::occlusion_frames)
      .Choice("silhouette", "", SilhouetteNames(),
              "a single camera's range from the object's apparent size: a disc facing it (seen "
              "from above), a sphere, or an upright cylinder's width (seen from the side)",
              &TaskResource::silhouette);
  return s;
}

Schema<TaskResource> ForceTorqueSchema() {
  Schema<TaskResource> s;
  s.Number("noise_n", "", "N", 1e-6, 1e3, "1-sigma noise per axis", &TaskResource::noise_N)
      .Number("range_n", "", "N", 1e-3, 1e6, "measuring range", &TaskResource::range_N);
  return s;
}

}  // namespace

const std::vector<std::string>& SilhouetteNames() {
  static const std::vector<std::string> kNames = {"disc", "sphere", "upright_cylinder"};
  return kNames;
}

const char* ToString(ResourceKind kind) { return KindNames()[static_cast<int>(kind)].c_str(); }

bool IsCamera(ResourceKind kind) {
  return kind == ResourceKind::kCamera || kind == ResourceKind::kStereoCamera;
}

TaskResources TaskResources::Read(const YamlNode& node) {
  TaskResources out;
  if (!node.IsMap()) node.Fail("expected a map of resource id -> {kind, sensors}");
  for (const std::string& id : node.Keys()) {
    const YamlNode r = node.Get(id);
    if (!r.IsMap()) r.Fail("expected {kind: ..., sensors: [...]}");
    const YamlNode kind_node = r.Get("kind");
    TaskResource resource;
    resource.kind = static_cast<ResourceKind>(ChoiceIndex(kind_node, KindNames()));
    ParameterSource source{{{"", r}}, {"kind", "sensors"}, "resource '" + id + "'"};
    if (resource.kind == ResourceKind::kStereoCamera && r.Find("silhouette")) {
      r.Get("silhouette").Fail("a stereo camera triangulates: it has no silhouette model");
    }
    if (IsCamera(resource.kind)) {
      const TaskResource p = CameraSchema().Read(source, {});
      resource.fresh_frames = p.fresh_frames;
      resource.occlusion_frames = p.occlusion_frames;
      resource.silhouette = p.silhouette;
    } else if (resource.kind == ResourceKind::kForceTorque) {
      const TaskResource p = ForceTorqueSchema().Read(source, {});
      resource.noise_N = p.noise_N;
      resource.range_N = p.range_N;
    } else {
      CheckKeys(source, {});
    }
    resource.id = id;
    resource.file = r.file();
    resource.line = r.line();
    const std::size_t count = SensorCount(resource.kind);
    if (count > 0) {
      const YamlNode sensors = r.Get("sensors");
      for (const YamlNode& s : sensors.Elements()) resource.sensors.push_back(s.AsString());
      if (resource.sensors.size() != count) {
        sensors.Fail(std::string("a ") + ToString(resource.kind) + " names " +
                     std::to_string(count) + (count == 1 ? " sensor" : " sensors (left, right)") +
                     ", found " + std::to_string(resource.sensors.size()));
      }
    } else if (const auto s = r.Find("sensors")) {
      s->Fail(std::string("a resource of kind ") + ToString(resource.kind) + " has no sensors");
    }
    out.resources_.push_back(std::move(resource));
  }
  return out;
}

int TaskResources::IndexOf(const std::string& id) const {
  for (std::size_t i = 0; i < resources_.size(); ++i) {
    if (resources_[i].id == id) return static_cast<int>(i);
  }
  return -1;
}

std::vector<std::string> TaskResources::ids() const {
  std::vector<std::string> out;
  for (const TaskResource& r : resources_) out.push_back(r.id);
  return out;
}

}  // namespace kitchensim::control
