// Python binding of motionlab::PlanarArm (kinematics.hpp).
#include <sstream>

#include "convert.hpp"
#include "motionlab/kinematics.hpp"
#include "nogil.hpp"
#include "registry.hpp"

namespace py = pybind11;
using namespace motionlab_py;
using motionlab::PlanarArm;

namespace {

std::string fmt_vec(const Eigen::VectorXd& v) {
  std::ostringstream s;
  s << "[";
  for (Eigen::Index i = 0; i < v.size(); ++i) s << (i ? ", " : "") << v[i];
  s << "]";
  return s.str();
}

std::string arm_repr(const PlanarArm& a) {
  std::ostringstream s;
  s << "PlanarArm(lengths=" << fmt_vec(a.lengths()) << ", base=(" << a.base()[0] << ", "
    << a.base()[1] << "), base_angle=" << a.base_angle() << ")";
  return s.str();
}

}  // namespace

static void init_kinematics(py::module_& m) {
  py::class_<PlanarArm>(m, "PlanarArm", R"doc(
An n-link planar serial chain.

Joint ``i`` turns link ``i`` relative to link ``i-1``; link 0 is measured
from ``base_angle``. Angles in radians, counter-clockwise positive.

Parameters
----------
lengths : array_like, shape (n,)
    Link lengths, each finite and > 0.
base : array_like, shape (2,)
    Position of joint 0.
base_angle : float
    Direction of the zero configuration (``pi`` gives a mirrored arm).

>>> import motionlab as ml
>>> arm = ml.PlanarArm([60.0, 60.0], base=(100.0, 0.0))
>>> arm.fk([0.0, 0.0]).tolist()
[[100.0, 0.0], [160.0, 0.0], [220.0, 0.0]]
>>> arm.reach, arm.inner_reach
(120.0, 0.0)
)doc")
      .def(py::init([](py::object lengths, py::object base, py::object base_angle) {
             return PlanarArm(to_vector(lengths, "lengths"), to_vector(base, "base", 2),
                              to_scalar(base_angle, "base_angle"));
           }),
           py::arg("lengths"), py::arg("base") = py::make_tuple(0.0, 0.0),
           py::arg("base_angle") = 0.0)
      .def_property_readonly("n", &PlanarArm::n, "Number of links.\n\n>>> ml.PlanarArm([1, 2, 3]).n\n3")
      .def_property_readonly(
          "lengths", [](const PlanarArm& a) { return to_numpy(a.lengths()); },
          "Link lengths, shape (n,).\n\n>>> ml.PlanarArm([1.0, 2.0]).lengths.tolist()\n[1.0, 2.0]")
      .def_property_readonly(
          "base", [](const PlanarArm& a) { return to_numpy(Eigen::VectorXd(a.base())); },
          "Base point, shape (2,).\n\n>>> ml.PlanarArm([1.0], base=(3, 4)).base.tolist()\n[3.0, 4.0]")
      .def_property_readonly("base_angle", &PlanarArm::base_angle,
                             "Base angle in radians.\n\n>>> ml.PlanarArm([1.0], base_angle=0.5).base_angle\n0.5")
      .def_property_readonly("reach", &PlanarArm::reach,
                             "Sum of the link lengths: the outer radius of the workspace.\n\n"
                             ">>> ml.PlanarArm([3.0, 1.0]).reach\n4.0")
      .def_property_readonly("inner_reach", &PlanarArm::inner_reach,
                             "max(0, 2 max L - sum L): radius of the hole around the base.\n\n"
                             ">>> ml.PlanarArm([3.0, 1.0]).inner_reach\n2.0")
      .def(
          "fk",
          [](const PlanarArm& a, py::object q) {
            const Eigen::VectorXd qv = to_vector(q, "q", a.n());
            return to_numpy(Eigen::MatrixXd(a.fk(qv)));
          },
          py::arg("q"), R"doc(
Forward kinematics: every joint point, shape (n+1, 2).

Row 0 is the base, the last row the end effector.

>>> ml.PlanarArm([1.0, 1.0]).fk([0.0, 1.5707963267948966]).round(12).tolist()
[[0.0, 0.0], [1.0, 0.0], [1.0, 1.0]]
)doc")
      .def(
          "fk_batch",
          [](const PlanarArm& a, py::object Q) {
            const Eigen::MatrixXd Qm = to_matrix(Q, "Q", -1, a.n());
            PlanarArm::check_angles(Qm.data(), Qm.size(), "Q");
            const Eigen::Index m = Qm.rows(), n = a.n();
            py::array_t<double> out({m, n + 1, Eigen::Index(2)});
            double* dst = out.mutable_data();
            {
              ReleaseGil release;
              // C-order (m, n+1, 2): x and y of one point are adjacent.
              for (Eigen::Index i = 0; i < m; ++i) {
                double* row = dst + i * (n + 1) * 2;
                a.fk_unchecked(Qm.data() + i, m, row, row + 1, 2);
              }
            }
            return out;
          },
          py::arg("Q"), R"doc(
Batch forward kinematics over the rows of ``Q`` (m, n): shape (m, n+1, 2).

>>> arm = ml.PlanarArm([1.0, 1.0])
>>> arm.fk_batch([[0.0, 0.0], [3.141592653589793, 0.0]])[:, -1].round(12).tolist()
[[2.0, 0.0], [-2.0, 0.0]]
)doc")
      .def(
          "end_effector",
          [](const PlanarArm& a, py::object q) {
            return to_numpy(Eigen::VectorXd(a.end_effector(to_vector(q, "q", a.n()))));
          },
          py::arg("q"), R"doc(
End-effector position, shape (2,).

>>> ml.PlanarArm([60.0, 60.0], base=(100.0, 0.0)).end_effector([0.0, 0.0]).tolist()
[220.0, 0.0]
)doc")
      .def(
          "jacobian",
          [](const PlanarArm& a, py::object q) {
            return to_numpy(Eigen::MatrixXd(a.jacobian(to_vector(q, "q", a.n()))));
          },
          py::arg("q"), R"doc(
Positional Jacobian of the end effector, shape (2, n).

Column i is the end-effector velocity when joint i turns at 1 rad/s.

>>> ml.PlanarArm([1.0, 1.0]).jacobian([0.0, 0.0]).tolist()
[[0.0, 0.0], [2.0, 1.0]]
)doc")
      .def(
          "segments",
          [](const PlanarArm& a, py::object q) {
            const Eigen::VectorXd qv = to_vector(q, "q", a.n());
            PlanarArm::check_angles(qv.data(), qv.size(), "q");
            const Eigen::Index n = a.n();
            py::array_t<double> out({n, Eigen::Index(2), Eigen::Index(2)});
            double* dst = out.mutable_data();
            // Joint points written with stride 2 into rows 0 and 1 of each link.
            std::vector<double> xy(static_cast<size_t>(2 * (n + 1)));
            a.fk_unchecked(qv.data(), 1, xy.data(), xy.data() + 1, 2);
            for (Eigen::Index i = 0; i < n; ++i) {
              std::copy(xy.data() + 2 * i, xy.data() + 2 * i + 4, dst + 4 * i);
            }
            return out;
          },
          py::arg("q"), R"doc(
The links as segments, shape (n, 2, 2): link i runs from ``s[i, 0]`` to ``s[i, 1]``.

>>> ml.PlanarArm([1.0, 2.0]).segments([0.0, 0.0]).tolist()
[[[0.0, 0.0], [1.0, 0.0]], [[1.0, 0.0], [3.0, 0.0]]]
)doc")
      .def("__repr__", &arm_repr);
}

MOTIONLAB_BIND(10, init_kinematics)
