# 06 - complementarity: Lemke's method on two small LCPs (find z >= 0 with
# w = M z + q >= 0 and z_i w_i = 0), one with no solution; then a point mass
# dropped onto a floor. The complementarity time step solves a contact LCP at
# every step, so the mass lands and slides at the safety distance eps above
# the floor; plain Euler steps fall into the floor and are stopped there.
# The same program in C++ and Octave (06_lcp_timestep.cpp, .m) prints the same
# lines. Lesson: lessons/05_complementarity_kinodynamic.ipynb; model:
# docs/models/p004.md (section 1).
import motionlab as ml

M = [[2.0, 1.0], [1.0, 2.0]]
for q in ([-5.0, -6.0], [1.0, -6.0]):
    r = ml.lcp_lemke(M, q)
    print(f"lemke q ({q[0]:.0f}, {q[1]:.0f}): status {r.status.name}, pivots {r.pivots}, "
          f"z ({r.z[0]:.4f}, {r.z[1]:.4f}), residual below 1e-12: {'yes' if r.residual < 1e-12 else 'no'}")
# w_1 = -z_1 - 1 < 0 for every z_1 >= 0: no solution, Lemke ends on a ray.
r = ml.lcp_lemke([[-1.0, 0.0], [0.0, 1.0]], [-1.0, 1.0])
print(f"lemke infeasible: status {r.status.name}, pivots {r.pivots}")

floor = [[-5.0, -1.0], [5.0, -1.0], [5.0, 0.0], [-5.0, 0.0]]   # a box whose top is y = 0
robot = ml.PointRobot([floor], None, mass=1.0)
# One step just above the floor, falling at 1 m/s: the impulse p stops it at eps = 0.01.
s = ml.complementarity_step(robot, [0.0, 0.015], [0.0, -1.0], h=0.01, eps=0.01)
print(f"one step: status {s.status.name}, contacts {s.contacts}, impulse {s.p[0]:.4f}, "
      f"y {s.q[1]:.4f}, vy {s.v[1]:.4f}")

# Drop from y = 1 with vx = 0.5 under a constant force (0, -9.81) for 1 s.
for method in ("complementarity", "euler"):
    p = ml.propagate(robot, [0.0, 1.0], [0.5, 0.0], u=[0.0, -9.81], duration=1.0, h=0.01, method=method)
    print(f"drop, {method}: status {p.status.name}, steps {p.steps} of {p.requested_steps}, "
          f"end q ({p.q[-1, 0]:.4f}, {p.q[-1, 1]:.4f}), min clearance {p.min_clearance:.4f}")
