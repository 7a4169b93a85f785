<?xml version="1.0"?>
<!--
  A chest of one drawer: 0.50 m deep (x), 0.60 m wide (y), 0.65 m tall. Frame: on the floor at
  the centre of the footprint; the front faces +x. The drawer slides out along +x on the
  prismatic drawer_joint (0 closed, 0.40 m out), its box open at the top (a scene says so with
  `container: {link: drawer, opening: +z}`); the handle is a horizontal bar on its front.
-->
<robot name="drawer_unit">
  <material name="wood"><color rgba="0.62 0.5 0.36 1"/></material>
  <material name="metal"><color rgba="0.8 0.8 0.85 1"/></material>
  <link name="drawer_unit">
    <inertial><mass value="25"/><inertia ixx="2" ixy="0" ixz="0" iyy="2" iyz="0" izz="2"/></inertial>
    <visual name="base"><origin xyz="0 0 0.18"/><geometry><box size="0.5 0.6 0.36"/></geometry><material name="wood"/></visual>
    <collision name="base"><origin xyz="0 0 0.18"/><geometry><box size="0.5 0.6 0.36"/></geometry></collision>
    <visual name="top"><origin xyz="0 0 0.635"/><geometry><box size="0.5 0.6 0.03"/></geometry><material name="wood"/></visual>
    <collision name="top"><origin xyz="0 0 0.635"/><geometry><box size="0.5 0.6 0.03"/></geometry></collision>
    <visual name="left"><origin xyz="0 -0.29 0.49"/><geometry><box size="0.5 0.02 0.26"/></geometry><material name="wood"/></visual>
    <collision name="left"><origin xyz="0 -0.29 0.49"/><geometry><box size="0.5 0.02 0.26"/></geometry></collision>
    <visual name="right"><origin xyz="0 0.29 0.49"/><geometry><box size="0.5 0.02 0.26"/></geometry><material name="wood"/></visual>
    <collision name="right"><origin xyz="0 0.29 0.49"/><geometry><box size="0.5 0.02 0.26"/></geometry></collision>
    <visual name="back"><origin xyz="-0.24 0 0.49"/><geometry><box size="0.02 0.56 0.26"/></geometry><material name="wood"/></visual>
    <collision name="back"><origin xyz="-0.24 0 0.49"/><geometry><box size="0.02 0.56 0.26"/></geometry></collision>
  </link>
  <link name="drawer">
    <inertial><mass value="3"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial>
    <!-- the front first: the MPC keeps the base off the moving link's first shape -->
    <visual name="front"><origin xyz="0.24 0 0.49"/><geometry><box size="0.02 0.54 0.25"/></geometry><material name="wood"/></visual>
    <collision name="front"><origin xyz="0.24 0 0.49"/><geometry><box size="0.02 0.54 0.25"/></geometry></collision>
    <visual name="floor"><origin xyz="0.065 0 0.38"/><geometry><box size="0.33 0.54 0.02"/></geometry><material name="wood"/></visual>
    <collision name="floor"><origin xyz="0.065 0 0.38"/><geometry><box size="0.33 0.54 0.02"/></geometry></collision>
    <visual name="left"><origin xyz="0.065 -0.26 0.47"/><geometry><box size="0.33 0.02 0.16"/></geometry><material name="wood"/></visual>
    <collision name="left"><origin xyz="0.065 -0.26 0.47"/><geometry><box size="0.33 0.02 0.16"/></geometry></collision>
    <visual name="right"><origin xyz="0.065 0.26 0.47"/><geometry><box size="0.33 0.02 0.16"/></geometry><material name="wood"/></visual>
    <collision name="right"><origin xyz="0.065 0.26 0.47"/><geometry><box size="0.33 0.02 0.16"/></geometry></collision>
    <visual name="back"><origin xyz="-0.09 0 0.47"/><geometry><box size="0.02 0.5 0.16"/></geometry><material name="wood"/></visual>
    <collision name="back"><origin xyz="-0.09 0 0.47"/><geometry><box size="0.02 0.5 0.16"/></geometry></collision>
  </link>
  <joint name="drawer_joint" type="prismatic">
    <parent link="drawer_unit"/><child link="drawer"/><origin xyz="0 0 0"/><axis xyz="1 0 0"/>
    <limit lower="0.0" upper="0.4" effort="50" velocity="0.15"/>
  </joint>
  <link name="drawer_handle">
    <inertial><mass value="0.1"/><inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/></inertial>
    <visual><geometry><box size="0.02 0.16 0.02"/></geometry><material name="metal"/></visual>
    <collision><geometry><box size="0.02 0.16 0.02"/></geometry></collision>
  </link>
  <joint name="drawer_handle_joint" type="fixed">
    <parent link="drawer"/><child link="drawer_handle"/><origin xyz="0.29 0 0.50"/>
  </joint>
</robot>
