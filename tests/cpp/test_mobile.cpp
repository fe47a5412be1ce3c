// Mobile base: mecanum kinematics against hand-computed wheel speeds and the
// round trip, the path follower against closed-form trapezoidal times and
// its limits, the LiDAR against walls at known distances.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "motionlab/geometry.hpp"
#include "motionlab/mobile.hpp"
#include "support.hpp"

using namespace motionlab;
using motionlab_test::expect_invalid;
using motionlab_test::kNaN;

namespace {
MatX rows(std::initializer_list<std::pair<double, double>> pts) {
  MatX P(static_cast<Eigen::Index>(pts.size()), 2);
  Eigen::Index i = 0;
  for (auto [x, y] : pts) P.row(i++) << x, y;
  return P;
}
}  // namespace

// ---- mecanum ---------------------------------------------------------------

TEST(Mecanum, KnownWheelSpeeds) {
  const Mecanum m;  // r = 0.0475, lx = 0.228, ly = 0.158
  const double r = 0.0475, k = 0.228 + 0.158;
  // Pure forward: every wheel rolls forward at v / r.
  Vec4 w = m.inverse(Vec3(0.3, 0, 0));
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(w[i], 0.3 / r, 1e-12);
  // Pure sideways to the left: front-left and rear-right backward, the other two forward.
  w = m.inverse(Vec3(0, 0.2, 0));
  EXPECT_NEAR(w[0], -0.2 / r, 1e-12);
  EXPECT_NEAR(w[1], 0.2 / r, 1e-12);
  EXPECT_NEAR(w[2], 0.2 / r, 1e-12);
  EXPECT_NEAR(w[3], -0.2 / r, 1e-12);
  // Pure counter-clockwise rotation: left wheels backward, right wheels forward, (lx+ly) wz / r.
  w = m.inverse(Vec3(0, 0, 1.0));
  EXPECT_NEAR(w[0], -k / r, 1e-12);
  EXPECT_NEAR(w[1], k / r, 1e-12);
  EXPECT_NEAR(w[2], -k / r, 1e-12);
  EXPECT_NEAR(w[3], k / r, 1e-12);
  // And back.
  const Vec3 tw = m.forward(Vec4(-1, 1, -1, 1) * (k / r));
  EXPECT_NEAR(tw[0], 0.0, 1e-12);
  EXPECT_NEAR(tw[1], 0.0, 1e-12);
  EXPECT_NEAR(tw[2], 1.0, 1e-12);
}

TEST(Mecanum, ContactPointModel) {
  // Second method: the wheel's contact point moves with the body velocity
  // v + w x p_i; a 45-degree roller only transmits the component along its
  // driven direction, so r w_i = v_px - sigma_i v_py (sigma = +1 for the
  // front-left/rear-right pair, -1 for the other diagonal).
  const Mecanum m(0.05, 0.3, 0.2);
  const double px[4] = {0.3, 0.3, -0.3, -0.3}, py[4] = {0.2, -0.2, 0.2, -0.2}, sigma[4] = {1, -1, -1, 1};
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int n = 0; n < 50; ++n) {
    const Vec3 tw(u(rng), u(rng), u(rng));
    const Vec4 w = m.inverse(tw);
    for (int i = 0; i < 4; ++i) {
      const double vpx = tw[0] - tw[2] * py[i], vpy = tw[1] + tw[2] * px[i];
      EXPECT_NEAR(0.05 * w[i], vpx - sigma[i] * vpy, 1e-12);
    }
  }
}

TEST(Mecanum, RoundTripAndBatch) {
  const Mecanum m;
  EXPECT_TRUE((m.forward_matrix() * m.inverse_matrix()).isApprox(Eigen::Matrix3d::Identity(), 1e-14));
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-2, 2);
  MatX T(20, 3);
  for (Eigen::Index i = 0; i < T.rows(); ++i) T.row(i) << u(rng), u(rng), u(rng);
  const MatX W = m.inverse_batch(T);
  ASSERT_EQ(W.rows(), 20);
  ASSERT_EQ(W.cols(), 4);
  const MatX T2 = m.forward_batch(W);
  EXPECT_LT((T2 - T).cwiseAbs().maxCoeff(), 1e-12);
  for (Eigen::Index i = 0; i < T.rows(); ++i) {
    const Vec4 wi = m.inverse(T.row(i).transpose());
    EXPECT_LT((W.row(i).transpose() - wi).cwiseAbs().maxCoeff(), 1e-13);
  }
  // Inconsistent wheel speeds (one wheel alone): the least-squares twist.
  const Vec3 t1 = m.forward(Vec4(1, 0, 0, 0));
  EXPECT_NEAR(t1[0], 0.0475 / 4, 1e-15);
  EXPECT_NEAR(t1[1], -0.0475 / 4, 1e-15);
  EXPECT_NEAR(t1[2], -0.0475 / (4 * 0.386), 1e-15);
}

TEST(Mecanum, Validation) {
  expect_invalid([] { Mecanum(0.0); }, "r");
  expect_invalid([] { Mecanum(0.05, -1); }, "half_wheelbase");
  expect_invalid([] { Mecanum(0.05, 0.2, kNaN); }, "half_track");
  const Mecanum m;
  expect_invalid([&] { m.inverse(Vec3(kNaN, 0, 0)); }, "twist");
  expect_invalid([&] { m.forward(Vec4(0, 0, kNaN, 0)); }, "wheels");
  expect_invalid([&] { m.inverse_batch(MatX::Zero(2, 4)); }, "twists");
  expect_invalid([&] { m.forward_batch(MatX::Zero(2, 3)); }, "wheels");
}

// ---- path follower -----------------------------------------------------------

TEST(Follower, StraightLineClosedForm) {
  // 3 m at 0.3 m/s, 0.5 m/s^2: 0.6 s up (0.09 m), 0.6 s down, 2.82 m cruise.
  FollowResult r = follow_path(rows({{0, 0}, {3, 0}}));
  EXPECT_NEAR(r.length, 3.0, 1e-12);
  EXPECT_NEAR(r.time, 1.2 + 2.82 / 0.3, 1e-12);
  // Short segment: triangular profile, peak sqrt(a L).
  r = follow_path(rows({{1, 1}, {1, 1.1}}));
  EXPECT_NEAR(r.time, 2 * std::sqrt(0.5 * 0.1) / 0.5, 1e-12);
  // Collinear interior points change nothing.
  r = follow_path(rows({{0, 0}, {1, 0}, {1, 0}, {2.5, 0}, {3, 0}}));
  EXPECT_NEAR(r.time, 1.2 + 2.82 / 0.3, 1e-12);
}

TEST(Follower, RightAngleCornerClosedForm) {
  // Corner cap v_max (1 + cos 90 deg) / 2 = 0.15 m/s. Per leg of 2 m:
  // 0 -> 0.3 in 0.6 s (0.09 m), 0.3 -> 0.15 in 0.3 s (0.0675 m), the rest cruising.
  const FollowResult r = follow_path(rows({{0, 0}, {2, 0}, {2, 2}}));
  const double leg = 0.6 + 0.3 + (2.0 - 0.09 - 0.0675) / 0.3;
  EXPECT_NEAR(r.time, 2 * leg, 1e-12);
  EXPECT_NEAR(r.length, 4.0, 1e-12);
  // A U-turn stops: two separate 1 m trips.
  const FollowResult u = follow_path(rows({{0, 0}, {1, 0}, {0, 0}}));
  EXPECT_NEAR(u.time, 2 * (1.2 + (1.0 - 0.18) / 0.3), 1e-12);
}

TEST(Follower, LimitsRespectedOnRandomPolylines) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-3, 3);
  for (int n = 0; n < 20; ++n) {
    MatX P(6, 2);
    for (int i = 0; i < 6; ++i) P.row(i) << u(rng), u(rng);
    FollowOptions o;
    o.dt = 0.01;
    const FollowResult r = follow_path(P, o);
    double L = 0;
    for (int i = 1; i < 6; ++i) L += (P.row(i) - P.row(i - 1)).norm();
    EXPECT_NEAR(r.length, L, 1e-9);
    EXPECT_GE(r.time, L / o.v_max);
    const MatX& T = r.trajectory;
    ASSERT_GE(T.rows(), 2);
    EXPECT_EQ(T(0, 0), 0.0);
    EXPECT_DOUBLE_EQ(T(T.rows() - 1, 0), r.time);
    EXPECT_NEAR(T(0, 1), P(0, 0), 1e-12);
    EXPECT_NEAR(T(T.rows() - 1, 2), P(5, 1), 1e-12);
    for (Eigen::Index k = 0; k < T.rows(); ++k) {
      const double speed = r.velocity.row(k).norm();
      EXPECT_LE(speed, o.v_max + 1e-12);
      // Every sample lies on the polyline.
      double dmin = 1e9;
      for (int i = 0; i + 1 < 6; ++i)
        dmin = std::min(dmin, point_segment_distance(Vec2(T(k, 1), T(k, 2)), P.row(i).transpose(),
                                                     P.row(i + 1).transpose()).distance);
      EXPECT_LT(dmin, 1e-9);
      if (k > 0) {
        const double dtk = T(k, 0) - T(k - 1, 0);
        // Speed changes at most a_max per unit time (the speed is continuous at corners).
        EXPECT_LE(std::abs(speed - r.velocity.row(k - 1).norm()), o.a_max * dtk + 1e-9);
        // Distance covered in a step never exceeds v_max dt.
        EXPECT_LE((T.row(k).tail<2>() - T.row(k - 1).tail<2>()).norm(), o.v_max * dtk + 1e-9);
      }
    }
  }
}

TEST(Follower, StartSpeedAndSinglePoint) {
  FollowOptions o;
  o.v0 = 0.3;  // already cruising: 3 m take 0.6 s of braking plus 2.91 m of cruise
  FollowResult r = follow_path(rows({{0, 0}, {3, 0}}), o);
  EXPECT_NEAR(r.time, 0.6 + 2.91 / 0.3, 1e-12);
  r = follow_path(rows({{2, 5}}));
  EXPECT_EQ(r.time, 0.0);
  EXPECT_EQ(r.length, 0.0);
  ASSERT_EQ(r.trajectory.rows(), 1);
  EXPECT_EQ(r.trajectory(0, 1), 2.0);
}

TEST(Follower, Validation) {
  expect_invalid([] { follow_path(MatX(0, 2)); }, "path");
  expect_invalid([] { follow_path(MatX::Zero(3, 3)); }, "path");
  expect_invalid([] { follow_path(rows({{0, 0}, {kNaN, 1}})); }, "path");
  FollowOptions o;
  o.v_max = 0;
  expect_invalid([&] { follow_path(rows({{0, 0}, {1, 1}}), o); }, "v_max");
  o = FollowOptions();
  o.a_max = -1;
  expect_invalid([&] { follow_path(rows({{0, 0}, {1, 1}}), o); }, "a_max");
  o = FollowOptions();
  o.dt = 0;
  expect_invalid([&] { follow_path(rows({{0, 0}, {1, 1}}), o); }, "dt");
  o = FollowOptions();
  o.v0 = kNaN;
  expect_invalid([&] { follow_path(rows({{0, 0}, {1, 1}}), o); }, "v0");
}

// ---- LiDAR -------------------------------------------------------------------

namespace {
// A 6 m x 4 m room of 0.05 m cells from origin (-1, -1) whose walls are the
// cells outside the inner rectangle [0, 4] x [0, 2].
GridMap room() {
  GridMap m(120, 80, 0.05, Vec2(-1, -1));
  m.add_rectangle(Vec2(-1, -1), Vec2(5, -0.01));
  m.add_rectangle(Vec2(-1, 2.01), Vec2(5, 3));
  m.add_rectangle(Vec2(-1, -1), Vec2(-0.01, 3));
  m.add_rectangle(Vec2(4.01, -1), Vec2(5, 3));
  return m;
}

// Distance from p along angle a to the boundary of [0, 4] x [0, 2] (p inside).
double box_range(const Vec2& p, double a) {
  const double c = std::cos(a), s = std::sin(a);
  double t = std::numeric_limits<double>::infinity();
  if (c > 1e-15) t = std::min(t, (4.0 - p.x()) / c);
  if (c < -1e-15) t = std::min(t, (0.0 - p.x()) / c);
  if (s > 1e-15) t = std::min(t, (2.0 - p.y()) / s);
  if (s < -1e-15) t = std::min(t, (0.0 - p.y()) / s);
  return t;
}
}  // namespace

TEST(Lidar, BeamLayout) {
  const Lidar l;
  EXPECT_EQ(l.beams(), 683);  // floor(240 / (360/1024)) + 1
  const VecX a = l.beam_angles();
  EXPECT_NEAR(a[0], -120.0 * Lidar::kPi / 180.0, 1e-12);
  EXPECT_NEAR(a[1] - a[0], 2 * Lidar::kPi / 1024, 1e-15);
  EXPECT_NEAR(l.period(), 0.1, 1e-15);
}

TEST(Lidar, RangesToWallsClosedForm) {
  const GridMap m = room();
  for (double heading : {0.0, 0.7, -2.0, 3.0}) {
    const Vec2 p(1.3, 0.8);
    Lidar l(0.02, 5.6, 240.0 * Lidar::kPi / 180.0, 2 * Lidar::kPi / 1024, 10, 0.0, 1);
    const LidarScan s = l.scan(m, Vec3(p.x(), p.y(), heading));
    ASSERT_EQ(s.ranges.size(), 683);
    EXPECT_EQ(s.points.rows(), 683);  // every beam hits a wall within 5.6 m
    Eigen::Index h = 0;
    for (Eigen::Index k = 0; k < s.ranges.size(); ++k) {
      EXPECT_NEAR(s.angles[k], heading - 120.0 * Lidar::kPi / 180.0 + k * 2 * Lidar::kPi / 1024, 1e-12);
      const double want = box_range(p, s.angles[k]);
      ASSERT_TRUE(s.hit[k]);
      EXPECT_NEAR(s.ranges[k], want, 1e-9) << "beam " << k << " heading " << heading;
      // The return point lies on the wall, and its cell is an occupied wall cell.
      EXPECT_NEAR(s.points(h, 0), p.x() + want * std::cos(s.angles[k]), 1e-9);
      EXPECT_EQ(m.state(s.cells(h, 0), s.cells(h, 1)), CellState::occupied);
      ++h;
    }
  }
  // Four axis directions by hand: 2.7 m ahead, 1.2 m left, 0.8 m right, 1.3 m behind.
  EXPECT_NEAR(Lidar::cast_ray(m, Vec2(1.3, 0.8), 0.0, 10), 2.7, 1e-9);
  EXPECT_NEAR(Lidar::cast_ray(m, Vec2(1.3, 0.8), Lidar::kPi / 2, 10), 1.2, 1e-9);
  EXPECT_NEAR(Lidar::cast_ray(m, Vec2(1.3, 0.8), -Lidar::kPi / 2, 10), 0.8, 1e-9);
  EXPECT_NEAR(Lidar::cast_ray(m, Vec2(1.3, 0.8), Lidar::kPi, 10), 1.3, 1e-9);
}

TEST(Lidar, RangeLimitsGiveNoReturn) {
  const GridMap m = room();
  // Range 1 m from (1.3, 0.8): only beams whose wall is within 1 m return.
  Lidar l(0.02, 1.0, 2 * Lidar::kPi, 2 * Lidar::kPi / 360, 10);
  const LidarScan s = l.scan(m, Vec3(1.3, 0.8, 0.0));
  int hits = 0;
  for (Eigen::Index k = 0; k < s.ranges.size(); ++k) {
    const double want = box_range(Vec2(1.3, 0.8), s.angles[k]);
    if (want <= 1.0 - 1e-9) {
      EXPECT_TRUE(s.hit[k]);
      EXPECT_NEAR(s.ranges[k], want, 1e-9);
      ++hits;
    } else if (want > 1.0 + 1e-9) {
      EXPECT_FALSE(s.hit[k]);
      EXPECT_TRUE(std::isinf(s.ranges[k]));
    }
  }
  EXPECT_GT(hits, 0);
  EXPECT_EQ(s.points.rows(), s.hit.count());
  // A wall closer than range_min returns nothing.
  Lidar near(0.5, 5.6);
  const LidarScan n = near.scan(m, Vec3(0.1, 1.0, Lidar::kPi));
  EXPECT_FALSE(n.hit[n.ranges.size() / 2]);  // the beam straight at the wall 0.1 m away
}

TEST(Lidar, SeededNoise) {
  const GridMap m = room();
  Lidar a(0.02, 5.6, 240.0 * Lidar::kPi / 180.0, 2 * Lidar::kPi / 1024, 10, 0.01, 42);
  Lidar b(0.02, 5.6, 240.0 * Lidar::kPi / 180.0, 2 * Lidar::kPi / 1024, 10, 0.01, 42);
  Lidar c(0.02, 5.6, 240.0 * Lidar::kPi / 180.0, 2 * Lidar::kPi / 1024, 10, 0.01, 43);
  const Vec3 pose(1.3, 0.8, 0.4);
  const LidarScan a1 = a.scan(m, pose), a2 = a.scan(m, pose), b1 = b.scan(m, pose), c1 = c.scan(m, pose);
  EXPECT_TRUE(a1.ranges == b1.ranges);   // bit-identical
  EXPECT_FALSE(a1.ranges == a2.ranges);  // the sequence moves on
  EXPECT_FALSE(a1.ranges == c1.ranges);
  a.reset(42);
  EXPECT_TRUE(a.scan(m, pose).ranges == a1.ranges);
  // The noise is zero-mean with the given sigma (683 x 20 draws).
  double sum = 0, sum2 = 0;
  int n = 0;
  Lidar d(0.02, 5.6, 240.0 * Lidar::kPi / 180.0, 2 * Lidar::kPi / 1024, 10, 0.01, 5);
  for (int rep = 0; rep < 20; ++rep) {
    const LidarScan s = d.scan(m, pose);
    for (Eigen::Index k = 0; k < s.ranges.size(); ++k) {
      const double e = s.ranges[k] - box_range(Vec2(1.3, 0.8), s.angles[k]);
      sum += e;
      sum2 += e * e;
      ++n;
    }
  }
  EXPECT_LT(std::abs(sum / n), 4 * 0.01 / std::sqrt(n));
  EXPECT_NEAR(std::sqrt(sum2 / n), 0.01, 0.0005);
}

TEST(Lidar, Validation) {
  expect_invalid([] { Lidar(-0.1); }, "range_min");
  expect_invalid([] { Lidar(0.02, 0.01); }, "range_max");
  expect_invalid([] { Lidar(0.02, 5.6, 0.0); }, "fov");
  expect_invalid([] { Lidar(0.02, 5.6, 7.0); }, "fov");
  expect_invalid([] { Lidar(0.02, 5.6, 1.0, 0.0); }, "step");
  expect_invalid([] { Lidar(0.02, 5.6, 1.0, 0.01, 0.0); }, "rate");
  expect_invalid([] { Lidar(0.02, 5.6, 1.0, 0.01, 10, kNaN); }, "noise_sigma");
  Lidar l;
  const GridMap m = room();
  expect_invalid([&] { l.scan(m, Vec3(kNaN, 0, 0)); }, "pose");
  expect_invalid([&] { l.scan(GridMap(), Vec3(0, 0, 0)); }, "map");
}

// The scanner's table rules (beyond the ranges) and the parameter structs'
// constructors, which validate through the tables.
TEST(MobileOptionTables, RulesAndStructs) {
  LidarOptions o;
  o.range_min = 3.0;
  o.range_max = 2.0;
  expect_invalid([&] { Lidar{o}; }, "range_max");
  o = LidarOptions();
  o.fov = 7.0;
  expect_invalid([&] { Lidar{o}; }, "fov");
  EXPECT_EQ(Lidar().beams(), 683);
  EXPECT_EQ(lidar_option_table().find("fov")->spec.default_text, "4.1887902047863905");  // 240 degrees, exactly
  MecanumParams m;
  m.half_track = 0.0;
  expect_invalid([&] { Mecanum{m}; }, "half_track");
  FollowOptions f;
  f.v0 = -1.0;
  expect_invalid([&] { follow_path((MatX(2, 2) << 0, 0, 1, 0).finished(), f); }, "v0");
}
