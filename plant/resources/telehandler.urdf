<?xml version="1.0"?>
<!--
  Rotating telehandler of the Manitou MRT 2260 class (about 22 m lift height,
  20 m reach, 6 t rated), as a 9-joint tree with the joint names of the paper.
  z up, x forward along the boom at zero slew. Dimensions and masses are
  plausible values for the class, not manufacturer data (docs/twin.md).
  The visuals (boxes and cylinders, for the browser view and URDF viewers)
  sit around each link's centre of mass; the cable and the hanging panel are
  drawn by the viewer, which knows their lengths at each instant.
  Positive luff raises the boom: its axis is -y.
-->
<robot name="telehandler_mrt2260">
  <material name="machine_yellow"><color rgba="0.93 0.62 0.08 1"/></material>
  <material name="steel"><color rgba="0.35 0.37 0.40 1"/></material>
  <material name="tyre"><color rgba="0.08 0.08 0.08 1"/></material>
  <material name="cab_glass"><color rgba="0.45 0.62 0.75 1"/></material>
  <material name="basket_rail"><color rgba="0.75 0.75 0.75 1"/></material>
  <material name="hook_red"><color rgba="0.80 0.12 0.10 1"/></material>

  <link name="base_link">
    <visual>
      <origin xyz="0 0 0.85" rpy="0 0 0"/>
      <geometry><box size="6.0 2.4 0.9"/></geometry>
      <material name="machine_yellow"/>
    </visual>
    <visual>
      <origin xyz="2.0 1.05 0.62" rpy="1.5708 0 0"/>
      <geometry><cylinder radius="0.62" length="0.55"/></geometry>
      <material name="tyre"/>
    </visual>
    <visual>
      <origin xyz="2.0 -1.05 0.62" rpy="1.5708 0 0"/>
      <geometry><cylinder radius="0.62" length="0.55"/></geometry>
      <material name="tyre"/>
    </visual>
    <visual>
      <origin xyz="-2.0 1.05 0.62" rpy="1.5708 0 0"/>
      <geometry><cylinder radius="0.62" length="0.55"/></geometry>
      <material name="tyre"/>
    </visual>
    <visual>
      <origin xyz="-2.0 -1.05 0.62" rpy="1.5708 0 0"/>
      <geometry><cylinder radius="0.62" length="0.55"/></geometry>
      <material name="tyre"/>
    </visual>
    <visual>
      <origin xyz="0 0 1.45" rpy="0 0 0"/>
      <geometry><cylinder radius="1.0" length="0.3"/></geometry>
      <material name="steel"/>
    </visual>
    <inertial>
      <origin xyz="0 0 0.8"/>
      <mass value="12000"/>
      <inertia ixx="12000" ixy="0" ixz="0" iyy="30000" iyz="0" izz="35000"/>
    </inertial>
  </link>

  <joint name="base_to_cylinder_joint" type="continuous">
    <parent link="base_link"/>
    <child link="cylinder_link"/>
    <origin xyz="0 0 1.6" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit effort="400000" velocity="0.2"/>
  </joint>
  <link name="cylinder_link">
    <visual>
      <origin xyz="-0.5 0 0.4" rpy="0 0 0"/>
      <geometry><box size="3.2 2.2 0.8"/></geometry>
      <material name="machine_yellow"/>
    </visual>
    <visual>
      <origin xyz="0.5 0.75 0.95" rpy="0 0 0"/>
      <geometry><box size="1.2 0.9 1.4"/></geometry>
      <material name="cab_glass"/>
    </visual>
    <visual>
      <origin xyz="-1.7 0 0.6" rpy="0 0 0"/>
      <geometry><box size="1.0 2.0 1.0"/></geometry>
      <material name="steel"/>
    </visual>
    <inertial>
      <origin xyz="-0.4 0 0.5"/>
      <mass value="5000"/>
      <inertia ixx="3500" ixy="0" ixz="-200" iyy="4500" iyz="0" izz="5500"/>
    </inertial>
  </link>

  <joint name="cylinder_to_arm1_joint" type="revolute">
    <parent link="cylinder_link"/>
    <child link="arm_link1"/>
    <origin xyz="-1.2 0 1.0" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-0.07" upper="1.40" effort="2500000" velocity="0.15"/>
  </joint>
  <link name="arm_link1">
    <visual>
      <origin xyz="3.3 0 0.05" rpy="0 0 0"/>
      <geometry><box size="7.0 0.70 0.60"/></geometry>
      <material name="machine_yellow"/>
    </visual>
    <inertial>
      <origin xyz="3.3 0 0.05"/>
      <mass value="1400"/>
      <inertia ixx="60" ixy="0" ixz="0" iyy="5100" iyz="0" izz="5100"/>
    </inertial>
  </link>

  <joint name="arm_link1_to_arm2_joint" type="prismatic">
    <parent link="arm_link1"/>
    <child link="arm_link2"/>
    <origin xyz="1.5 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="4.4" effort="300000" velocity="0.25"/>
  </joint>
  <link name="arm_link2">
    <visual>
      <origin xyz="3.0 0 0" rpy="0 0 0"/>
      <geometry><box size="6.0 0.60 0.50"/></geometry>
      <material name="machine_yellow"/>
    </visual>
    <inertial>
      <origin xyz="3.0 0 0"/>
      <mass value="700"/>
      <inertia ixx="25" ixy="0" ixz="0" iyy="2100" iyz="0" izz="2100"/>
    </inertial>
  </link>

  <joint name="arm_link2_to_arm3_joint" type="prismatic">
    <parent link="arm_link2"/>
    <child link="arm_link3"/>
    <origin xyz="1.4 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="4.4" effort="300000" velocity="0.25"/>
  </joint>
  <link name="arm_link3">
    <visual>
      <origin xyz="3.0 0 0" rpy="0 0 0"/>
      <geometry><box size="6.0 0.50 0.42"/></geometry>
      <material name="machine_yellow"/>
    </visual>
    <inertial>
      <origin xyz="3.0 0 0"/>
      <mass value="550"/>
      <inertia ixx="18" ixy="0" ixz="0" iyy="1650" iyz="0" izz="1650"/>
    </inertial>
  </link>

  <joint name="arm_link3_to_arm4_joint" type="prismatic">
    <parent link="arm_link3"/>
    <child link="arm_link4"/>
    <origin xyz="1.3 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="4.4" effort="300000" velocity="0.25"/>
  </joint>
  <link name="arm_link4">
    <visual>
      <origin xyz="3.2 0 0" rpy="0 0 0"/>
      <geometry><box size="6.4 0.42 0.34"/></geometry>
      <material name="machine_yellow"/>
    </visual>
    <inertial>
      <origin xyz="3.2 0 0"/>
      <mass value="420"/>
      <inertia ixx="12" ixy="0" ixz="0" iyy="1450" iyz="0" izz="1450"/>
    </inertial>
  </link>

  <joint name="arm_link4_to_armFork_joint" type="revolute">
    <parent link="arm_link4"/>
    <child link="armFork_link"/>
    <origin xyz="6.4 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.3" upper="1.3" effort="90000" velocity="0.3"/>
  </joint>
  <link name="armFork_link">
    <visual>
      <origin xyz="0.15 0 -0.2" rpy="0 0 0"/>
      <geometry><box size="0.25 1.2 0.9"/></geometry>
      <material name="steel"/>
    </visual>
    <visual>
      <origin xyz="0.7 0.4 -0.6" rpy="0 0 0"/>
      <geometry><box size="1.2 0.12 0.08"/></geometry>
      <material name="steel"/>
    </visual>
    <visual>
      <origin xyz="0.7 -0.4 -0.6" rpy="0 0 0"/>
      <geometry><box size="1.2 0.12 0.08"/></geometry>
      <material name="steel"/>
    </visual>
    <inertial>
      <origin xyz="0.3 0 -0.2"/>
      <mass value="320"/>
      <inertia ixx="40" ixy="0" ixz="0" iyy="35" iyz="0" izz="45"/>
    </inertial>
  </link>

  <joint name="basket_link_to_armFork_joint" type="revolute">
    <parent link="armFork_link"/>
    <child link="basket_link"/>
    <origin xyz="0.6 0 -0.4" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.14159" upper="3.14159" effort="40000" velocity="0.3"/>
  </joint>
  <link name="basket_link">
    <visual>
      <origin xyz="0.4 0 -0.45" rpy="0 0 0"/>
      <geometry><box size="1.4 1.1 0.12"/></geometry>
      <material name="steel"/>
    </visual>
    <visual>
      <origin xyz="0.4 0 0.05" rpy="0 0 0"/>
      <geometry><box size="1.4 1.1 0.05"/></geometry>
      <material name="basket_rail"/>
    </visual>
    <visual>
      <origin xyz="0.8 0 -0.15" rpy="0 0 0"/>
      <geometry><cylinder radius="0.12" length="0.7"/></geometry>
      <material name="steel"/>
    </visual>
    <inertial>
      <origin xyz="0.4 0 -0.3"/>
      <mass value="260"/>
      <inertia ixx="30" ixy="0" ixz="2" iyy="40" iyz="0" izz="35"/>
    </inertial>
  </link>

  <joint name="basket_crane_link_to_basket_link" type="revolute">
    <parent link="basket_link"/>
    <child link="basket_crane_link"/>
    <origin xyz="0.8 0 0.2" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-0.8" upper="1.2" effort="30000" velocity="0.2"/>
  </joint>
  <link name="basket_crane_link">
    <visual>
      <origin xyz="1.0 0 0" rpy="0 0 0"/>
      <geometry><box size="2.2 0.18 0.18"/></geometry>
      <material name="machine_yellow"/>
    </visual>
    <inertial>
      <origin xyz="1.0 0 0"/>
      <mass value="140"/>
      <inertia ixx="2" ixy="0" ixz="0" iyy="48" iyz="0" izz="48"/>
    </inertial>
  </link>

  <joint name="winch_link_to_basket_crane_link" type="prismatic">
    <parent link="basket_crane_link"/>
    <child link="winch_link"/>
    <origin xyz="2.0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 -1"/>
    <limit lower="0" upper="12" effort="20000" velocity="0.5"/>
  </joint>
  <link name="winch_link">
    <visual>
      <origin xyz="0 0 -0.2" rpy="0 0 0"/>
      <geometry><box size="0.25 0.25 0.35"/></geometry>
      <material name="hook_red"/>
    </visual>
    <inertial>
      <origin xyz="0 0 -0.2"/>
      <mass value="60"/>
      <inertia ixx="1.5" ixy="0" ixz="0" iyy="1.5" iyz="0" izz="0.8"/>
    </inertial>
  </link>
</robot>
