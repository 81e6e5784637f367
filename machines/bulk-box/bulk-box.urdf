<?xml version="1.0"?>
<!-- Bulk compression box (machines/README.md): a closed-bottom steel box, inside 0.22 x 0.22 m
     and 0.3 m tall, and a pressing plate on a prismatic joint along z. Meshes in millimetres
     (scripts/make_meshes.py), hence scale 0.001. -->
<robot name="bulk-box">
  <!-- Root link, fixed: world frame. Floor top at z = 0, inner walls at x, y = +-0.11 m up to
       z = 0.3 m, 10 mm thick; open at the top. -->
  <link name="box">
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <mesh filename="../../meshes/bulk-box.stl" scale="0.001 0.001 0.001"/>
      </geometry>
    </collision>
  </link>
  <!-- Plate 0.218 x 0.218 x 0.01 m (1 mm clearance to each wall), its link frame on the
       bottom (pressing) face. -->
  <link name="plate">
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <mesh filename="../../meshes/bulk-plate.stl" scale="0.001 0.001 0.001"/>
      </geometry>
    </collision>
  </link>
  <!-- At position 0 the plate's pressing face is at z = 0.15 m; negative positions press
       down: the chamber under the plate is 0.15 m + position high. -->
  <joint name="plate_slide" type="prismatic">
    <parent link="box"/>
    <child link="plate"/>
    <origin xyz="0 0 0.15" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.14" upper="0.14" effort="100000" velocity="10"/>
  </joint>
</robot>
