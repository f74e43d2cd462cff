#include "sim/render/camera_config.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "common/message_text.h"
#include "perception/vision/calibration_file.h"

namespace kitchensim::sim {

perception::CameraModel PinholeFromFov(int width_px, int height_px, double fov_deg) {
  perception::CameraModel m;
  m.width_px = width_px;
  m.height_px = height_px;
  const double f = 0.5 * width_px / std::tan(0.5 * fov_deg * std::numbers::pi / 180.0);
  m.K = cv::Matx33d(f, 0, 0.5 * (width_px - 1), 0, f, 0.5 * (height_px - 1), 0, 0, 1);
  return m;
}

CameraSpec DefaultCameraSpec(const std::string& name) {
  CameraSpec s;
  s.name = name;
  s.mount = name;
  s.model = PinholeFromFov(640, 480, kDefaultFovDeg);
  s.rate_hz = 15.0;
  s.good_range_near_m = 0.4;
  s.good_range_far_m = 1.5;
  return s;
}

namespace {

// `mount_prefix`: a robot's sensors file names links, which are scene nodes with the robot's
// prefix.
void ReadCamera(const YamlNode& node, const Scene& scene, CameraSpec* spec,
                const std::string& mount_prefix = "") {
  node.ExpectKeys({"mount", "width_px", "height_px", "fx", "fy", "cx", "cy", "fov_deg",
                   "distortion", "rate_hz", "exposure", "read_noise", "shot_noise", "latency_s",
                   "good_range_m", "calibration_error_deg"});
  if (auto m = node.Find("mount")) {
    spec->mount = mount_prefix + m->AsString();
  }
  if (!scene.Find(spec->mount)) {
    const YamlNode at = node.Find("mount").value_or(node);
    at.Fail("expected the name of a scene node to mount camera " + QuoteInput(spec->name) +
            " on, found " + QuoteInput(spec->mount));
  }
  auto read_size = [&](const char* key, int fallback) {
    auto n = node.Find(key);
    if (!n) return fallback;
    const std::int64_t v = n->AsInt();
    if (v < 8 || v > 8192) n->Fail("expected 8 to 8192 pixels");
    return static_cast<int>(v);
  };
  const int w = read_size("width_px", spec->model.width_px);
  const int h = read_size("height_px", spec->model.height_px);
  const bool explicit_focal = node.Has("fx") || node.Has("fy") || node.Has("cx") || node.Has("cy");
  if (explicit_focal && node.Has("fov_deg")) {
    node.Get("fov_deg").Fail("expected either fov_deg or fx, fy, cx, cy, not both");
  }
  if (w != spec->model.width_px || h != spec->model.height_px || node.Has("fov_deg")) {
    const double default_fov =
        2.0 * std::atan(0.5 * spec->model.width_px / spec->model.fx()) * 180.0 / std::numbers::pi;
    const double fov =
        node.Find("fov_deg") ? node.Get("fov_deg").AsDoubleIn(1.0, 170.0) : default_fov;
    const auto dist = spec->model.dist;
    spec->model = PinholeFromFov(w, h, fov);
    spec->model.dist = dist;
  }
  if (auto fx = node.Find("fx")) {
    spec->model.K(0, 0) = fx->AsDoubleIn(1.0, 1e5);
    spec->model.K(1, 1) = spec->model.K(0, 0);  // square pixels unless fy says otherwise
  }
  if (auto fy = node.Find("fy")) spec->model.K(1, 1) = fy->AsDoubleIn(1.0, 1e5);
  if (auto cx = node.Find("cx")) spec->model.K(0, 2) = cx->AsDoubleIn(-1e4, 1e4);
  if (auto cy = node.Find("cy")) spec->model.K(1, 2) = cy->AsDoubleIn(-1e4, 1e4);
  if (auto d = node.Find("distortion")) {
    // OpenCV's lengths: k1, k2, p1, p2[, k3[, k4, k5, k6[, s1 .. s4[, tauX, tauY]]]]
    const std::vector<double> k = d->AsDoubles();
    if (k.size() != 4 && k.size() != 5 && k.size() != 8 && k.size() != 12 && k.size() != 14) {
      d->Fail("expected 4, 5, 8, 12 or 14 distortion coefficients (OpenCV's order), found " +
              std::to_string(k.size()));
    }
    spec->model.dist = perception::MakeDistortion({});
    for (std::size_t i = 0; i < k.size(); ++i) {
      if (std::abs(k[i]) > 10.0) d->Fail("expected distortion coefficients within +-10");
      spec->model.dist[static_cast<int>(i)] = k[i];
    }
  }
  if (auto r = node.Find("rate_hz")) spec->rate_hz = r->AsDoubleIn(0.1, 1000.0);
  if (auto e = node.Find("exposure")) spec->exposure = e->AsDoubleIn(0.0, 1e3);
  if (auto r = node.Find("read_noise")) spec->read_noise = r->AsDoubleIn(0.0, 255.0);
  if (auto s = node.Find("shot_noise")) spec->shot_noise = s->AsDoubleIn(0.0, 255.0);
  if (auto l = node.Find("latency_s")) spec->latency_s = l->AsDoubleIn(0.0, 10.0);
  if (auto g = node.Find("good_range_m")) {
    const std::vector<double> r = g->AsDoubles(2);
    if (!(r[0] >= 0.0 && r[1] > r[0])) g->Fail("expected [near, far] with 0 <= near < far [m]");
    spec->good_range_near_m = r[0];
    spec->good_range_far_m = r[1];
  }
  if (auto e = node.Find("calibration_error_deg")) {
    e->ExpectKeys({"rig", "camera"});
    if (auto r = e->Find("rig")) spec->calibration.rig_deg = r->AsDoubleIn(0.0, 10.0);
    if (auto c = e->Find("camera")) spec->calibration.camera_deg = c->AsDoubleIn(0.0, 10.0);
  }
  perception::ValidateCameraModel(spec->model, node.file());
}

}  // namespace

std::vector<CameraSpec> ReadCameraSpecs(const YamlNode* cameras, const Scene& scene) {
  std::vector<CameraSpec> out;
  for (const RobotPlacement& robot : scene.robots()) {
    if (!robot.sensors.cameras) continue;
    const YamlNode& listed = *robot.sensors.cameras;
    for (const std::string& name : listed.Keys()) {
      CameraSpec spec = DefaultCameraSpec(robot.prefix + name);
      const YamlNode node = listed.Get(name);
      if (!node.IsNull()) ReadCamera(node, scene, &spec, robot.prefix);
      out.push_back(std::move(spec));
    }
  }
  if (cameras && !cameras->IsNull()) {
    if (!cameras->IsMap()) cameras->Fail("expected a map of camera name -> settings");
    for (const std::string& name : cameras->Keys()) {
      auto it =
          std::find_if(out.begin(), out.end(), [&](const CameraSpec& s) { return s.name == name; });
      if (it == out.end()) {
        out.push_back(DefaultCameraSpec(name));
        it = out.end() - 1;
      }
      const YamlNode node = cameras->Get(name);
      if (node.IsNull()) {
        if (!scene.Find(it->mount)) node.Fail("no scene node '" + it->mount + "' to mount on");
        continue;
      }
      if (!node.IsMap()) node.Fail("expected a map of camera settings");
      ReadCamera(node, scene, &*it);
    }
  }
  std::sort(out.begin(), out.end(),
            [](const CameraSpec& a, const CameraSpec& b) { return a.name < b.name; });
  return out;
}

perception::StereoCameraModel MakeStereoModel(const perception::CameraModel& left,
                                              const perception::CameraModel& right,
                                              const Eigen::Isometry3d& X_WL,
                                              const Eigen::Isometry3d& X_WR) {
  const Eigen::Isometry3d X_RL = X_WR.inverse() * X_WL;
  perception::StereoCameraModel m;
  m.left = left;
  m.right = right;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) m.R(r, c) = X_RL.linear()(r, c);
    m.T[r] = X_RL.translation()[r];
  }
  return m;
}

std::vector<StereoPair> ReadStereoPairs(const YamlNode* pairs, const Scene& scene,
                                        const std::vector<CameraSpec>& cameras) {
  std::vector<StereoPair> out;
  for (const RobotPlacement& robot : scene.robots()) {
    for (const auto& [left, right] : robot.sensors.stereo_pairs) {
      out.push_back({robot.prefix + left, robot.prefix + right});
    }
  }
  if (!pairs || pairs->IsNull()) return out;
  const auto paired = [&](const std::string& name) {
    return std::any_of(out.begin(), out.end(),
                       [&](const StereoPair& p) { return p[0] == name || p[1] == name; });
  };
  for (const YamlNode& pair : pairs->Elements()) {
    const std::vector<YamlNode> sides = pair.Elements();
    if (sides.size() != 2) pair.Fail("expected [left, right] camera names");
    const StereoPair names{sides[0].AsString(), sides[1].AsString()};
    for (std::size_t k = 0; k < 2; ++k) {
      const bool known = std::any_of(cameras.begin(), cameras.end(),
                                     [&](const CameraSpec& c) { return c.name == names[k]; });
      if (!known) sides[k].Fail("expected one of the scenario's cameras, found '" + names[k] + "'");
      if (paired(names[k])) sides[k].Fail("camera '" + names[k] + "' is in a stereo pair already");
    }
    if (names[0] == names[1]) pair.Fail("expected two different cameras");
    out.push_back(names);
  }
  return out;
}

std::optional<StereoSide> StereoPartner(const std::vector<StereoPair>& pairs,
                                        const std::string& camera) {
  for (const auto& [left, right] : pairs) {
    if (left == camera) return StereoSide{right, true};
    if (right == camera) return StereoSide{left, false};
  }
  return std::nullopt;
}

}  // namespace kitchensim::sim
