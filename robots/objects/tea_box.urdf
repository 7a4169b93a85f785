<?xml version="1.0"?>
<!-- A box of tea: 0.14 m long (x), 0.07 m wide (y), 0.10 m tall (z). Frame: at its centre. -->
<robot name="tea_box">
  <material name="red"><color rgba="0.7 0.2 0.2 1"/></material>
  <link name="tea_box">
    <inertial><mass value="0.25"/><inertia ixx="0.0003" ixy="0" ixz="0" iyy="0.0006" iyz="0" izz="0.0005"/></inertial>
    <visual><geometry><box size="0.14 0.07 0.10"/></geometry><material name="red"/></visual>
    <collision><geometry><box size="0.14 0.07 0.10"/></geometry></collision>
  </link>
</robot>
