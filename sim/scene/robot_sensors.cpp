#include "sim/scene/robot_sensors.h"

#include <algorithm>

namespace kitchensim::sim {

namespace {

std::string Known(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

class SensorsReader {
 public:
  explicit SensorsReader(const RobotDescription& robot) {
    for (const LinkDescription& l : robot.links) links_.push_back(l.name);
    for (const JointDescription& j : robot.joints) joints_.push_back(j.name);
  }

  RobotSensors Read(const YamlNode& root) const {
    root.ExpectKeys({"cameras", "stereo_pairs", "microphone_array", "force_torque", "tactile_pads",
                     "tactile_array", "gripper", "description"});
    RobotSensors s;
    s.file = root.file();
    if (auto cameras = root.Find("cameras")) {
      if (!cameras->IsMap()) cameras->Fail("expected a map of camera name -> settings");
      for (const std::string& name : cameras->Keys()) {
        const YamlNode camera = cameras->Get(name);
        if (camera.IsNull()) {
          Link(camera, name);
          continue;
        }
        if (!camera.IsMap()) camera.Fail("expected a map of camera settings");
        if (auto mount = camera.Find("mount")) {
          Link(*mount, mount->AsString());
        } else {
          Link(camera, name);
        }
      }
      s.cameras = cameras;
    }
    if (auto pairs = root.Find("stereo_pairs")) {
      for (const YamlNode& pair : pairs->Elements()) {
        const std::vector<YamlNode> sides = pair.Elements();
        if (sides.size() != 2) pair.Fail("expected [left, right] camera names");
        std::array<std::string, 2> names{sides[0].AsString(), sides[1].AsString()};
        for (std::size_t k = 0; k < 2; ++k) {
          if (!s.cameras || !s.cameras->Has(names[k])) {
            sides[k].Fail("expected a camera of this file's cameras, found '" + names[k] + "'");
          }
        }
        if (names[0] == names[1]) pair.Fail("expected two different cameras");
        s.stereo_pairs.push_back(names);
      }
    }
    if (auto mics = root.Find("microphone_array")) {
      mics->ExpectKeys({"link", "geometry"});
      s.microphone_array = Link(mics->Get("link"));
      const YamlNode geometry = mics->Get("geometry");
      s.microphone_geometry = geometry.ResolvePath(geometry.AsString());
      std::error_code ec;
      if (!std::filesystem::is_regular_file(s.microphone_geometry, ec)) {
        geometry.Fail("microphone array file '" + s.microphone_geometry.string() + "' not found");
      }
    }
    if (auto ft = root.Find("force_torque")) {
      ft->ExpectKeys({"link", "frame"});
      s.force_torque_link = Link(ft->Get("link"));
      s.force_torque_frame = Link(ft->Get("frame"));
    }
    if (auto pads = root.Find("tactile_pads")) {
      for (const YamlNode& pad : pads->Elements()) s.tactile_pads.push_back(Link(pad));
    }
    if (auto array = root.Find("tactile_array")) s.tactile_array = ReadTactileArray(*array);
    if (auto gripper = root.Find("gripper")) {
      gripper->ExpectKeys({"name", "finger_joints"});
      s.gripper = gripper->Get("name").AsString();
      for (const YamlNode& j : gripper->Get("finger_joints").Elements()) {
        const std::string name = j.AsString();
        if (std::find(joints_.begin(), joints_.end(), name) == joints_.end()) {
          j.Fail("expected a joint of the robot's URDF (" + Known(joints_) + "), found '" + name +
                 "'");
        }
        s.finger_joints.push_back(name);
      }
    }
    return s;
  }

 private:
  static TactileArraySpec ReadTactileArray(const YamlNode& node) {
    node.ExpectKeys({"taxels", "pitch_m", "spread_m", "noise_N", "min_force_N", "accuracy_m"});
    TactileArraySpec t;
    if (auto taxels = node.Find("taxels")) {
      const std::vector<YamlNode> n = taxels->Elements();
      if (n.size() != 2) taxels->Fail("expected [columns, rows]");
      for (const YamlNode& k : n) {
        if (k.AsInt() < 1 || k.AsInt() > 1000) k.Fail("expected 1 to 1000 taxels");
      }
      t.columns = static_cast<int>(n[0].AsInt());
      t.rows = static_cast<int>(n[1].AsInt());
    }
    auto read = [&](const char* key, double lo, double hi, const char* unit, double* out) {
      if (auto v = node.Find(key)) *out = v->AsDoubleIn(lo, hi, unit);
    };
    read("pitch_m", 1e-4, 0.1, "m", &t.pitch_m);
    read("spread_m", 1e-5, 0.05, "m", &t.spread_m);
    read("noise_N", 0.0, 100.0, "N", &t.noise_N);
    read("min_force_N", 1e-3, 1000.0, "N", &t.min_force_N);
    read("accuracy_m", 1e-6, 0.1, "m", &t.accuracy_m);
    return t;
  }

  std::string Link(const YamlNode& node) const { return Link(node, node.AsString()); }
  std::string Link(const YamlNode& at, const std::string& name) const {
    if (std::find(links_.begin(), links_.end(), name) == links_.end()) {
      at.Fail("expected a link of the robot's URDF (" + Known(links_) + "), found '" + name + "'");
    }
    return name;
  }

  std::vector<std::string> links_, joints_;
};

}  // namespace

RobotSensors ReadRobotSensors(const YamlNode& entry, const RobotDescription& robot) {
  const SensorsReader reader(robot);
  if (entry.IsMap()) return reader.Read(entry);
  const std::filesystem::path path = entry.ResolvePath(entry.AsString());
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    entry.Fail("robot sensors file '" + path.string() + "' not found");
  }
  return reader.Read(YamlNode::LoadFile(path));
}

}  // namespace kitchensim::sim
