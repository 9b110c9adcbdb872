<?xml version="1.0"?>
<!-- The Adept Cobra S600's axes 1 and 2 (presets/robots/scara-s600.json) as a
     URDF: the geometry of section 2.3 and the masses, centre-of-mass
     distances and inertias about the centre of mass of Table 2. Both axes
     are vertical (z), so gravity loads neither joint. Only izz acts on links
     turning about z; ixx and iyy are placeholders that keep each inertia
     physical. The joints are continuous: the paper gives no joint range. The
     joints' stiffness, damping, friction and velocity limits, which a URDF
     does not hold, are the robot file's. -->
<robot name="scara-s600">
  <link name="base"/>
  <joint name="axis1" type="continuous">
    <parent link="base"/>
    <child link="link1"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <link name="link1">
    <inertial>
      <origin xyz="0.12 0 0" rpy="0 0 0"/>
      <mass value="12"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.082" iyz="0" izz="0.082"/>
    </inertial>
  </link>
  <joint name="axis2" type="continuous">
    <parent link="link1"/>
    <child link="link2"/>
    <origin xyz="0.324489 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <link name="link2">
    <inertial>
      <origin xyz="0.225 0 0" rpy="0 0 0"/>
      <mass value="6.21"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.212" iyz="0" izz="0.212"/>
    </inertial>
  </link>
  <joint name="tool_mount" type="fixed">
    <parent link="link2"/>
    <child link="tool"/>
    <origin xyz="0.275019 0 0" rpy="0 0 0"/>
  </joint>
  <link name="tool"/>
</robot>
