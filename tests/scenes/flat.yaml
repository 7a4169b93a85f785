# Another room (tests): the cabinet on the north wall facing south, two cans of one URDF,
# three supports, the desk turned along the west wall. URDFs from the package's robots/.
name: flat
robot:
  urdf: ridgeback_ur5e.urdf
  spheres: ridgeback_ur5e_spheres.yaml
  base: [0.0, 0.0, 0.0]
  arm: [0.0, -2.0, 2.2, -1.77, -1.5708, 0.0]
bounds: {min: [-2.5, -2.5], max: [3.5, 3.0]}
objects:
  - name: cabinet
    urdf: objects/cabinet.urdf
    pose: {xyz: [0.5, 2.6, 0.0], rpy: [0.0, 0.0, -1.5707963267948966]}
    joints: {door_joint: 0.0}
    articulated: {joint: door_joint, handle: handle, open: 1.5708, closed: 0.0, open_above: 1.2, closed_below: 0.08}
    container:
      min: [-0.205, -0.38, 0.05]
      max: [0.225, 0.38, 0.86]
      surfaces: [{height: 0.45, min: [-0.2, -0.37], max: [0.2, 0.37]}]
  - name: tea_table
    urdf: objects/tea_table.urdf
    pose: {xyz: [2.6, -1.6, 0.0], rpy: [0.0, 0.0, 0.5]}
    support: {height: 0.45, min: [-0.35, -0.25], max: [0.35, 0.25]}
  - name: desk
    urdf: objects/desk.urdf
    pose: {xyz: [-1.8, 0.5, 0.0], rpy: [0.0, 0.0, 1.5707963267948966]}
    support: {height: 0.74, min: [-0.6, -0.3], max: [0.6, 0.3]}
  - name: side_table
    urdf: objects/tea_table.urdf
    pose: {xyz: [2.8, 1.8, 0.0], rpy: [0.0, 0.0, 0.0]}
    support: {height: 0.45, min: [-0.35, -0.25], max: [0.35, 0.25]}
  - name: tea_can
    urdf: objects/tea_can.urdf
    pose: {xyz: [-1.8, 0.3, 0.80], rpy: [0.0, 0.0, 0.0]}
    movable: {half_height: 0.06, radius: 0.04}
  - name: coffee_can
    urdf: objects/tea_can.urdf
    pose: {xyz: [2.8, 1.8, 0.51], rpy: [0.0, 0.0, 0.0]}
    movable: {half_height: 0.06, radius: 0.04}
walls:
  - {name: wall_north, center: [0.5, 3.05], length: 6.2, yaw: 0.0}
  - {name: wall_south, center: [0.5, -2.55], length: 6.2, yaw: 0.0}
  - {name: wall_west, center: [-2.55, 0.25], length: 5.8, yaw: 1.5707963267948966}
  - {name: wall_east, center: [3.55, 0.25], length: 5.8, yaw: 1.5707963267948966}
