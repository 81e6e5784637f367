<?xml version="1.0"?>
<!-- Square baler at 1/4 scale (machines/README.md, README "Square baler"): a bale chamber
     0.09 m wide (y) and 0.115 m high (z), 1/4 of a small square baler's 0.36 x 0.46 m, along
     +x; a plunger on a prismatic joint along +x driven by a slider-crank (scenario motion,
     stroke 2 r = 0.175 m, 1/4 of 0.7 m); a fixed roof over the plunger's stroke (the feed
     opening is the region where the charges appear, scenario feed:); and a tension rail over
     the bale chamber hinged at the roof's end, pressed down at its far end by a cylinder
     (scenario motion {type: force} on the hinge: the cylinder's force x 0.2 m) so that it
     narrows the chamber by up to 30 mm at its end and holds the bale by friction. The floor
     and walls are URDF boxes, each its own link; the plunger and the rail
     are meshes in millimetres (scripts/make_meshes.py), hence scale 0.001. -->
<robot name="square-baler">
  <!-- Root link, fixed: world frame. Floor top at z = 0, from x = -0.25 to 0.575 m. -->
  <link name="floor">
    <collision>
      <origin xyz="0.1625 0 -0.005" rpy="0 0 0"/>
      <geometry><box size="0.825 0.11 0.01"/></geometry>
    </collision>
  </link>
  <!-- Side walls, inner faces at y = -0.045 and +0.045, 0.15 m high. -->
  <link name="wall_left">
    <collision><geometry><box size="0.825 0.01 0.15"/></geometry></collision>
  </link>
  <link name="wall_right">
    <collision><geometry><box size="0.825 0.01 0.15"/></geometry></collision>
  </link>
  <!-- Roof over the plunger's stroke, bottom face at z = 0.115, x from -0.25 to 0.175. -->
  <link name="roof">
    <collision><geometry><box size="0.425 0.09 0.01"/></geometry></collision>
  </link>
  <!-- Plunger 88 x 113 mm (1 mm clearance to each side wall, roof and floor), its link frame
       on the pressing face (x = 0 of the mesh). -->
  <link name="plunger">
    <inertial><mass value="20"/><inertia ixx="0.05" iyy="0.05" izz="0.05" ixy="0" ixz="0" iyz="0"/></inertial>
    <collision>
      <geometry><mesh filename="../../meshes/baler-plunger.stl" scale="0.001 0.001 0.001"/></geometry>
    </collision>
  </link>
  <!-- Tension rail: a flat bar 0.2 m long, 88 mm wide, 10 mm thick, its pressing (bottom)
       face at z = 0 of the link frame, from 1 mm behind the hinge (the link frame's origin)
       to 0.2 m; 2 kg, centred on the bar (URDF inertial). -->
  <link name="tension_rail">
    <inertial><origin xyz="0.1005 0 0.005"/><mass value="2"/><inertia ixx="0.006667" iyy="0.006667" izz="0.006667" ixy="0" ixz="0" iyz="0"/></inertial>
    <collision>
      <geometry><mesh filename="../../meshes/baler-rail.stl" scale="0.001 0.001 0.001"/></geometry>
    </collision>
  </link>
  <joint name="wall_left_mount" type="fixed">
    <parent link="floor"/><child link="wall_left"/>
    <origin xyz="0.1625 -0.05 0.075" rpy="0 0 0"/>
  </joint>
  <joint name="wall_right_mount" type="fixed">
    <parent link="floor"/><child link="wall_right"/>
    <origin xyz="0.1625 0.05 0.075" rpy="0 0 0"/>
  </joint>
  <joint name="roof_mount" type="fixed">
    <parent link="floor"/><child link="roof"/>
    <origin xyz="-0.0375 0 0.12" rpy="0 0 0"/>
  </joint>
  <!-- The crank drives the plunger from behind: the axis points into the chamber (+x). At
       position 0 the pressing face is at x = 0 (retracted, with the crank phase pi); at the
       front dead centre (position 2 r = 0.175 m) it is at x = 0.175. -->
  <joint name="plunger_crank" type="prismatic">
    <parent link="floor"/>
    <child link="plunger"/>
    <origin xyz="0 0 0.0575" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.001" upper="0.18" effort="100000" velocity="10"/>
  </joint>
  <!-- The rail's hinge at the roof's end (x = 0.175, z = 0.115), axis +y: at angle 0 the rail
       is level with the roof (the chamber at its full 0.115 m height); a positive angle turns
       its far end down, at most 0.15 rad (30 mm narrower at x = 0.375). -->
  <joint name="rail_cylinder" type="revolute">
    <parent link="floor"/>
    <child link="tension_rail"/>
    <origin xyz="0.175 0 0.115" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0" upper="0.15" effort="100000" velocity="10"/>
  </joint>
</robot>
