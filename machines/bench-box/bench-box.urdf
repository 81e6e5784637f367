<?xml version="1.0"?>
<!-- Bench box (bench/README.md): an open box of steel plates, 0.2 x 0.2 m inside, 0.4 m tall,
     and a top plate that presses the stem bed, on a prismatic joint along z. URDF box
     primitives only (12 triangles each). Every plate is its own link, so the broadphase sees
     five thin slabs instead of one box-sized AABB around the whole bed. -->
<robot name="bench-box">
  <!-- Root link, fixed: world frame. Floor top surface at z = 0, inside x, y in [-0.1, 0.1]. -->
  <link name="floor">
    <collision>
      <origin xyz="0 0 -0.005" rpy="0 0 0"/>
      <geometry><box size="0.22 0.22 0.01"/></geometry>
    </collision>
  </link>
  <link name="wall_x_lo">
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.01 0.22 0.4"/></geometry>
    </collision>
  </link>
  <link name="wall_x_hi">
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.01 0.22 0.4"/></geometry>
    </collision>
  </link>
  <link name="wall_y_lo">
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.2 0.01 0.4"/></geometry>
    </collision>
  </link>
  <link name="wall_y_hi">
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.2 0.01 0.4"/></geometry>
    </collision>
  </link>
  <!-- Top plate: 0.198 x 0.198 x 0.01 m, its link frame on the bottom face (z = 0). -->
  <link name="plate">
    <collision>
      <origin xyz="0 0 0.005" rpy="0 0 0"/>
      <geometry><box size="0.198 0.198 0.01"/></geometry>
    </collision>
  </link>

  <!-- Walls: inner faces at x = +-0.1 and y = +-0.1, from z = 0 to z = 0.4. -->
  <joint name="wall_x_lo_mount" type="fixed">
    <parent link="floor"/><child link="wall_x_lo"/>
    <origin xyz="-0.105 0 0.2" rpy="0 0 0"/>
  </joint>
  <joint name="wall_x_hi_mount" type="fixed">
    <parent link="floor"/><child link="wall_x_hi"/>
    <origin xyz="0.105 0 0.2" rpy="0 0 0"/>
  </joint>
  <joint name="wall_y_lo_mount" type="fixed">
    <parent link="floor"/><child link="wall_y_lo"/>
    <origin xyz="0 -0.105 0.2" rpy="0 0 0"/>
  </joint>
  <joint name="wall_y_hi_mount" type="fixed">
    <parent link="floor"/><child link="wall_y_hi"/>
    <origin xyz="0 0.105 0.2" rpy="0 0 0"/>
  </joint>
  <!-- At position 0 the plate's bottom face is at z = 0.2 m; negative positions press down. -->
  <joint name="plate_slide" type="prismatic">
    <parent link="floor"/><child link="plate"/>
    <origin xyz="0 0 0.2" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.2" upper="0.1" effort="100000" velocity="10"/>
  </joint>
</robot>
