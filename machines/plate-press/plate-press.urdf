<?xml version="1.0"?>
<!-- Plate press: a fixed base plate and a top plate sliding along z (machines/README.md).
     Meshes are in millimetres, hence scale 0.001. -->
<robot name="plate-press">
  <!-- Root link, fixed: world frame = base_plate frame. plate.stl spans x, y in [-50, 50] mm
       and z in [-5, 0] mm: the top surface is at z = 0. -->
  <link name="base_plate">
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <mesh filename="../../meshes/plate.stl" scale="0.001 0.001 0.001"/>
      </geometry>
    </collision>
  </link>

  <!-- The same plate turned over (half a turn about x): z in [0, 5] mm of the link frame,
       bottom surface at z = 0. -->
  <link name="top_plate">
    <collision>
      <origin xyz="0 0 0" rpy="3.141592653589793 0 0"/>
      <geometry>
        <mesh filename="../../meshes/plate.stl" scale="0.001 0.001 0.001"/>
      </geometry>
    </collision>
  </link>

  <!-- At position 0 the top plate's bottom surface is at z = 0.0035 m: a 3.5 mm stem lying at
       z = 1.75 mm just touches both plates. Negative positions close the gap. -->
  <joint name="top_plate_slide" type="prismatic">
    <parent link="base_plate"/>
    <child link="top_plate"/>
    <origin xyz="0 0 0.0035" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.0035" upper="0.05" effort="10000" velocity="1"/>
  </joint>
</robot>
