// The holonomic mobile base of paper 003 (docs/models/p003.md): mecanum-wheel
// kinematics of the KUKA youBot, a speed- and acceleration-limited path
// follower, and a simulated 2-D LiDAR that scans a GridMap.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <random>
#include <vector>

#include "motionlab/common.hpp"
#include "motionlab/grid.hpp"
#include "motionlab/option_table.hpp"

namespace motionlab {

using Vec3 = Eigen::Vector3d;
using Vec4 = Eigen::Vector4d;

// ---- mecanum kinematics ----------------------------------------------------
//
// Convention (stated once, used everywhere):
//  - body frame: x forward, y to the left, z up; twist (vx, vy, wz) in m/s
//    and rad/s, counter-clockwise positive;
//  - wheel order as on the youBot: 0 front-left, 1 front-right, 2 rear-left,
//    3 rear-right; the wheels sit at (+-lx, +-ly) with lx the half wheelbase
//    and ly the half track;
//  - wheel speed (rad/s) is positive when that wheel, on its own, would roll
//    the base forward (the youBot driver flips the sign of the right-hand
//    motors; we do not);
//  - rollers at 45 degrees in the "X" layout (seen from above the rollers
//    touching the floor point toward the centre), which gives
//        w_fl = (vx - vy - (lx+ly) wz) / r      w_fr = (vx + vy + (lx+ly) wz) / r
//        w_rl = (vx + vy - (lx+ly) wz) / r      w_rr = (vx - vy + (lx+ly) wz) / r
//    The forward map is the exact left inverse (the 4 x 3 map has full
//    column rank); wheel speeds outside its range (slipping rollers) are
//    projected in the least-squares sense.
// The base's geometry, in metres (KUKA youBot by default).
struct MecanumParams {
  double r = 0.0475;              // wheel radius
  double half_wheelbase = 0.228;  // half the front-rear wheel distance (lx)
  double half_track = 0.158;      // half the left-right wheel distance (ly)
};
const OptionTable<MecanumParams>& mecanum_option_table();

class Mecanum {
 public:
  Mecanum() : Mecanum(MecanumParams()) {}
  explicit Mecanum(const MecanumParams& p);
  Mecanum(double r, double half_wheelbase = MecanumParams().half_wheelbase,
          double half_track = MecanumParams().half_track);

  double r() const { return r_; }
  double half_wheelbase() const { return lx_; }
  double half_track() const { return ly_; }

  // 4 x 3 matrix J with wheels = J * twist.
  Eigen::Matrix<double, 4, 3> inverse_matrix() const;
  // 3 x 4 matrix with twist = F * wheels (F * J = identity).
  Eigen::Matrix<double, 3, 4> forward_matrix() const;

  Vec4 inverse(const Vec3& twist) const;  // body twist -> 4 wheel speeds
  Vec3 forward(const Vec4& wheels) const;  // 4 wheel speeds -> body twist

  // Row-wise batch forms: twists m x 3 -> wheels m x 4, and back.
  MatX inverse_batch(const Eigen::Ref<const MatX>& twists) const;
  MatX forward_batch(const Eigen::Ref<const MatX>& wheels) const;

 private:
  double r_, lx_, ly_;
};

// ---- path follower ---------------------------------------------------------
//
// A holonomic base tracks the polyline exactly, with a speed profile s(t)
// along its arc length: |ds/dt| <= v_max and |d2s/dt2| <= a_max everywhere,
// starting from v0 and ending at rest. The velocity direction changes
// instantly at a vertex (the wheels of a holonomic base can do that), but
// the speed there is capped at
//     v_corner = v_max * (1 + cos(theta)) / 2,
// theta the turning angle at the vertex (0 = straight on, pi = U-turn): full
// speed through collinear points, half speed at a right angle, a stop before
// reversing. Between the caps the profile is trapezoidal (accelerate,
// cruise, brake), computed with the usual backward/forward passes, so it is
// the fastest profile under these rules.
struct FollowOptions {
  double v_max = 0.3;  // m/s
  double a_max = 0.5;  // m/s^2
  double dt = 0.05;    // sampling period of the returned trajectory
  double v0 = 0.0;     // speed along the first segment at t = 0 (capped by the profile)
};
const OptionTable<FollowOptions>& follow_option_table();

// Speed profile along a fixed polyline; the building block of follow_path
// and of the replanning loop (which restarts it from the robot's speed).
class SpeedProfile {
 public:
  SpeedProfile() = default;
  // path: k x 2 (k >= 1), finite; consecutive duplicate points are dropped.
  SpeedProfile(const Eigen::Ref<const MatX>& path, double v_max, double a_max, double v0 = 0.0);

  double duration() const { return t_.empty() ? 0.0 : t_.back(); }
  double length() const { return s_.empty() ? 0.0 : s_.back(); }
  // State at time t (clamped to [0, duration]): position, velocity, arc length.
  void state(double t, Vec2& position, Vec2& velocity, double* arc = nullptr) const;
  // The cleaned vertices (k' x 2) and their arc lengths.
  const MatX& vertices() const { return P_; }
  // Speed cap at each vertex after both passes (first = v0, last = 0).
  const std::vector<double>& vertex_speeds() const { return v_; }

 private:
  MatX P_;
  std::vector<double> s_;  // arc length at each vertex
  std::vector<double> v_;  // speed at each vertex
  std::vector<double> t_;  // time at each vertex
  double v_max_ = 0.3, a_max_ = 0.5;
  // Distance travelled and speed after time tau on segment i.
  void segment_state(std::size_t i, double tau, double& ds, double& v) const;
  double segment_time(std::size_t i) const;
};

struct FollowResult {
  double time = 0.0;    // traversed time (s)
  double length = 0.0;  // traversed length (m), the polyline's length
  MatX trajectory;      // m x 3 rows (t, x, y) every dt, the last row at t = time
  MatX velocity;        // m x 2 rows (vx, vy) at the same instants (world frame)
};

FollowResult follow_path(const Eigen::Ref<const MatX>& path, const FollowOptions& options = FollowOptions());

// ---- LiDAR -------------------------------------------------------------------
//
// A planar scanner like the Hokuyo URG-04LX of the paper: beams every `step`
// radians across a field of view `fov` centred on the heading, beam k at
// heading - fov/2 + k step, k = 0 .. floor(fov/step) (683 beams for 240 deg
// and 360/1024 deg steps). Each beam is cast through the grid cell by cell
// (Amanatides-Woo exact traversal, so no cell a ray passes through is
// skipped; at an exact cell corner it steps in x first) from the pose's
// position; the range is the distance at which the ray enters the first
// OCCUPIED cell (unknown cells do not reflect; a ray leaving the map
// returns nothing). A beam returns nothing - range +inf - when that distance
// is above range_max or below range_min (a real scanner reports an error
// code for both). Optional Gaussian range noise (sigma in metres, drawn
// from the scanner's own seeded generator with portable draws, so a seed
// reproduces the scan bit for bit) is added to the returned ranges, which
// are then clamped to [range_min, range_max].
struct LidarScan {
  VecX angles;       // n beam directions in the world frame (radians)
  VecX ranges;       // n ranges (m), +inf where the beam returned nothing
  Eigen::Array<bool, Eigen::Dynamic, 1> hit;  // n: the beam returned a range
  MatX points;       // h x 2 world points of the returns (h = number of hits), beam order
  CellMat cells;     // h x 2 (row, col) of the occupied cell each return came from
};

// The scanner's parameters (the paper's Hokuyo URG-04LX by default).
struct LidarOptions {
  static constexpr double kPi = 3.14159265358979323846;
  double range_min = 0.02;            // m
  double range_max = 5.6;             // m
  double fov = 240.0 * kPi / 180.0;   // field of view, rad
  double step = 2.0 * kPi / 1024.0;   // angle between beams, rad
  double rate = 10.0;                 // scans per second
  double noise_sigma = 0.0;           // Gaussian range noise, m
  std::uint64_t seed = 0;             // of the noise
};
// Ranges, plus the rules range_max > range_min, fov <= 2 pi, fewer than a million beams.
const OptionTable<LidarOptions>& lidar_option_table();

class Lidar {
 public:
  static constexpr double kPi = LidarOptions::kPi;
  Lidar() : Lidar(LidarOptions()) {}
  explicit Lidar(const LidarOptions& o);
  Lidar(double range_min, double range_max = LidarOptions().range_max, double fov = LidarOptions().fov,
        double step = LidarOptions().step, double rate = LidarOptions().rate,
        double noise_sigma = LidarOptions().noise_sigma, std::uint64_t seed = LidarOptions().seed);
  LidarOptions options() const { return {range_min_, range_max_, fov_, step_, rate_, noise_sigma_, seed_}; }

  double range_min() const { return range_min_; }
  double range_max() const { return range_max_; }
  double fov() const { return fov_; }
  double step() const { return step_; }
  double rate() const { return rate_; }
  double period() const { return 1.0 / rate_; }
  double noise_sigma() const { return noise_sigma_; }
  std::uint64_t seed() const { return seed_; }
  int beams() const { return beams_; }
  // Beam directions relative to the heading (n,).
  VecX beam_angles() const;

  // Scans `map` from pose (x, y, heading); draws noise from the scanner's
  // generator (so successive scans differ, and the same seed repeats the sequence).
  LidarScan scan(const GridMap& map, const Vec3& pose);
  // Same, with the caller's generator (the scanner is left untouched).
  LidarScan scan(const GridMap& map, const Vec3& pose, std::mt19937_64& rng) const;
  // Restarts the noise sequence.
  void reset(std::uint64_t seed);

  // Range along one ray from p in direction angle (no noise, no range_min):
  // distance to the first occupied cell, +inf if none within max_range.
  // Writes the cell when found. Allocation-free.
  static double cast_ray(const GridMap& map, const Vec2& p, double angle, double max_range, int* row = nullptr,
                         int* col = nullptr);

 private:
  double range_min_, range_max_, fov_, step_, rate_, noise_sigma_;
  std::uint64_t seed_;
  int beams_;
  std::mt19937_64 rng_;
};

}  // namespace motionlab
