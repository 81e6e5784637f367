<?xml version="1.0"?>
<!-- Square baler at full scale (machines/README.md, README "Square baler"): square-baler.urdf
     with every length x 4: chamber
     0.36 m wide (y) and 0.46 m high (z) along +x, plunger stroke 0.7 m (crank radius 0.35 m),
     the roof over the stroke, the tension rail (a 0.8 m bar hinged at the roof's end) narrowing the
     chamber by up to 0.12 m at its end; the meshes at scale 0.004 (millimetres x 4).
     Plunger 300 kg, rail 30 kg (URDF inertial). -->
<robot name="square-baler-full">
  <link name="floor">
    <collision>
      <origin xyz="0.65 0 -0.02" rpy="0 0 0"/>
      <geometry><box size="3.3 0.44 0.04"/></geometry>
    </collision>
  </link>
  <link name="wall_left">
    <collision><geometry><box size="3.3 0.04 0.6"/></geometry></collision>
  </link>
  <link name="wall_right">
    <collision><geometry><box size="3.3 0.04 0.6"/></geometry></collision>
  </link>
  <link name="roof">
    <collision><geometry><box size="1.7 0.36 0.04"/></geometry></collision>
  </link>
  <link name="plunger">
    <inertial><mass value="300"/><inertia ixx="0.05" iyy="0.05" izz="0.05" ixy="0" ixz="0" iyz="0"/></inertial>
    <collision>
      <geometry><mesh filename="../../meshes/baler-plunger.stl" scale="0.004 0.004 0.004"/></geometry>
    </collision>
  </link>
  <link name="tension_rail">
    <inertial><origin xyz="0.402 0 0.02"/><mass value="30"/><inertia ixx="1.6" iyy="1.6" izz="1.6" ixy="0" ixz="0" iyz="0"/></inertial>
    <collision>
      <geometry><mesh filename="../../meshes/baler-rail.stl" scale="0.004 0.004 0.004"/></geometry>
    </collision>
  </link>
  <joint name="wall_left_mount" type="fixed">
    <parent link="floor"/><child link="wall_left"/>
    <origin xyz="0.65 -0.2 0.3" rpy="0 0 0"/>
  </joint>
  <joint name="wall_right_mount" type="fixed">
    <parent link="floor"/><child link="wall_right"/>
    <origin xyz="0.65 0.2 0.3" rpy="0 0 0"/>
  </joint>
  <joint name="roof_mount" type="fixed">
    <parent link="floor"/><child link="roof"/>
    <origin xyz="-0.15 0 0.48" rpy="0 0 0"/>
  </joint>
  <joint name="plunger_crank" type="prismatic">
    <parent link="floor"/>
    <child link="plunger"/>
    <origin xyz="0 0 0.23" rpy="0 0 0"/>
    <axis xyz="4 0 0"/>
    <limit lower="-0.004" upper="0.72" effort="100000" velocity="10"/>
  </joint>
  <joint name="rail_cylinder" type="revolute">
    <parent link="floor"/>
    <child link="tension_rail"/>
    <origin xyz="0.7 0 0.46" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0" upper="0.15" effort="100000" velocity="10"/>
  </joint>
</robot>
