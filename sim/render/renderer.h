#pragma once

#include <Eigen/Geometry>
#include <memory>
#include <opencv2/core.hpp>
#include <vector>

#include "sim/render/camera_rays.h"
#include "sim/scene/scene.h"

namespace kitchensim::sim {

/// The visual geometry of a scene, built once per scene (model): every node with a shape becomes
/// one Embree geometry in its own scene, in the node's frame. Spheres are exact (Embree sphere
/// primitives); boxes, cylinders, capsules and meshes are the shape's tessellation. Immutable
/// after construction and shared read-only by the renderers of every episode and thread.
class RenderGeometry {
 public:
  /// @param scene the scene graph; only shapes and looks are read, nothing is kept.
  explicit RenderGeometry(const Scene& scene);
  ~RenderGeometry();
  RenderGeometry(const RenderGeometry&) = delete;
  RenderGeometry& operator=(const RenderGeometry&) = delete;

  /// Number of scene nodes (the length of the pose vector a Renderer expects).
  int node_count() const;

  struct Impl;  // Embree objects, defined in renderer.cpp
  const Impl& impl() const { return *impl_; }

 private:
  std::unique_ptr<Impl> impl_;
};

/// Shading constants of the renderer.
struct RenderOptions {
  /// Radiance of a white surface lit by ambient light alone at light level 1 (diffuse
  /// interreflection that the direct lighting misses).
  double ambient = 0.25;
  /// Shadow rays start this far off the surface along its normal [m] (against self-shadowing
  /// from float round-off).
  double shadow_offset_m = 1e-4;
  /// One shadow ray per lit pixel and light (true), or none, so that every surface facing a light
  /// is lit by it: benchmarks turn shadows off to measure what they cost.
  bool cast_shadows = true;
};

/// One rendered view of the scene, before the sensor model. All images are the size of `window`;
/// their pixel (u, v), in row v, column u, is the image's pixel (window.x + u, window.y + v).
struct RenderedView {
  cv::Rect window;       ///< the rectangle of the camera image rendered [px]
  cv::Mat radiance_rgb;  ///< CV_32FC3, linear radiance per channel in R, G, B order (1 = a white
                         ///< surface facing a unit light at 1 m); may exceed 1
  cv::Mat depth_C;       ///< CV_32F, depth along the optical axis z_C [m]; 0 where nothing is hit
  cv::Mat ids;           ///< CV_32S, index of the scene node hit, -1 where nothing is hit
  long shadow_rays = 0;  ///< shadow rays cast for this view (packet lanes that needed one)
};

/// One episode's renderer (state): the top-level Embree scene that instances the geometry with
/// the current node poses. Per frame only the instance transforms are updated and committed.
///
/// Lighting: Lambert shading from every light node of the scene, each occluded by shadow rays,
/// plus RenderOptions::ambient, all scaled by the light level. A point light falls off with the
/// inverse square of distance. A directional light shines along its node's -z axis from the plane
/// through its node's origin (a window or a skylight: shadow rays test the geometry between the
/// surface and that plane, so the room's own walls do not block it; surfaces beyond the plane
/// are lit unshadowed).
class Renderer {
 public:
  /// @param geometry must not be null.
  explicit Renderer(std::shared_ptr<const RenderGeometry> geometry, RenderOptions options = {});
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  /// Moves every node to its world pose (X_WN for node i, as PhysicsWorld::world_poses()) and
  /// commits the top-level scene. Lights follow their nodes too.
  /// @pre X_WN.size() == geometry.node_count().
  void SetPoses(const std::vector<Eigen::Isometry3d>& X_WN);
  /// Hides a node (a spawned prop not yet in the world) or shows it again; takes effect at the
  /// next SetPoses.
  void SetVisible(int node, bool visible);

  /// Renders the scene from a camera at X_WC (C in OpenCV's optical convention).
  /// @param light_level factor on every light and the ambient term (1 = nominal), >= 0.
  /// @param out images, (re)allocated to the camera's size.
  /// @pre SetPoses was called.
  /// @return the number of primary rays cast.
  long Render(const CameraRays& rays, const Eigen::Isometry3d& X_WC, double light_level,
              RenderedView* out) const;
  /// Renders only the pixel rectangle `window` of the camera's image, through the same path as
  /// a full frame (which is the window covering the image): every pixel equals the full frame's
  /// bit for bit. Rays go in packets of 4x4 pixels on the image's grid, so a window casts the
  /// packets that cover it, up to 3 pixels beyond each edge.
  /// @param window inside the image, not empty [px].
  /// @param out images, (re)allocated to the window's size.
  /// @return the number of primary rays cast.
  long Render(const CameraRays& rays, const Eigen::Isometry3d& X_WC, double light_level,
              RenderedView* out, const cv::Rect& window) const;

  /// The first hit of one ray from p_W along d_W (any length; t is in units of |d_W|): depth
  /// queries and tests. Returns the node index and sets *t, or -1 when nothing is hit.
  int CastRay(const Eigen::Vector3d& p_W, const Eigen::Vector3d& d_W, double* t) const;

  const RenderOptions& options() const { return options_; }

  struct State;  // Embree objects, defined in renderer.cpp

 private:
  std::shared_ptr<const RenderGeometry> geometry_;
  RenderOptions options_;
  std::unique_ptr<State> state_;
};

}  // namespace kitchensim::sim
