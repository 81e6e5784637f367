<?xml version="1.0"?>
<!-- Plate press for two crossed layers of 3.5 mm stems, with BOTH plates on prismatic joints
     so both are load cells (Newton's third law: the sum of the link forces is minus the sum of
     the contact forces on the stems). plate.stl: 0.1 x 0.1 x 0.005 m, top face at z = 0,
     800 triangles per face (machines/README.md). -->
<robot name="two-layer-press">
  <link name="frame"/>

  <!-- Top surface at z = 0 of the world at position 0. -->
  <link name="bottom_plate">
    <collision>
      <geometry>
        <mesh filename="../../../meshes/plate.stl" scale="0.001 0.001 0.001"/>
      </geometry>
    </collision>
  </link>

  <!-- Turned over: bottom surface at z = 0 of the link frame. -->
  <link name="top_plate">
    <collision>
      <origin xyz="0 0 0" rpy="3.141592653589793 0 0"/>
      <geometry>
        <mesh filename="../../../meshes/plate.stl" scale="0.001 0.001 0.001"/>
      </geometry>
    </collision>
  </link>

  <joint name="bottom_plate_slide" type="prismatic">
    <parent link="frame"/>
    <child link="bottom_plate"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.01" upper="0.01" effort="10000" velocity="1"/>
  </joint>

  <!-- Bottom surface at z = 6.95 mm: two 3.5 mm layers (7 mm) start pressed by 0.05 mm. -->
  <joint name="top_plate_slide" type="prismatic">
    <parent link="frame"/>
    <child link="top_plate"/>
    <origin xyz="0 0 0.00695" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.007" upper="0.05" effort="10000" velocity="1"/>
  </joint>
</robot>
