<?xml version="1.0"?>
<!-- Deliberately broken (bad-URDF test): the base plate's end tag is misspelt on line 10. -->
<robot name="malformed">
  <link name="base_plate">
    <collision>
      <geometry>
        <box size="0.1 0.1 0.005"/>
      </geometry>
    </collision>
  </lnik>
</robot>
