# Paper 000 (docs/models/p000.md): the line-obstacle field and the C-space
# scenarios. Everything here is a choice of ours; the paper prints no
# numbers except the goal (1.7, 0.5) of its fitness-space example.

# Fig. 1: combined potential of one line obstacle and a goal (docs/models/p000.md choice).
line_field:
  goal: [10.0, 10.0]
  segments: [[3.0, 7.0, 7.0, 3.0]]
  domain: [0.0, 12.0, 0.0, 12.0]   # x0, x1, y0, y1
  s: 2.0
  r: 0.3
  beta: 2.0
  m: 10.0

# Fig. 2-4: two-link arm and one static line obstacle.
cspace2:
  arm: {lengths: [1.0, 1.0], base: [0.0, 0.0], base_angle: 0.0}
  # docs/models/p000.md suggests the segment (1.2, -0.2)-(1.2, 0.4). With the goal
  # (1.7, 0.5) that segment crosses the second link of the elbow-down IK
  # solution, so the fitness space could not show the paper's two maxima at
  # the two IK solutions. We keep its shape (vertical, length 0.6, at
  # x = 1.2) and move it down to y in [-1.0, -0.4]: both IK solutions keep a
  # clearance of 0.30 or more, larger than the influence distance s below.
  segments: [[1.2, -1.0, 1.2, -0.4]]
  spec_segment: [1.2, -0.2, 1.2, 0.4]
  goal: [1.7, 0.5]
  # Field scaled to the arm (links of length 1): influence 0.25, contact 0.05;
  # steep slopes so the fitness drops near the obstacle (Po = 2.8 on it).
  field: {s: 0.25, r: 0.05, beta: 4.0, m: 40.0}
  clearance: 0.0
  resolution: 256
  # 64 points per link (spacing 1/63): the sampled maximum then misses the
  # true one by at most m * 1/126 = 0.32 inside the contact zone.
  samples_per_link: 64
  domain: [-2.2, 2.2, -2.2, 2.2]

# Fig. 5: three-link arm and three static obstacles (one segment, two
# circles of radius 0.2) 1.5 from the base at -70, 0 and 70 degrees. The
# chain is too short to touch two of them at once (a touch needs at least
# 1.3 of its 2.1 length, and the gap between two obstacles is over 1.3), so
# the 3-D C-space holds three separate forbidden regions; none of them
# straddles q1 = +-pi, so they also look separate in a picture.
cspace3:
  arm: {lengths: [0.7, 0.7, 0.7], base: [0.0, 0.0], base_angle: 0.0}
  segments: [[1.5, -0.2, 1.5, 0.2]]
  circles: [[0.5130302149885032, 1.4095389311788624, 0.2], [0.5130302149885032, -1.4095389311788624, 0.2]]
  clearance: 0.0
  resolution: 64
  domain: [-2.3, 2.3, -2.3, 2.3]
