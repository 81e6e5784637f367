<?xml version="1.0"?>
<!-- Mimic joints (URDF <mimic>): the top plate slides on top_plate_slide (driven by the
     scenario); side_plate_slide follows it with multiplier -2 and offset 1 mm, and
     far_plate_slide follows side_plate_slide (a chain) with multiplier 0.5 and offset 0.5 mm.
     All three plates are 10 cm thin slabs of plate.stl, far from the test stem. -->
<robot name="mimic-press">
  <link name="frame"/>
  <link name="top_plate">
    <collision>
      <origin xyz="0 0 0" rpy="3.141592653589793 0 0"/>
      <geometry><mesh filename="../../../meshes/plate.stl" scale="0.001 0.001 0.001"/></geometry>
    </collision>
  </link>
  <link name="side_plate">
    <collision>
      <geometry><mesh filename="../../../meshes/plate.stl" scale="0.001 0.001 0.001"/></geometry>
    </collision>
  </link>
  <link name="far_plate">
    <collision>
      <geometry><mesh filename="../../../meshes/plate.stl" scale="0.001 0.001 0.001"/></geometry>
    </collision>
  </link>
  <joint name="top_plate_slide" type="prismatic">
    <parent link="frame"/>
    <child link="top_plate"/>
    <origin xyz="0 0 0.0035" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.0035" upper="0.05" effort="10000" velocity="1"/>
  </joint>
  <joint name="side_plate_slide" type="prismatic">
    <parent link="frame"/>
    <child link="side_plate"/>
    <origin xyz="0.3 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 2"/>
    <limit lower="-0.05" upper="0.05" effort="10000" velocity="1"/>
    <mimic joint="plunger_slide" multiplier="-2" offset="0.001"/>
  </joint>
  <joint name="far_plate_slide" type="prismatic">
    <parent link="frame"/>
    <child link="far_plate"/>
    <origin xyz="-0.3 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.05" upper="0.05" effort="10000" velocity="1"/>
    <mimic joint="side_plate_slide" multiplier="0.5" offset="0.0005"/>
  </joint>
</robot>
