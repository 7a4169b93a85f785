# The experiment of Fig. 6: a room with a cabinet, a tea table, a desk, and a tea can inside
# the closed cabinet. Format: see README.md, "Scene files". Poses: xyz (m), rpy (rad).
name: household
robot:
  urdf: ridgeback_ur5e.urdf
  spheres: ridgeback_ur5e_spheres.yaml
  base: [1.0, 0.0, 0.0]
  arm: [0.0, -2.0, 2.2, -1.77, -1.5708, 0.0]
bounds: {min: [-1.5, -3.0], max: [5.0, 3.0]}
objects:
  - name: cabinet
    urdf: objects/cabinet.urdf
    pose: {xyz: [4.6, 0.0, 0.0], rpy: [0.0, 0.0, 3.141592653589793]}
    joints: {door_joint: 0.0}
    articulated:
      joint: door_joint
      handle: handle
      open: 1.5708        # the place target "open_pose" (rad)
      closed: 0.0         # the place target "closed_pose" (rad)
      open_above: 1.2     # the fact (open cabinet) holds above this value (rad)
      closed_below: 0.08  # the fact (closed cabinet) holds below this value (rad)
    container:
      # interior volume in the cabinet frame (m); (inside ?o cabinet) when the object's
      # centre is within it
      min: [-0.205, -0.38, 0.05]
      max: [0.225, 0.38, 0.86]
      surfaces: [{height: 0.45, min: [-0.2, -0.37], max: [0.2, 0.37]}]
  - name: tea_table
    urdf: objects/tea_table.urdf
    pose: {xyz: [2.2, -1.9, 0.0], rpy: [0.0, 0.0, 0.0]}
    support: {height: 0.45, min: [-0.35, -0.25], max: [0.35, 0.25]}
  - name: desk
    urdf: objects/desk.urdf
    pose: {xyz: [1.8, 2.35, 0.0], rpy: [0.0, 0.0, 0.0]}
    support: {height: 0.74, min: [-0.6, -0.3], max: [0.6, 0.3]}
  - name: tea_can
    urdf: objects/tea_can.urdf
    pose: {xyz: [4.57, 0.0, 0.51], rpy: [0.0, 0.0, 0.0]}
    movable: {half_height: 0.06, radius: 0.04}
walls:
  - {name: wall_north, center: [1.75, 3.05], length: 6.6, yaw: 0.0}
  - {name: wall_south, center: [1.75, -3.05], length: 6.6, yaw: 0.0}
  - {name: wall_west, center: [-1.55, 0.0], length: 6.2, yaw: 1.5707963267948966}
  - {name: wall_east, center: [5.05, 0.0], length: 6.2, yaw: 1.5707963267948966}
