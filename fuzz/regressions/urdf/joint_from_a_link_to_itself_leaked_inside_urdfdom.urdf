<?xml version="1.0"?>
<!--
Gener, SI units):
  base_line on the arm flange, z along the approach axis.
  hand        parallel-jf the model.
-->
<robot name="kitchen_robot">
  <material name="grey">
    <color rgba="0.55 0.57 0.6 1"/>
  </material>
  <material name="white">
   2 0.4 0.75 1"/>
  </material>
  <material name="rubber">
    <color rgba="0.1 0.1 0.1 1"/>
  </material>

  <!-- fixed torso: base on the floor, column, shelf carrying the arm -->
  <link name="base_link">
    <inertial>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <mass value="25"/>
      <inertia ixx="0.354167" ixy="0" ixz="0" iyy="0.354167" iyz="0" izz="0.666667"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <geometry><box size="0.4 0.4 0.1"/></geometry>
      <material name="dark"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>metry>
    </collision>
  </link>
  <joint name="torso_joint" type="fixed">
    <parent link="base_link"/>
    <child link="torso"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/>
  </joint>
  <link name="torso">
    <inertial>
      <origin xyz="0.0130769 -0.0138462 0.559231" rpy="0 0 0"/>
      <mass value="19.5"/>
      <inertia ixx="2.01845" ixy="0.0423692" ixz="-0.0282462" iyy="1.965" iyz="0.0299077" izz="0.312677"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.55" rpy="0 0 0"/>
  "0.17 -0.18 0.67" rpylimit 0  </visual>
    <collision>
      <origin xyz="0.17 -0.18 0.67" rpy="0 0 0"/>
      <geometry><box size="0.16 0.16 0.06"/></geometry>
    </collision>
  </link>

  <!-- 7-DoF arm -->
  <joint name="arm_mount_joint" type="fixed">
    <parent link="torso"/>
 ype="revolute">
 k1"/>
    <child link="arm_link2"/>
    <origin xyz="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.0943951023931953" upper="2.0943951023931953" velocity="1.71" effort="176"/>
    <dynamics damping="0.1" friction="0"/>
  </joint>
  <link name="arm_link2">
    <inertial>
      <origin xyz="0 0 0.09" rpy="0 0 0"/>
      <mass value="2.7"/>
      <inertia ixx="0.00972" ixy="0" ixz="0" iyy="0.00972" iyz="0" izz="0.00486"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.09" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.18"/></geometry>
      <material name="white"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.09" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.18"/></geometry>
    </collision>
  </link>
  <joint name="arm_joint3" type="revolute">
    <parent link="arm_link3"/>
    <child link="arm_link3"/>
    <origin xyz="0 0 0.18" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9670597283903604" upper="2.9670597283903604" velocity="1.75" effort="110"/>
    <dynamics damping="0.1" friction="0"/>
  </joint>
  <link name="arm_link3">
    <inertial>
      <origin xyz="0 0 0.1" rpy="0 0 0"/>
      <mass value="2.3"/>"2.3"/>
      <inertia ixx="0.00794937" ixy="0" ixz="0" iyy="0.00794937" iyz="0" izz="0.00347875"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.09" rpy="0 0 0"/>
   </visual>
    <collision>
 
      <geometry><box size="0.08 0.18 0.05"/></geometry>
    </collision>
  </link>

  <!-- parallel-jaoint>
  <link name="left_fing="0 0 0"/>
      <mass value="0.03"/>
      <inertia i/>

  <!--<mimic joint="j" multiplier="1" offset="0"/> pan-tilt head with stereo cameras and a microphone array -->
  <joint name="head_pan_joint" type="revolute">
    <parent link="torso"/>
    <child link="head_pan_link"/>
    <origin xyz="0 0 1.3" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.792526803190927" upper="2.792526803190927" velocity="2.5" effort="10"/>
    <dynamics damping="0.05" friction="0"/>
  </joint>
  <link name="head_pan_link">
    <inertial>
      <origin xyz="0 0 -0.1" rpy="0 0 0"/>
      <mass value="0.5"/>
      <inertia ixx="0.00346667" ixy="0" ixz="0" iyy="0.00346667" iyz="0" izz="0.0004"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.1" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.28"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.1" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.28"/></geometry>
    </collision>
  </link>
  <joint name="head_tilt_joint" type="revolute">
    <parent link="head_pan_link"/>
    <child link="head_link"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.6108652381980153" upper="1.2217304763960306" velocity="2.5" effort="10"/>
    <dynamics damping="0.05" friction="0"/>
  </joint>
  <link name="head_link">
    <inertial>
      <origin xyz="0.02 0 0.04" rpy="0 0 0"/>
      <mass value="1.2"/>
      <inertia ixx="0.00584" ixy="0" ixz="0" iyy="0.00244" iyz="0" izz="0.00628"/>
    </inertial>
    <visual>
      <origin xyz="0.02 0 0.04" rpy="0 0 0"/>
      <geometry><box size="0.12 0.22 0.1"/></geometry>
      <material name="white"/>
    </visual>
    <collision>
      <origin xyz="0.02 0 0.04" rpy="0 0 0"/>
      <geometry><box size="0.12 0.22 0.1"/></geometry>
    </collision>
  </link>
  <joint name="head_lefoint" type="fixed">
    <parent link="head_link"/>
    <child link="head_left"/>
    <origin xyz="0.085 0.05 0.04" rpy="-1.5707963267948966 0 -1.5707963267948966"/>
  </joint>
  <link name="head_left"/>
  <joint name="head_right_joint" type="fixed">
    <parent link="head_link"/>
    ë<child link="head_right"/>
    <origin xyz="0.085 -0.05 0.04" rpy="-1.5707963267948966 0 -1.5707963248966"/>
  </joint>
  <link name="head_right"/>
  <joint name="head_mics_joint" type="fixed">
    <parent link="head_link"/>
    <child link="head_mics"/>
    <origin xyz="0.02 0 0.095" rpy="0 0 0"/>
  </joint>
  <link name="head_mics"/>
</robot>
