<?xml version="1.0"?>
<!--
  Spherical RRP arm of the ME460 project #3 report (fig. 1.1 and 1.2).

  All values SI: metres, kilograms, newtons, N*m, rad/s, m/s.
  Frames at home (theta1 = theta2 = 0, s3 = s3_max): x along the arm, z up.

  theta1  revolute about the world z axis through the base point O;
  theta2  revolute at height d1 about -y, so that positive theta2 raises the tip;
  s3      prismatic along the arm, measured from R2 to the tip P, in [a2, s3_max].

  Each link is a solid cylinder of radius `radius` (inertia from that shape); the
  centre of mass is at the link's midpoint. Quasi-static efforts do not depend on
  the inertia tensors, only on the masses and the centres of mass.
-->
<robot name="rrp" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:arg name="d1" default="0.125"/>
  <xacro:arg name="s3_max" default="0.125"/>
  <xacro:arg name="a2" default="0"/>
  <xacro:arg name="m1" default="7.5"/>
  <xacro:arg name="m2" default="5"/>
  <xacro:arg name="m3" default="3"/>
  <xacro:arg name="radius" default="0.01"/>
  <xacro:arg name="effort_theta1" default="20"/>
  <xacro:arg name="effort_theta2" default="20"/>
  <xacro:arg name="effort_s3" default="100"/>
  <xacro:arg name="velocity_theta1" default="1"/>
  <xacro:arg name="velocity_theta2" default="1"/>
  <xacro:arg name="velocity_s3" default="0.1"/>

  <!-- The dimensions and masses are read with xacro.arg() rather than $(arg ...): the same
       file then also renders with SymPy symbols for these args (rrp_pin.symbolic), while
       the xacro command line and string args work as before. -->
  <xacro:property name="d1" value="${xacro.arg('d1')}"/>
  <xacro:property name="s3_max" value="${xacro.arg('s3_max')}"/>
  <xacro:property name="a2" value="${xacro.arg('a2')}"/>
  <xacro:property name="r" value="$(arg radius)"/>
  <xacro:property name="m1" value="${xacro.arg('m1')}"/>
  <xacro:property name="m2" value="${xacro.arg('m2')}"/>
  <xacro:property name="m3" value="${xacro.arg('m3')}"/>

  <!-- Solid cylinder of mass m and length `length` whose axis is the link's x axis. -->
  <xacro:macro name="cylinder_inertial" params="m length xyz">
    <inertial>
      <origin xyz="${xyz}" rpy="0 0 0"/>
      <mass value="${m}"/>
      <inertia ixx="${m * r**2 / 2}" ixy="0" ixz="0"
               iyy="${m * (3 * r**2 + length**2) / 12}" iyz="0"
               izz="${m * (3 * r**2 + length**2) / 12}"/>
    </inertial>
  </xacro:macro>

  <material name="base_grey"><color rgba="0.35 0.35 0.38 1"/></material>
  <material name="link1_blue"><color rgba="0.12 0.40 0.80 1"/></material>
  <material name="link2_orange"><color rgba="0.95 0.55 0.10 1"/></material>
  <material name="link3_green"><color rgba="0.15 0.65 0.30 1"/></material>

  <link name="base">
    <visual>
      <origin xyz="0 0 ${-r / 2}" rpy="0 0 0"/>
      <geometry><cylinder radius="${3 * r}" length="${r}"/></geometry>
      <material name="base_grey"/>
    </visual>
  </link>

  <joint name="theta1" type="revolute">
    <parent link="base"/>
    <child link="link1"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="${-pi}" upper="${pi}"
           effort="$(arg effort_theta1)" velocity="$(arg velocity_theta1)"/>
  </joint>

  <!-- Link 1: the column from O up to R2. Its inertial frame has z along the column,
       so the cylinder formula is written here with the axis on z. -->
  <link name="link1">
    <inertial>
      <origin xyz="0 0 ${d1 / 2}" rpy="0 0 0"/>
      <mass value="${m1}"/>
      <inertia ixx="${m1 * (3 * r**2 + d1**2) / 12}" ixy="0" ixz="0"
               iyy="${m1 * (3 * r**2 + d1**2) / 12}" iyz="0"
               izz="${m1 * r**2 / 2}"/>
    </inertial>
    <visual>
      <origin xyz="0 0 ${d1 / 2}" rpy="0 0 0"/>
      <geometry><cylinder radius="${r}" length="${d1}"/></geometry>
      <material name="link1_blue"/>
    </visual>
  </link>

  <joint name="theta2" type="revolute">
    <parent link="link1"/>
    <child link="link2"/>
    <origin xyz="0 0 ${d1}" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="${-pi / 2}" upper="${pi / 2}"
           effort="$(arg effort_theta2)" velocity="$(arg velocity_theta2)"/>
  </joint>

  <!-- Link 2: the fixed arm segment of length a2 from R2 (fig. 1.2a); with a2 = 0 it
       is the joint housing at R2 and carries its mass there (fig. 1.2b). -->
  <link name="link2">
    <xacro:cylinder_inertial m="${m2}" length="${a2}" xyz="${a2 / 2} 0 0"/>
    <visual>
      <origin xyz="0 0 0" rpy="${pi / 2} 0 0"/>
      <geometry><cylinder radius="${1.5 * r}" length="${3 * r}"/></geometry>
      <material name="link2_orange"/>
    </visual>
    <xacro:if value="${a2 > 0}">
      <visual>
        <origin xyz="${a2 / 2} 0 0" rpy="0 ${pi / 2} 0"/>
        <geometry><cylinder radius="${1.2 * r}" length="${a2}"/></geometry>
        <material name="link2_orange"/>
      </visual>
    </xacro:if>
  </link>

  <joint name="s3" type="prismatic">
    <parent link="link2"/>
    <child link="link3"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="${a2}" upper="${s3_max}"
           effort="$(arg effort_s3)" velocity="$(arg velocity_s3)"/>
  </joint>

  <!-- Link 3: the sliding rod of length s3_max whose far end is the tip P; its frame
       sits at P, so its centre of mass is s3_max / 2 behind it. -->
  <link name="link3">
    <xacro:cylinder_inertial m="${m3}" length="${s3_max}" xyz="${-s3_max / 2} 0 0"/>
    <visual>
      <origin xyz="${-s3_max / 2} 0 0" rpy="0 ${pi / 2} 0"/>
      <geometry><cylinder radius="${0.8 * r}" length="${s3_max}"/></geometry>
      <material name="link3_green"/>
    </visual>
  </link>

  <joint name="tip_joint" type="fixed">
    <parent link="link3"/>
    <child link="tip"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>

  <link name="tip"/>
</robot>
