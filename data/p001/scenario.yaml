# Paper 001 (two-link planar arm): the scenarios its figures and tables use.
# Values marked "choice" are not given by the paper; they are our defaults,
# kept as parameters, and named as such in the lesson and the figure report.
field:
  # paper table 3: trial obstacles (points), start and goal of the end effector
  obstacles: [[30.0, 10.0], [30.0, 50.0], [50.0, 10.0]]
  start: [0.0, 0.0]
  goal: [100.0, 100.0]
  domain: [-10.0, 110.0, -10.0, 110.0]    # xmin, xmax, ymin, ymax (choice)
  zeta: 1.0        # choice
  d: 20.0          # choice
  # choice: strong and wide repulsion, so that the path bends round the
  # obstacles as the paper's does (docs/models/p001.md, "Table 2"). With the
  # textbook-sized eta = 2e4, rho0 = 15 the path stays within 0.11 of the
  # start-goal diagonal. These two are the best fit, among the gains of
  # table2_scan whose path reaches the goal, to the paper's table 2 read with
  # x and y swapped (see paper_path_nodes).
  eta: 200000.0    # choice
  rho0: 80.0       # choice
  step: 1.0        # choice
  goal_tol: 1.0    # choice
# paper table 2: the first path nodes it printed (its gains are unknown).
# Read literally the path turns from (5, 5) to (6, 4), towards the two lower
# obstacles; no gains of this field can do that (at (5, 5) the repulsion always
# pushes harder in -x than in -y). We read the columns swapped (MATLAB's
# row/column order of a grid): (5, 5) -> (4, 6) -> (4, 7) ..., a turn away from
# (30, 10) that heads up the left side of the obstacles.
paper_path_nodes:
  x: [2, 3, 4, 5, 6, 7, 8, 9, 10]
  y: [2, 3, 4, 5, 4, 4, 4, 4, 4]
  reading: swapped     # "swapped": the paper's node is (y, x); "literal": (x, y)
# the gain grid searched for the reading above (choice); a path must reach the
# goal, and the fit is the largest distance of a paper node to our path
table2_scan:
  eta: [20000.0, 50000.0, 100000.0, 200000.0, 500000.0]
  rho0: [15.0, 30.0, 45.0, 60.0, 80.0]
  # acceptance: the default path must leave the diagonal by more than this
  min_offset: 10.0
arm:
  # choice: the paper gives no link lengths; every path point must be reachable
  lengths: [60.0, 60.0]
  base: [100.0, 0.0]
  base_angle: 0.0
# paper table 1: IK position errors at the intermediate and final node
paper_ik_errors: {xerr1: 0.0190, yerr1: 0.0432, xerr2: 0.0107, yerr2: 0.0664}
ik_tracking:
  # choice: how table 1 is reproduced. The end effector follows the field
  # path through nodes node_spacing apart; at each node the IK either takes a
  # single Jacobian update from the previous configuration (what a
  # non-iterated method gives) or iterates to tol. Errors are read at the
  # middle node ("intermediate") and the last ("final"). Elbow down (choice).
  # Along the default path neither branch keeps its links clear: elbow up
  # passes within 0.01 of (30, 10), elbow down within 0.05 of (30, 50); the
  # field only keeps the end effector clear (lesson 01, section 6).
  elbow: down
  tol: 1.0e-10
  # choice: distance between consecutive IK nodes along the path (the path's
  # points are 1 apart; nodes are taken at equal arc-length spacing close to
  # this). The one-update error grows like the spacing squared; 3 gives
  # errors of the paper's size (docs/models/p001.md, "Table 1").
  node_spacing: 3.0
  # the spacings of the error-versus-spacing figure (choice)
  spacing_sweep: [0.5, 0.75, 1.0, 1.5, 2.0, 2.5, 3.0, 3.5, 4.0, 5.0, 6.0]
spline:
  # fig 3: one joint through three nodes (choice: the paper's inputs are not printed)
  p0: 0.0
  v0: 0.0
  p1: 0.5
  p2: 1.2
  v2: 0.0
  v_max: 1.0
trap:
  # a case where plain gradient descent gets stuck: an obstacle straight on the
  # start-goal line, so the attractive and repulsive forces cancel on it (choice)
  obstacles: [[50.0, 50.0]]
  start: [0.0, 0.0]
  goal: [100.0, 100.0]
  eta: 20000.0     # choice: the trap keeps the textbook-sized repulsion
  rho0: 15.0       # choice
