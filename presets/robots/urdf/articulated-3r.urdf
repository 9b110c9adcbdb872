<?xml version="1.0"?>
<!-- A three-axis articulated arm that works against gravity: a waist about
     the vertical z axis, then a shoulder and an elbow about horizontal axes.
     Not a catalogue robot: FlexTune's own example, sized like a small
     payload arm, with every inertia computed from its stated shape:
       - column: a solid cylinder, 8 kg, radius 80 mm, 300 mm tall, on the
         waist axis; the shoulder axis at its top. I = m r^2 / 2 about its
         axis, m (3 r^2 + h^2) / 12 across.
       - upper arm: a uniform rod, 5 kg, 400 mm from the shoulder to the
         elbow, radius 40 mm. I = m L^2 / 12 across its length, m r^2 / 2
         along it.
       - forearm: a uniform rod, 2.5 kg, 350 mm from the elbow to the tool
         point, radius 30 mm.
     At q = 0 the arm is horizontal along x, the pose where gravity loads
     the shoulder and the elbow the most; positive shoulder and elbow angles
     raise it (their axes are -y). The joints' stiffness, damping, friction
     and limits, which a URDF does not hold, are the robot file's
     (articulated-3r.json). -->
<robot name="articulated-3r">
  <link name="base"/>
  <joint name="waist" type="revolute">
    <parent link="base"/>
    <child link="column"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.14159" upper="3.14159" effort="200" velocity="5"/>
  </joint>
  <link name="column">
    <inertial>
      <origin xyz="0 0 0.15" rpy="0 0 0"/>
      <mass value="8"/>
      <inertia ixx="0.0728" ixy="0" ixz="0" iyy="0.0728" iyz="0" izz="0.0256"/>
    </inertial>
  </link>
  <joint name="shoulder" type="revolute">
    <parent link="column"/>
    <child link="upper_arm"/>
    <origin xyz="0 0 0.3" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-1.5708" upper="1.5708" effort="200" velocity="5"/>
  </joint>
  <link name="upper_arm">
    <inertial>
      <origin xyz="0.2 0 0" rpy="0 0 0"/>
      <mass value="5"/>
      <inertia ixx="0.004" ixy="0" ixz="0" iyy="0.0666667" iyz="0" izz="0.0666667"/>
    </inertial>
  </link>
  <joint name="elbow" type="revolute">
    <parent link="upper_arm"/>
    <child link="forearm"/>
    <origin xyz="0.4 0 0" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-2.618" upper="2.618" effort="100" velocity="5"/>
  </joint>
  <link name="forearm">
    <inertial>
      <origin xyz="0.175 0 0" rpy="0 0 0"/>
      <mass value="2.5"/>
      <inertia ixx="0.001125" ixy="0" ixz="0" iyy="0.0255208" iyz="0" izz="0.0255208"/>
    </inertial>
  </link>
  <joint name="tool_mount" type="fixed">
    <parent link="forearm"/>
    <child link="tool"/>
    <origin xyz="0.35 0 0" rpy="0 0 0"/>
  </joint>
  <link name="tool"/>
</robot>
