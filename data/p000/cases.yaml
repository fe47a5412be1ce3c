# Two arms sharing a workspace: the eleven cases of paper 000 tables 1, 2 and 4
# (docs/models/p000.md). Angles are in DEGREES here; the scenario loader
# (motionlab.scenarios.p000.case) converts them to radians. Goals are
# end-effector positions. "0..." in the paper means "all remaining joints 0";
# it is written out in full below.
#
# Cell (choice of docs/models/p000.md, the paper gives no link lengths): arm A at (0, 0)
# with base angle 0; arm B at (x_B, 0) with base angle pi (mirrored).
cells:
  3dof: {lengths: [0.7, 0.7, 0.7], x_B: 3.6}
  7dof: {lengths: [0.6, 0.6, 0.6, 0.6, 0.6, 0.6, 0.6], x_B: 5.95}

# Planner parameters of docs/models/p000.md (choices marked there).
planner:
  goal_tol: 0.01
  s: 0.5
  r: 0.1
  dt: 0.05

cases:
  3dof:
    static:
      I:   {start_a: [90, 0, 0],    goal_a: [0.0, -2.0],  start_b: [0, 0, 0], goal_b: [1.5, 0.0]}
      II:  {start_a: [90, 0, 0],    goal_a: [1.9, -0.5],  start_b: [0, 0, 0], goal_b: [1.5, 0.0]}
      III: {start_a: [-35, 20, 15], goal_a: [1.95, 0.5],  start_b: [0, 0, 0], goal_b: [1.5, 0.0]}
  7dof:
    static:
      I:   {start_a: [90, 0, 0, 0, 0, 0, 0],        goal_a: [0.0, -4.0],    start_b: [0, 0, 0, 0, 0, 0, 0], goal_b: [1.75, 0.0]}
      II:  {start_a: [90, 0, 0, 0, 0, 0, 0],        goal_a: [2.75, -1.705], start_b: [0, 0, 0, 0, 0, 0, 0], goal_b: [1.75, 0.0]}
      III: {start_a: [90, 0, 0, 0, 0, 0, 0],        goal_a: [3.5, -1.1],    start_b: [0, 0, 0, 0, 0, 0, 0], goal_b: [1.75, 0.0]}
      IV:  {start_a: [90, 0, 0, 0, 0, 0, 0],        goal_a: [3.95, -0.45],  start_b: [0, 0, 0, 0, 0, 0, 0], goal_b: [1.75, 0.0]}
      V:   {start_a: [85, -25, -25, -35, 0, 0, 0],  goal_a: [2.75, -1.705], start_b: [0, 0, 0, 0, 0, 0, 0], goal_b: [1.75, 0.0]}
    dynamic:
      I:   {start_a: [-15, 15, 0, 0, 0, 0, 0], goal_a: [3.8, 1.0],  start_b: [-15, 15, 0, 0, 0, 0, 0], goal_b: [1.95, -1.0]}
      II:  {start_a: [-90, 0, 0, 0, 0, 0, 0],  goal_a: [0.5, 3.5],  start_b: [-90, 0, 0, 0, 0, 0, 0],  goal_b: [5.25, -3.5]}
      III: {start_a: [90, 0, 0, 0, 0, 0, 0],   goal_a: [3.8, -0.5], start_b: [90, 0, 0, 0, 0, 0, 0],   goal_b: [2.0, 0.5]}

# The paper's results (MATLAB, ca. 2006): segments, total seconds, seconds per segment.
paper_results:
  3dof:
    static:
      I:   {segments: 63,  seconds: 9,  per_segment: 0.14}
      II:  {segments: 61,  seconds: 17, per_segment: 0.28}
      III: {segments: 50,  seconds: 7,  per_segment: 0.14}
  7dof:
    static:
      I:   {segments: 182, seconds: 36, per_segment: 0.20}
      II:  {segments: 177, seconds: 34, per_segment: 0.19}
      III: {segments: 165, seconds: 31, per_segment: 0.19}
      IV:  {segments: 199, seconds: 40, per_segment: 0.20}
      V:   {segments: 170, seconds: 35, per_segment: 0.20}
    dynamic:
      I:   {segments: 71,  seconds: 14, per_segment: 0.20}
      II:  {segments: 128, seconds: 26, per_segment: 0.20}
      III: {segments: 138, seconds: 27, per_segment: 0.20}
