#include "sim/scene/scene_loader.h"

#include <algorithm>
#include <utility>
#include <vector>

#include "common/input_error.h"
#include "common/message_text.h"
#include "common/yaml_node.h"
#include "sim/robot/robot_nodes.h"
#include "sim/scene/pose_yaml.h"

namespace kitchensim::sim {
namespace {

// Physical bounds of what a scene may say. A kitchen holds bodies from grams to a few hundred
// kilograms and millimetres to metres in size; past these bounds Bullet's single-precision
// solver and Embree's geometry lose their precision and, with gravity of 1e12 m/s^2, Embree
// aborts on a scene bound that is no longer finite.
constexpr double kMaxSizeM = 1e3;
constexpr double kMaxMassKg = 1e4;
constexpr double kMaxGravityMps2 = 100.0;  // about 10 g
constexpr double kMaxMeshScale = 1e4;

Eigen::Vector3d ReadGravity(const YamlNode& g) {
  const Eigen::Vector3d gravity = g.AsVector3();
  if (gravity.norm() > kMaxGravityMps2) {
    g.Fail("expected a gravity vector of at most " + FormatNumber(kMaxGravityMps2) +
           " m/s^2 (Earth's is 9.81), found one of " + FormatNumber(gravity.norm()) + " m/s^2");
  }
  return gravity;
}

// The bounding box of the shapes that ride on body `owner`, in the owner's frame.
Eigen::AlignedBox3d BodyBox(const Scene& scene, int owner) {
  Eigen::AlignedBox3d box;
  const Eigen::Isometry3d X_OW = scene.initial_world_poses()[owner].inverse();
  for (int j = owner; j < static_cast<int>(scene.nodes().size()); ++j) {
    const SceneNode& n = scene.node(j);
    if (!n.shape || scene.BodyOwner(j) != owner) continue;
    const Eigen::Isometry3d X_OS = X_OW * scene.initial_world_poses()[j];
    for (const Eigen::Vector3d& p : n.shape->Tessellate().vertices) box.extend(X_OS * p);
  }
  return box;
}

// Given principal moments must fit the body's mass and size. No mass distribution inside the
// body's bounding box has a moment above m d^2 (d its diagonal); a moment far below m r^2 (r the
// smallest half-extent) means mass concentrated at a point, which Bullet integrates into
// spinning blow-ups: a 1000 kg box with 1e-12 kg m^2 fell through the floor. A solid sphere has
// 0.4 m r^2, a thin rod about its axis far less than its other moments but still (r/2)^2 m.
void CheckGivenInertias(const Scene& scene) {
  for (int i = 0; i < static_cast<int>(scene.nodes().size()); ++i) {
    const SceneNode& n = scene.node(i);
    if (!n.body || !n.body->inertia_kgm2) continue;
    const Eigen::AlignedBox3d box = BodyBox(scene, i);
    if (box.isEmpty()) continue;
    const double m = n.body->mass_kg;
    const double r = 0.5 * box.sizes().minCoeff();
    const double lo = 1e-3 * m * r * r;
    const double hi = m * box.sizes().squaredNorm();
    const Eigen::Vector3d& I = *n.body->inertia_kgm2;
    if (I.minCoeff() < lo || I.maxCoeff() > hi) {
      throw InputError(n.file, n.line, n.name + ".body.inertia",
                       "expected principal moments in " + FormatRange(lo, hi, "kg m^2") +
                           " for a body of " + FormatNumber(m) + " kg whose shapes span " +
                           FormatNumber(box.sizes().x()) + " x " + FormatNumber(box.sizes().y()) +
                           " x " + FormatNumber(box.sizes().z()) + " m, found [" +
                           FormatNumber(I.x()) + ", " + FormatNumber(I.y()) + ", " +
                           FormatNumber(I.z()) + "]");
    }
  }
}

class SceneBuilder {
 public:
  SceneBuilder(Scene& scene, MeshCache& meshes) : scene_(scene), meshes_(meshes) {}

  void LoadRoot(const YamlNode& root) {
    if (!root.IsMap()) root.Fail("expected a scene map with 'nodes'");
    root.ExpectKeys({"name", "gravity", "nodes", "robots", "description"});
    scene_.set_name(root.GetString("name", "scene"));
    if (auto g = root.Find("gravity")) scene_.set_gravity(ReadGravity(*g));
    ReadNodeList(root.Get("nodes"), -1);
    if (auto robots = root.Find("robots")) {
      for (const YamlNode& r : robots->Elements()) ReadRobot(r);
    }
    CheckGivenInertias(scene_);
  }

  void PushFile(const std::string& file) { include_stack_.push_back(file); }

 private:
  void ReadNodeList(const YamlNode& list, int parent) {
    for (const YamlNode& entry : list.Elements()) {
      if (entry.IsMap() && entry.Has("include")) {
        entry.ExpectKeys({"include"});
        Include(entry.Get("include"), parent);
      } else {
        ReadNode(entry, parent);
      }
    }
  }

  void Include(const YamlNode& key, int parent) {
    const std::filesystem::path path = key.ResolvePath(key.AsString());
    std::error_code ec;
    const std::string canonical = std::filesystem::weakly_canonical(path, ec).string();
    if (std::find(include_stack_.begin(), include_stack_.end(), canonical) !=
        include_stack_.end()) {
      std::string chain;
      for (const auto& f : include_stack_) chain += f + " -> ";
      key.Fail("cyclic include: " + chain + canonical);
    }
    if (!std::filesystem::is_regular_file(path, ec)) {
      key.Fail("included file '" + path.string() + "' not found");
    }
    const YamlNode root = YamlNode::LoadFile(path);
    if (!root.IsMap()) root.Fail("expected an included scene part with 'nodes'");
    root.ExpectKeys({"nodes", "description"});
    include_stack_.push_back(canonical);
    ReadNodeList(root.Get("nodes"), parent);
    include_stack_.pop_back();
  }

  void ReadNode(const YamlNode& n, int parent) {
    if (!n.IsMap()) n.Fail("expected a node map with at least 'name'");
    n.ExpectKeys(
        {"name", "pose", "shape", "body", "look", "acoustic", "tags", "light", "children"});
    SceneNode node;
    const YamlNode name = n.Get("name");
    node.name = name.AsString();
    if (node.name.empty()) name.Fail("expected a non-empty node name");
    if (scene_.Find(node.name)) {
      const SceneNode& first = scene_.node(*scene_.Find(node.name));
      name.Fail("duplicate node name " + QuoteInput(node.name) + " (first defined at " +
                first.file + ":" + std::to_string(first.line) + ")");
    }
    node.parent = parent;
    node.file = n.file();
    node.line = n.line();
    if (auto pose = n.Find("pose")) node.X_PN = ReadPose(*pose);
    if (auto shape = n.Find("shape")) node.shape = ReadShape(*shape);
    if (auto body = n.Find("body")) node.body = ReadBody(*body, node.shape);
    if (auto look = n.Find("look")) node.look = ReadLook(*look);
    if (auto acoustic = n.Find("acoustic")) {
      const std::string text = acoustic->AsString();
      auto material = AcousticMaterialFromName(text);
      if (!material) {
        std::string names;
        for (const auto& m : AcousticMaterialNames()) names += (names.empty() ? "" : ", ") + m;
        acoustic->Fail("unknown acoustic material " + QuoteInput(text) +
                       " (expected one of: " + names + ")");
      }
      node.acoustic = *material;
    }
    if (auto tags = n.Find("tags")) {
      for (const YamlNode& t : tags->Elements()) node.tags.push_back(t.AsString());
    }
    if (auto light = n.Find("light")) node.light = ReadLight(*light);
    if (node.body && node.body->type == BodySpec::Type::kDynamic && !node.shape) {
      // a dynamic body may take its shape from attached children; check there is one
      bool child_shape = false;
      if (auto children = n.Find("children")) {
        for (const YamlNode& c : children->Elements()) {
          child_shape = child_shape || (c.IsMap() && c.Has("shape") && !c.Has("body"));
        }
      }
      if (!child_shape) n.Fail("a dynamic body needs a shape (its own or an attached child's)");
    }
    const int index = scene_.AddNode(std::move(node));
    if (auto children = n.Find("children")) ReadNodeList(*children, index);
  }

  Shape ReadShape(const YamlNode& s) {
    if (!s.IsMap() || s.size() != 1) {
      s.Fail("expected exactly one of box, sphere, cylinder, capsule, mesh");
    }
    s.ExpectKeys({"box", "sphere", "cylinder", "capsule", "mesh"});
    Shape shape;
    auto positive = [](const YamlNode& v) {
      const double x = v.AsDouble();
      if (x <= 0 || x > kMaxSizeM) {
        v.Fail("expected a size in (0, " + FormatNumber(kMaxSizeM) + "] m, found " +
               QuoteInput(v.AsString()));
      }
      return x;
    };
    if (auto box = s.Find("box")) {
      shape.kind = Shape::Kind::kBox;
      const auto e = box->Elements();
      if (e.size() != 3) box->Fail("expected [sx, sy, sz] in metres");
      shape.size = Eigen::Vector3d(positive(e[0]), positive(e[1]), positive(e[2]));
    } else if (auto sphere = s.Find("sphere")) {
      shape.kind = Shape::Kind::kSphere;
      shape.radius = positive(*sphere);
    } else if (auto cyl = s.Find("cylinder")) {
      shape.kind = Shape::Kind::kCylinder;
      cyl->ExpectKeys({"radius", "length"});
      shape.radius = positive(cyl->Get("radius"));
      shape.length = positive(cyl->Get("length"));
    } else if (auto cap = s.Find("capsule")) {
      shape.kind = Shape::Kind::kCapsule;
      cap->ExpectKeys({"radius", "length"});
      shape.radius = positive(cap->Get("radius"));
      shape.length = positive(cap->Get("length"));
    } else if (auto mesh = s.Find("mesh")) {
      shape.kind = Shape::Kind::kMesh;
      ReadMesh(*mesh, shape);
    }
    return shape;
  }

  void ReadMesh(const YamlNode& m, Shape& shape) {
    m.ExpectKeys({"file", "scale", "up_axis", "decomposition"});
    MeshImportOptions options;
    if (auto scale = m.Find("scale")) {
      if (scale->IsSequence()) {
        options.scale = scale->AsVector3();
      } else {
        options.scale.setConstant(scale->AsDouble());
      }
      if ((options.scale.array() == 0).any() ||
          options.scale.cwiseAbs().maxCoeff() > kMaxMeshScale) {
        scale->Fail("expected a non-zero scale within " +
                    FormatRange(-kMaxMeshScale, kMaxMeshScale, ""));
      }
    }
    if (auto up = m.Find("up_axis")) {
      const std::string a = up->AsString();
      if (a == "x") {
        options.up_axis = UpAxis::kX;
      } else if (a == "y") {
        options.up_axis = UpAxis::kY;
      } else if (a == "z") {
        options.up_axis = UpAxis::kZ;
      } else {
        up->Fail("expected x, y or z, found " + QuoteInput(a));
      }
    }
    const YamlNode file = m.Get("file");
    const std::filesystem::path path = file.ResolvePath(file.AsString());
    shape.mesh_file = path.string();
    try {
      shape.mesh = meshes_.Get(path, options);
      if (auto dec = m.Find("decomposition")) {
        const std::filesystem::path dpath = dec->ResolvePath(dec->AsString());
        try {
          for (auto& part : LoadMeshParts(dpath, options)) {
            shape.convex_parts.push_back(std::make_shared<const TriangleMesh>(std::move(part)));
          }
        } catch (const InputError& e) {
          dec->Fail("decomposition '" + dpath.string() + "': " + e.message());
        }
      }
    } catch (const InputError& e) {
      if (e.file() != path.string()) throw;
      file.Fail("mesh '" + path.string() + "': " + e.message());
    }
  }

  BodySpec ReadBody(const YamlNode& b, const std::optional<Shape>& shape) {
    b.ExpectKeys({"type", "mass", "inertia", "friction", "rolling_friction", "spinning_friction",
                  "restitution", "linear_damping", "angular_damping"});
    BodySpec body;
    const std::string type = b.GetString("type", "static");
    if (type == "static") {
      body.type = BodySpec::Type::kStatic;
    } else if (type == "dynamic") {
      body.type = BodySpec::Type::kDynamic;
    } else if (type == "kinematic") {
      body.type = BodySpec::Type::kKinematic;
    } else {
      b.Get("type").Fail("expected static, dynamic or kinematic, found " + QuoteInput(type));
    }
    if (auto mass = b.Find("mass")) {
      body.mass_kg = mass->AsDouble();
      if (body.mass_kg <= 0 || body.mass_kg > kMaxMassKg) {
        mass->Fail("expected a mass in (0, " + FormatNumber(kMaxMassKg) + "] kg, found " +
                   QuoteInput(mass->AsString()));
      }
      if (body.type != BodySpec::Type::kDynamic) {
        mass->Fail("only dynamic bodies have a mass (this body is " + type + ")");
      }
    } else if (body.type == BodySpec::Type::kDynamic) {
      b.Fail("a dynamic body needs a mass in kg");
    }
    if (auto inertia = b.Find("inertia")) {
      const Eigen::Vector3d I = inertia->AsVector3();
      if ((I.array() <= 0).any()) {
        inertia->Fail("expected positive principal moments [kg m^2], found [" +
                      FormatNumber(I.x()) + ", " + FormatNumber(I.y()) + ", " +
                      FormatNumber(I.z()) + "]");
      }
      // the principal moments of a rigid body obey the triangle inequality
      if (I.x() + I.y() < I.z() || I.y() + I.z() < I.x() || I.x() + I.z() < I.y()) {
        inertia->Fail("principal moments violate the triangle inequality");
      }
      body.inertia_kgm2 = I;
    }
    auto non_negative = [&b](const char* key, double fallback, double hi) {
      auto v = b.Find(key);
      return v ? v->AsDoubleIn(0.0, hi) : fallback;
    };
    body.friction = non_negative("friction", body.friction, 10.0);
    body.rolling_friction = non_negative("rolling_friction", body.rolling_friction, 1.0);
    body.spinning_friction = non_negative("spinning_friction", body.spinning_friction, 1.0);
    body.restitution = non_negative("restitution", body.restitution, 1.0);
    body.linear_damping = non_negative("linear_damping", body.linear_damping, 1.0);
    body.angular_damping = non_negative("angular_damping", body.angular_damping, 1.0);
    (void)shape;
    return body;
  }

  Look ReadLook(const YamlNode& l) {
    l.ExpectKeys({"rgb", "texture"});
    Look look;
    if (auto rgb = l.Find("rgb")) {
      look.rgb = rgb->AsVector3();
      if ((look.rgb.array() < 0).any() || (look.rgb.array() > 1).any()) {
        rgb->Fail("expected colour components in [0, 1]");
      }
    }
    if (auto tex = l.Find("texture")) {
      look.texture = tex->ResolvePath(tex->AsString());
      std::error_code ec;
      if (!std::filesystem::is_regular_file(look.texture, ec)) {
        tex->Fail("texture '" + look.texture.string() + "' not found");
      }
    }
    return look;
  }

  LightSpec ReadLight(const YamlNode& l) {
    l.ExpectKeys({"type", "intensity", "rgb"});
    LightSpec light;
    const std::string type = l.GetString("type", "point");
    if (type == "point") {
      light.type = LightSpec::Type::kPoint;
    } else if (type == "directional") {
      light.type = LightSpec::Type::kDirectional;
    } else {
      l.Get("type").Fail("expected point or directional, found " + QuoteInput(type));
    }
    if (auto i = l.Find("intensity")) light.intensity = i->AsDoubleIn(0.0, 1e6);
    if (auto rgb = l.Find("rgb")) {
      light.rgb = rgb->AsVector3();
      if ((light.rgb.array() < 0).any() || (light.rgb.array() > 1).any()) {
        rgb->Fail(
            "expected colour components in [0, 1] (the brightness is the intensity), found [" +
            FormatNumber(light.rgb.x()) + ", " + FormatNumber(light.rgb.y()) + ", " +
            FormatNumber(light.rgb.z()) + "]");
      }
    }
    return light;
  }

  void ReadRobot(const YamlNode& r) {
    r.ExpectKeys({"name", "urdf", "pose", "prefix", "sensors"});
    RobotPlacement robot;
    robot.name = r.GetString("name", "robot");
    const YamlNode urdf = r.Get("urdf");
    robot.urdf = urdf.ResolvePath(urdf.AsString());
    std::error_code ec;
    if (!std::filesystem::is_regular_file(robot.urdf, ec)) {
      urdf.Fail("URDF '" + robot.urdf.string() + "' not found");
    }
    if (auto pose = r.Find("pose")) robot.X_WB = ReadPose(*pose);
    robot.prefix = r.GetString("prefix", "");
    robot.description = std::make_shared<const RobotDescription>(
        LoadRobotDescription(robot.urdf, {robot.urdf.parent_path()}));
    if (auto sensors = r.Find("sensors"))
      robot.sensors = ReadRobotSensors(*sensors, *robot.description);
    robot.file = r.file();
    robot.line = r.line();
    for (const auto& other : scene_.robots()) {
      if (other.name == robot.name) r.Fail("duplicate robot name " + QuoteInput(robot.name));
    }
    const std::string prefix = robot.prefix;
    const auto description = robot.description;
    scene_.AddRobot(std::move(robot));
    AddRobotNodes(scene_, static_cast<int>(scene_.robots().size()) - 1, *description, prefix,
                  meshes_);
  }

  Scene& scene_;
  MeshCache& meshes_;
  std::vector<std::string> include_stack_;
};

}  // namespace

Scene LoadScene(const std::filesystem::path& path, MeshCache& meshes) {
  const YamlNode root = YamlNode::LoadFile(path);
  Scene scene;
  scene.set_file(path);
  SceneBuilder builder(scene, meshes);
  std::error_code ec;
  builder.PushFile(std::filesystem::weakly_canonical(path, ec).string());
  builder.LoadRoot(root);
  return scene;
}

Scene LoadSceneFromString(const std::string& text, const std::string& name, MeshCache& meshes) {
  const YamlNode root = YamlNode::LoadString(text, name);
  Scene scene;
  scene.set_file(name);
  SceneBuilder builder(scene, meshes);
  builder.LoadRoot(root);
  return scene;
}

}  // namespace kitchensim::sim
