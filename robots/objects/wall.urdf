<?xml version="1.0"?>
<!-- A straight wall segment 1 m long (x), 0.1 m thick, 2.5 m tall; scenes scale it by length. -->
<robot name="wall">
  <material name="white"><color rgba="0.95 0.95 0.95 0.4"/></material>
  <link name="wall">
    <inertial><mass value="100"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial>
    <visual><origin xyz="0 0 1.25"/><geometry><box size="1.0 0.1 2.5"/></geometry><material name="white"/></visual>
    <collision><origin xyz="0 0 1.25"/><geometry><box size="1.0 0.1 2.5"/></geometry></collision>
  </link>
</robot>
