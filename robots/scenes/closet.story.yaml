# Fig. 5: the closet opened while people walk across the robot's way; Fig. 5a's pedestrian
# once the robot moves to the handle, Fig. 5b's once it pulls the door open (positions in m,
# velocities in m/s, as in the paper's text; see README.md, "Fig. 5 scenes"). `delay`: the
# fallback, should no progress be reported.
goal: ["(open closet)"]
interventions:
  - during: {action: "pick closet", occurrence: 1, delay: 30.0}
    do: {kind: add_pedestrian, id: fig5a, position: [-0.8, 4.2], velocity: [0.1, 0.35]}
  - during: {action: "place closet open_pose", occurrence: 1, delay: 30.0}
    do: {kind: add_pedestrian, id: fig5b, position: [2.4, 4.0], velocity: [-0.2, 0.1]}
