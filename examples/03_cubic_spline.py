# 03 - a joint-space trajectory through via points: a clamped cubic spline per
# joint on shared knots (zero velocity at both ends, velocity and acceleration
# continuous at the via points). Prints positions and velocities at a few
# times and the exact largest speed and acceleration of each joint.
# The same program in C++ and Octave (03_cubic_spline.cpp, .m) prints the same
# lines. Lesson: lessons/01_two_link_arm.ipynb; model: docs/models/p001.md
# (section 3).
import motionlab as ml

t = [0.0, 1.0, 2.5, 4.0]                                  # knots, s
Q = [[0.0, 0.5], [0.8, 1.2], [1.5, 0.4], [1.0, -0.3]]    # a row per knot: (q1, q2), rad
s = ml.cubic_spline(t, Q)                                 # end velocities default to 0

for tt in (0.5, 1.0, 1.75, 3.0):
    q, v = s(tt), s(tt, 1)  # position and its first derivative
    print(f"t {tt:.2f} s: q ({q[0]:.4f}, {q[1]:.4f}) rad, v ({v[0]:.4f}, {v[1]:.4f}) rad/s")
q = s(4.0)
print(f"t 4.00 s: q ({q[0]:.4f}, {q[1]:.4f}) rad (the last knot)")
vm, am = s.max_velocity, s.max_acceleration
print(f"max |v|: ({vm[0]:.4f}, {vm[1]:.4f}) rad/s, max |a|: ({am[0]:.4f}, {am[1]:.4f}) rad/s^2")
