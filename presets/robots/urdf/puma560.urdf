<?xml version="1.0"?>
<!-- The Unimation PUMA 560 (six axes) as a URDF, from the standard
     Denavit-Hartenberg and dynamic parameters of P. Corke's Robotics Toolbox
     model mdl_puma560, which takes them from B. Armstrong, O. Khatib and
     J. Burdick, "The explicit dynamic model and inertial parameters of the
     PUMA 560 arm", IEEE ICRA 1986, pp. 510-518, and P. Corke and
     B. Armstrong-Helouvry, "A search for consensus among model parameters
     reported for the PUMA 560 robot", IEEE ICRA 1994, pp. 1608-1613.
     Each joint i turns link i about the z axis of DH frame i-1; the fixed
     joint "frame_i" places DH frame i (a_i along x, d_i along z, alpha_i
     about x), in which the toolbox gives link i's centre of mass r_i and
     its inertia about the centre of mass (products of inertia zero).
     Link 1's mass is not given (only its 0.35 kg m^2 about axis 1): the
     base frame is at the shoulder, so it does not move the others. Joint
     ranges: the toolbox's qlim; each limit's effort and velocity are
     placeholders that URDF requires (the robot file's limits are the ones
     FlexTune uses). The tool is FlexTune's, not the toolbox's: a 1 kg
     cylinder 40 mm in radius and 100 mm long on z6 from the wrist centre,
     whose end is the tool point (the chain to link dh6 is the toolbox's arm
     alone). Written by
     tools/robots/puma560_urdf.py: edit that, not this. -->
<robot name="puma560">
  <link name="base"/>
  <joint name="joint1" type="revolute">
    <parent link="base"/>
    <child link="link1"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.792527" upper="2.792527" effort="1000" velocity="10"/>
  </joint>
  <link name="link1"/>
  <joint name="frame1" type="fixed">
    <parent link="link1"/>
    <child link="dh1"/>
    <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
  </joint>
  <link name="dh1">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0"/>
      <inertia ixx="0" ixy="0" ixz="0" iyy="0.35" iyz="0" izz="0"/>
    </inertial>
  </link>
  <joint name="joint2" type="revolute">
    <parent link="dh1"/>
    <child link="link2"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.785398" upper="3.926991" effort="1000" velocity="10"/>
  </joint>
  <link name="link2"/>
  <joint name="frame2" type="fixed">
    <parent link="link2"/>
    <child link="dh2"/>
    <origin xyz="0.4318 0 0" rpy="0 0 0"/>
  </joint>
  <link name="dh2">
    <inertial>
      <origin xyz="-0.3638 0.006 0.2275" rpy="0 0 0"/>
      <mass value="17.4"/>
      <inertia ixx="0.13" ixy="0" ixz="0" iyy="0.524" iyz="0" izz="0.539"/>
    </inertial>
  </link>
  <joint name="joint3" type="revolute">
    <parent link="dh2"/>
    <child link="link3"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.926991" upper="0.785398" effort="1000" velocity="10"/>
  </joint>
  <link name="link3"/>
  <joint name="frame3" type="fixed">
    <parent link="link3"/>
    <child link="dh3"/>
    <origin xyz="0.0203 0 0.15005" rpy="-1.5707963267948966 0 0"/>
  </joint>
  <link name="dh3">
    <inertial>
      <origin xyz="-0.0203 -0.0141 0.07" rpy="0 0 0"/>
      <mass value="4.8"/>
      <inertia ixx="0.066" ixy="0" ixz="0" iyy="0.086" iyz="0" izz="0.0125"/>
    </inertial>
  </link>
  <joint name="joint4" type="revolute">
    <parent link="dh3"/>
    <child link="link4"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.919862" upper="2.967060" effort="1000" velocity="10"/>
  </joint>
  <link name="link4"/>
  <joint name="frame4" type="fixed">
    <parent link="link4"/>
    <child link="dh4"/>
    <origin xyz="0 0 0.4318" rpy="1.5707963267948966 0 0"/>
  </joint>
  <link name="dh4">
    <inertial>
      <origin xyz="0 0.019 0" rpy="0 0 0"/>
      <mass value="0.82"/>
      <inertia ixx="0.0018" ixy="0" ixz="0" iyy="0.0013" iyz="0" izz="0.0018"/>
    </inertial>
  </link>
  <joint name="joint5" type="revolute">
    <parent link="dh4"/>
    <child link="link5"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.745329" upper="1.745329" effort="1000" velocity="10"/>
  </joint>
  <link name="link5"/>
  <joint name="frame5" type="fixed">
    <parent link="link5"/>
    <child link="dh5"/>
    <origin xyz="0 0 0" rpy="-1.5707963267948966 0 0"/>
  </joint>
  <link name="dh5">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.34"/>
      <inertia ixx="0.0003" ixy="0" ixz="0" iyy="0.0004" iyz="0" izz="0.0003"/>
    </inertial>
  </link>
  <joint name="joint6" type="revolute">
    <parent link="dh5"/>
    <child link="link6"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-4.642576" upper="4.642576" effort="1000" velocity="10"/>
  </joint>
  <link name="link6"/>
  <joint name="frame6" type="fixed">
    <parent link="link6"/>
    <child link="dh6"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <link name="dh6">
    <inertial>
      <origin xyz="0 0 0.032" rpy="0 0 0"/>
      <mass value="0.09"/>
      <inertia ixx="0.00015" ixy="0" ixz="0" iyy="0.00015" iyz="0" izz="4e-05"/>
    </inertial>
  </link>
  <joint name="tool_mount" type="fixed">
    <parent link="dh6"/>
    <child link="tool"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/>
  </joint>
  <link name="tool">
    <inertial>
      <origin xyz="0 0 -0.05" rpy="0 0 0"/>
      <mass value="1.0"/>
      <inertia ixx="0.00123333" ixy="0" ixz="0" iyy="0.00123333" iyz="0" izz="0.0008"/>
    </inertial>
  </link>
</robot>
