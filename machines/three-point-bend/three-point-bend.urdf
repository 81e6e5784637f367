<?xml version="1.0"?>
<!-- Three-point bending: two fixed cylindrical supports 0.08 m apart and a loading nose
     sliding along z (machines/README.md). Cylinders of radius 5 mm and length 0.1 m, axes
     along y. The supports are an STL mesh (millimetres, scale 0.001); the nose is a URDF
     cylinder primitive. Each cylinder's link frame is on its axis, at mid-length. -->
<robot name="three-point-bend">
  <!-- Root link, no geometry: the world frame. -->
  <link name="frame"/>

  <!-- Cylinders are along local z; a quarter turn about x lays them along y. -->
  <link name="support_left">
    <collision>
      <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
      <geometry>
        <mesh filename="../../meshes/cylinder.stl" scale="0.001 0.001 0.001"/>
      </geometry>
    </collision>
  </link>

  <link name="support_right">
    <collision>
      <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
      <geometry>
        <mesh filename="../../meshes/cylinder.stl" scale="0.001 0.001 0.001"/>
      </geometry>
    </collision>
  </link>

  <link name="nose">
    <collision>
      <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
      <geometry>
        <cylinder radius="0.005" length="0.1"/>
      </geometry>
    </collision>
  </link>

  <!-- Support axes at x = -+0.04 m, z = -0.005 m: their tops are at z = 0. -->
  <joint name="support_left_mount" type="fixed">
    <parent link="frame"/>
    <child link="support_left"/>
    <origin xyz="-0.04 0 -0.005" rpy="0 0 0"/>
  </joint>

  <joint name="support_right_mount" type="fixed">
    <parent link="frame"/>
    <child link="support_right"/>
    <origin xyz="0.04 0 -0.005" rpy="0 0 0"/>
  </joint>

  <!-- Nose axis at z = 0.0085 m: its lowest point is at z = 0.0035 m at position 0, so a
       3.5 mm stem along x at z = 1.75 mm touches supports and nose. Negative positions push
       the nose down. -->
  <joint name="nose_slide" type="prismatic">
    <parent link="frame"/>
    <child link="nose"/>
    <origin xyz="0 0 0.0085" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.03" upper="0.05" effort="10000" velocity="1"/>
  </joint>
</robot>
