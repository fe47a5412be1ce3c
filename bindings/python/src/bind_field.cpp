// Python bindings of the potential field and the gradient-descent planner.
#include <sstream>

#include "convert.hpp"
#include "motionlab/field.hpp"
#include "nogil.hpp"
#include "options.hpp"
#include "registry.hpp"

namespace py = pybind11;
using namespace motionlab;
using namespace motionlab_py;

namespace {

// [] / empty arrays mean "no obstacles"; otherwise a (k, 2) or (k, 3) array
// (the core checks the column count and the radii).
MatX obstacles_arg(py::handle obj) {
  auto a = as_array(obj, "obstacles");
  if (a.size() == 0) return MatX(0, (a.ndim() == 2 && a.shape(1) == 3) ? 3 : 2);
  return to_matrix(obj, "obstacles");
}

// Points for the evaluation methods: (2,) -> one point (scalar result),
// (m, 2) -> m points. Returns true for the single-point form.
py::object potential_py(const PotentialField& f, py::handle obj, FieldPart part) {
  MatX P;
  const bool single = to_points(obj, "P", P);
  if (single) return py::float_(f.potential(Vec2(P(0, 0), P(0, 1)), part));
  py::array_t<double> out(P.rows());
  double* u = out.mutable_data();
  {
    ReleaseGil nogil;
    if (P.rows() > 0) f.evaluate(P.col(0).data(), P.col(1).data(), P.rows(), u, nullptr, nullptr, part);
  }
  return std::move(out);
}

py::object force_py(const PotentialField& f, py::handle obj, FieldPart part) {
  MatX P;
  const bool single = to_points(obj, "P", P);
  const Eigen::Index m = P.rows();
  // Fortran order: column 0 (Fx) then column 1 (Fy), as the kernel writes them.
  py::array_t<double, py::array::f_style> out({m, Eigen::Index(2)});
  double* F = out.mutable_data();
  {
    ReleaseGil nogil;
    VecX U(m);
    if (m > 0) f.evaluate(P.col(0).data(), P.col(1).data(), m, U.data(), F, F + m, part);
  }
  if (single) {
    py::array_t<double> one(2);
    one.mutable_data()[0] = F[0];
    one.mutable_data()[1] = F[1];
    return std::move(one);
  }
  return std::move(out);
}

std::string field_repr(const PotentialField& f) {
  std::ostringstream s;
  s << "PotentialField(goal=(" << f.goal().x() << ", " << f.goal().y() << "), " << f.num_obstacles()
    << (f.circles() ? " circle" : " point") << " obstacle(s), zeta=" << f.zeta() << ", d=" << f.d()
    << ", eta=" << f.eta() << ", rho0=" << f.rho0() << ")";
  return s.str();
}

std::string path_repr(const GradientPath& p) {
  std::ostringstream s;
  s << "GradientPath(status=" << to_string(p.status) << ", points=" << p.path.rows()
    << ", iterations=" << p.iterations << ", escapes=" << p.escapes
    << ", final_distance=" << p.final_distance << ")";
  return s.str();
}

}  // namespace

static void init_field(py::module_& m) {
  const auto& ft = potential_field_option_table();
  const auto& gt = gradient_option_table();
  publish("PotentialField", specs_of(ft));
  publish("plan_gradient", specs_of(gt));
  py::enum_<PlanStatus>(m, "PlanStatus",
                        "Outcome of a path planner (one enum shared by every planner; each\n"
                        "documents the values it returns).\n\n"
                        ">>> import motionlab as ml\n"
                        ">>> ml.PlanStatus.reached.name\n"
                        "'reached'")
      .value("reached", PlanStatus::reached)
      .value("local_minimum", PlanStatus::local_minimum)
      .value("oscillation", PlanStatus::oscillation)
      .value("max_iterations", PlanStatus::max_iterations)
      .value("no_path", PlanStatus::no_path)
      .value("collision", PlanStatus::collision)
      .value("blocked", PlanStatus::blocked)
      .value("infeasible", PlanStatus::infeasible);

  py::class_<PotentialField>(m, "PotentialField", with_options_doc(R"doc(
Artificial potential field of a point robot: a goal that attracts (parabolic
bowl within ``d`` of the goal, cone beyond) and obstacles that repel within
``rho0`` of their rim.

``obstacles`` is a (k, 2) array of points, a (k, 3) array of circles
``(x, y, R)``, or ``[]`` for none. Inside an obstacle the potential is
``inf`` and the force is a huge finite push out of it (never NaN).

>>> import motionlab as ml
>>> f = ml.PotentialField((100, 100), [(30, 10), (30, 50), (50, 10)])
>>> f.potential((103, 104))          # 0.5 * zeta * 5**2, no obstacle nearby
12.5
>>> f.force((103, 104)).tolist()
[-3.0, -4.0]
)doc", specs_of(ft)))
      .def(py::init([](py::handle goal, py::handle obstacles, py::handle zeta, py::handle d, py::handle eta,
                       py::handle rho0) {
             const auto& t = potential_field_option_table();
             Vec2 g = to_vector(goal, "goal", 2);
             MatX o = obstacles_arg(obstacles);
             PotentialFieldParams p;
             set_option(t, p, "zeta", zeta);
             set_option(t, p, "d", d);
             set_option(t, p, "eta", eta);
             set_option(t, p, "rho0", rho0);
             return PotentialField(g, o, p);
           }),
           py::arg("goal"), py::arg("obstacles"), option_arg(ft, "zeta"), option_arg(ft, "d"), option_arg(ft, "eta"),
           option_arg(ft, "rho0"))
      .def_property_readonly("goal", [](const PotentialField& f) { return to_numpy(VecX(f.goal())); },
                             "Goal position (2,).")
      .def_property_readonly("obstacles", [](const PotentialField& f) { return to_numpy(f.obstacles()); },
                             "Obstacles as given: (k, 2) points or (k, 3) circles.")
      .def_property_readonly("zeta", &PotentialField::zeta, "Attractive gain.")
      .def_property_readonly("d", &PotentialField::d, "Distance where the bowl turns into a cone.")
      .def_property_readonly("eta", &PotentialField::eta, "Repulsive gain.")
      .def_property_readonly("rho0", &PotentialField::rho0, "Distance of influence of an obstacle.")
      .def_property_readonly(
          "options", [](const PotentialField& f) { return options_dict(potential_field_option_table(), f.params()); },
          "The parameters as a dict (a copy).\n\n"
          ">>> import motionlab as ml\n>>> ml.PotentialField((0, 0), [], eta=5.0).options['eta']\n5.0")
      .def(
          "potential", [](const PotentialField& f, py::handle P) { return potential_py(f, P, FieldPart::total); },
          py::arg("P"), R"doc(
Total potential U at a point (2,) -> float, or at m points (m, 2) -> (m,).

>>> import motionlab as ml
>>> ml.PotentialField((0, 0), []).potential([[3, 4], [0, 0]]).tolist()
[12.5, 0.0]
)doc")
      .def(
          "attractive",
          [](const PotentialField& f, py::handle P) { return potential_py(f, P, FieldPart::attractive); },
          py::arg("P"), R"doc(
Attractive part of the potential (same shapes as ``potential``).

>>> import motionlab as ml
>>> ml.PotentialField((0, 0), [], d=2.0).attractive((3, 4))   # cone: 2*5 - 2
8.0
)doc")
      .def(
          "repulsive",
          [](const PotentialField& f, py::handle P) { return potential_py(f, P, FieldPart::repulsive); },
          py::arg("P"), R"doc(
Repulsive part of the potential, summed over the obstacles (same shapes as ``potential``).

>>> import motionlab as ml
>>> f = ml.PotentialField((100, 0), [(0, 0)], eta=2.0, rho0=10.0)
>>> round(f.repulsive((5, 0)), 12)      # 0.5 * 2 * (1/5 - 1/10)**2
0.01
)doc")
      .def(
          "force", [](const PotentialField& f, py::handle P) { return force_py(f, P, FieldPart::total); },
          py::arg("P"), R"doc(
Force F = -grad U at a point (2,) -> (2,), or at m points (m, 2) -> (m, 2).

>>> import motionlab as ml
>>> ml.PotentialField((0, 0), []).force([[3, 4]]).tolist()
[[-3.0, -4.0]]
)doc")
      .def(
          "attractive_force",
          [](const PotentialField& f, py::handle P) { return force_py(f, P, FieldPart::attractive); },
          py::arg("P"), R"doc(
Force of the attractive part only (same shapes as ``force``).

>>> import motionlab as ml
>>> ml.PotentialField((0, 0), [], d=1.0).attractive_force((3, 4)).tolist()
[-0.6000000000000001, -0.8]
)doc")
      .def(
          "repulsive_force",
          [](const PotentialField& f, py::handle P) { return force_py(f, P, FieldPart::repulsive); },
          py::arg("P"), R"doc(
Force of the obstacles only (same shapes as ``force``).

>>> import motionlab as ml
>>> f = ml.PotentialField((100, 0), [(0, 0)])
>>> f.repulsive_force((20, 0)).tolist()     # beyond rho0 = 15
[0.0, 0.0]
)doc")
      .def(
          "clearance",
          [](const PotentialField& f, py::handle obj) -> py::object {
            MatX P;
            const bool single = to_points(obj, "P", P);
            if (single) return py::float_(f.clearance(Vec2(P(0, 0), P(0, 1))));
            VecX c(P.rows());
            for (Eigen::Index i = 0; i < P.rows(); ++i) c[i] = f.clearance(P.row(i).transpose());
            return to_numpy(c);
          },
          py::arg("P"), R"doc(
Smallest distance rho to any obstacle rim (inf without obstacles); <= 0 inside.

>>> import motionlab as ml
>>> ml.PotentialField((100, 100), [(0, 0, 2)]).clearance((3, 4))
3.0
)doc")
      .def(
          "grid",
          [](const PotentialField& f, py::handle xs_obj, py::handle ys_obj) {
            VecX xs = to_vector(xs_obj, "xs"), ys = to_vector(ys_obj, "ys");
            require_nonempty(xs, "xs");
            require_nonempty(ys, "ys");
            const Eigen::Index nx = xs.size(), ny = ys.size();
            py::array_t<double> U({ny, nx}), Fx({ny, nx}), Fy({ny, nx});
            double *u = U.mutable_data(), *fx = Fx.mutable_data(), *fy = Fy.mutable_data();
            {
              ReleaseGil nogil;
              f.grid(xs.data(), nx, ys.data(), ny, u, fx, fy, true);
            }
            return py::make_tuple(U, Fx, Fy);
          },
          py::arg("xs"), py::arg("ys"), R"doc(
U, Fx, Fy on the mesh xs x ys, each of shape (len(ys), len(xs)); row i is
y = ys[i] (numpy.meshgrid 'xy' convention), ready for contour and quiver plots.

>>> import motionlab as ml, numpy as np
>>> f = ml.PotentialField((0, 0), [])
>>> U, Fx, Fy = f.grid(np.array([0.0, 3.0]), np.array([0.0, 4.0, 8.0]))
>>> U.shape, float(U[1, 1]), float(Fy[2, 0])
((3, 2), 12.5, -8.0)
)doc")
      .def("__repr__", &field_repr);

  py::class_<GradientPath>(m, "GradientPath", R"doc(
Result of ``plan_gradient``: ``path`` (k, 2) from the start to the last point,
``status`` (a ``PlanStatus``), ``iterations`` (steps, random-walk steps
included), ``escapes`` (random walks made), ``final_distance`` to the goal and
``walk_segments``: half-open row ranges ``(begin, end)`` of ``path`` that are
random walks (``path[begin:end]``, starting at the stuck point).

>>> import motionlab as ml
>>> p = ml.plan_gradient(ml.PotentialField((5, 0), []), (0, 0))
>>> p.status.name, p.iterations, p.path.shape
('reached', 5, (6, 2))
)doc")
      .def_property_readonly("path", [](const GradientPath& p) { return to_numpy(p.path); })
      .def_readonly("status", &GradientPath::status)
      .def_readonly("iterations", &GradientPath::iterations)
      .def_readonly("escapes", &GradientPath::escapes)
      .def_readonly("final_distance", &GradientPath::final_distance)
      .def_property_readonly("walk_segments",
                             [](const GradientPath& p) {
                               py::list l;
                               for (auto [b, e] : p.walk_segments) l.append(py::make_tuple(b, e));
                               return l;
                             })
      .def("__repr__", &path_repr);

  m.def(
      "plan_gradient",
      [](const PotentialField& f, py::handle start, py::handle step, py::handle goal_tol,
         py::handle max_iterations, py::handle escape, py::handle seed, py::handle n_walk, py::handle max_escapes,
         py::handle oscillation_lag, py::handle progress_window, py::handle max_iter) {
        const auto& t = gradient_option_table();
        Vec2 s = to_vector(start, "start", 2);
        GradientOptions o;
        set_option(t, o, "step", step);
        set_option(t, o, "goal_tol", goal_tol);
        set_option(t, o, "max_iterations", deprecated_max_iter(max_iter) ? max_iter : max_iterations);
        set_option(t, o, "escape", escape);
        set_option(t, o, "seed", seed);
        set_option(t, o, "n_walk", n_walk);
        set_option(t, o, "max_escapes", max_escapes);
        set_option(t, o, "oscillation_lag", oscillation_lag);
        set_option(t, o, "progress_window", progress_window);
        return without_gil([&] { return plan_gradient(f, s, o); });
      },
      py::arg("field"), py::arg("start"), option_arg(gt, "step"), option_arg(gt, "goal_tol"),
      option_arg(gt, "max_iterations"), option_arg(gt, "escape"), option_arg(gt, "seed"), option_arg(gt, "n_walk"),
      option_arg(gt, "max_escapes"), option_arg(gt, "oscillation_lag"), option_arg(gt, "progress_window"),
      py::kw_only(), py::arg("max_iter") = py::none(), with_options_doc(R"doc(
Gradient descent on the field from ``start``: x <- x + step * F/|F| until
|x - goal| < goal_tol. Stops with ``local_minimum`` (|F| ~ 0, no progress
for ``progress_window`` steps, or the next step would enter an obstacle),
``oscillation`` (back within step/2 of a point visited ``oscillation_lag``
or more steps earlier) or ``max_iterations``. With ``escape=True`` a stuck
descent random-walks ``n_walk`` steps (seeded) and resumes, at most
``max_escapes`` times. ``max_iter`` is the deprecated spelling of
``max_iterations``.

>>> import motionlab as ml
>>> f = ml.PotentialField((100, 100), [(30, 10), (30, 50), (50, 10)])
>>> p = ml.plan_gradient(f, (0, 0))
>>> p.status == ml.PlanStatus.reached, p.final_distance < 1.0
(True, True)
)doc", specs_of(gt)));
}

MOTIONLAB_BIND(40, init_field)
