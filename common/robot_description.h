#pragma once

#include <Eigen/Geometry>
#include <filesystem>
#include <limits>
#include <optional>
#include <string>
#include <vector>

namespace kitchensim {

/// The joint kinds kitchensim models. URDF's `floating` and `planar` are rejected on load.
enum class JointType { kFixed, kRevolute, kContinuous, kPrismatic };

/// "fixed", "revolute", "continuous" or "prismatic".
const char* JointTypeName(JointType type);

/// Position (rad or m), velocity (rad/s or m/s) and effort (N m or N) limits of one joint.
/// Continuous joints have infinite position limits; URDF velocity or effort 0 means "not given"
/// in many real files and is kept as 0 (the caller decides what a zero limit means).
struct JointLimits {
  double lower = -std::numeric_limits<double>::infinity();
  double upper = std::numeric_limits<double>::infinity();
  double velocity = std::numeric_limits<double>::infinity();
  double effort = std::numeric_limits<double>::infinity();
};

/// A primitive or mesh shape placed in its link frame L.
struct GeometryDescription {
  enum class Shape { kBox, kSphere, kCylinder, kMesh };
  Shape shape = Shape::kBox;
  /// Box: edge lengths x, y, z. Sphere: (radius, 0, 0). Cylinder (axis along its z): (radius,
  /// length, 0). Mesh: the scale along x, y, z. Metres.
  Eigen::Vector3d size = Eigen::Vector3d::Zero();
  std::string mesh_uri;             ///< the filename as written in the URDF (meshes only)
  std::filesystem::path mesh_file;  ///< the resolved, existing file (meshes only)
  Eigen::Isometry3d X_LG = Eigen::Isometry3d::Identity();  ///< geometry frame G in link L
};

struct VisualDescription {
  GeometryDescription geometry;
  std::string material_name;            ///< may be empty
  std::optional<Eigen::Vector4d> rgba;  ///< colour in [0, 1], when the URDF gives one
};

/// Mass properties of a link: mass (kg), centre of mass Cm in the link frame L (m), and the
/// rotational inertia about Cm expressed in L (kg m^2; URDF's inertial rotation already applied).
struct InertialDescription {
  double mass = 0.0;
  Eigen::Vector3d p_LCm = Eigen::Vector3d::Zero();
  Eigen::Matrix3d I_Cm_L = Eigen::Matrix3d::Zero();
};

struct LinkDescription {
  std::string name;
  int line = 0;  ///< line of the link element in the URDF file
  std::optional<InertialDescription> inertial;
  std::vector<VisualDescription> visuals;
  std::vector<GeometryDescription> collisions;
};

struct JointDescription {
  std::string name;
  int line = 0;  ///< line of the joint element in the URDF file
  JointType type = JointType::kFixed;
  std::string parent_link;
  std::string child_link;
  /// The joint frame J (which coincides with the child link frame at zero position) in the
  /// parent link frame P.
  Eigen::Isometry3d X_PJ = Eigen::Isometry3d::Identity();
  Eigen::Vector3d axis_J = Eigen::Vector3d::UnitX();  ///< unit axis in J (URDF's default is x)
  JointLimits limits;
  double damping = 0.0;   ///< N m s/rad or N s/m
  double friction = 0.0;  ///< N m or N
  /// A mimic joint follows another: position = multiplier * position(mimic_joint) + offset.
  /// Empty for an independent joint. The followed joint is a moving joint that mimics none.
  std::string mimic_joint;
  double mimic_multiplier = 1.0;
  double mimic_offset = 0.0;  ///< rad or m
};

/// A URDF robot as read and checked: everything the kinematic model and the simulator need,
/// with mesh paths resolved. Loaded once, immutable, shareable across threads.
struct RobotDescription {
  std::string name;
  std::filesystem::path file;            ///< the URDF file it came from
  std::string root_link;                 ///< the one link that is no joint's child
  std::vector<LinkDescription> links;    ///< in document order
  std::vector<JointDescription> joints;  ///< in document order
  /// What urdfdom warned about while parsing, each once, without urdfdom's source lines (the
  /// command that loads the robot prints them).
  std::vector<std::string> warnings;
};

/// The entries of $ROS_PACKAGE_PATH (colon-separated), in order; none when it is unset.
std::vector<std::filesystem::path> RosPackagePath();

/// Resolves a resource URI from a URDF: `package://NAME/REST`, `file://ABS`, an absolute path
/// or a path relative to the URDF's folder. `package://NAME/REST` is looked for, in order:
///   1. as ENTRY/NAME/REST for each entry of `search_path` (--package-path), then of
///      ROS_PACKAGE_PATH (or ENTRY/REST when the entry is the package folder NAME itself);
///   2. in a folder NAME with a package.xml up to three levels below a ROS_PACKAGE_PATH entry;
///   3. as ANCESTOR/REST for every ancestor of the URDF named NAME (NAME/urdf/robot.urdf);
///   4. as PyBullet does: NAME/REST relative to the URDF's folder and each of its parents
///      (pybullet_data's `package://meshes/link0.obj` next to its meshes/ folder), then
///      URDF_FOLDER/REST.
/// Relative paths are tried against the URDF's folder, then each search-path entry.
/// @return the first existing file, or nullopt with `tried` filled with every place looked,
///         each once, in order.
std::optional<std::filesystem::path> ResolveUrdfResource(
    const std::string& uri, const std::filesystem::path& urdf_folder,
    const std::vector<std::filesystem::path>& search_path,
    std::vector<std::filesystem::path>* tried = nullptr);

/// Reads and checks a URDF file.
///
/// Checks beyond urdfdom's: one root link; every joint's parent and child exist; no link has two
/// parents; joint types are fixed, revolute, continuous or prismatic; revolute and prismatic
/// limits satisfy lower <= upper; a mimic joint follows an existing moving joint that is not a
/// mimic itself; every link that moves has mass (its own inertial or, as real
/// URDFs often do, an inertial on a link fixed to it); every mesh file exists.
/// @param search_path folders where `package://` and relative URIs are also looked for.
/// @throws InputError naming the file, the line of the element at fault and a key such as
///         `joint[elbow].parent` for a missing or unreadable file, malformed XML, and every
///         failed check above.
RobotDescription LoadRobotDescription(const std::filesystem::path& urdf_file,
                                      const std::vector<std::filesystem::path>& search_path = {});

}  // namespace kitchensim
