#include "common/robot_description.h"

#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <map>
#include <mutex>
#include <set>

#include "common/csv.h"
#include "common/input_error.h"
#include "common/input_limits.h"
#include "common/message_text.h"
#include "common/urdf_attributes.h"
#include "common/xml_outline.h"

namespace kitchensim {

using internal::XmlElement;
using internal::XmlOutline;
namespace fs = std::filesystem;

const char* JointTypeName(JointType type) {
  switch (type) {
    case JointType::kFixed:
      return "fixed";
    case JointType::kRevolute:
      return "revolute";
    case JointType::kContinuous:
      return "continuous";
    case JointType::kPrismatic:
      return "prismatic";
  }
  return "?";
}

std::vector<fs::path> RosPackagePath() {
  std::vector<fs::path> out;
  const char* env = std::getenv("ROS_PACKAGE_PATH");
  if (!env) return out;
  std::stringstream entries(env);
  std::string entry;
  while (std::getline(entries, entry, ':')) {
    if (!entry.empty()) out.emplace_back(entry);
  }
  return out;
}

namespace {

// ROS finds a package anywhere below a ROS_PACKAGE_PATH entry: a folder of the package's name
// holding package.xml (or the older manifest.xml). Bounded, as rospack's crawl is in practice.
void FindPackageFolders(const fs::path& dir, const std::string& package, int depth,
                        std::vector<fs::path>& out) {
  std::error_code ec;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    if (!it->is_directory(ec)) continue;
    const fs::path& sub = it->path();
    if (sub.filename() == package &&
        (fs::exists(sub / "package.xml", ec) || fs::exists(sub / "manifest.xml", ec))) {
      out.push_back(sub);
    } else if (depth > 0 && sub.filename().string().front() != '.') {
      FindPackageFolders(sub, package, depth - 1, out);
    }
  }
}

}  // namespace

std::optional<fs::path> ResolveUrdfResource(const std::string& uri, const fs::path& urdf_folder,
                                            const std::vector<fs::path>& search_path,
                                            std::vector<fs::path>* tried) {
  std::vector<fs::path> candidates;
  constexpr std::string_view kPackage = "package://";
  constexpr std::string_view kFile = "file://";
  if (uri.rfind(kPackage, 0) == 0) {
    const std::string rest_of_uri = uri.substr(kPackage.size());
    const std::size_t slash = rest_of_uri.find('/');
    const std::string package = rest_of_uri.substr(0, slash);
    const fs::path rest =
        slash == std::string::npos ? fs::path() : fs::path(rest_of_uri.substr(slash + 1));
    // 1. the given search path (--package-path), then ROS_PACKAGE_PATH: NAME/REST in each, or
    //    REST when the entry is the package itself
    std::vector<fs::path> roots = search_path;
    const std::vector<fs::path> ros = RosPackagePath();
    roots.insert(roots.end(), ros.begin(), ros.end());
    for (const fs::path& dir : roots) {
      candidates.push_back(dir / package / rest);
      if (dir.filename() == package) candidates.push_back(dir / rest);
    }
    // 2. a package folder deeper below a ROS_PACKAGE_PATH entry
    for (const fs::path& dir : ros) {
      std::vector<fs::path> found;
      FindPackageFolders(dir, package, 3, found);
      for (const fs::path& f : found) candidates.push_back(f / rest);
    }
    // 3. the ROS layout NAME/urdf/robot.urdf: an ancestor of the URDF named NAME (a URDF named
    // without a folder is in the working directory; fs::absolute throws on an empty path)
    const fs::path folder = fs::absolute(urdf_folder.empty() ? fs::path(".") : urdf_folder);
    for (fs::path dir = folder; !dir.empty(); dir = dir.parent_path()) {
      if (dir.filename() == package) candidates.push_back(dir / rest);
      if (dir == dir.parent_path()) break;
    }
    // 4. PyBullet's fallback: what follows package:// (NAME/REST, as pybullet_data's
    //    package://meshes/... means it) relative to the URDF's folder and each of its parents,
    //    and REST in the URDF's folder
    for (fs::path dir = folder; !dir.empty(); dir = dir.parent_path()) {
      candidates.push_back(dir / rest_of_uri);
      if (dir == dir.parent_path()) break;
    }
    candidates.push_back(urdf_folder / rest);
  } else if (uri.rfind(kFile, 0) == 0) {
    candidates.emplace_back(uri.substr(kFile.size()));
  } else if (fs::path(uri).is_absolute()) {
    candidates.emplace_back(uri);
  } else {
    candidates.push_back(urdf_folder / uri);
    for (const fs::path& dir : search_path) candidates.push_back(dir / uri);
  }
  for (const fs::path& candidate : candidates) {
    std::error_code ec;
    if (fs::is_regular_file(candidate, ec)) return candidate.lexically_normal();
  }
  if (tried) {
    // each place once, in the order looked
    tried->clear();
    for (const fs::path& c : candidates) {
      const fs::path n = c.lexically_normal();
      if (std::find(tried->begin(), tried->end(), n) == tried->end()) tried->push_back(n);
    }
  }
  return std::nullopt;
}

namespace {

// Element lookups on the outline, so that errors can name the line urdfdom does not give.
class UrdfOutline {
 public:
  UrdfOutline(XmlOutline outline, std::string file)
      : outline_(std::move(outline)), file_(std::move(file)) {}

  const XmlOutline& outline() const { return outline_; }
  const std::string& file() const { return file_; }

  [[noreturn]] void Fail(int line, const std::string& key, const std::string& message) const {
    throw InputError(file_, line, key, message);
  }

  const XmlElement& Element(int index) const { return outline_.elements()[index]; }

  // The element's attribute, or an error naming the element's line.
  std::string Require(int index, std::string_view attribute, const std::string& key) const {
    const XmlElement& e = Element(index);
    auto value = e.Attribute(attribute);
    if (!value || value->empty()) {
      Fail(e.line, key, "<" + e.name + "> needs a '" + std::string(attribute) + "' attribute");
    }
    return *value;
  }

 private:
  XmlOutline outline_;
  std::string file_;
};

// urdfdom names the link or joint at fault in brackets ("... for Link [arm]"): the line of the
// element with that name, else the robot's.
int LineOfNamedElement(const XmlOutline& xml, const std::string& message) {
  const std::size_t open = message.find('[');
  const std::size_t close = open == std::string::npos ? open : message.find(']', open);
  if (close != std::string::npos) {
    const std::string name = message.substr(open + 1, close - open - 1);
    for (int child : xml.elements()[xml.root()].children) {
      if (xml.elements()[child].Attribute("name") == name) return xml.elements()[child].line;
    }
  }
  return xml.elements()[xml.root()].line;
}

// The rotational inertia of a rigid body is symmetric positive definite and its principal
// moments obey the triangle inequality (I1 + I2 >= I3: no mass distribution gives less).
// 0.1 % of slack lets files rounded to a few digits through.
void CheckInertia(const Eigen::Matrix3d& I, double mass, const UrdfOutline& u, int line,
                  const std::string& key) {
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(I);
  const Eigen::Vector3d moments = solver.eigenvalues();  // ascending
  const auto text = [&] {
    return FormatNumber(moments[0]) + ", " + FormatNumber(moments[1]) + ", " +
           FormatNumber(moments[2]);
  };
  if (mass > 0.0 && !(moments[0] > 0.0)) {
    u.Fail(line, key,
           "expected a positive definite inertia (all principal moments above 0 kg m^2), found "
           "principal moments " +
               text());
  }
  if (!(moments[0] >= 0.0)) {
    u.Fail(line, key, "expected principal moments of inertia >= 0 kg m^2, found " + text());
  }
  if (moments[0] + moments[1] < moments[2] * (1.0 - 1e-3)) {
    u.Fail(line, key,
           "the principal moments of inertia " + text() +
               " kg m^2 violate the triangle inequality (the two smaller must add up to at least "
               "the largest)");
  }
}

// Checks on the element skeleton that urdfdom either does not make or reports without a line.
void CheckStructure(const UrdfOutline& u) {
  const XmlOutline& xml = u.outline();
  const XmlElement& robot = u.Element(xml.root());
  if (robot.name != "robot") {
    u.Fail(robot.line, "", "expected the root element <robot>, found <" + robot.name + ">");
  }
  u.Require(xml.root(), "name", "robot.name");

  std::map<std::string, int> links;
  for (int index : xml.ChildrenNamed(xml.root(), "link")) {
    const std::string name = u.Require(index, "name", "link.name");
    auto [it, inserted] = links.emplace(name, index);
    if (!inserted) {
      u.Fail(u.Element(index).line, "link[" + name + "]",
             "a second link named '" + name + "' (the first is on line " +
                 std::to_string(u.Element(it->second).line) + ")");
    }
  }
  if (links.empty()) u.Fail(robot.line, "robot", "the robot has no <link>");
  // an <inertial> needs a mass and all six inertia entries (urdfdom rejects it otherwise)
  for (const auto& [name, index] : links) {
    const int inertial = xml.FirstChildNamed(index, "inertial");
    if (inertial < 0) continue;
    const std::string key = "link[" + name + "].inertial";
    const int mass = xml.FirstChildNamed(inertial, "mass");
    if (mass < 0) u.Fail(u.Element(inertial).line, key + ".mass", "<inertial> needs a <mass>");
    u.Require(mass, "value", key + ".mass.value");
    const int inertia = xml.FirstChildNamed(inertial, "inertia");
    if (inertia < 0) {
      u.Fail(u.Element(inertial).line, key + ".inertia", "<inertial> needs an <inertia>");
    }
    for (const char* entry : {"ixx", "ixy", "ixz", "iyy", "iyz", "izz"}) {
      u.Require(inertia, entry, key + ".inertia." + entry);
    }
  }

  static const std::set<std::string> kSupported = {"fixed", "revolute", "continuous", "prismatic"};
  std::set<std::string> joint_names;
  std::map<std::string, std::string> parent_joint_of;                 // child link -> joint
  std::map<std::string, std::pair<std::string, int>> parent_link_of;  // child -> parent, line
  for (int index : xml.ChildrenNamed(xml.root(), "joint")) {
    const std::string name = u.Require(index, "name", "joint.name");
    const std::string key = "joint[" + name + "]";
    const int line = u.Element(index).line;
    if (!joint_names.insert(name).second) u.Fail(line, key, "a second joint named '" + name + "'");
    const std::string type = u.Require(index, "type", key + ".type");
    if (!kSupported.count(type)) {
      u.Fail(line, key + ".type",
             "expected fixed, revolute, continuous or prismatic, found " + QuoteInput(type));
    }
    std::string parent_link;
    for (const char* role : {"parent", "child"}) {
      const int element = xml.FirstChildNamed(index, role);
      if (element < 0) u.Fail(line, key + "." + role, "joint '" + name + "' has no <" + role + ">");
      const std::string link = u.Require(element, "link", key + "." + role + ".link");
      if (!links.count(link)) {
        u.Fail(u.Element(element).line, key + "." + role,
               std::string(role) + " link '" + link + "' of joint '" + name +
                   "' is not a link of this robot");
      }
      if (std::string(role) == "parent") parent_link = link;
      if (std::string(role) == "child") {
        parent_link_of[link] = {parent_link, u.Element(element).line};
        auto [it, inserted] = parent_joint_of.emplace(link, name);
        if (!inserted) {
          u.Fail(u.Element(element).line, key + ".child",
                 "link '" + link + "' already has a parent through joint '" + it->second + "'");
        }
      }
    }
    // urdfdom needs velocity and effort on every <limit>, and a <limit> on these two types
    const int limit = xml.FirstChildNamed(index, "limit");
    if (limit < 0 && (type == "revolute" || type == "prismatic")) {
      u.Fail(line, key + ".limit", "a " + type + " joint needs a <limit>");
    }
    if (limit >= 0) {
      for (const char* attribute : {"velocity", "effort"}) {
        u.Require(limit, attribute, key + ".limit." + attribute);
      }
    }
  }

  // a loop anywhere (a joint from a link to itself, or links that are each other's parents
  // beside a root): urdfdom builds it of shared pointers that never free each other
  for (const auto& [start, index] : links) {
    std::string link = start;
    for (std::size_t steps = 0; parent_link_of.count(link); ++steps) {
      const auto& [parent, line] = parent_link_of.at(link);
      if (steps >= links.size()) {
        u.Fail(line, "joint[" + parent_joint_of.at(link) + "]",
               "the joints form a loop through link '" + link + "'");
      }
      link = parent;
    }
  }
  std::vector<std::string> roots;
  for (const auto& [name, index] : links) {
    if (!parent_joint_of.count(name)) roots.push_back(name);
  }
  if (roots.empty()) u.Fail(robot.line, "robot", "the joints form a loop: no link is the root");
  if (roots.size() > 1) {
    // report the link that appears later in the file: the earlier one is most likely the root
    const int second = std::max(links.at(roots[0]), links.at(roots[1]));
    const int first = std::min(links.at(roots[0]), links.at(roots[1]));
    u.Fail(u.Element(second).line, "link[" + u.Element(second).Attribute("name").value() + "]",
           "link is not connected to the root '" + u.Element(first).Attribute("name").value() +
               "': no joint has it as its child");
  }
}

Eigen::Isometry3d ToIsometry(const urdf::Pose& pose) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() =
      Eigen::Quaterniond(pose.rotation.w, pose.rotation.x, pose.rotation.y, pose.rotation.z)
          .normalized()
          .toRotationMatrix();
  X.translation() = Eigen::Vector3d(pose.position.x, pose.position.y, pose.position.z);
  return X;
}

// The line of the <mesh filename="uri"> element inside the link, for error messages.
int MeshLine(const UrdfOutline& u, int link_index, const std::string& uri) {
  const XmlOutline& xml = u.outline();
  for (const char* part : {"visual", "collision"}) {
    for (int p : xml.ChildrenNamed(link_index, part)) {
      const int geometry = xml.FirstChildNamed(p, "geometry");
      if (geometry < 0) continue;
      const int mesh = xml.FirstChildNamed(geometry, "mesh");
      if (mesh >= 0 && u.Element(mesh).Attribute("filename") == uri) return u.Element(mesh).line;
    }
  }
  return u.Element(link_index).line;
}

GeometryDescription ToGeometry(const urdf::Geometry& geometry, const urdf::Pose& origin,
                               const UrdfOutline& u, int link_index, const std::string& key,
                               const fs::path& folder, const std::vector<fs::path>& search_path) {
  GeometryDescription g;
  g.X_LG = ToIsometry(origin);
  switch (geometry.type) {
    case urdf::Geometry::BOX: {
      const auto& box = static_cast<const urdf::Box&>(geometry);
      g.shape = GeometryDescription::Shape::kBox;
      g.size = Eigen::Vector3d(box.dim.x, box.dim.y, box.dim.z);
      break;
    }
    case urdf::Geometry::SPHERE:
      g.shape = GeometryDescription::Shape::kSphere;
      g.size = Eigen::Vector3d(static_cast<const urdf::Sphere&>(geometry).radius, 0, 0);
      break;
    case urdf::Geometry::CYLINDER: {
      const auto& cylinder = static_cast<const urdf::Cylinder&>(geometry);
      g.shape = GeometryDescription::Shape::kCylinder;
      g.size = Eigen::Vector3d(cylinder.radius, cylinder.length, 0);
      break;
    }
    case urdf::Geometry::MESH: {
      const auto& mesh = static_cast<const urdf::Mesh&>(geometry);
      g.shape = GeometryDescription::Shape::kMesh;
      g.size = Eigen::Vector3d(mesh.scale.x, mesh.scale.y, mesh.scale.z);
      g.mesh_uri = mesh.filename;
      std::vector<fs::path> tried;
      auto file = ResolveUrdfResource(mesh.filename, folder, search_path, &tried);
      if (!file) {
        std::string looked;
        for (const fs::path& p : tried) looked += (looked.empty() ? "" : ", ") + p.string();
        const bool package = mesh.filename.rfind("package://", 0) == 0;
        u.Fail(MeshLine(u, link_index, mesh.filename), key + ".geometry.mesh.filename",
               "mesh file '" + mesh.filename + "' not found (looked for " + looked + ")" +
                   (package ? "; a package:// path is also looked for below --package-path "
                              "and ROS_PACKAGE_PATH"
                            : ""));
      }
      g.mesh_file = *file;
      break;
    }
  }
  return g;
}

// A mimic joint must follow a moving joint that is independent (chains of mimics are rare and
// would make q's meaning depend on resolution order).
void CheckMimics(const RobotDescription& robot, const UrdfOutline& u) {
  std::map<std::string, const JointDescription*> by_name;
  for (const JointDescription& joint : robot.joints) by_name[joint.name] = &joint;
  for (const JointDescription& joint : robot.joints) {
    if (joint.mimic_joint.empty()) continue;
    const std::string key = "joint[" + joint.name + "].mimic";
    auto it = by_name.find(joint.mimic_joint);
    if (it == by_name.end() || it->second->type == JointType::kFixed) {
      u.Fail(joint.line, key,
             "joint '" + joint.name + "' mimics '" + joint.mimic_joint +
                 "', which is not a moving joint of this robot");
    }
    if (!it->second->mimic_joint.empty()) {
      u.Fail(joint.line, key,
             "joint '" + joint.name + "' mimics '" + joint.mimic_joint +
                 "', which mimics another joint: follow the independent joint directly");
    }
  }
}

// Every link that moves must carry mass, its own or that of links welded to it by fixed joints.
void CheckMovingLinksHaveMass(const RobotDescription& robot, const UrdfOutline& u) {
  std::map<std::string, const LinkDescription*> link_by_name;
  for (const LinkDescription& link : robot.links) link_by_name[link.name] = &link;
  std::map<std::string, std::vector<const JointDescription*>> children;
  for (const JointDescription& joint : robot.joints) children[joint.parent_link].push_back(&joint);
  for (const JointDescription& joint : robot.joints) {
    if (joint.type == JointType::kFixed) continue;
    double mass = 0.0;
    std::vector<std::string> stack = {joint.child_link};
    while (!stack.empty()) {
      const std::string name = stack.back();
      stack.pop_back();
      const LinkDescription& link = *link_by_name.at(name);
      if (link.inertial) mass += link.inertial->mass;
      for (const JointDescription* child : children[name]) {
        if (child->type == JointType::kFixed) stack.push_back(child->child_link);
      }
    }
    if (!(mass > 0.0)) {
      const LinkDescription& link = *link_by_name.at(joint.child_link);
      u.Fail(link.line, "link[" + link.name + "].inertial",
             "link '" + link.name + "' moves (joint '" + joint.name + "' is " +
                 JointTypeName(joint.type) +
                 ") but has no <inertial> with positive mass, nor does any link fixed to it");
    }
  }
}

// What urdfdom said while parsing, through console_bridge: each message once (urdfdom repeats
// some for every visual), without the source file and line of urdfdom's own code that
// console_bridge's default printer adds. Errors that urdfdom recovers from are warnings to the
// user; when it rejects the file they say why.
struct UrdfdomMessages {
  std::vector<std::string> lines;
};

class CollectingHandler : public console_bridge::OutputHandler {
 public:
  explicit CollectingHandler(UrdfdomMessages& messages) : messages_(messages) {}
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level < console_bridge::CONSOLE_BRIDGE_LOG_WARN) return;
    std::string line = text;
    while (!line.empty() && (line.back() == '\n' || line.back() == ' ')) line.pop_back();
    std::vector<std::string>& lines = messages_.lines;
    if (std::find(lines.begin(), lines.end(), line) == lines.end()) lines.push_back(line);
  }

 private:
  UrdfdomMessages& messages_;
};

UrdfdomMessages ParseWithUrdfdom(const std::string& text, urdf::ModelInterfaceSharedPtr* model,
                                 std::string* reason) {
  UrdfdomMessages messages;
  CollectingHandler handler(messages);
  // console_bridge's handler is one per process: parses that overlap (episodes loading their
  // robots on several threads) take turns, so that each collects its own messages
  static std::mutex console_bridge_handler;
  const std::lock_guard<std::mutex> lock(console_bridge_handler);
  console_bridge::useOutputHandler(&handler);
  try {
    *model = urdf::parseURDF(text);
  } catch (const std::exception& e) {
    *reason = e.what();
  }
  console_bridge::restorePreviousOutputHandler();
  return messages;
}

// urdfdom's XML reader decodes a name otherwise than the text says (an '&' that starts no
// entity, bytes that are not UTF-8): its model has no element of the name kitchensim read
// (found by fuzz_urdf, as a null link dereferenced).
[[noreturn]] void NameReadDifferently(const UrdfOutline& u, int line, const std::string& what,
                                      const std::string& name) {
  u.Fail(line, what + ".name",
         "urdfdom reads the name " + QuoteInput(name) +
             " otherwise (write '&' as &amp; and use UTF-8 text)");
}

}  // namespace

RobotDescription LoadRobotDescription(const fs::path& urdf_file,
                                      const std::vector<fs::path>& search_path) {
  const std::string file = urdf_file.string();
  const std::string text = ReadInputFile(urdf_file, limits::kMaxTextBytes, "URDF");
  const UrdfOutline u(XmlOutline::Scan(text, file), file);
  CheckStructure(u);
  internal::CheckUrdfAttributes(u.outline(), file);

  urdf::ModelInterfaceSharedPtr model;
  std::string reason;
  const UrdfdomMessages messages = ParseWithUrdfdom(text, &model, &reason);
  if (!model) {
    // the exception's text, then what urdfdom logged (an error names the element at fault)
    for (const std::string& m : messages.lines) reason += (reason.empty() ? "" : "; ") + m;
    reason = reason.empty() ? "no reason given" : EscapeInput(reason, 200);
    u.Fail(LineOfNamedElement(u.outline(), reason), "",
           "urdfdom rejected the robot description: " + reason);
  }

  RobotDescription robot;
  robot.warnings = messages.lines;
  robot.name = model->getName();
  robot.file = urdf_file;
  robot.root_link = model->getRoot()->name;
  const fs::path folder = urdf_file.parent_path().empty() ? fs::path(".") : urdf_file.parent_path();

  // links in document order
  for (int index : u.outline().ChildrenNamed(u.outline().root(), "link")) {
    const std::string name = u.Element(index).Attribute("name").value();
    const urdf::LinkConstSharedPtr link = model->getLink(name);
    LinkDescription out;
    out.name = name;
    out.line = u.Element(index).line;
    if (!link) NameReadDifferently(u, out.line, "link", name);
    if (link->inertial) {
      const urdf::Inertial& i = *link->inertial;
      const Eigen::Isometry3d X_LI = ToIsometry(i.origin);
      Eigen::Matrix3d I_I;
      I_I << i.ixx, i.ixy, i.ixz, i.ixy, i.iyy, i.iyz, i.ixz, i.iyz, i.izz;
      InertialDescription inertial;
      inertial.mass = i.mass;
      inertial.p_LCm = X_LI.translation();
      inertial.I_Cm_L = X_LI.linear() * I_I * X_LI.linear().transpose();
      if (!(i.mass >= 0.0)) {
        u.Fail(out.line, "link[" + name + "].inertial.mass", "expected a mass >= 0 kg");
      }
      const int inertial_index = u.outline().FirstChildNamed(index, "inertial");
      const int inertia_index = u.outline().FirstChildNamed(inertial_index, "inertia");
      CheckInertia(I_I, i.mass, u, u.Element(inertia_index).line,
                   "link[" + name + "].inertial.inertia");
      out.inertial = inertial;
    }
    const std::string key = "link[" + name + "]";
    for (const urdf::VisualSharedPtr& visual : link->visual_array) {
      if (!visual || !visual->geometry) continue;
      VisualDescription v;
      v.geometry = ToGeometry(*visual->geometry, visual->origin, u, index, key + ".visual", folder,
                              search_path);
      v.material_name = visual->material_name;
      if (visual->material) {
        const urdf::Color& c = visual->material->color;
        v.rgba = Eigen::Vector4d(c.r, c.g, c.b, c.a);
      }
      out.visuals.push_back(std::move(v));
    }
    for (const urdf::CollisionSharedPtr& collision : link->collision_array) {
      if (!collision || !collision->geometry) continue;
      out.collisions.push_back(ToGeometry(*collision->geometry, collision->origin, u, index,
                                          key + ".collision", folder, search_path));
    }
    robot.links.push_back(std::move(out));
  }

  // joints in document order
  for (int index : u.outline().ChildrenNamed(u.outline().root(), "joint")) {
    const std::string name = u.Element(index).Attribute("name").value();
    const urdf::JointConstSharedPtr joint = model->getJoint(name);
    JointDescription out;
    out.name = name;
    out.line = u.Element(index).line;
    if (!joint) NameReadDifferently(u, out.line, "joint", name);
    out.parent_link = joint->parent_link_name;
    out.child_link = joint->child_link_name;
    out.X_PJ = ToIsometry(joint->parent_to_joint_origin_transform);
    switch (joint->type) {
      case urdf::Joint::REVOLUTE:
        out.type = JointType::kRevolute;
        break;
      case urdf::Joint::CONTINUOUS:
        out.type = JointType::kContinuous;
        break;
      case urdf::Joint::PRISMATIC:
        out.type = JointType::kPrismatic;
        break;
      default:
        out.type = JointType::kFixed;
        break;
    }
    const Eigen::Vector3d axis(joint->axis.x, joint->axis.y, joint->axis.z);
    if (out.type != JointType::kFixed) {
      if (!(axis.norm() > 1e-12)) {
        u.Fail(out.line, "joint[" + name + "].axis", "expected a non-zero axis");
      }
      out.axis_J = axis.normalized();
    }
    if (joint->limits) {
      out.limits.velocity = joint->limits->velocity;
      out.limits.effort = joint->limits->effort;
      if (out.type == JointType::kRevolute || out.type == JointType::kPrismatic) {
        out.limits.lower = joint->limits->lower;
        out.limits.upper = joint->limits->upper;
        if (!(out.limits.lower <= out.limits.upper)) {
          const int limit = u.outline().FirstChildNamed(index, "limit");
          u.Fail(u.Element(limit).line, "joint[" + name + "].limit",
                 "expected lower <= upper, found lower " + FormatDouble(out.limits.lower) +
                     " > upper " + FormatDouble(out.limits.upper));
        }
      }
    }
    if (joint->dynamics) {
      out.damping = joint->dynamics->damping;
      out.friction = joint->dynamics->friction;
    }
    if (joint->mimic && out.type != JointType::kFixed) {
      out.mimic_joint = joint->mimic->joint_name;
      out.mimic_multiplier = joint->mimic->multiplier;
      out.mimic_offset = joint->mimic->offset;
    }
    robot.joints.push_back(std::move(out));
  }
  CheckMimics(robot, u);
  CheckMovingLinksHaveMass(robot, u);
  return robot;
}

}  // namespace kitchensim
