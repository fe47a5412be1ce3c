// Uses the installed motionlab like any C++ program would and checks each
// answer against an independent value: exits 0 and prints "consumer ok" when
// all hold, else prints what failed and exits 1.
#include <cmath>
#include <cstdio>
#include <string>

#include <motionlab/ik.hpp>
#include <motionlab/kinematics.hpp>
#include <motionlab/lcp.hpp>
#include <motionlab/spline.hpp>
#ifdef CONSUMER_WITH_RENDER
#include <motionlab/render.hpp>
#endif

namespace ml = motionlab;

static int failures = 0;
static void expect(bool ok, const std::string& what) {
  std::printf("%s %s\n", ok ? "ok  " : "FAIL", what.c_str());
  if (!ok) ++failures;
}

int main() {
  // IK of a two-link arm; the solution is checked by the closed-form forward
  // kinematics written out here, not by the library's own fk.
  ml::PlanarArm arm((ml::VecX(2) << 60.0, 60.0).finished(), ml::Vec2(100.0, 0.0));
  const ml::Vec2 target(150.0, 60.0);
  ml::IKResult ik = ml::ik_jacobian(arm, target, (ml::VecX(2) << 0.5, 0.5).finished());
  const double q1 = ik.q[0], q2 = ik.q[1];
  const double x = 100.0 + 60.0 * std::cos(q1) + 60.0 * std::cos(q1 + q2);
  const double y = 60.0 * std::sin(q1) + 60.0 * std::sin(q1 + q2);
  expect(ik.status == ml::IKStatus::converged, std::string("ik_jacobian status ") + ml::to_string(ik.status));
  expect(std::hypot(x - target[0], y - target[1]) < 1e-8, "ik_jacobian reaches the target (closed-form fk)");

  // A 2x2 LCP whose solution is interior (w = 0): z = M^-1 (-q) = (4/3, 7/3).
  ml::MatX M(2, 2);
  M << 2.0, 1.0, 1.0, 2.0;
  ml::LcpResult lcp = ml::lcp_lemke(M, (ml::VecX(2) << -5.0, -6.0).finished());
  expect(std::abs(lcp.z[0] - 4.0 / 3.0) < 1e-12 && std::abs(lcp.z[1] - 7.0 / 3.0) < 1e-12,
         "lcp_lemke z = (4/3, 7/3)");

  // Time-optimal spline durations (the NLopt dependency): the optimum keeps
  // every limit and makes at least one of them active.
  Eigen::MatrixXd Q(4, 1);
  Q << 0.0, 1.0, 0.5, 2.0;
  const Eigen::VectorXd v = Eigen::VectorXd::Constant(1, 1.0), a = Eigen::VectorXd::Constant(1, 2.0),
                        j = Eigen::VectorXd::Constant(1, 10.0);
  ml::TimeOptimalResult to = ml::time_optimal_spline(Q, v, a, j);
  const double rv = to.max_velocity[0] / v[0], ra = to.max_acceleration[0] / a[0],
               rj = to.max_jerk[0] / j[0];
  const double tight = std::max(rv, std::max(ra, rj));
  expect(to.total_time > 0.0 && to.total_time <= to.initial_time + 1e-9,
         "time_optimal_spline (" + ml::to_string(to.status) + ") total " + std::to_string(to.total_time) +
             " s <= initial " + std::to_string(to.initial_time) + " s");
  expect(tight <= 1.0 + 1e-6 && tight > 1.0 - 1e-3, "time_optimal_spline: limits kept, one active");

#ifdef CONSUMER_WITH_RENDER
  // The renderer's PNG codec (libpng): an image survives encode and decode.
  ml::render::Image img;
  img.width = 3;
  img.height = 2;
  for (int i = 0; i < 18; ++i) img.pixels.push_back(static_cast<std::uint8_t>(14 * i));
  const std::string path = "consumer.png";
  ml::render::write_png(img, path);
  ml::render::Image back = ml::render::read_png(path);
  expect(back.width == 3 && back.height == 2 && back.pixels == img.pixels, "render: PNG round trip");
  std::printf("render backends here: %zu\n", ml::render::available_backends().size());
#endif

  if (failures) {
    std::printf("consumer: %d check(s) failed\n", failures);
    return 1;
  }
  std::printf("consumer ok\n");
  return 0;
}
