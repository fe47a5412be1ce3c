# Paper 004 (complementarity-based dynamic simulation for kinodynamic motion
# planning): its two simulation examples. Numbers the paper prints are marked
# "paper"; everything else is our choice (docs/models/p004.md) and is marked
# "choice". Units: metres / radians, seconds, kg, N and N m.
#
# States are (q, v): example 1 (x, y, vx, vy), example 2 (q1, q2, q1', q2').
# The applied impulse of the PD input is P_app = -h (Kp (q - q_goal) + Kd v);
# Kp and Kd are diagonal and stored as their diagonals.

example1:
  title: point robot in a sawtooth passage
  robot: point
  mass: 1.0                       # paper
  start: [0.4, 0.9, 0.0, 0.0]     # paper
  goal: [5.0, 0.5, 0.0, 0.0]      # paper
  h: 0.01                         # paper
  eps: 0.01                       # paper
  Kp: [1.0, 1.0]                  # paper
  Kd: [1.0, 1.0]                  # paper
  dt: 2.0                         # choice: input duration of the planners
  u_max: 2.0                      # choice: magnitude of the coordinate inputs
  # paper: the goal pull plus one maximum input per actuated coordinate;
  # choice: its signs point from the start toward the goal (+x, -y)
  input_set: one_sign
  input_signs: [1.0, -1.0]
  stuck_rule: reject              # paper: a segment that got stuck is thrown away
  actuator_limit: null            # choice: the paper gives no actuator bounds
  duration: 30.0                  # choice: how long the single PD input runs (figs 2-3)
  goal_tol: 0.05                  # choice: |q - q_goal| of the goal region
  goal_vel_tol: 0.1               # choice: |v| of the goal region
  domain: [0.0, 5.5, 0.0, 2.0]    # choice: the free rectangle x0 x1 y0 y1
  # choice: the rectangle's walls, as convex polygons just outside it
  walls:
    - [[-0.5, 2.0], [6.0, 2.0], [6.0, 2.3], [-0.5, 2.3]]
    - [[-0.5, -0.3], [6.0, -0.3], [6.0, 0.0], [-0.5, 0.0]]
    - [[-0.3, 0.0], [0.0, 0.0], [0.0, 2.0], [-0.3, 2.0]]
    - [[5.5, 0.0], [5.8, 0.0], [5.8, 2.0], [5.5, 2.0]]
  # choice: sawtooth teeth (triangles) rising from the floor and hanging
  # from the ceiling; the floor teeth reach higher than the ceiling teeth
  # come down, so the passage zig-zags and the straight start-goal line
  # crosses the first tooth.
  teeth:
    - [[1.0, 0.0], [2.0, 0.0], [1.5, 1.3]]
    - [[1.8, 2.0], [2.3, 0.6], [2.8, 2.0]]
    - [[2.6, 0.0], [3.6, 0.0], [3.1, 1.3]]
    - [[3.4, 2.0], [3.9, 0.6], [4.4, 2.0]]
  # choice: RRT sampling box per state coordinate
  lower: [0.0, 0.0, -2.0, -2.0]
  upper: [5.5, 2.0, 2.0, 2.0]

example2:
  title: 2R arm among three circles, two narrow passages
  robot: two_link
  # paper: m1 = m2 = 1, l1 = l2 = 1, r1 = r2 = 0.5; choice: uniform rods,
  # inertia about the centre of mass m l^2 / 12
  params: {m1: 1.0, m2: 1.0, l1: 1.0, l2: 1.0, r1: 0.5, r2: 0.5, I1: 0.08333333333333333, I2: 0.08333333333333333}
  start: [0.227, 1.947, 0.0, 0.0]  # paper
  goal: [0.57, 0.17, 0.0, 0.0]     # paper
  h: 0.01                          # paper
  eps: 0.01                        # choice (the paper's example 1 value)
  Kp: [3.0, 3.0]                   # paper
  Kd: [4.0, 4.0]                   # paper
  dt: 2.0                          # paper
  u_max: 2.0                       # choice
  # paper: the goal pull plus one maximum input per joint; choice of the
  # signs: joint 1 turns the way the start's passage opens (-q1), joint 2
  # the way the goal lies (-q2); docs/models/p004.md has the reasons and
  # what the other three sign pairs give
  input_set: one_sign
  input_signs: [-1.0, -1.0]
  stuck_rule: reject               # paper: a segment that got stuck is thrown away
  actuator_limit: null             # choice: none given
  duration: 10.0                   # choice: how long the PD pull alone is tried
  goal_tol: 0.05                   # choice
  goal_vel_tol: 0.1                # choice
  # choice (the paper describes the scene, not its numbers): three circles
  # (x, y, R) placed so that the free C-space has two narrow passages joined
  # by a large free region, with the start at the closed end of one and the
  # goal at the closed end of the other. The circle nearest the base is
  # within link 1's reach: its C-obstacle is the wall q1 in [0.61, 0.96] that
  # closes the goal's passage on the right. docs/models/p004.md shows the
  # C-space map and the passage widths.
  variant: passages
  circles:
    - [0.542, 0.54, 0.132]
    - [1.326, 1.225, 0.146]
    - [0.843, 0.905, 0.143]
  # choice: RRT sampling box (joint angles over one turn, rates +-2 rad/s)
  lower: [-3.141592653589793, -3.141592653589793, -2.0, -2.0]
  upper: [3.141592653589793, 3.141592653589793, 2.0, 2.0]
  # Named variants of the scene: only the keys listed differ.
  variants:
    open:
      title: 2R arm among three circles, open scene
      # an earlier choice: all three circles beyond link 1's reach; start and
      # goal sit close to the C-obstacle but not inside narrow passages
      circles:
        - [0.155, 1.412, 0.197]
        - [0.795, 1.112, 0.259]
        - [1.249, 1.225, 0.181]
