# A kitchen: a chest with a drawer against the north wall, an open shelf against the west wall,
# the cabinet (with its door) against the east wall, the tea table in the middle of the room,
# the desk and the counter along the south wall. The tea can stands in the cabinet, the coffee
# can on the shelf, the tea box on the desk.
# Format: README.md, "Scene files". Poses: xyz (m), rpy (rad).
name: kitchen
robot:
  urdf: ridgeback_ur5e.urdf
  spheres: ridgeback_ur5e_spheres.yaml
  base: [0.4, 0.2, 0.0]
  arm: [0.0, -2.0, 2.2, -1.77, -1.5708, 0.0]
bounds: {min: [-2.5, -2.5], max: [3.5, 2.5]}
objects:
  - name: drawer_unit
    urdf: objects/drawer_unit.urdf
    pose: {xyz: [0.6, 2.2, 0.0], rpy: [0.0, 0.0, -1.5707963267948966]}
    joints: {drawer_joint: 0.0}
    articulated:
      joint: drawer_joint
      handle: drawer_handle
      open: 0.38          # m out: the place target "open_pose"
      closed: 0.0         # the place target "closed_pose"
      open_above: 0.3     # (open drawer_unit) holds above this (m)
      closed_below: 0.03  # (closed drawer_unit) holds below this (m)
    container:
      link: drawer        # the volume slides out with the drawer
      min: [-0.08, -0.25, 0.39]
      max: [0.22, 0.25, 0.55]
      opening: +z
  - name: shelf
    urdf: objects/open_shelf.urdf
    pose: {xyz: [-2.22, 0.0, 0.0], rpy: [0.0, 0.0, 1.5707963267948966]}
    container:
      min: [-0.38, -0.225, 0.05]
      max: [0.38, 0.205, 0.86]
      surfaces: [{height: 0.45, min: [-0.37, -0.2], max: [0.37, 0.2]}]
      opening: -y
  - name: cabinet
    urdf: objects/cabinet.urdf
    pose: {xyz: [3.1, 0.6, 0.0], rpy: [0.0, 0.0, 3.141592653589793]}
    joints: {door_joint: 0.0}
    articulated:
      joint: door_joint
      handle: handle
      open: 1.5708
      closed: 0.0
      open_above: 1.2
      closed_below: 0.08
    container:
      min: [-0.205, -0.38, 0.05]
      max: [0.225, 0.38, 0.86]
      surfaces: [{height: 0.45, min: [-0.2, -0.37], max: [0.2, 0.37]}]
  - name: tea_table
    urdf: objects/tea_table.urdf
    pose: {xyz: [0.2, -0.9, 0.0], rpy: [0.0, 0.0, 0.0]}
    support: {height: 0.45, min: [-0.35, -0.25], max: [0.35, 0.25]}
  - name: desk
    urdf: objects/desk.urdf
    pose: {xyz: [-1.2, -2.15, 0.0], rpy: [0.0, 0.0, 0.0]}
    support: {height: 0.74, min: [-0.6, -0.3], max: [0.6, 0.3]}
  - name: counter
    urdf: objects/desk.urdf
    pose: {xyz: [2.1, -2.15, 0.0], rpy: [0.0, 0.0, 0.0]}
    support: {height: 0.74, min: [-0.6, -0.3], max: [0.6, 0.3]}
  - name: tea_can
    urdf: objects/tea_can.urdf
    pose: {xyz: [3.07, 0.6, 0.51], rpy: [0.0, 0.0, 0.0]}
    movable: {half_height: 0.06, radius: 0.04}
  - name: coffee_can
    urdf: objects/tea_can.urdf
    pose: {xyz: [-2.27, 0.15, 0.51], rpy: [0.0, 0.0, 0.0]}
    movable: {half_height: 0.06, radius: 0.04}
  - name: tea_box
    urdf: objects/tea_box.urdf
    pose: {xyz: [-1.1, -2.0, 0.79], rpy: [0.0, 0.0, 0.3]}
    movable: {box: [0.14, 0.07, 0.10]}
walls:  # segments: centre (m), length (m), yaw (rad); 0.1 m thick about the centre line
  - {name: wall_north, center: [0.5, 2.55], length: 6.2, yaw: 0.0}
  - {name: wall_south, center: [0.5, -2.55], length: 6.2, yaw: 0.0}
  - {name: wall_west, center: [-2.55, 0.0], length: 5.2, yaw: 1.5707963267948966}
  - {name: wall_east, center: [3.55, 0.0], length: 5.2, yaw: 1.5707963267948966}
