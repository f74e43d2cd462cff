#include "sim/render/renderer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <opencv2/calib3d.hpp>

#include "sim/render/camera_config.h"
#include "sim/render/camera_sensor.h"
#include "tests/sim/render/render_test_scenes.h"

namespace kitchensim::sim {
namespace {

using testing::CameraLookingAlongX;
using testing::LoadInline;
using testing::PosedRenderer;

// A wall whose front face is the plane x = 2 m, a sphere in front of it and a point light.
constexpr const char* kWallAndSphere = R"(
nodes:
  - name: wall
    pose: {xyz: [2.05, 0, 0]}
    shape: {box: [0.1, 6, 6]}
    look: {rgb: [0.8, 0.8, 0.8]}
  - name: ball
    pose: {xyz: [1.2, 0.15, -0.1]}
    shape: {sphere: 0.12}
    look: {rgb: [0.8, 0.1, 0.1]}
  - name: lamp
    pose: {xyz: [0.5, 0, 1.0]}
    light: {type: point, intensity: 1.0}
)";

perception::CameraModel DistortedCamera() {
  perception::CameraModel m = PinholeFromFov(320, 240, 70.0);
  m.K(1, 1) = 0.98 * m.K(0, 0);
  m.K(0, 2) += 3.0;
  m.K(1, 2) -= 2.0;
  m.dist = perception::MakeDistortion({-0.12, 0.03, 0.002, -0.0015, -0.004});
  return m;
}

TEST(RendererTest, PlaneAtKnownDistanceRendersAtThatDepth) {
  const Scene scene = LoadInline(kWallAndSphere);
  const auto renderer = PosedRenderer(scene);
  const CameraRays rays(PinholeFromFov(160, 120, 60.0));
  RenderedView view;
  renderer->Render(rays, CameraLookingAlongX({0, 0, 0}), 1.0, &view);
  const int wall = *scene.Find("wall");
  int wall_pixels = 0;
  for (int v = 0; v < view.depth_C.rows; ++v) {
    for (int u = 0; u < view.depth_C.cols; ++u) {
      if (view.ids.at<int>(v, u) != wall) continue;
      ++wall_pixels;
      // the optical axis is normal to the plane: depth is 2 m for every pixel; float rays carry
      // about 1e-7 relative round-off, so 2 um is a generous bound
      EXPECT_NEAR(view.depth_C.at<float>(v, u), 2.0, 2e-6) << u << "," << v;
    }
  }
  EXPECT_GT(wall_pixels, 160 * 120 / 2);
}

// A camera mounted flush on a surface (the palm camera on the palm) sees the scene in front, not
// the housing behind its lens: the box whose face the camera sits on appears in no pixel.
TEST(RendererTest, CameraFlushWithAHousingDoesNotSeeIt) {
  const Scene scene = LoadInline(R"(
nodes:
  - name: housing
    pose: {xyz: [-0.0498, 0, 0]}
    shape: {box: [0.1, 0.1, 0.1]}
  - name: wall
    pose: {xyz: [2.05, 0, 0]}
    shape: {box: [0.1, 6, 6]}
)");
  const auto renderer = PosedRenderer(scene);
  const CameraRays rays(PinholeFromFov(64, 48, 60.0));
  RenderedView view;
  // the camera's origin lies 0.2 mm inside the housing's front face, as a mount on the face may
  // by rounding
  renderer->Render(rays, CameraLookingAlongX({0, 0, 0}), 1.0, &view);
  const int housing = *scene.Find("housing");
  int housing_pixels = 0;
  for (int v = 0; v < view.ids.rows; ++v) {
    for (int u = 0; u < view.ids.cols; ++u) housing_pixels += view.ids.at<int>(v, u) == housing;
  }
  EXPECT_EQ(housing_pixels, 0);
}

// Independent ground truth: the analytic first hit of the plane x = 2 and the sphere, along the
// ray through the pixel from CameraModel (OpenCV's undistortion), in double precision.
TEST(RendererTest, DepthAndIdsEqualAnalyticRayCastWithDistortion) {
  const Scene scene = LoadInline(kWallAndSphere);
  const auto renderer = PosedRenderer(scene);
  const perception::CameraModel model = DistortedCamera();
  const CameraRays rays(model);
  const Eigen::Isometry3d X_WC = CameraLookingAlongX({0, 0.05, 0.02});
  RenderedView view;
  renderer->Render(rays, X_WC, 1.0, &view);

  const Eigen::Vector3d c_W(1.2, 0.15, -0.1);
  const double r = 0.12;
  const int wall = *scene.Find("wall"), ball = *scene.Find("ball");
  int ball_pixels = 0, checked = 0;
  for (int v = 0; v < model.height_px; v += 3) {
    for (int u = 0; u < model.width_px; u += 3) {
      const cv::Point2d n = model.Normalize({double(u), double(v)});
      const Eigen::Vector3d d_W = X_WC.linear() * Eigen::Vector3d(n.x, n.y, 1.0);
      const Eigen::Vector3d o_W = X_WC.translation();
      // the ray parameter t equals the depth because d_C has z = 1
      double t_expected = (2.0 - o_W.x()) / d_W.x();
      int id_expected = wall;
      const Eigen::Vector3d oc = o_W - c_W;
      const double a = d_W.squaredNorm(), b = oc.dot(d_W), c = oc.squaredNorm() - r * r;
      const double disc = b * b - a * c;
      // rays grazing the silhouette within float precision may go either way: skip them
      if (std::abs(disc) < 1e-5 * a) continue;
      if (disc > 0) {
        t_expected = (-b - std::sqrt(disc)) / a;
        id_expected = ball;
        ++ball_pixels;
      }
      ++checked;
      ASSERT_EQ(view.ids.at<int>(v, u), id_expected) << u << "," << v;
      // float geometry and rays: ~1e-6 relative; 1e-5 m covers it at these depths
      EXPECT_NEAR(view.depth_C.at<float>(v, u), t_expected, 1e-5) << u << "," << v;
    }
  }
  EXPECT_GT(ball_pixels, 50);
  EXPECT_GT(checked, 8000);
}

// Frames are cast in packets of 4x4 pixels. An image whose sides are no multiple of 4 has partial
// packets at its right and bottom edges; every pixel, there too, is what a single ray through it
// hits (Renderer::CastRay, one ray at a time).
TEST(RendererTest, EveryPixelOfAPacketIsTheSingleRayThroughIt) {
  const Scene scene = LoadInline(kWallAndSphere);
  const auto renderer = PosedRenderer(scene);
  const CameraRays rays(PinholeFromFov(101, 75, 60.0));
  const Eigen::Isometry3d X_WC = CameraLookingAlongX({0, 0.05, 0.02});
  RenderedView view;
  renderer->Render(rays, X_WC, 1.0, &view);
  ASSERT_EQ(view.ids.cols, 101);
  ASSERT_EQ(view.ids.rows, 75);
  for (int v = 0; v < 75; ++v) {
    for (int u = 0; u < 101; ++u) {
      const Eigen::Vector3d d_W = X_WC.linear() * rays.d_C(u, v).cast<double>();
      double t = 0.0;
      const int id = renderer->CastRay(X_WC.translation(), d_W, &t);
      ASSERT_EQ(view.ids.at<int>(v, u), id) << u << "," << v;
      // the single ray's direction is rounded from double: float round-off, ~1e-6 relative
      EXPECT_NEAR(view.depth_C.at<float>(v, u), t, 1e-5) << u << "," << v;
    }
  }
}

TEST(RendererTest, WorldPointAppearsWhereProjectPointsPredictsWithDistortion) {
  // small spheres at known points: the centroid of a sphere's pixels is the projection of its
  // centre up to perspective and distortion bias of order f (r / z)^2 (< 0.1 px here) plus the
  // quantisation of ~100 pixels (~0.1 px)
  const std::vector<Eigen::Vector3d> points = {
      {1.0, 0.0, 0.0}, {1.0, 0.45, 0.3}, {1.2, -0.6, -0.35}, {0.9, 0.5, -0.3}, {1.1, -0.3, 0.4}};
  const perception::CameraModel model = DistortedCamera();
  const CameraRays rays(model);
  const Eigen::Isometry3d X_WC = CameraLookingAlongX({0, 0, 0});
  for (const Eigen::Vector3d& p_W : points) {
    const std::string yaml = "nodes:\n  - name: dot\n    pose: {xyz: [" + std::to_string(p_W.x()) +
                             ", " + std::to_string(p_W.y()) + ", " + std::to_string(p_W.z()) +
                             "]}\n    shape: {sphere: 0.02}\n";
    const Scene scene = LoadInline(yaml);
    const auto renderer = PosedRenderer(scene);
    RenderedView view;
    renderer->Render(rays, X_WC, 1.0, &view);
    double su = 0, sv = 0, count = 0;
    for (int v = 0; v < view.ids.rows; ++v) {
      for (int u = 0; u < view.ids.cols; ++u) {
        if (view.ids.at<int>(v, u) == 0) su += u, sv += v, ++count;
      }
    }
    ASSERT_GT(count, 20) << p_W.transpose();
    const Eigen::Vector3d p_C = X_WC.inverse() * p_W;
    std::vector<cv::Point3d> object{{p_C.x(), p_C.y(), p_C.z()}};
    std::vector<cv::Point2d> image;
    cv::projectPoints(object, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0), model.K, model.dist, image);
    EXPECT_NEAR(su / count, image[0].x, 0.5) << p_W.transpose();
    EXPECT_NEAR(sv / count, image[0].y, 0.5) << p_W.transpose();
  }
}

TEST(RendererTest, OccluderBetweenCameraAndObjectRemovesItsIds) {
  Scene scene = LoadInline(std::string(kWallAndSphere) + R"(
  - name: board
    pose: {xyz: [0.6, 0.075, -0.05]}
    shape: {box: [0.02, 0.4, 0.4]}
)");
  const int ball = *scene.Find("ball"), board = *scene.Find("board");
  const auto renderer = PosedRenderer(scene);
  const CameraRays rays(PinholeFromFov(160, 120, 60.0));
  RenderedView view;
  auto count = [&](int id) { return cv::countNonZero(view.ids == id); };
  renderer->Render(rays, CameraLookingAlongX({0, 0, 0}), 1.0, &view);
  EXPECT_EQ(count(ball), 0);
  EXPECT_GT(count(board), 0);
  // without the board the ball is in view
  renderer->SetVisible(board, false);
  renderer->SetPoses(scene.initial_world_poses());
  renderer->Render(rays, CameraLookingAlongX({0, 0, 0}), 1.0, &view);
  EXPECT_GT(count(ball), 100);
  EXPECT_EQ(count(board), 0);
}

TEST(RendererTest, LambertAndShadowMatchTheLightModel) {
  // a floor at z = 0 below a point light 1 m up; a box hides part of the floor from the light
  const Scene scene = LoadInline(R"(
nodes:
  - name: floor
    pose: {xyz: [0, 0, -0.05]}
    shape: {box: [6, 6, 0.1]}
    look: {rgb: [0.5, 0.5, 0.5]}
  - name: blocker
    pose: {xyz: [0.5, 0.5, 0.5]}
    shape: {box: [0.2, 0.2, 0.02]}
  - name: lamp
    pose: {xyz: [0, 0, 1.0]}
    light: {type: point, intensity: 2.0}
)");
  RenderOptions options;
  options.ambient = 0.2;
  const auto renderer = PosedRenderer(scene, options);
  // a camera 2 m up looking straight down (optical z = -z_W)
  Eigen::Isometry3d X_WC = Eigen::Isometry3d::Identity();
  X_WC.linear() << 1, 0, 0, 0, -1, 0, 0, 0, -1;
  X_WC.translation() = Eigen::Vector3d(0, 0, 2.0);
  const perception::CameraModel model = PinholeFromFov(201, 201, 60.0);
  const CameraRays rays(model);
  RenderedView view;
  renderer->Render(rays, X_WC, 1.0, &view);
  auto radiance_at = [&](const Eigen::Vector3d& p_W) {
    const Eigen::Vector3d p_C = X_WC.inverse() * p_W;
    const cv::Point2d px = model.Project({p_C.x(), p_C.y(), p_C.z()});
    return view.radiance_rgb.at<cv::Vec3f>(int(std::lround(px.y)), int(std::lround(px.x)))[0];
  };
  // right below the light: albedo (ambient + I cos / d^2) = 0.5 (0.2 + 2 / 1)
  EXPECT_NEAR(radiance_at({0, 0, 0}), 0.5 * (0.2 + 2.0), 1e-3);
  // off axis at (0.3, -0.3, 0): cos = 1 / d, d^2 = 1.18
  const double d = std::sqrt(1.18);
  EXPECT_NEAR(radiance_at({0.3, -0.3, 0}), 0.5 * (0.2 + 2.0 / (d * d * d)), 2e-3);
  // in the blocker's shadow (the light through the blocker's centre hits the floor at
  // (1, 1, 0)): ambient only
  EXPECT_NEAR(radiance_at({1.0, 1.0, 0}), 0.5 * 0.2, 1e-4);
  // every surface in view faces the one light: one shadow ray per pixel that hits, none when
  // shadows are off
  EXPECT_EQ(view.shadow_rays, cv::countNonZero(view.ids >= 0));
  RenderOptions unshadowed = options;
  unshadowed.cast_shadows = false;
  RenderedView unshadowed_view;
  PosedRenderer(scene, unshadowed)->Render(rays, X_WC, 1.0, &unshadowed_view);
  EXPECT_EQ(unshadowed_view.shadow_rays, 0);
  // the light level scales everything
  RenderedView dim;
  renderer->Render(rays, X_WC, 0.5, &dim);
  EXPECT_NEAR(cv::mean(dim.radiance_rgb)[0], 0.5 * cv::mean(view.radiance_rgb)[0], 1e-4);
}

TEST(RendererTest, DimmingTheLightLowersMeanBrightnessMonotonically) {
  const Scene scene = LoadInline(kWallAndSphere);
  const auto renderer = PosedRenderer(scene);
  CameraSpec spec = DefaultCameraSpec("head_left");
  spec.model = PinholeFromFov(160, 120, 60.0);
  const CameraRays rays(spec.model);
  RenderedView view;
  double previous = 1e9, nominal = 0;
  for (const double level : {1.0, 0.8, 0.6, 0.4, 0.3, 0.2}) {
    renderer->Render(rays, CameraLookingAlongX({0, 0, 0}), level, &view);
    const double mean = cv::mean(ExposeImage(view.radiance_rgb, spec, 7))[1];
    EXPECT_LT(mean, previous) << level;
    previous = mean;
    if (level == 1.0) nominal = mean;
    // nothing saturates: the sensor is linear, so brightness follows the level (noise and
    // rounding move a mean of ~100 DN by well under 1 DN)
    EXPECT_NEAR(mean, level * nominal, 1.0) << level;
  }
  EXPECT_LT(nominal, 250.0);
}

TEST(RendererTest, AWindowIsTheFullFramesPixelsBitForBit) {
  // radiance before the sensor model, depth and ids, with distortion and a shadowed sphere; the
  // odd-sized camera's last column and row of packets lie across the image's edge
  const Scene scene = LoadInline(kWallAndSphere);
  const auto renderer = PosedRenderer(scene);
  perception::CameraModel odd = DistortedCamera();
  odd.width_px = 101;
  odd.height_px = 75;
  odd.K(0, 2) = 50.5;
  odd.K(1, 2) = 37.0;
  const std::vector<std::pair<CameraRays, std::vector<cv::Rect>>> cameras = {
      {CameraRays(DistortedCamera()),
       {cv::Rect(130, 90, 61, 57), cv::Rect(0, 0, 320, 240), cv::Rect(317, 0, 3, 240),
        cv::Rect(5, 239, 300, 1)}},
      {CameraRays(odd),
       {cv::Rect(97, 70, 4, 5), cv::Rect(100, 0, 1, 75), cv::Rect(30, 74, 71, 1),
        cv::Rect(41, 20, 33, 29)}}};
  for (const auto& [rays, windows] : cameras) {
    RenderedView full, part;
    renderer->Render(rays, CameraLookingAlongX({0, 0, 0}), 1.0, &full);
    for (const cv::Rect& window : windows) {
      const long rays_cast =
          renderer->Render(rays, CameraLookingAlongX({0, 0, 0}), 1.0, &part, window);
      EXPECT_EQ(part.window, window);
      for (const auto& [a, b] :
           {std::pair{&part.radiance_rgb, &full.radiance_rgb},
            std::pair{&part.depth_C, &full.depth_C}, std::pair{&part.ids, &full.ids}}) {
        ASSERT_EQ(a->size(), window.size());
        const cv::Mat expected = (*b)(window);
        for (int v = 0; v < window.height; ++v) {
          EXPECT_EQ(std::memcmp(a->ptr(v), expected.ptr(v), window.width * a->elemSize()), 0)
              << window << " row " << v;
        }
      }
      EXPECT_GE(rays_cast, window.area());
    }
  }
  const CameraRays rays(DistortedCamera());
  RenderedView part;
  EXPECT_THROW(renderer->Render(rays, CameraLookingAlongX({0, 0, 0}), 1.0, &part,
                                cv::Rect(300, 200, 30, 10)),
               std::invalid_argument);
}

TEST(RendererTest, SceneWithoutGeometryRendersEmpty) {
  const Scene scene = LoadInline("nodes:\n  - name: lamp\n    light: {type: point}\n");
  const auto renderer = PosedRenderer(scene);
  const CameraRays rays(PinholeFromFov(32, 24, 60.0));
  RenderedView view;
  renderer->Render(rays, CameraLookingAlongX({0, 0, 0}), 1.0, &view);
  EXPECT_EQ(cv::countNonZero(view.ids == -1), 32 * 24);
  EXPECT_EQ(cv::countNonZero(view.depth_C), 0);
}

}  // namespace
}  // namespace kitchensim::sim
