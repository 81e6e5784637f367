<?xml version="1.0"?>
<!-- Bulk compression box (machines/README.md): a closed-bottom steel box, inside 0.22 x 0.22 m
     and 0.3 m tall, and a pressing plate on a prismatic joint along z. The floor and the walls
     are URDF box primitives, each its own link (so the broadphase sees five thin slabs, not one
     box-sized bounding box around the whole bed); the plate is a mesh in millimetres
     (meshes/bulk-plate.stl, scripts/make_meshes.py), hence scale 0.001. -->
<robot name="bulk-box">
  <!-- Root link, fixed: world frame. Floor top at z = 0, 10 mm thick. -->
  <link name="floor">
    <collision>
      <origin xyz="0 0 -0.005" rpy="0 0 0"/>
      <geometry><box size="0.24 0.24 0.01"/></geometry>
    </collision>
  </link>
  <link name="wall_x_lo">
    <collision><geometry><box size="0.01 0.24 0.3"/></geometry></collision>
  </link>
  <link name="wall_x_hi">
    <collision><geometry><box size="0.01 0.24 0.3"/></geometry></collision>
  </link>
  <link name="wall_y_lo">
    <collision><geometry><box size="0.22 0.01 0.3"/></geometry></collision>
  </link>
  <link name="wall_y_hi">
    <collision><geometry><box size="0.22 0.01 0.3"/></geometry></collision>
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
  <!-- Inner wall faces at x = +-0.11 and y = +-0.11 m, from z = 0 to z = 0.3 m. -->
  <joint name="wall_x_lo_mount" type="fixed">
    <parent link="floor"/><child link="wall_x_lo"/>
    <origin xyz="-0.115 0 0.15" rpy="0 0 0"/>
  </joint>
  <joint name="wall_x_hi_mount" type="fixed">
    <parent link="floor"/><child link="wall_x_hi"/>
    <origin xyz="0.115 0 0.15" rpy="0 0 0"/>
  </joint>
  <joint name="wall_y_lo_mount" type="fixed">
    <parent link="floor"/><child link="wall_y_lo"/>
    <origin xyz="0 -0.115 0.15" rpy="0 0 0"/>
  </joint>
  <joint name="wall_y_hi_mount" type="fixed">
    <parent link="floor"/><child link="wall_y_hi"/>
    <origin xyz="0 0.115 0.15" rpy="0 0 0"/>
  </joint>
  <!-- At position 0 the plate's pressing face is at z = 0.035 m; negative positions press
       down: the chamber under the plate is 0.035 m + position high. -->
  <joint name="plate_slide" type="prismatic">
    <parent link="floor"/>
    <child link="plate"/>
    <origin xyz="0 0 0.035" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.033" upper="0.26" effort="100000" velocity="10"/>
  </joint>
</robot>
