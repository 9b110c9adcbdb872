#!/usr/bin/env python3
# Writes presets/robots/urdf/puma560.urdf from the standard DH and dynamic
# parameters of Corke's Robotics Toolbox model mdl_puma560 (Armstrong,
# Khatib and Burdick 1986; Corke and Armstrong-Helouvry 1994), so that each
# number in the URDF can be traced to the tables below.
#   python3 tools/robots/puma560_urdf.py
from math import pi, radians
from pathlib import Path
dh = [  # a (m), d (m), alpha (rad)
    (0.0, 0.0, pi/2), (0.4318, 0.0, 0.0), (0.0203, 0.15005, -pi/2),
    (0.0, 0.4318, pi/2), (0.0, 0.0, -pi/2), (0.0, 0.0, 0.0)]
mass = [0.0, 17.4, 4.8, 0.82, 0.34, 0.09]
com = [(0, 0, 0), (-0.3638, 0.006, 0.2275), (-0.0203, -0.0141, 0.070), (0, 0.019, 0), (0, 0, 0), (0, 0, 0.032)]
inertia = [(0, 0.35, 0), (0.13, 0.524, 0.539), (0.066, 0.086, 0.0125), (1.8e-3, 1.3e-3, 1.8e-3), (0.3e-3, 0.4e-3, 0.3e-3), (0.15e-3, 0.15e-3, 0.04e-3)]
qlim_deg = [(-160, 160), (-45, 225), (-225, 45), (-110, 170), (-100, 100), (-266, 266)]
def g(x): return repr(float(x)) if x != 0 else "0"
out = ['<?xml version="1.0"?>',
'''<!-- The Unimation PUMA 560 (six axes) as a URDF, from the standard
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
     tools/robots/puma560_urdf.py: edit that, not this. -->''',
'<robot name="puma560">', '  <link name="base"/>']
parent = "base"
for i in range(6):
    n = i + 1
    lo, hi = qlim_deg[i]
    out += [f'  <joint name="joint{n}" type="revolute">', f'    <parent link="{parent}"/>', f'    <child link="link{n}"/>',
            '    <origin xyz="0 0 0" rpy="0 0 0"/>', '    <axis xyz="0 0 1"/>',
            f'    <limit lower="{radians(lo):.6f}" upper="{radians(hi):.6f}" effort="1000" velocity="10"/>', '  </joint>',
            f'  <link name="link{n}"/>']
    a, d, alpha = dh[i]
    out += [f'  <joint name="frame{n}" type="fixed">', f'    <parent link="link{n}"/>', f'    <child link="dh{n}"/>',
            f'    <origin xyz="{g(a)} 0 {g(d)}" rpy="{alpha!r} 0 0"/>' if alpha else f'    <origin xyz="{g(a)} 0 {g(d)}" rpy="0 0 0"/>',
            '  </joint>', f'  <link name="dh{n}">', '    <inertial>',
            f'      <origin xyz="{g(com[i][0])} {g(com[i][1])} {g(com[i][2])}" rpy="0 0 0"/>',
            f'      <mass value="{g(mass[i])}"/>',
            f'      <inertia ixx="{g(inertia[i][0])}" ixy="0" ixz="0" iyy="{g(inertia[i][1])}" iyz="0" izz="{g(inertia[i][2])}"/>',
            '    </inertial>', '  </link>']
    parent = f"dh{n}"
# FlexTune's tool, not the toolbox's: a 1 kg cylinder 40 mm in radius and
# 100 mm long on z6 from the wrist centre (its centre 50 mm out; I = m r^2 / 2
# about its axis, m (3 r^2 + h^2) / 12 across), its tool point at its end.
tool_mass, tool_radius, tool_length = 1.0, 0.04, 0.1
tool_axial = tool_mass * tool_radius**2 / 2
tool_across = tool_mass * (3 * tool_radius**2 + tool_length**2) / 12
out += ['  <joint name="tool_mount" type="fixed">', '    <parent link="dh6"/>', '    <child link="tool"/>',
        f'    <origin xyz="0 0 {tool_length!r}" rpy="0 0 0"/>', '  </joint>', '  <link name="tool">', '    <inertial>',
        f'      <origin xyz="0 0 {-tool_length / 2!r}" rpy="0 0 0"/>', f'      <mass value="{tool_mass!r}"/>',
        f'      <inertia ixx="{tool_across:.6g}" ixy="0" ixz="0" iyy="{tool_across:.6g}" iyz="0" izz="{tool_axial:.6g}"/>',
        '    </inertial>', '  </link>', '</robot>']
(Path(__file__).resolve().parents[2] / 'presets/robots/urdf/puma560.urdf').write_text("\n".join(out) + "\n")
