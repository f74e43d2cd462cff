#include "sim/render/camera_config.h"

#include <algorithm>
#include <cmath>
#include <numbers>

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
  if (name == "palm") {
    s.model = PinholeFromFov(320, 240, kPalmFovDeg);
    // a wide-angle lens: mild barrel distortion that perception must undo
    s.model.dist = perception::MakeDistortion({-0.08, 0.012, 0.0, 0.0, 0.0});
    s.rate_hz = 30.0;
    s.good_range_near_m = 0.1;
    s.good_range_far_m = 0.4;
  } else {
    s.model = PinholeFromFov(640, 480, kHeadFovDeg);
    s.rate_hz = 15.0;
    s.good_range_near_m = 0.4;
    s.good_range_far_m = 1.5;
  }
  return s;
}

namespace {

void ReadCamera(const YamlNode& node, const Scene& scene, CameraSpec* spec) {
  node.ExpectKeys({"mount", "width_px", "height_px", "fx", "fy", "cx", "cy", "fov_deg",
                   "distortion", "rate_hz", "exposure", "read_noise", "shot_noise", "latency_s",
                   "good_range_m"});
  if (auto m = node.Find("mount")) {
    spec->mount = m->AsString();
  }
  if (!scene.Find(spec->mount)) {
    const YamlNode at = node.Find("mount").value_or(node);
    at.Fail("expected the name of a scene node to mount camera '" + spec->name + "' on, found '" +
            spec->mount + "'");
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
  perception::ValidateCameraModel(spec->model, node.file());
}

}  // namespace

std::vector<CameraSpec> ReadCameraSpecs(const YamlNode* cameras, const Scene& scene) {
  std::vector<CameraSpec> out;
  for (const char* name : {"head_left", "head_right", "palm"}) {
    if (scene.Find(name)) out.push_back(DefaultCameraSpec(name));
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

std::optional<std::string> StereoPartner(const std::string& camera) {
  if (camera == "head_left") return "head_right";
  if (camera == "head_right") return "head_left";
  return std::nullopt;
}

}  // namespace kitchensim::sim
