# The studio's story: the tea can from the cabinet (past the partition) to the tea table in
# the wing, and the cabinet closed; while the robot closes the cabinet a person puts the can
# on the desk, and while it carries the can to the wing again a person reopens the cabinet.
goal: ["(on tea_can tea_table)", "(closed cabinet)"]
interventions:
  - during: {action: "place cabinet closed_pose", occurrence: 1}
    do: {kind: move_object, object: tea_can, position: [-2.1, 0.2, 0.8]}
  - during: {action: "place tea_can tea_table", occurrence: 2}
    do: {kind: set_joint, object: cabinet, value: 1.57}
