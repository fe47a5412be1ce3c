// Python bindings of the contact geometry and the robots of the time
// stepper (contact.hpp). Robots are held by shared_ptr so planners bound
// elsewhere can keep them alive.
#include <memory>
#include <sstream>

#include "convert.hpp"
#include "options.hpp"
#include "motionlab/contact.hpp"
#include "registry.hpp"

namespace py = pybind11;
using namespace motionlab;
using namespace motionlab_py;

namespace {

// A contact as Python sees it: the geometric data plus its column of W.
struct PyContact {
  ContactPoint c;
  VecX w;
};

py::array_t<double> np2(const Vec2& v) { return to_numpy(VecX(v)); }

VecX state_arg(const Robot& r, py::handle o, const char* name) { return to_vector(o, name, r.dof()); }

std::vector<Circle> circles_arg(py::handle o) {
  if (o.is_none()) return {};
  auto a = as_array(o, "circles");
  if (a.size() == 0) return {};
  return make_circles(to_matrix(o, "circles", -1, 3), "circles");
}

MatX circles_matrix(const std::vector<Circle>& cs) {
  MatX C(static_cast<Eigen::Index>(cs.size()), 3);
  for (size_t i = 0; i < cs.size(); ++i) C.row(i) << cs[i].c.x(), cs[i].c.y(), cs[i].r;
  return C;
}

py::list contacts_py(const Robot& r, py::handle q_, double activation) {
  const VecX q = state_arg(r, q_, "q");
  require_finite(activation, "activation");
  std::vector<ContactPoint> cps;
  MatX W;
  r.contacts(q, activation, cps, W);
  py::list out;
  for (size_t k = 0; k < cps.size(); ++k) out.append(PyContact{cps[k], W.col(static_cast<Eigen::Index>(k))});
  return out;
}

std::string sd_repr(const SignedDistance& d) {
  std::ostringstream o;
  o << "SignedDistance(distance=" << d.distance << ", normal=(" << d.normal.x() << ", " << d.normal.y() << "))";
  return o.str();
}

}  // namespace

static void init_contact(py::module_& m) {
  py::class_<SignedDistance>(m, "SignedDistance", R"doc(
Signed distance between a robot point and an obstacle: ``distance``
(negative inside), the unit ``normal`` pointing from the obstacle into free
space, and the witness points ``witness_robot`` and ``witness_obstacle``.

>>> import motionlab as ml
>>> d = ml.point_polygon_distance((0.5, 0.2), [(0, 0), (1, 0), (1, 1), (0, 1)])
>>> round(d.distance, 12), d.normal.tolist()
(-0.2, [0.0, -1.0])
)doc")
      .def_readonly("distance", &SignedDistance::distance,
                    "Signed distance psi.\n\n>>> ml.point_polygon_distance((3, 0), [(0, 0), (1, 0), (0, 1)]).distance\n2.0")
      .def_property_readonly("normal", [](const SignedDistance& d) { return np2(d.normal); },
                             "Unit normal, obstacle -> free space.\n\n"
                             ">>> ml.point_polygon_distance((3, 0), [(0, 0), (1, 0), (0, 1)]).normal.tolist()\n[1.0, 0.0]")
      .def_property_readonly("witness_robot", [](const SignedDistance& d) { return np2(d.witness_robot); },
                             "Nearest point of the robot.\n\n"
                             ">>> ml.point_polygon_distance((3, 0), [(0, 0), (1, 0), (0, 1)]).witness_robot.tolist()\n[3.0, 0.0]")
      .def_property_readonly("witness_obstacle", [](const SignedDistance& d) { return np2(d.witness_obstacle); },
                             "Nearest point of the obstacle boundary.\n\n"
                             ">>> ml.point_polygon_distance((3, 0), [(0, 0), (1, 0), (0, 1)]).witness_obstacle.tolist()\n"
                             "[1.0, 0.0]")
      .def("__repr__", &sd_repr);

  m.def(
      "point_polygon_distance",
      [](py::handle p, py::handle vertices) {
        const Vec2 pt = Vec2(to_vector(p, "p", 2));
        const ConvexPolygon poly = make_convex_polygon(to_matrix(vertices, "vertices", -1, 2), "vertices");
        return point_polygon_distance(pt, poly);
      },
      py::arg("p"), py::arg("vertices"), R"doc(
Exact signed distance from point ``p`` to a convex polygon (vertices in
either orientation; non-convex input raises ``ValueError``). Inside, the
nearest edge gives the (negative) distance and the normal.

>>> import motionlab as ml
>>> d = ml.point_polygon_distance((2, 2), [(0, 0), (1, 0), (1, 1), (0, 1)])
>>> round(d.distance, 12), d.witness_obstacle.tolist()
(1.414213562373, [1.0, 1.0])
)doc");

  py::class_<PyContact>(m, "ContactPoint", R"doc(
One contact of a robot: ``psi`` (signed distance), ``normal`` (obstacle ->
free space), ``witness_robot``, ``witness_obstacle``, ``obstacle`` (index;
polygons first, then circles), ``link`` (robot part) and ``w``, the column
``J^T n`` of the contact matrix W.

>>> import motionlab as ml
>>> robot = ml.PointRobot(circles=[(2, 0, 1)])
>>> c = robot.contacts((0, 0), 5.0)[0]
>>> c.psi, c.normal.tolist(), c.w.tolist()
(1.0, [-1.0, 0.0], [-1.0, 0.0])
)doc")
      .def_property_readonly("psi", [](const PyContact& c) { return c.c.psi; },
                             "Signed distance.\n\n>>> ml.PointRobot(circles=[(2, 0, 1)]).contacts((0, 0), 5)[0].psi\n1.0")
      .def_property_readonly("normal", [](const PyContact& c) { return np2(c.c.normal); },
                             "Unit normal.\n\n>>> ml.PointRobot(circles=[(0, 2, 1)]).contacts((0, 0), 5)[0].normal.tolist()\n"
                             "[0.0, -1.0]")
      .def_property_readonly("witness_robot", [](const PyContact& c) { return np2(c.c.witness_robot); },
                             "Witness on the robot.\n\n"
                             ">>> ml.PointRobot(circles=[(0, 2, 1)]).contacts((0, 0), 5)[0].witness_robot.tolist()\n[0.0, 0.0]")
      .def_property_readonly("witness_obstacle", [](const PyContact& c) { return np2(c.c.witness_obstacle); },
                             "Witness on the obstacle.\n\n"
                             ">>> ml.PointRobot(circles=[(0, 2, 1)]).contacts((0, 0), 5)[0].witness_obstacle.tolist()\n"
                             "[0.0, 1.0]")
      .def_property_readonly("obstacle", [](const PyContact& c) { return c.c.obstacle; },
                             "Obstacle index.\n\n>>> ml.PointRobot(circles=[(0, 2, 1)]).contacts((0, 0), 5)[0].obstacle\n0")
      .def_property_readonly("link", [](const PyContact& c) { return c.c.link; },
                             "Robot part (link index of the 2R arm, 0 for a point).\n\n"
                             ">>> ml.TwoLinkDynamics([(1.5, 0.5, 0.2)]).contacts((0, 0), 9)[1].link\n1")
      .def_property_readonly("w", [](const PyContact& c) { return to_numpy(c.w); },
                             "Column J^T n of W.\n\n>>> ml.PointRobot(circles=[(0, 2, 1)]).contacts((0, 0), 5)[0].w.tolist()\n"
                             "[0.0, -1.0]")
      .def("__repr__", [](const PyContact& c) {
        std::ostringstream o;
        o << "ContactPoint(psi=" << c.c.psi << ", obstacle=" << c.c.obstacle << ", link=" << c.c.link << ")";
        return o.str();
      });

  py::class_<Robot, std::shared_ptr<Robot>>(m, "Robot", R"doc(
Base class of the robots the complementarity stepper drives
(``PointRobot``, ``TwoLinkDynamics``): mass matrix, Coriolis matrix,
contacts, clearance.

>>> import motionlab as ml
>>> isinstance(ml.PointRobot(), ml.Robot)
True
)doc")
      .def_property_readonly("dof", &Robot::dof, "Number of coordinates.\n\n>>> ml.PointRobot().dof\n2")
      .def(
          "mass",
          [](const Robot& r, py::handle q) {
            MatX M;
            r.mass(state_arg(r, q, "q"), M);
            return to_numpy(M);
          },
          py::arg("q"), "Mass matrix M(q).\n\n>>> ml.PointRobot(mass=2).mass((0, 0)).tolist()\n[[2.0, 0.0], [0.0, 2.0]]")
      .def(
          "coriolis",
          [](const Robot& r, py::handle q, py::handle v) {
            MatX C;
            r.coriolis_matrix(state_arg(r, q, "q"), state_arg(r, v, "v"), C);
            return to_numpy(C);
          },
          py::arg("q"), py::arg("v"),
          "Coriolis/centrifugal matrix C(q, v); the force term is C(q, v) @ v.\n\n"
          ">>> ml.TwoLinkDynamics([]).coriolis((0, 1.5707963267948966), (1, 0)).round(12).tolist()\n"
          "[[-0.0, -0.5], [0.5, 0.0]]")
      .def("contacts", &contacts_py, py::arg("q"), py::arg("activation") = 1e300,
           "Contacts with psi < activation (all of them by default), as ``ContactPoint`` s.\n\n"
           ">>> len(ml.TwoLinkDynamics([(1.5, 0.5, 0.2)]).contacts((0, 0)))\n2")
      .def(
          "clearance", [](const Robot& r, py::handle q) { return r.clearance(state_arg(r, q, "q")); }, py::arg("q"),
          "Smallest signed distance to any obstacle (inf without obstacles).\n\n"
          ">>> ml.PointRobot(circles=[(3, 4, 1)]).clearance((0, 0))\n4.0")
      .def(
          "in_collision",
          [](const Robot& r, py::handle q, double margin) {
            require_finite(margin, "margin");
            return r.in_collision(state_arg(r, q, "q"), margin);
          },
          py::arg("q"), py::arg("margin") = 0.0,
          "clearance(q) < margin.\n\n>>> ml.PointRobot(circles=[(0, 0, 1)]).in_collision((0.5, 0))\nTrue")
      .def(
          "kinetic_energy",
          [](const Robot& r, py::handle q, py::handle v) {
            return r.kinetic_energy(state_arg(r, q, "q"), state_arg(r, v, "v"));
          },
          py::arg("q"), py::arg("v"), "0.5 v^T M(q) v.\n\n>>> ml.PointRobot(mass=2).kinetic_energy((0, 0), (1, 1))\n2.0");

  py::class_<PointRobot, Robot, std::shared_ptr<PointRobot>>(m, "PointRobot", R"doc(
A point mass in the plane (paper example 1): q = (x, y), M = mass * I, no
Coriolis term, contact Jacobian = identity. ``polygons`` is a list of (k, 2)
vertex arrays of convex polygons (either orientation), ``circles`` a (k, 3)
array of (x, y, r).

>>> import motionlab as ml
>>> robot = ml.PointRobot(polygons=[[(0, 0), (1, 0), (1, 1), (0, 1)]], circles=[(3, 0.5, 0.5)])
>>> robot.clearance((2, 0.5))
0.5
)doc")
      .def(py::init([](py::object polygons, py::object circles, double mass) {
             Obstacles o;
             if (!polygons.is_none()) {
               if (!py::isinstance<py::iterable>(polygons) || py::isinstance<py::str>(polygons))
                 invalid("polygons", "expected a list of (k, 2) vertex arrays");
               size_t i = 0;
               for (py::handle p : polygons) {
                 const std::string name = "polygons[" + std::to_string(i++) + "]";
                 o.polygons.push_back(make_convex_polygon(to_matrix(p, name.c_str(), -1, 2), name));
               }
             }
             o.circles = circles_arg(circles);
             return std::make_shared<PointRobot>(std::move(o), mass);
           }),
           py::arg("polygons") = py::none(), py::arg("circles") = py::none(), py::arg("mass") = 1.0)
      .def_property_readonly(
          "polygons",
          [](const PointRobot& r) {
            py::list out;
            for (const auto& p : r.obstacles().polygons) out.append(to_numpy(MatX(p.vertices)));
            return out;
          },
          "Polygon vertices, counter-clockwise.\n\n"
          ">>> ml.PointRobot(polygons=[[(0, 0), (0, 1), (1, 0)]]).polygons[0].tolist()\n"
          "[[1.0, 0.0], [0.0, 1.0], [0.0, 0.0]]")
      .def_property_readonly("circles", [](const PointRobot& r) { return to_numpy(circles_matrix(r.obstacles().circles)); },
                             "Circles (k, 3).\n\n>>> ml.PointRobot(circles=[(1, 2, 3)]).circles.tolist()\n[[1.0, 2.0, 3.0]]")
      .def_property_readonly("mass_value", &PointRobot::mass_value, "The mass m.\n\n>>> ml.PointRobot().mass_value\n1.0")
      .def("__repr__", [](const PointRobot& r) {
        std::ostringstream o;
        o << "PointRobot(polygons=" << r.obstacles().polygons.size() << ", circles=" << r.obstacles().circles.size()
          << ", mass=" << r.mass_value() << ")";
        return o.str();
      });

  const auto& two = two_link_option_table();
  publish("TwoLinkDynamics", specs_of(two));
  py::class_<TwoLinkDynamics, Robot, std::shared_ptr<TwoLinkDynamics>>(m, "TwoLinkDynamics", with_options_doc(R"doc(
Gravity-free planar 2R arm with its base at the origin (paper example 2,
eq. 10-11): masses ``m1, m2``, lengths ``l1, l2``, centre-of-mass distances
``r1, r2`` from the proximal joint, inertias ``I1, I2`` about the centres
(uniform rods by default). ``circles`` (k, 3) are the obstacles; every
(circle, link) pair is a contact.

>>> import motionlab as ml
>>> arm = ml.TwoLinkDynamics([(1.5, 0.5, 0.2)])
>>> arm.mass((0, 0)).round(6).tolist()
[[2.666667, 0.833333], [0.833333, 0.333333]]
)doc", specs_of(two)))
      .def(py::init([](py::object circles, py::handle m1, py::handle m2, py::handle l1, py::handle l2,
                       py::handle r1, py::handle r2, py::handle I1, py::handle I2, const py::kwargs& kw) {
             const auto& t = two_link_option_table();
             no_other_options(t, kw);
             TwoLinkParams p;
             set_options(t, p, {{"m1", m1}, {"m2", m2}, {"l1", l1}, {"l2", l2},
                                {"r1", r1}, {"r2", r2}, {"I1", I1}, {"I2", I2}});
             return std::make_shared<TwoLinkDynamics>(circles_arg(circles), p);
           }),
           py::arg("circles") = py::none(), option_arg(two, "m1"), option_arg(two, "m2"), option_arg(two, "l1"),
           option_arg(two, "l2"), option_arg(two, "r1"), option_arg(two, "r2"), option_arg(two, "I1"),
           option_arg(two, "I2"))
      .def_property_readonly("circles", [](const TwoLinkDynamics& a) { return to_numpy(circles_matrix(a.circles())); },
                             "Obstacle circles (k, 3).\n\n>>> ml.TwoLinkDynamics([(1, 1, 0.1)]).circles.tolist()\n"
                             "[[1.0, 1.0, 0.1]]")
      .def_property_readonly(
          "params",
          [](const TwoLinkDynamics& a) {
            return options_dict(two_link_option_table(), a.params());
          },
          "The parameters as a dict.\n\n>>> ml.TwoLinkDynamics(l2=0.5).params['l2']\n0.5")
      .def_property_readonly("alpha", &TwoLinkDynamics::alpha,
                             "alpha = I1 + I2 + m1 r1^2 + m2 (l1^2 + r2^2).\n\n>>> round(ml.TwoLinkDynamics().alpha, 6)\n1.666667")
      .def_property_readonly("beta", &TwoLinkDynamics::beta, "beta = m2 l1 r2.\n\n>>> ml.TwoLinkDynamics().beta\n0.5")
      .def_property_readonly("delta", &TwoLinkDynamics::delta,
                             "delta = I2 + m2 r2^2.\n\n>>> round(ml.TwoLinkDynamics().delta, 6)\n0.333333")
      .def(
          "elbow", [](const TwoLinkDynamics& a, py::handle q) { return np2(a.elbow(state_arg(a, q, "q"))); },
          py::arg("q"), "Elbow position.\n\n>>> ml.TwoLinkDynamics().elbow((0, 1)).tolist()\n[1.0, 0.0]")
      .def(
          "tip", [](const TwoLinkDynamics& a, py::handle q) { return np2(a.tip(state_arg(a, q, "q"))); }, py::arg("q"),
          "Tip position.\n\n>>> ml.TwoLinkDynamics().tip((0, 0)).tolist()\n[2.0, 0.0]")
      .def("__repr__", [](const TwoLinkDynamics& a) {
        std::ostringstream o;
        const TwoLinkParams& p = a.params();
        o << "TwoLinkDynamics(circles=" << a.circles().size() << ", m1=" << p.m1 << ", m2=" << p.m2 << ", l1=" << p.l1
          << ", l2=" << p.l2 << ")";
        return o.str();
      });
}

MOTIONLAB_BIND(92, init_contact)
