#pragma once

// The rendering floor of the benchmarks: a bare Embree loop casting primary rays at a scene's
// geometry, built directly with Embree calls as one flat world-space scene (every shape's
// tessellation moved to its world pose, spheres as Embree spheres as in the renderer), no
// instancing, no shading; and the shadow rays from a frame's hits to the scene's lights, cast
// the same way. Used by bench/render (per frame) and bench/cli (per episode).

#include <embree3/rtcore.h>

#include <Eigen/Geometry>
#include <array>
#include <cmath>
#include <functional>
#include <limits>
#include <vector>

#include "sim/render/camera_rays.h"
#include "sim/scene/scene.h"

namespace kitchensim::bench {

// The head's view: 1.3 m up at the robot's place, looking along +x, 30 deg down at the counter.
inline Eigen::Isometry3d KitchenHeadView() {
  Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();
  X_WB.translation() = Eigen::Vector3d(0.0, 0.0, 1.3);
  X_WB.linear() = Eigen::AngleAxisd(30.0 * M_PI / 180.0, Eigen::Vector3d::UnitY()).matrix();
  Eigen::Isometry3d X_BC = Eigen::Isometry3d::Identity();
  X_BC.linear() << 0, 0, 1, -1, 0, 0, 0, -1, 0;
  return X_WB * X_BC;
}

// The floor scene, at the scene's initial poses.
class BareEmbreeKitchen {
 public:
  explicit BareEmbreeKitchen(const sim::Scene& scene) {
    device_ = rtcNewDevice("threads=1");
    scene_ = rtcNewScene(device_);
    rtcSetSceneBuildQuality(scene_, RTC_BUILD_QUALITY_HIGH);
    for (int i = 0; i < static_cast<int>(scene.nodes().size()); ++i) {
      const sim::SceneNode& n = scene.node(i);
      if (!n.shape) continue;
      const Eigen::Isometry3d& X_WN = scene.initial_world_poses()[i];
      RTCGeometry g;
      if (n.shape->kind == sim::Shape::Kind::kSphere) {
        g = rtcNewGeometry(device_, RTC_GEOMETRY_TYPE_SPHERE_POINT);
        auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(
            g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT4, 4 * sizeof(float), 1));
        for (int k = 0; k < 3; ++k) v[k] = static_cast<float>(X_WN.translation()[k]);
        v[3] = static_cast<float>(n.shape->radius);
      } else {
        const sim::TriangleMesh mesh = n.shape->Tessellate();
        g = rtcNewGeometry(device_, RTC_GEOMETRY_TYPE_TRIANGLE);
        auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0,
                                                              RTC_FORMAT_FLOAT3, 3 * sizeof(float),
                                                              mesh.vertices.size()));
        for (std::size_t j = 0; j < mesh.vertices.size(); ++j) {
          const Eigen::Vector3d p_W = X_WN * mesh.vertices[j];
          for (int k = 0; k < 3; ++k) v[3 * j + k] = static_cast<float>(p_W[k]);
        }
        auto* idx = static_cast<unsigned*>(
            rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                    3 * sizeof(unsigned), mesh.triangles.size()));
        for (std::size_t j = 0; j < mesh.triangles.size(); ++j) {
          for (int k = 0; k < 3; ++k) idx[3 * j + k] = static_cast<unsigned>(mesh.triangles[j][k]);
        }
      }
      rtcCommitGeometry(g);
      rtcAttachGeometry(scene_, g);
      rtcReleaseGeometry(g);
    }
    rtcCommitScene(scene_);
    for (int i = 0; i < static_cast<int>(scene.nodes().size()); ++i) {
      const sim::SceneNode& n = scene.node(i);
      if (!n.light) continue;
      const Eigen::Isometry3d& X_WN = scene.initial_world_poses()[i];
      // a directional light shines along its node's -z: towards it is +z
      lights_.push_back({n.light->type == sim::LightSpec::Type::kDirectional,
                         X_WN.translation().cast<float>(), X_WN.linear().col(2).cast<float>()});
    }
  }
  ~BareEmbreeKitchen() {
    rtcReleaseScene(scene_);
    rtcReleaseDevice(device_);
  }

  // One frame of primary rays; returns the number of hits (kept, so nothing is optimised away).
  long Cast(const sim::CameraRays& rays, const Eigen::Isometry3d& X_WC) const {
    const Eigen::Matrix3f R_WC = X_WC.linear().cast<float>();
    const Eigen::Vector3f p_WC = X_WC.translation().cast<float>();
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
    long hits = 0;
    for (int v = 0; v < rays.height_px(); ++v) {
      for (int u = 0; u < rays.width_px(); ++u) {
        const Eigen::Vector3f d_W = R_WC * rays.d_C(u, v);
        RTCRayHit rh;
        rh.ray.org_x = p_WC.x();
        rh.ray.org_y = p_WC.y();
        rh.ray.org_z = p_WC.z();
        rh.ray.dir_x = d_W.x();
        rh.ray.dir_y = d_W.y();
        rh.ray.dir_z = d_W.z();
        rh.ray.tnear = 0.0f;
        rh.ray.tfar = std::numeric_limits<float>::infinity();
        rh.ray.time = 0.0f;
        rh.ray.mask = 0xFFFFFFFFu;
        rh.ray.id = 0;
        rh.ray.flags = 0;
        rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
        rtcIntersect1(scene_, &context, &rh);
        hits += rh.hit.geomID != RTC_INVALID_GEOMETRY_ID;
      }
    }
    return hits;
  }

  // The same frame in packets of 4x4 pixels (rtcIntersect16), the way the renderer casts: the
  // best primary-ray rate Embree gives on this geometry.
  // `on_tile`, when set, sees every tile's packet after it was cast.
  using OnTile = std::function<void(const int* valid, const RTCRayHit16& rh)>;
  long CastPackets(const sim::CameraRays& rays, const Eigen::Isometry3d& X_WC,
                   const OnTile& on_tile) const {
    const Eigen::Matrix3f R_WC = X_WC.linear().cast<float>();
    const Eigen::Vector3f p_WC = X_WC.translation().cast<float>();
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
    const int w = rays.width_px(), h = rays.height_px();
    long hits = 0;
    for (int v0 = 0; v0 < h; v0 += 4) {
      for (int u0 = 0; u0 < w; u0 += 4) {
        alignas(64) int valid[16];
        RTCRayHit16 rh;
        const float* d_C = rays.Tile(u0, v0);  // the tile's x, then y; z = 1
        for (int i = 0; i < 16; ++i) {
          const int u = u0 + i % 4, v = v0 + i / 4;
          valid[i] = u < w && v < h ? -1 : 0;
          const Eigen::Vector3f d_W = R_WC * Eigen::Vector3f(d_C[i], d_C[16 + i], 1.0f);
          rh.ray.org_x[i] = p_WC.x();
          rh.ray.org_y[i] = p_WC.y();
          rh.ray.org_z[i] = p_WC.z();
          rh.ray.dir_x[i] = d_W.x();
          rh.ray.dir_y[i] = d_W.y();
          rh.ray.dir_z[i] = d_W.z();
          rh.ray.tnear[i] = 0.0f;
          rh.ray.tfar[i] = std::numeric_limits<float>::infinity();
          rh.ray.time[i] = 0.0f;
          rh.ray.mask[i] = 0xFFFFFFFFu;
          rh.ray.id[i] = 0;
          rh.ray.flags[i] = 0;
          rh.hit.geomID[i] = RTC_INVALID_GEOMETRY_ID;
        }
        rtcIntersect16(valid, scene_, &context, &rh);
        for (int i = 0; i < 16; ++i)
          hits += valid[i] && rh.hit.geomID[i] != RTC_INVALID_GEOMETRY_ID;
        if (on_tile) on_tile(valid, rh);
      }
    }
    return hits;
  }
  long CastPackets(const sim::CameraRays& rays, const Eigen::Isometry3d& X_WC) const {
    return CastPackets(rays, X_WC, nullptr);
  }

  // The shadow rays of one frame, made once: from every hit of the frame's primary rays (moved
  // 1 mm back along its ray) to each light, a packet per tile and light as the renderer casts
  // them (a directional light's rays end at its plane, and a point beyond the plane casts none).
  // With no normals here, a surface facing away from a light casts a ray too, which the renderer
  // skips; the episode's floor scales to the episode's count, so only the cost per ray counts.
  struct ShadowPackets {
    std::vector<RTCRay16> rays;
    std::vector<std::array<int, 16>> valid;
    long count = 0;  // lanes that cast
  };
  ShadowPackets MakeShadowPackets(const sim::CameraRays& rays,
                                  const Eigen::Isometry3d& X_WC) const {
    ShadowPackets out;
    CastPackets(rays, X_WC, [&](const int* valid, const RTCRayHit16& rh) {
      for (const Light& l : lights_) {
        RTCRay16 shadow{};
        std::array<int, 16> cast{};
        for (int i = 0; i < 16; ++i) {
          if (!valid[i] || rh.hit.geomID[i] == RTC_INVALID_GEOMETRY_ID) continue;
          const Eigen::Vector3f d(rh.ray.dir_x[i], rh.ray.dir_y[i], rh.ray.dir_z[i]);
          const Eigen::Vector3f p_W =
              Eigen::Vector3f(rh.ray.org_x[i], rh.ray.org_y[i], rh.ray.org_z[i]) +
              (rh.ray.tfar[i] - 1e-3f / d.norm()) * d;
          Eigen::Vector3f to_light = l.l_W;
          float tfar = (l.p_WL - p_W).dot(l.l_W);
          if (!l.directional) {
            to_light = l.p_WL - p_W;
            tfar = to_light.norm();
            to_light /= tfar;
          }
          if (!(tfar > 0.0f)) continue;
          shadow.org_x[i] = p_W.x();
          shadow.org_y[i] = p_W.y();
          shadow.org_z[i] = p_W.z();
          shadow.dir_x[i] = to_light.x();
          shadow.dir_y[i] = to_light.y();
          shadow.dir_z[i] = to_light.z();
          shadow.tfar[i] = tfar;
          shadow.mask[i] = 0xFFFFFFFFu;
          cast[i] = -1;
          ++out.count;
        }
        out.rays.push_back(shadow);
        out.valid.push_back(cast);
      }
    });
    return out;
  }

  // Casts every packet of `packets` (rtcOccluded16); returns the rays found blocked. The packets
  // keep their rays: Embree marks a blocked one by setting its tfar to -inf in a copy here.
  long CastShadows(const ShadowPackets& packets) const {
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    long blocked = 0;
    for (std::size_t k = 0; k < packets.rays.size(); ++k) {
      RTCRay16 shadow = packets.rays[k];
      rtcOccluded16(packets.valid[k].data(), scene_, &context, &shadow);
      for (int i = 0; i < 16; ++i) blocked += packets.valid[k][i] && shadow.tfar[i] < 0.0f;
    }
    return blocked;
  }

 private:
  struct Light {
    bool directional;
    Eigen::Vector3f p_WL;  // point: the position; directional: a point of its plane
    Eigen::Vector3f l_W;   // directional: the unit vector towards the light
  };
  RTCDevice device_;
  RTCScene scene_;
  std::vector<Light> lights_;
};

}  // namespace kitchensim::bench
