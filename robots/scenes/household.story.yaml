# Fig. 6: the can goes from the closed cabinet to the tea table, and the cabinet is closed
# again; while the robot closes the cabinet a person moves the can to the desk, and while it
# puts the can on the tea table (again) a person opens the cabinet. Format: README.md,
# "Stories".
goal: ["(on tea_can tea_table)", "(closed cabinet)"]
interventions:
  - during: {action: "place cabinet closed_pose", occurrence: 1}
    do: {kind: move_object, object: tea_can, position: [1.8, 2.2, 0.8]}
  - during: {action: "place tea_can tea_table", occurrence: 2}
    do: {kind: set_joint, object: cabinet, value: 1.57}
