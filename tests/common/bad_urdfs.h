#pragma once

// Broken URDF files shared by the library test (robot_description_test) and the command-line
// test (robot_command_test): each with the line, key and message the error must carry.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace kitchensim::testing_support {

struct BadUrdf {
  std::string name;          // test name
  std::string text;          // URDF content; empty: the file is not written (missing file)
  int line;                  // expected line, 0 when there is none
  std::string key;           // expected key
  std::string message_part;  // expected substring of the message
};

// A link with mass, for the valid parts of the broken files.
inline std::string MassiveLink(const std::string& name) {
  return "  <link name=\"" + name +
         "\"><inertial><mass value=\"1\"/><inertia ixx=\"0.01\" ixy=\"0\" ixz=\"0\" iyy=\"0.01\" "
         "iyz=\"0\" izz=\"0.01\"/></inertial></link>\n";
}

inline std::vector<BadUrdf> BadUrdfs() {
  return {
      {"MissingFile", "", 0, "", "not found"},
      {"BrokenXml",
       "<?xml version=\"1.0\"?>\n"
       "<robot name=\"broken\">\n"
       "  <link name=\"a\">\n"
       "    <inertial>\n"
       "      <mass value=\"1\"/>\n"
       "  </link>\n"
       "</robot>\n",
       6, "", "does not match <inertial> opened on line 4"},
      {"TruncatedXml", "<robot name=\"cut\">\n" + MassiveLink("a") + "  <joint name=\"j\" type=", 3,
       "", "not quoted"},
      // urdfdom builds a loop of shared pointers that never free each other (fuzz_urdf: a leak)
      {"AJointFromALinkToItself",
       "<robot name=\"r\">\n" + MassiveLink("base") + MassiveLink("arm") +
           "  <joint name=\"spin\" type=\"fixed\"><parent link=\"arm\"/><child "
           "link=\"arm\"/></joint>\n"
           "</robot>\n",
       4, "joint[spin]", "the joints form a loop through link 'arm'"},
      {"TwoLinksParentsOfEachOtherBesideTheRoot",
       "<robot name=\"r\">\n" + MassiveLink("base") + MassiveLink("a") + MassiveLink("b") +
           "  <joint name=\"ab\" type=\"fixed\"><parent link=\"a\"/><child link=\"b\"/></joint>\n"
           "  <joint name=\"ba\" type=\"fixed\"><parent link=\"b\"/><child link=\"a\"/></joint>\n"
           "</robot>\n",
       5, "joint[ab]", "the joints form a loop through link 'b'"},
      {"UnknownParentLink",
       "<robot name=\"r\">\n" + MassiveLink("base") + MassiveLink("arm") +
           "  <joint name=\"shoulder\" type=\"revolute\">\n"
           "    <parent link=\"torso\"/>\n"
           "    <child link=\"arm\"/>\n"
           "    <axis xyz=\"0 0 1\"/>\n"
           "    <limit lower=\"-1\" upper=\"1\" velocity=\"1\" effort=\"10\"/>\n"
           "  </joint>\n"
           "</robot>\n",
       5, "joint[shoulder].parent", "parent link 'torso' of joint 'shoulder' is not a link"},
      {"MissingInertialInAMovingLink",
       "<robot name=\"r\">\n" + MassiveLink("base") +
           "  <link name=\"finger\">\n"
           "    <visual><geometry><box size=\"0.01 0.01 0.05\"/></geometry></visual>\n"
           "  </link>\n"
           "  <joint name=\"slide\" type=\"prismatic\">\n"
           "    <parent link=\"base\"/>\n"
           "    <child link=\"finger\"/>\n"
           "    <axis xyz=\"0 1 0\"/>\n"
           "    <limit lower=\"0\" upper=\"0.04\" velocity=\"0.1\" effort=\"20\"/>\n"
           "  </joint>\n"
           "</robot>\n",
       3, "link[finger].inertial", "moves (joint 'slide' is prismatic) but has no <inertial>"},
      {"MeshNotFound",
       "<robot name=\"r\">\n"
       "  <link name=\"base\">\n"
       "    <visual>\n"
       "      <geometry>\n"
       "        <mesh filename=\"meshes/missing.obj\"/>\n"
       "      </geometry>\n"
       "    </visual>\n"
       "  </link>\n"
       "</robot>\n",
       5, "link[base].visual.geometry.mesh.filename", "mesh file 'meshes/missing.obj' not found"},
      {"PackageMeshNotFound",
       "<robot name=\"r\">\n" + MassiveLink("base") +
           "  <link name=\"tool\">\n"
           "    <collision><geometry><mesh filename=\"package://nope/tool.stl\"/></geometry>"
           "</collision>\n"
           "  </link>\n"
           "  <joint name=\"weld\" type=\"fixed\"><parent link=\"base\"/><child link=\"tool\"/>"
           "</joint>\n"
           "</robot>\n",
       4, "link[tool].collision.geometry.mesh.filename", "'package://nope/tool.stl' not found"},
      {"UnsupportedJointType",
       "<robot name=\"r\">\n" + MassiveLink("world") + MassiveLink("body") +
           "  <joint name=\"free\" type=\"floating\"><parent link=\"world\"/>"
           "<child link=\"body\"/></joint>\n"
           "</robot>\n",
       4, "joint[free].type", "found 'floating'"},
      {"DisconnectedLink",
       "<robot name=\"r\">\n" + MassiveLink("base") + MassiveLink("stray") + "</robot>\n", 3,
       "link[stray]", "not connected to the root 'base'"},
      {"RevoluteWithoutLimit",
       "<robot name=\"r\">\n" + MassiveLink("a") + MassiveLink("b") +
           "  <joint name=\"elbow\" type=\"revolute\"><parent link=\"a\"/><child link=\"b\"/>"
           "</joint>\n"
           "</robot>\n",
       4, "joint[elbow].limit", "needs a <limit>"},
      {"LowerAboveUpper",
       "<robot name=\"r\">\n" + MassiveLink("a") + MassiveLink("b") +
           "  <joint name=\"elbow\" type=\"revolute\"><parent link=\"a\"/><child link=\"b\"/>\n"
           "    <limit lower=\"1\" upper=\"-1\" velocity=\"1\" effort=\"1\"/>\n"
           "  </joint>\n"
           "</robot>\n",
       5, "joint[elbow].limit", "expected lower <= upper"},
      {"InertialWithoutInertia",
       "<robot name=\"r\">\n"
       "  <link name=\"a\">\n"
       "    <inertial>\n"
       "      <mass value=\"1\"/>\n"
       "    </inertial>\n"
       "  </link>\n"
       "</robot>\n",
       3, "link[a].inertial.inertia", "<inertial> needs an <inertia>"},
      {"MimicOfAnUnknownJoint",
       "<robot name=\"r\">\n" + MassiveLink("a") + MassiveLink("b") +
           "  <joint name=\"follower\" type=\"continuous\"><parent link=\"a\"/>"
           "<child link=\"b\"/><mimic joint=\"leader\"/></joint>\n"
           "</robot>\n",
       4, "joint[follower].mimic", "mimics 'leader', which is not a moving joint"},
      {"NotARobot", "<?xml version=\"1.0\"?>\n<sdf version=\"1.6\"/>\n", 2, "",
       "expected the root element <robot>, found <sdf>"},
      // numbers urdfdom would report only on its log, or accept (issue 18)
      {"NegativeInertia",
       "<robot name=\"r\">\n"
       "  <link name=\"a\"><inertial><mass value=\"1\"/>\n"
       "    <inertia ixx=\"-0.01\" ixy=\"0\" ixz=\"0\" iyy=\"0.01\" iyz=\"0\" izz=\"0.01\"/>\n"
       "  </inertial></link>\n"
       "</robot>\n",
       3, "link[a].inertial.inertia", "expected a positive definite inertia"},
      {"InertiaViolatingTheTriangleInequality",
       "<robot name=\"r\">\n"
       "  <link name=\"a\"><inertial><mass value=\"1\"/>\n"
       "    <inertia ixx=\"0.01\" ixy=\"0\" ixz=\"0\" iyy=\"0.01\" iyz=\"0\" izz=\"0.05\"/>\n"
       "  </inertial></link>\n"
       "</robot>\n",
       3, "link[a].inertial.inertia", "violate the triangle inequality"},
      {"OriginWithTwoNumbers",
       "<robot name=\"r\">\n"
       "  <link name=\"a\">\n"
       "    <visual><origin xyz=\"0 0\"/><geometry><box size=\"1 1 1\"/></geometry></visual>\n"
       "  </link>\n"
       "</robot>\n",
       3, "link[a].visual.origin.xyz", "expected 3 numbers in [-1000, 1000] m, found 2 values"},
      {"NotANumber",
       "<robot name=\"r\">\n"
       "  <link name=\"a\"><inertial><mass value=\"heavy\"/>\n"
       "    <inertia ixx=\"1\" ixy=\"0\" ixz=\"0\" iyy=\"1\" iyz=\"0\" izz=\"1\"/>\n"
       "  </inertial></link>\n"
       "</robot>\n",
       2, "link[a].inertial.mass.value", "found 'heavy'"},
      {"NanLimit",
       "<robot name=\"r\">\n" + MassiveLink("a") + MassiveLink("b") +
           "  <joint name=\"elbow\" type=\"revolute\"><parent link=\"a\"/><child link=\"b\"/>\n"
           "    <limit lower=\"nan\" upper=\"1\" velocity=\"1\" effort=\"1\"/>\n"
           "  </joint>\n"
           "</robot>\n",
       5, "joint[elbow].limit.lower", "found 'nan'"},
      {"NegativeBoxSize",
       "<robot name=\"r\">\n"
       "  <link name=\"a\">\n"
       "    <collision><geometry><box size=\"1 -1 1\"/></geometry></collision>\n"
       "  </link>\n"
       "</robot>\n",
       3, "link[a].collision.geometry.box.size", "above 0, found -1"},
      {"ColourAboveOne",
       "<robot name=\"r\">\n"
       "  <material name=\"red\"><color rgba=\"2 0 0 1\"/></material>\n" +
           MassiveLink("a") + "</robot>\n",
       2, "material[red].color.rgba", "expected 4 numbers in [0, 1], found 2"},
      {"NestedFiftyThousandDeep",
       "<robot name=\"r\">\n" + MassiveLink("a") +
           [] {
             std::string deep;
             for (int i = 0; i < 50000; ++i) deep += "<x>";
             for (int i = 0; i < 50000; ++i) deep += "</x>";
             return deep;
           }() +
           "\n</robot>\n",
       3, "nesting", "nested more than 100 levels deep"},
  };
}

// Writes the case into its own file under the test temp folder; returns its path.
inline std::filesystem::path WriteBadUrdf(const BadUrdf& bad, const std::string& folder) {
  const std::filesystem::path dir = std::filesystem::path(::testing::TempDir()) / folder;
  std::filesystem::create_directories(dir);
  const std::filesystem::path file = dir / (bad.name + ".urdf");
  std::filesystem::remove(file);
  if (!bad.text.empty()) std::ofstream(file) << bad.text;
  return file;
}

}  // namespace kitchensim::testing_support
