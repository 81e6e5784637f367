<?xml version="1.0"?>
<!-- Bad-URDF test: the top plate's mesh file (line 14) does not exist. -->
<robot name="missing-mesh">
  <link name="base_plate">
    <collision>
      <geometry>
        <mesh filename="../../../meshes/plate.stl" scale="0.001 0.001 0.001"/>
      </geometry>
    </collision>
  </link>
  <link name="top_plate">
    <collision>
      <geometry>
        <mesh filename="meshes/no-such-plate.stl" scale="0.001 0.001 0.001"/>
      </geometry>
    </collision>
  </link>
  <joint name="top_plate_slide" type="prismatic">
    <parent link="base_plate"/>
    <child link="top_plate"/>
    <origin xyz="0 0 0.0035" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.0035" upper="0.05" effort="10000" velocity="1"/>
  </joint>
</robot>
