#include "sim/render/renderer.h"

#include <embree3/rtcore.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <opencv2/core/hal/intrin.hpp>
#include <stdexcept>

namespace kitchensim::sim {
namespace {

void AbortOnEmbreeError(void* /*user*/, RTCError code, const char* message) {
  // Embree fails only on broken invariants (bad buffers, out of memory): abort loudly
  std::fprintf(stderr, "embree error %d: %s\n", static_cast<int>(code), message ? message : "");
  std::abort();
}

// The geometry of one shaped node in its own frame.
struct NodeGeometry {
  int node = -1;
  RTCScene scene = nullptr;
  bool sphere = false;
  std::vector<Eigen::Vector3f> n_N;  // triangle normals in the node frame (meshes)
  Eigen::Vector3f albedo = Eigen::Vector3f::Constant(0.7f);
};

RTCScene BuildNodeScene(RTCDevice device, const Shape& shape, NodeGeometry* out) {
  RTCScene scene = rtcNewScene(device);
  rtcSetSceneBuildQuality(scene, RTC_BUILD_QUALITY_HIGH);
  RTCGeometry geometry;
  if (shape.kind == Shape::Kind::kSphere) {
    geometry = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_SPHERE_POINT);
    auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_VERTEX, 0,
                                                          RTC_FORMAT_FLOAT4, 4 * sizeof(float), 1));
    v[0] = v[1] = v[2] = 0.0f;
    v[3] = static_cast<float>(shape.radius);
    out->sphere = true;
  } else {
    const TriangleMesh mesh = shape.Tessellate();
    geometry = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
    auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_VERTEX, 0,
                                                          RTC_FORMAT_FLOAT3, 3 * sizeof(float),
                                                          mesh.vertices.size()));
    for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
      for (int k = 0; k < 3; ++k) v[3 * i + k] = static_cast<float>(mesh.vertices[i][k]);
    }
    auto* idx = static_cast<unsigned*>(
        rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                3 * sizeof(unsigned), mesh.triangles.size()));
    out->n_N.reserve(mesh.triangles.size());
    for (std::size_t i = 0; i < mesh.triangles.size(); ++i) {
      const Eigen::Vector3i& t = mesh.triangles[i];
      for (int k = 0; k < 3; ++k) idx[3 * i + k] = static_cast<unsigned>(t[k]);
      const Eigen::Vector3d n = (mesh.vertices[t[1]] - mesh.vertices[t[0]])
                                    .cross(mesh.vertices[t[2]] - mesh.vertices[t[0]]);
      out->n_N.push_back(n.normalized().cast<float>());
    }
  }
  rtcCommitGeometry(geometry);
  rtcAttachGeometry(scene, geometry);
  rtcReleaseGeometry(geometry);
  rtcCommitScene(scene);
  return scene;
}

void ToEmbreeTransform(const Eigen::Isometry3d& X, float m[12]) {
  // RTC_FORMAT_FLOAT3X4_COLUMN_MAJOR: the three axes, then the translation
  for (int c = 0; c < 4; ++c) {
    for (int r = 0; r < 3; ++r) m[3 * c + r] = static_cast<float>(X.matrix()(r, c));
  }
}

}  // namespace

struct RenderGeometry::Impl {
  RTCDevice device = nullptr;
  int node_count = 0;
  std::vector<NodeGeometry> shaped;               // one per node with a shape
  std::vector<std::pair<int, LightSpec>> lights;  // light nodes

  ~Impl() {
    for (NodeGeometry& g : shaped) {
      if (g.scene) rtcReleaseScene(g.scene);
    }
    if (device) rtcReleaseDevice(device);
  }
};

RenderGeometry::RenderGeometry(const Scene& scene) : impl_(std::make_unique<Impl>()) {
  // one build thread: an episode runs on one core, and builds stay reproducible
  impl_->device = rtcNewDevice("threads=1");
  if (!impl_->device) throw std::runtime_error("cannot create an Embree device");
  rtcSetDeviceErrorFunction(impl_->device, AbortOnEmbreeError, nullptr);
  impl_->node_count = static_cast<int>(scene.nodes().size());
  for (int i = 0; i < impl_->node_count; ++i) {
    const SceneNode& n = scene.node(i);
    if (n.light) impl_->lights.emplace_back(i, *n.light);
    if (!n.shape) continue;
    NodeGeometry g;
    g.node = i;
    g.albedo = n.look.rgb.cast<float>();
    g.scene = BuildNodeScene(impl_->device, *n.shape, &g);
    impl_->shaped.push_back(std::move(g));
  }
}

RenderGeometry::~RenderGeometry() = default;

int RenderGeometry::node_count() const { return impl_->node_count; }

// A light with its pose applied.
struct WorldLight {
  bool directional = false;
  Eigen::Vector3f p_WL;   // point: position; directional: a point on the light's plane
  Eigen::Vector3f l_W;    // directional: unit vector towards the light
  Eigen::Vector3f power;  // rgb * intensity
};

struct Renderer::State {
  RTCScene top = nullptr;
  std::vector<RTCGeometry> instances;  // parallel to geometry.shaped
  std::vector<char> visible;           // per shaped geometry
  std::vector<char> enabled;           // as last committed
  std::vector<int> shaped_of_node;     // node -> index into shaped, -1 without a shape
  std::vector<Eigen::Matrix3f> R_WN;   // per shaped geometry
  std::vector<Eigen::Vector3f> p_WN;
  std::vector<WorldLight> lights;
  bool posed = false;

  ~State() {
    for (RTCGeometry g : instances) rtcReleaseGeometry(g);
    if (top) rtcReleaseScene(top);
  }
};

Renderer::Renderer(std::shared_ptr<const RenderGeometry> geometry, RenderOptions options)
    : geometry_(std::move(geometry)), options_(options), state_(std::make_unique<State>()) {
  if (!geometry_) throw std::invalid_argument("Renderer: null geometry");
  const RenderGeometry::Impl& g = geometry_->impl();
  State& s = *state_;
  s.top = rtcNewScene(g.device);
  // the top level is rebuilt every frame from a few dozen instances: build fast
  rtcSetSceneFlags(s.top, RTC_SCENE_FLAG_DYNAMIC);
  rtcSetSceneBuildQuality(s.top, RTC_BUILD_QUALITY_LOW);
  s.shaped_of_node.assign(static_cast<std::size_t>(g.node_count), -1);
  for (std::size_t k = 0; k < g.shaped.size(); ++k) {
    RTCGeometry inst = rtcNewGeometry(g.device, RTC_GEOMETRY_TYPE_INSTANCE);
    rtcSetGeometryInstancedScene(inst, g.shaped[k].scene);
    const float identity[12] = {1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0};
    rtcSetGeometryTransform(inst, 0, RTC_FORMAT_FLOAT3X4_COLUMN_MAJOR, identity);
    rtcCommitGeometry(inst);
    rtcAttachGeometryByID(s.top, inst, static_cast<unsigned>(k));
    s.instances.push_back(inst);
    s.shaped_of_node[static_cast<std::size_t>(g.shaped[k].node)] = static_cast<int>(k);
  }
  s.visible.assign(g.shaped.size(), 1);
  s.enabled.assign(g.shaped.size(), 1);
  s.R_WN.assign(g.shaped.size(), Eigen::Matrix3f::Identity());
  s.p_WN.assign(g.shaped.size(), Eigen::Vector3f::Zero());
}

Renderer::~Renderer() = default;

void Renderer::SetVisible(int node, bool visible) {
  const int k = state_->shaped_of_node.at(static_cast<std::size_t>(node));
  if (k >= 0) state_->visible[static_cast<std::size_t>(k)] = visible ? 1 : 0;
}

void Renderer::SetPoses(const std::vector<Eigen::Isometry3d>& X_WN) {
  const RenderGeometry::Impl& g = geometry_->impl();
  State& s = *state_;
  if (static_cast<int>(X_WN.size()) != g.node_count) {
    throw std::invalid_argument("Renderer::SetPoses: one pose per scene node expected");
  }
  for (std::size_t k = 0; k < g.shaped.size(); ++k) {
    const Eigen::Isometry3d& X = X_WN[static_cast<std::size_t>(g.shaped[k].node)];
    float m[12];
    ToEmbreeTransform(X, m);
    rtcSetGeometryTransform(s.instances[k], 0, RTC_FORMAT_FLOAT3X4_COLUMN_MAJOR, m);
    rtcCommitGeometry(s.instances[k]);
    if (s.visible[k] != s.enabled[k]) {
      if (s.visible[k]) {
        rtcEnableGeometry(s.instances[k]);
      } else {
        rtcDisableGeometry(s.instances[k]);
      }
      s.enabled[k] = s.visible[k];
    }
    s.R_WN[k] = X.linear().cast<float>();
    s.p_WN[k] = X.translation().cast<float>();
  }
  rtcCommitScene(s.top);
  s.lights.clear();
  for (const auto& [node, spec] : g.lights) {
    const Eigen::Isometry3d& X = X_WN[static_cast<std::size_t>(node)];
    WorldLight l;
    l.directional = spec.type == LightSpec::Type::kDirectional;
    l.p_WL = X.translation().cast<float>();
    l.l_W = X.linear().col(2).cast<float>();  // shines along -z: towards the light is +z
    l.power = (spec.rgb * spec.intensity).cast<float>();
    s.lights.push_back(l);
  }
  s.posed = true;
}

namespace {

// A lens sits on its housing: a camera mounted flush with a surface (the palm camera on the
// palm) must not see that surface from behind, so camera rays start this far out [m].
constexpr float kCameraNearClip_m = 1e-3f;

void InitRay(const Eigen::Vector3f& o, const Eigen::Vector3f& d, float tnear, float tfar,
             RTCRay* ray) {
  ray->org_x = o.x();
  ray->org_y = o.y();
  ray->org_z = o.z();
  ray->dir_x = d.x();
  ray->dir_y = d.y();
  ray->dir_z = d.z();
  ray->tnear = tnear;
  ray->tfar = tfar;
  ray->time = 0.0f;
  ray->mask = 0xFFFFFFFFu;
  ray->id = 0;
  ray->flags = 0;
}

// Every lane of a packet of 16 rays from o along d, over [tnear, tfar]. Embree changes only
// tfar (and the hit) of a ray it casts, so the fields set here hold for the whole frame and a
// tile sets only what differs between its rays.
template <typename Packet>
void InitPacket(const Eigen::Vector3f& o, float tnear, float tfar, Packet* ray) {
  for (int i = 0; i < 16; ++i) {
    ray->org_x[i] = o.x();
    ray->org_y[i] = o.y();
    ray->org_z[i] = o.z();
    ray->dir_x[i] = 0.0f;
    ray->dir_y[i] = 0.0f;
    ray->dir_z[i] = 1.0f;
    ray->tnear[i] = tnear;
    ray->tfar[i] = tfar;
    ray->time[i] = 0.0f;
    ray->mask[i] = 0xFFFFFFFFu;
    ray->id[i] = 0;
    ray->flags[i] = 0;
  }
}

// The surface points of a tile's 16 lanes, structure of arrays: where shadow rays start and the
// normals there (W). A lane that hits nothing has hit = 0 and holds the camera's position and +z:
// LightLanes computes on all 16 lanes, so its values must be finite, and hit = 0 masks them out.
struct TileSurfaces {
  alignas(16) float p_x[16], p_y[16], p_z[16];
  alignas(16) float n_x[16], n_y[16], n_z[16];
  alignas(16) int hit[16];  // -1 or 0
};

// One light's Lambert weight for every lane of a tile and the shadow rays to test it, four
// lanes at a time (OpenCV's SIMD intrinsics). The arithmetic is that of the scalar Eigen
// expressions in the same order (Eigen sums three terms as a0 + (a1 + a2)), so every pixel is
// what one ray at a time gives, to the bit. Sets `lit` (-1: the surface faces the light),
// `weight` (level * cos * falloff where lit) and, for the lit lanes that need one, the shadow
// ray (`valid` -1); a directional light's surfaces beyond its plane are lit unshadowed.
// Returns whether any lane needs a shadow ray.
bool LightLanes(const WorldLight& l, float level, const TileSurfaces& t, RTCRay16* shadow,
                int valid[16], float weight[16], int lit[16]) {
  using cv::v_float32x4;
  const v_float32x4 zero = cv::v_setzero_f32(), one = cv::v_setall_f32(1.0f);
  const v_float32x4 L_x = cv::v_setall_f32(l.p_WL.x()), L_y = cv::v_setall_f32(l.p_WL.y()),
                    L_z = cv::v_setall_f32(l.p_WL.z());
  bool any = false;
  for (int j = 0; j < 16; j += 4) {
    const v_float32x4 p_x = cv::v_load(t.p_x + j), p_y = cv::v_load(t.p_y + j),
                      p_z = cv::v_load(t.p_z + j);
    v_float32x4 d_x, d_y, d_z, tfar, falloff;
    if (l.directional) {
      d_x = cv::v_setall_f32(l.l_W.x());
      d_y = cv::v_setall_f32(l.l_W.y());
      d_z = cv::v_setall_f32(l.l_W.z());
      tfar = cv::v_max(zero, (L_x - p_x) * d_x + ((L_y - p_y) * d_y + (L_z - p_z) * d_z));
      falloff = one;
    } else {
      d_x = L_x - p_x;
      d_y = L_y - p_y;
      d_z = L_z - p_z;
      const v_float32x4 d2 = d_x * d_x + (d_y * d_y + d_z * d_z);
      tfar = cv::v_sqrt(d2);
      d_x = d_x / tfar;
      d_y = d_y / tfar;
      d_z = d_z / tfar;
      falloff = one / d2;
    }
    const v_float32x4 cosine =
        cv::v_load(t.n_x + j) * d_x + (cv::v_load(t.n_y + j) * d_y + cv::v_load(t.n_z + j) * d_z);
    const v_float32x4 faces = cv::v_reinterpret_as_f32(cv::v_load(t.hit + j)) & (cosine > zero);
    const v_float32x4 needs_ray = faces & (tfar > zero);
    cv::v_store(weight + j, cv::v_setall_f32(level) * cosine * falloff);
    cv::v_store(lit + j, cv::v_reinterpret_as_s32(faces));
    cv::v_store(valid + j, cv::v_reinterpret_as_s32(needs_ray));
    cv::v_store(shadow->org_x + j, p_x);
    cv::v_store(shadow->org_y + j, p_y);
    cv::v_store(shadow->org_z + j, p_z);
    cv::v_store(shadow->dir_x + j, d_x);
    cv::v_store(shadow->dir_y + j, d_y);
    cv::v_store(shadow->dir_z + j, d_z);
    cv::v_store(shadow->tfar + j, tfar);
    any = any || cv::v_check_any(needs_ray);
  }
  return any;
}

// The light that reaches a tile's 16 surface points, per colour channel.
struct TileLight {
  alignas(16) float r[16], g[16], b[16];

  // Adds a light's power times its Lambert weight where the surface faces the light and the
  // shadow ray (if it needed one) was not blocked; Embree marks a blocked ray with tfar = -inf.
  // Elsewhere it adds 0, which changes no value.
  void Add(const Eigen::Vector3f& power, const float weight[16], const int lit[16],
           const int valid[16], const RTCRay16& shadow) {
    using cv::v_float32x4;
    const v_float32x4 zero = cv::v_setzero_f32();
    for (int j = 0; j < 16; j += 4) {
      const v_float32x4 blocked =
          cv::v_reinterpret_as_f32(cv::v_load(valid + j)) & (cv::v_load(shadow.tfar + j) < zero);
      const v_float32x4 adds = cv::v_reinterpret_as_f32(cv::v_load(lit + j)) & ~blocked;
      const v_float32x4 w = cv::v_select(adds, cv::v_load(weight + j), zero);
      cv::v_store(r + j, cv::v_load(r + j) + w * cv::v_setall_f32(power.x()));
      cv::v_store(g + j, cv::v_load(g + j) + w * cv::v_setall_f32(power.y()));
      cv::v_store(b + j, cv::v_load(b + j) + w * cv::v_setall_f32(power.z()));
    }
  }
};

// A tile's 16 pixel directions d_C (CameraRays::Tile: x, then y; z = 1) turned into W, into
// the packet's lanes: R_WC * d_C summed as R(r, 0) x + (R(r, 1) y + R(r, 2) z), with z = 1.
void RotateTile(const Eigen::Matrix3f& R_WC, const float* d_C, RTCRay16* ray) {
  float* out[3] = {ray->dir_x, ray->dir_y, ray->dir_z};
  for (int j = 0; j < 16; j += 4) {
    const cv::v_float32x4 x = cv::v_load(d_C + j), y = cv::v_load(d_C + 16 + j);
    for (int r = 0; r < 3; ++r) {
      cv::v_store(out[r] + j, cv::v_setall_f32(R_WC(r, 0)) * x + (cv::v_setall_f32(R_WC(r, 1)) * y +
                                                                  cv::v_setall_f32(R_WC(r, 2))));
    }
  }
}

}  // namespace

int Renderer::CastRay(const Eigen::Vector3d& p_W, const Eigen::Vector3d& d_W, double* t) const {
  const RenderGeometry::Impl& g = geometry_->impl();
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  RTCRayHit rh;
  InitRay(p_W.cast<float>(), d_W.cast<float>(), 0.0f, std::numeric_limits<float>::infinity(),
          &rh.ray);
  rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
  rtcIntersect1(state_->top, &context, &rh);
  if (rh.hit.instID[0] == RTC_INVALID_GEOMETRY_ID) return -1;
  if (t) *t = rh.ray.tfar;
  return g.shaped[rh.hit.instID[0]].node;
}

long Renderer::Render(const CameraRays& rays, const Eigen::Isometry3d& X_WC, double light_level,
                      RenderedView* out) const {
  return Render(rays, X_WC, light_level, out, cv::Rect(0, 0, rays.width_px(), rays.height_px()));
}

long Renderer::Render(const CameraRays& rays, const Eigen::Isometry3d& X_WC, double light_level,
                      RenderedView* out, const cv::Rect& window) const {
  const RenderGeometry::Impl& g = geometry_->impl();
  const State& s = *state_;
  if (!s.posed) throw std::logic_error("Renderer::Render before SetPoses");
  const int w = rays.width_px(), h = rays.height_px();
  if (window.empty() || (window & cv::Rect(0, 0, w, h)) != window) {
    throw std::invalid_argument("Renderer::Render: window not a non-empty part of the image");
  }
  out->window = window;
  out->radiance_rgb.create(window.size(), CV_32FC3);
  out->depth_C.create(window.size(), CV_32F);
  out->ids.create(window.size(), CV_32S);
  long rays_cast = 0;

  const Eigen::Matrix3f R_WC = X_WC.linear().cast<float>();
  const Eigen::Vector3f p_WC = X_WC.translation().cast<float>();
  const float level = static_cast<float>(light_level);
  const float ambient = static_cast<float>(options_.ambient) * level;
  const float offset = static_cast<float>(options_.shadow_offset_m);
  const float inf = std::numeric_limits<float>::infinity();

  RTCIntersectContext primary_context;
  rtcInitIntersectContext(&primary_context);
  primary_context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
  RTCIntersectContext shadow_context;
  rtcInitIntersectContext(&shadow_context);
  out->shadow_rays = 0;

  // Rays go to Embree in packets of kTile x kTile pixels: neighbouring rays traverse the same
  // BVH nodes, and Embree tests them together. Each lane is the ray the pixel would cast alone,
  // shaded in the same order, so a frame is the same image as with one ray at a time.
  constexpr int kTile = CameraRays::kTile;
  constexpr int kLanes = kTile * kTile;
  static_assert(kLanes == 16, "RTCRayHit16 packets");
  RTCRayHit16 rh;
  InitPacket(p_WC, kCameraNearClip_m, inf, &rh.ray);
  RTCRay16 shadow;
  InitPacket(p_WC, 0.0f, 0.0f, &shadow);
  // the tiles of the image's grid that cover the window, each cast exactly as in a full frame
  // (the same lanes, directions and packet): a window's pixels are the full frame's, bit for bit
  const int u_end = window.x + window.width, v_end = window.y + window.height;
  for (int v0 = window.y - window.y % kTile; v0 < v_end; v0 += kTile) {
    for (int u0 = window.x - window.x % kTile; u0 < u_end; u0 += kTile) {
      alignas(64) int valid[kLanes];
      RotateTile(R_WC, rays.Tile(u0, v0), &rh.ray);
      // lanes beyond the image (a tile across its edge) are not cast
      for (int i = 0; i < kLanes; ++i) {
        valid[i] = u0 + i % kTile < w && v0 + i / kTile < h ? -1 : 0;
      }
      for (int i = 0; i < kLanes; ++i) {
        rh.ray.tfar[i] = inf;
        rh.hit.geomID[i] = RTC_INVALID_GEOMETRY_ID;
        rh.hit.instID[0][i] = RTC_INVALID_GEOMETRY_ID;
      }
      rtcIntersect16(valid, s.top, &primary_context, &rh);
      rays_cast += std::count(valid, valid + kLanes, -1);

      // the hit points, their normals in W turned towards the camera, and the ambient light
      const NodeGeometry* node[kLanes] = {};
      TileLight light;
      TileSurfaces surfaces;
      bool any_hit = false;
      for (int i = 0; i < kLanes; ++i) {
        surfaces.hit[i] = 0;
        light.r[i] = light.g[i] = light.b[i] = ambient;
        Eigen::Vector3f n_W = Eigen::Vector3f::UnitZ(), p_shadow = p_WC;
        if (valid[i] && rh.hit.instID[0][i] != RTC_INVALID_GEOMETRY_ID) {
          const Eigen::Vector3f d_W(rh.ray.dir_x[i], rh.ray.dir_y[i], rh.ray.dir_z[i]);
          const std::size_t k = rh.hit.instID[0][i];
          node[i] = &g.shaped[k];
          any_hit = true;
          surfaces.hit[i] = -1;
          const Eigen::Vector3f p_W = p_WC + rh.ray.tfar[i] * d_W;
          n_W = node[i]->sphere ? Eigen::Vector3f((p_W - s.p_WN[k]).normalized())
                                : Eigen::Vector3f(s.R_WN[k] * node[i]->n_N[rh.hit.primID[i]]);
          if (n_W.dot(d_W) > 0.0f) n_W = -n_W;
          p_shadow = p_W + offset * n_W;
        }
        surfaces.p_x[i] = p_shadow.x();
        surfaces.p_y[i] = p_shadow.y();
        surfaces.p_z[i] = p_shadow.z();
        surfaces.n_x[i] = n_W.x();
        surfaces.n_y[i] = n_W.y();
        surfaces.n_z[i] = n_W.z();
      }

      // Lambert from each light that a surface faces and sees: one packet of shadow rays per
      // light (none for a tile that sees only the void)
      for (const WorldLight& l : s.lights) {
        if (!any_hit) break;
        alignas(64) int shadow_valid[kLanes];
        alignas(16) float weight[kLanes];
        alignas(16) int lit[kLanes];
        if (LightLanes(l, level, surfaces, &shadow, shadow_valid, weight, lit) &&
            options_.cast_shadows) {
          out->shadow_rays += std::count(shadow_valid, shadow_valid + kLanes, -1);
          rtcOccluded16(shadow_valid, s.top, &shadow_context, &shadow);
        }
        light.Add(l.power, weight, lit, shadow_valid, shadow);
      }

      // the tile's pixels inside the window, at their places in the window's images
      const int dv_begin = std::max(0, window.y - v0), dv_end = std::min(kTile, v_end - v0);
      const int du_begin = std::max(0, window.x - u0), du_end = std::min(kTile, u_end - u0);
      for (int dv = dv_begin; dv < dv_end; ++dv) {
        const int v = v0 + dv - window.y;
        auto* radiance = out->radiance_rgb.ptr<cv::Vec3f>(v);
        auto* depth = out->depth_C.ptr<float>(v);
        auto* ids = out->ids.ptr<int>(v);
        for (int du = du_begin; du < du_end; ++du) {
          const int i = dv * kTile + du, u = u0 + du - window.x;
          if (!node[i]) {
            radiance[u] = cv::Vec3f(0, 0, 0);
            depth[u] = 0.0f;
            ids[u] = -1;
            continue;
          }
          // d_C has z = 1: the ray parameter is the depth along the optical axis
          depth[u] = rh.ray.tfar[i];
          ids[u] = node[i]->node;
          const Eigen::Vector3f& albedo = node[i]->albedo;
          radiance[u] =
              cv::Vec3f(light.r[i] * albedo.x(), light.g[i] * albedo.y(), light.b[i] * albedo.z());
        }
      }
    }
  }
  return rays_cast;
}

}  // namespace kitchensim::sim
