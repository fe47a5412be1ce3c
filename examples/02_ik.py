# 02 - inverse kinematics of a two-link arm: the iterative Jacobian
# (damped least squares) solver and the closed-form half-angle solution reach
# the same joint angles; a target out of reach is reported as `unreachable`,
# and bad input is an error that names the argument.
# The same program in C++ and Octave (02_ik.cpp, .m) prints the same lines.
# Lesson: lessons/01_two_link_arm.ipynb; model: docs/models/p001.md (section 2).
import math

import motionlab as ml

# Links of 60 and 60, base at (100, 0), base angle 0.
arm = ml.PlanarArm([60.0, 60.0], base=(100.0, 0.0))
target = [150.0, 60.0]

r = ml.ik_jacobian(arm, target, q0=[0.5, 0.5], tol=1e-10)
print(f"jacobian: status {r.status.name}, iterations {r.iterations}, "
      f"q ({r.q[0]:.6f}, {r.q[1]:.6f}), error below 1e-10: {'yes' if r.error < 1e-10 else 'no'}")

s = ml.ik_halfangle(arm, target)  # both elbow branches at once
print(f"half-angle elbow up:   q ({s.elbow_up[0]:.6f}, {s.elbow_up[1]:.6f})")
print(f"half-angle elbow down: q ({s.elbow_down[0]:.6f}, {s.elbow_down[1]:.6f})")
# From q0 = (0.5, 0.5) the iteration lands on the elbow-down branch.
gap = math.hypot(r.q[0] - s.elbow_down[0], r.q[1] - s.elbow_down[1])
print(f"jacobian equals elbow down: {'yes' if gap < 1e-8 else 'no'}")

# 400 is beyond the reach 120 of the base: a status, not an error.
far = ml.ik_jacobian(arm, [400.0, 0.0], q0=[0.5, 0.5])
print(f"far target: jacobian status {far.status.name}, error {far.error:.4f}")
print(f"far target: half-angle reachable {'yes' if ml.ik_halfangle(arm, [400.0, 0.0]).reachable else 'no'}")

# Bad input raises ValueError; the message starts with the argument's name.
for bad in (lambda: ml.ik_halfangle(-1.0, 60.0, [1.0, 1.0]),
            lambda: ml.ik_jacobian(arm, target, q0=[0.5, 0.5], tol=-1.0)):
    try:
        bad()
    except ValueError as e:
        print(f"bad input: {e}")
