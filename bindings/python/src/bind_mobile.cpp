// Python bindings of the mobile base: mecanum kinematics, the path follower
// and the LiDAR.
#include <sstream>

#include "convert.hpp"
#include "motionlab/mobile.hpp"
#include "nogil.hpp"
#include "options.hpp"
#include "registry.hpp"

namespace py = pybind11;
using namespace motionlab;
using namespace motionlab_py;

namespace {

// (3,) or (m, 3) twists / (4,) or (m, 4) wheel speeds.
py::object mecanum_map(const Mecanum& m, py::handle obj, const char* name, int in, bool inverse) {
  auto a = as_array(obj, name);
  if (a.ndim() == 1) {
    const VecX v = to_vector(obj, name, in);
    if (inverse) return to_numpy(VecX(m.inverse(Vec3(v))));
    return to_numpy(VecX(m.forward(Vec4(v))));
  }
  const MatX M = to_matrix(obj, name, -1, in);
  return to_numpy(inverse ? m.inverse_batch(M) : m.forward_batch(M));
}

py::array_t<int> cells_numpy(const CellMat& c) {
  py::array_t<int> out({c.rows(), Eigen::Index(2)});
  auto v = out.mutable_unchecked<2>();
  for (Eigen::Index i = 0; i < c.rows(); ++i) {
    v(i, 0) = c(i, 0);
    v(i, 1) = c(i, 1);
  }
  return out;
}

}  // namespace

static void init_mobile(py::module_& m) {
  const auto& mec = mecanum_option_table();
  const auto& follow = follow_option_table();
  const auto& lid = lidar_option_table();
  publish("Mecanum", specs_of(mec));
  publish("follow_path", specs_of(follow));
  publish("Lidar", specs_of(lid));
  py::class_<Mecanum>(m, "Mecanum", with_options_doc(R"doc(
Kinematics of a four-mecanum-wheel base (KUKA youBot defaults): wheel
radius ``r``, half wheelbase and half track, in metres.

Body frame x forward, y left; twist ``(vx, vy, wz)``. Wheel order
front-left, front-right, rear-left, rear-right; a positive wheel speed
(rad/s) rolls that wheel forward. With k = half_wheelbase + half_track::

    w_fl = (vx - vy - k wz) / r      w_fr = (vx + vy + k wz) / r
    w_rl = (vx + vy - k wz) / r      w_rr = (vx - vy + k wz) / r

>>> import motionlab as ml
>>> b = ml.Mecanum()
>>> (b.inverse([0.0, 0.2, 0.0]) * b.r).round(12).tolist()   # sideways to the left
[-0.2, 0.2, 0.2, -0.2]
>>> b.forward(b.inverse([0.1, -0.2, 0.5])).round(12).tolist()
[0.1, -0.2, 0.5]
)doc", specs_of(mec)))
      .def(py::init([](py::handle r, py::handle lx, py::handle ly, const py::kwargs& kw) {
             const auto& t = mecanum_option_table();
             no_other_options(t, kw);
             MecanumParams p;
             set_options(t, p, {{"r", r}, {"half_wheelbase", lx}, {"half_track", ly}});
             return Mecanum(p);
           }),
           option_arg(mec, "r"), option_arg(mec, "half_wheelbase"), option_arg(mec, "half_track"))
      .def_property_readonly(
          "options",
          [](const Mecanum& b) {
            return options_dict(mecanum_option_table(), MecanumParams{b.r(), b.half_wheelbase(), b.half_track()});
          },
          "The geometry as a dict.\n\n>>> import motionlab as ml\n>>> ml.Mecanum().options['r']\n0.0475")
      .def_property_readonly("r", &Mecanum::r, "Wheel radius (m).")
      .def_property_readonly("half_wheelbase", &Mecanum::half_wheelbase, "Half the front-rear wheel distance (m).")
      .def_property_readonly("half_track", &Mecanum::half_track, "Half the left-right wheel distance (m).")
      .def(
          "inverse", [](const Mecanum& b, py::handle t) { return mecanum_map(b, t, "twist", 3, true); },
          py::arg("twist"), R"doc(
Wheel speeds (rad/s) for a body twist: (3,) -> (4,), or (m, 3) -> (m, 4).

>>> import motionlab as ml
>>> b = ml.Mecanum()
>>> round(float(b.inverse([0.3, 0, 0])[0]), 6)        # 0.3 / 0.0475
6.315789
)doc")
      .def(
          "forward", [](const Mecanum& b, py::handle w) { return mecanum_map(b, w, "wheels", 4, false); },
          py::arg("wheels"), R"doc(
Body twist (vx, vy, wz) from four wheel speeds: (4,) -> (3,), or (m, 4) -> (m, 3).
Inconsistent wheel speeds (rollers slipping) give the least-squares twist.

>>> import motionlab as ml
>>> ml.Mecanum(r=0.05).forward([2.0, 2.0, 2.0, 2.0]).round(12).tolist()
[0.1, 0.0, 0.0]
)doc")
      .def_property_readonly(
          "inverse_matrix", [](const Mecanum& b) { return to_numpy(MatX(b.inverse_matrix())); },
          "4 x 3 matrix J with wheels = J @ twist.")
      .def_property_readonly(
          "forward_matrix", [](const Mecanum& b) { return to_numpy(MatX(b.forward_matrix())); },
          "3 x 4 matrix F with twist = F @ wheels (F @ J = I).")
      .def("__repr__", [](const Mecanum& b) {
        std::ostringstream s;
        s << "Mecanum(r=" << b.r() << ", half_wheelbase=" << b.half_wheelbase() << ", half_track=" << b.half_track()
          << ")";
        return s.str();
      });

  py::class_<FollowResult>(m, "FollowResult", R"doc(
Result of ``follow_path``: traversed ``time`` (s) and ``length`` (m),
``trajectory`` (m, 3) rows (t, x, y) every dt (the last row at t = time) and
``velocity`` (m, 2) in the world frame at the same instants.

>>> import motionlab as ml
>>> r = ml.follow_path([[0, 0], [3, 0]])
>>> round(r.time, 9), r.length, r.trajectory.shape[1]
(10.6, 3.0, 3)
)doc")
      .def_readonly("time", &FollowResult::time)
      .def_readonly("length", &FollowResult::length)
      .def_property_readonly("trajectory", [](const FollowResult& r) { return to_numpy(r.trajectory); })
      .def_property_readonly("velocity", [](const FollowResult& r) { return to_numpy(r.velocity); })
      .def("__repr__", [](const FollowResult& r) {
        std::ostringstream s;
        s << "FollowResult(time=" << r.time << ", length=" << r.length << ", samples=" << r.trajectory.rows() << ")";
        return s.str();
      });

  m.def(
      "follow_path",
      [](py::handle path, py::handle v_max, py::handle a_max, py::handle dt, py::handle v0, const py::kwargs& kw) {
        const auto& t = follow_option_table();
        no_other_options(t, kw);
        const MatX P = to_matrix(path, "path", -1, 2);
        FollowOptions o;
        set_options(t, o, {{"v_max", v_max}, {"a_max", a_max}, {"dt", dt}, {"v0", v0}});
        return without_gil([&] { return follow_path(P, o); });
      },
      py::arg("path"), option_arg(follow, "v_max"), option_arg(follow, "a_max"), option_arg(follow, "dt"),
      option_arg(follow, "v0"), with_options_doc(R"doc(
Drives a holonomic base along the polyline ``path`` (k, 2) to its end with
speed <= v_max (m/s) and tangential acceleration <= a_max (m/s^2), starting
at speed v0 and stopping at the end. At a vertex turning by theta the speed
is capped at ``v_max * (1 + cos(theta)) / 2`` (full speed straight on, half
at a right angle, a stop before a U-turn); between vertices the speed
profile is trapezoidal and as fast as these rules allow.

>>> import motionlab as ml
>>> r = ml.follow_path([[0, 0], [2, 0], [2, 2]])     # a right-angle corner
>>> round(r.time, 6), r.length
(14.083333, 4.0)
)doc", specs_of(follow)));

  py::class_<LidarScan>(m, "LidarScan", R"doc(
One LiDAR scan: ``angles`` (n,) beam directions in the world frame,
``ranges`` (n,) with ``inf`` where nothing returned, ``hit`` (n,) bool,
``points`` (h, 2) world points of the returns and ``cells`` (h, 2) the
(row, col) of the occupied cell each came from.

>>> import motionlab as ml
>>> import numpy as np
>>> m = ml.GridMap(np.zeros((40, 40), bool), 0.05)
>>> _ = m.add_obstacle(rectangle=(1.5, 0.0, 2.0, 2.0))
>>> s = ml.Lidar().scan(m, (0.5, 1.0, 0.0))
>>> round(float(s.ranges[341]), 3), int(s.hit.sum()) == len(s.points)
(1.0, True)
)doc")
      .def_property_readonly("angles", [](const LidarScan& s) { return to_numpy(s.angles); })
      .def_property_readonly("ranges", [](const LidarScan& s) { return to_numpy(s.ranges); })
      .def_property_readonly("hit",
                             [](const LidarScan& s) {
                               py::array_t<bool> out(s.hit.size());
                               for (Eigen::Index i = 0; i < s.hit.size(); ++i) out.mutable_data()[i] = s.hit[i];
                               return out;
                             })
      .def_property_readonly("points", [](const LidarScan& s) { return to_numpy(s.points); })
      .def_property_readonly("cells", [](const LidarScan& s) { return cells_numpy(s.cells); })
      .def("__repr__", [](const LidarScan& s) {
        std::ostringstream o;
        o << "LidarScan(beams=" << s.ranges.size() << ", hits=" << s.points.rows() << ")";
        return o.str();
      });

  py::class_<Lidar>(m, "Lidar", with_options_doc(R"doc(
Simulated 2-D laser scanner (defaults of the paper's Hokuyo URG-04LX: range
0.02-5.6 m, 240 degree field of view, 360/1024 degree steps, 10 Hz).
Angles are in radians. Beams are cast through the grid cell by cell (exact
traversal); a beam returns the distance at which it enters the first
occupied cell, or ``inf`` when that is beyond ``range_max``, below
``range_min`` or outside the map. ``noise_sigma`` (m) adds seeded Gaussian
range noise: the same seed repeats the same sequence of scans.

>>> import math, motionlab as ml
>>> l = ml.Lidar(noise_sigma=0.01, seed=3)
>>> l.beams, round(math.degrees(l.fov))
(683, 240)
)doc", specs_of(lid)))
      .def(py::init([](py::handle rmin, py::handle rmax, py::handle fov, py::handle step, py::handle rate,
                       py::handle sigma, py::handle seed, const py::kwargs& kw) {
             const auto& t = lidar_option_table();
             no_other_options(t, kw);
             LidarOptions o;
             set_options(t, o, {{"range_min", rmin}, {"range_max", rmax}, {"fov", fov}, {"step", step},
                                {"rate", rate}, {"noise_sigma", sigma}, {"seed", seed}});
             return Lidar(o);
           }),
           option_arg(lid, "range_min"), option_arg(lid, "range_max"), option_arg(lid, "fov"), option_arg(lid, "step"),
           option_arg(lid, "rate"), option_arg(lid, "noise_sigma"), option_arg(lid, "seed"))
      .def_property_readonly(
          "options", [](const Lidar& l) { return options_dict(lidar_option_table(), l.options()); },
          "The parameters as a dict (seed: the last one set).\n\n>>> import motionlab as ml\n"
          ">>> ml.Lidar().options['range_max']\n5.6")
      .def_property_readonly("range_min", &Lidar::range_min)
      .def_property_readonly("range_max", &Lidar::range_max)
      .def_property_readonly("fov", &Lidar::fov)
      .def_property_readonly("step", &Lidar::step)
      .def_property_readonly("rate", &Lidar::rate)
      .def_property_readonly("period", &Lidar::period)
      .def_property_readonly("noise_sigma", &Lidar::noise_sigma)
      .def_property_readonly("seed", &Lidar::seed)
      .def_property_readonly("beams", &Lidar::beams)
      .def(
          "beam_angles", [](const Lidar& l) { return to_numpy(l.beam_angles()); },
          R"doc(
Beam directions relative to the heading, (n,), from -fov/2 upward.

>>> import motionlab as ml
>>> a = ml.Lidar().beam_angles()
>>> len(a), round(float(a[0]), 6)
(683, -2.094395)
)doc")
      .def(
          "scan",
          [](Lidar& l, const GridMap& map, py::handle pose) {
            const Vec3 p = to_vector(pose, "pose", 3);
            // Keeps the GIL: a scan advances the scanner's noise generator,
            // so two threads scanning with one Lidar must not overlap.
            return l.scan(map, p);
          },
          py::arg("map"), py::arg("pose"), R"doc(
Scans ``map`` (a GridMap) from ``pose`` = (x, y, heading) -> ``LidarScan``.
Each call draws fresh noise from the scanner's generator.

>>> import motionlab as ml
>>> import numpy as np
>>> m = ml.GridMap(np.zeros((40, 40), bool), 0.05)
>>> _ = m.add_obstacle(rectangle=(0.0, 1.5, 2.0, 2.0))   # a wall 1 m to the left
>>> s = ml.Lidar().scan(m, (1.0, 0.5, 1.5707963267948966))
>>> round(float(s.ranges[341]), 3)
1.0
)doc")
      .def(
          "reset", [](Lidar& l, py::handle seed) { l.reset(to_seed(seed)); }, py::arg("seed"),
          "Restarts the noise sequence with ``seed``.\n\n>>> import motionlab as ml\n>>> l = ml.Lidar()\n"
          ">>> l.reset(7); l.seed\n7")
      .def("__repr__", [](const Lidar& l) {
        std::ostringstream s;
        s << "Lidar(range_min=" << l.range_min() << ", range_max=" << l.range_max() << ", fov=" << l.fov()
          << ", step=" << l.step() << ", rate=" << l.rate() << ", noise_sigma=" << l.noise_sigma()
          << ", seed=" << l.seed() << ")";
        return s.str();
      });
}

MOTIONLAB_BIND(85, init_mobile)
