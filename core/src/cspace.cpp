// C-space obstacle maps, C-space potential and GA fitness space (docs/models/p000.md).
//
// Every map walks the configurations joint by joint: link j depends only on
// q1..qj, so its pose is computed once per prefix (q1..qj) and reused for all
// the n^(dof-j) configurations below it. A link that already collides marks
// its whole subtree forbidden without looking at the distal links.
#include "motionlab/cspace.hpp"

#include <algorithm>
#include <cmath>

namespace motionlab {

namespace {

constexpr double kPi = 3.14159265358979323846;
// Relative margin on the bounding-circle culls, so rounding can never skip
// a pair that the exact test would report.
constexpr double kCullMargin = 1.0 + 1e-9;

void check_resolution(int resolution, int dof) {
  if (resolution < 2) invalid("resolution", "must be at least 2 (got " + fmt(resolution) + ")");
  double cells = 1.0;
  for (int i = 0; i < dof; ++i) cells *= resolution;
  if (cells > static_cast<double>(kMaxCSpaceCells))
    invalid("resolution", "too large: " + fmt(resolution) + "^" + fmt(dof) + " cells exceed the limit of " +
                              fmt(kMaxCSpaceCells));
}

// Obstacles prepared for link tests: each with a bounding circle for a cheap
// first rejection (most links are far from most obstacles).
struct LinkTester {
  struct Seg {
    Vec2 a, b, mid;
    double rad;
  };
  struct Circ {
    Vec2 c;
    double R;
  };
  std::vector<Seg> segs;
  std::vector<Circ> circs;
  double clearance = 0.0;

  LinkTester(const CSpaceObstacles& o, double c) : clearance(c) {
    for (Eigen::Index i = 0; i < o.segments.rows(); ++i) {
      const Vec2 a(o.segments(i, 0), o.segments(i, 1)), b(o.segments(i, 2), o.segments(i, 3));
      segs.push_back({a, b, 0.5 * (a + b), 0.5 * (b - a).norm()});
    }
    for (Eigen::Index i = 0; i < o.circles.rows(); ++i)
      circs.push_back({Vec2(o.circles(i, 0), o.circles(i, 1)), o.circles(i, 2)});
  }

  // True when nothing lies within R (+ clearance) of p: a chain of total
  // length R hanging from p can then touch no obstacle, whatever its angles.
  bool disc_clear(const Vec2& p, double R) const noexcept {
    for (const Seg& s : segs) {
      const double reach = (R + clearance) * kCullMargin + 1e-12;
      if (point_segment_distance2(p, s.a, s.b) <= reach * reach) return false;
    }
    for (const Circ& k : circs) {
      const double reach = (R + k.R + clearance) * kCullMargin + 1e-12;
      if ((p - k.c).squaredNorm() <= reach * reach) return false;
    }
    return true;
  }

  bool collides(const Vec2& a, const Vec2& b) const noexcept {
    const Vec2 mid = 0.5 * (a + b);
    const double hl = 0.5 * (b - a).norm();
    const double c2 = clearance * clearance;
    for (const Seg& s : segs) {
      const double reach = (hl + s.rad + clearance) * kCullMargin;
      if ((mid - s.mid).squaredNorm() > reach * reach) continue;
      // segment-segment distance <= clearance: crossing, or one of the four
      // endpoint-to-segment distances within the clearance (the planar
      // minimum of non-crossing segments sits at an endpoint).
      if (segments_intersect(a, b, s.a, s.b)) return true;
      if (point_segment_distance2(a, s.a, s.b) <= c2 || point_segment_distance2(b, s.a, s.b) <= c2 ||
          point_segment_distance2(s.a, a, b) <= c2 || point_segment_distance2(s.b, a, b) <= c2)
        return true;
    }
    for (const Circ& k : circs) {
      const double R = k.R + clearance;
      const double reach = (hl + R) * kCullMargin;
      if ((mid - k.c).squaredNorm() > reach * reach) continue;
      if (point_segment_distance2(k.c, a, b) <= R * R) return true;
    }
    return false;
  }
};

struct MapWalk {
  const LinkTester& tester;
  const double* axis;
  const double* L;
  int n, dof;
  std::size_t stride[3];
  double rest[3];  // rest[j] = L[j] + ... + L[dof-1]: the chain hanging from joint j
  std::uint8_t* out;

  void fill(int j, std::size_t off) const {
    for (int i = 0; i < n; ++i) {
      const std::size_t o = off + static_cast<std::size_t>(i) * stride[j];
      if (j >= dof - 1 || j >= 2)  // (the second test bounds the recursion for the compiler)
        out[o] = 1;
      else
        fill(j + 1, o);
    }
  }

  void walk(int j, const Vec2& p, double theta, std::size_t off) const {
    // The rest of the chain cannot reach any obstacle from here: the whole
    // subtree stays free (the map starts all free), which skips most of the
    // distal work in a sparse scene.
    if (tester.disc_clear(p, rest[j])) return;
    for (int i = 0; i < n; ++i) {
      const double th = theta + axis[i];
      const Vec2 e(p.x() + L[j] * std::cos(th), p.y() + L[j] * std::sin(th));
      const std::size_t o = off + static_cast<std::size_t>(i) * stride[j];
      const bool hit = tester.collides(p, e);
      if (j >= dof - 1 || j >= 2)
        out[o] = hit ? 1 : 0;
      else if (hit)
        fill(j + 1, o);
      else
        walk(j + 1, e, th, o);
    }
  }
};

// Largest Po over one link (sampled or exact), with a per-link cull: only
// segments whose influence zone can reach the link are looked at. `near` is
// scratch space sized to the number of segments (no allocation per call).
struct LinkPotential {
  const LineObstacleField& field;
  int samples;
  std::vector<Vec2> mids;
  std::vector<double> rads;
  mutable std::vector<int> near;

  LinkPotential(const LineObstacleField& f, int s) : field(f), samples(s) {
    for (const Segment& sg : f.segments()) {
      mids.push_back(0.5 * (sg.a + sg.b));
      rads.push_back(0.5 * sg.length());
    }
    near.resize(f.segments().size());
  }

  // True when every point within R of p is at least s from every segment.
  bool beyond_reach(const Vec2& p, double R) const noexcept {
    const double reach = (R + field.params().s) * kCullMargin + 1e-12;
    for (const Segment& sg : field.segments())
      if (point_segment_distance2(p, sg.a, sg.b) < reach * reach) return false;
    return true;
  }

  double operator()(const Vec2& a, const Vec2& b) const noexcept {
    const LineFieldParams& p = field.params();
    const auto& segs = field.segments();
    const Vec2 mid = 0.5 * (a + b);
    const double hl = 0.5 * (b - a).norm();
    int k = 0;
    for (std::size_t i = 0; i < segs.size(); ++i) {
      const double reach = (hl + rads[i] + p.s) * kCullMargin;
      if ((mid - mids[i]).squaredNorm() <= reach * reach) near[static_cast<std::size_t>(k++)] = static_cast<int>(i);
    }
    if (k == 0) return 0.0;
    if (samples == 0) {
      double po = 0.0;
      for (int i = 0; i < k; ++i) {
        const Segment& sg = segs[static_cast<std::size_t>(near[static_cast<std::size_t>(i)])];
        po += line_obstacle_potential(segment_segment_distance(a, b, sg.a, sg.b).distance, p);
      }
      return po;
    }
    const double s2 = p.s * p.s;
    double best = 0.0;
    for (int j = 0; j < samples; ++j) {
      const double t = static_cast<double>(j) / static_cast<double>(samples - 1);
      const Vec2 x = a + t * (b - a);
      double po = 0.0;
      for (int i = 0; i < k; ++i) {
        const Segment& sg = segs[static_cast<std::size_t>(near[static_cast<std::size_t>(i)])];
        const double d2 = point_segment_distance2(x, sg.a, sg.b);
        if (d2 < s2) po += line_obstacle_potential(std::sqrt(d2), p);
      }
      best = std::max(best, po);
    }
    return best;
  }
};

void check_two_dof(const PlanarArm& arm, const char* what) {
  if (arm.n() != 2)
    invalid("arm", std::string(what) + " needs a 2-dof arm (got " + fmt(arm.n()) + " links)");
}

OptionTable<CSpaceOptions> make_table(const char* owner, bool map) {
  using O = CSpaceOptions;
  OptionTable<O> t(owner);
  if (map) t.add("clearance", &O::clearance, "a link this close to an obstacle collides", non_negative());
  // The upper bound is the cell limit of a one-joint map; the maps check their dof's.
  t.add("resolution", &O::resolution, "cells per joint range [-pi, pi)", within(2, double(kMaxCSpaceCells)));
  if (!map)
    t.add("samples_per_link", &O::samples_per_link, "points per link for Po (0: exact per-link value)",
          within(0, 100000))
        .rule([](const O& o) {
          if (o.samples_per_link == 1)
            invalid("samples_per_link", "must be 0 (exact) or between 2 and 100000 (got 1)");
        });
  return t;
}

// Potential over the 2-dof C-space into a column-major (rows q2) buffer.
void potential_into(const PlanarArm& arm, const LineObstacleField& field, const VecX& axis, int samples,
                    MatX& out) {
  const LinkPotential link(field, samples);
  const Eigen::Index n = axis.size();
  const double L1 = arm.lengths()[0], L2 = arm.lengths()[1];
  const Vec2 base = arm.base();
  for (Eigen::Index i1 = 0; i1 < n; ++i1) {
    const double th1 = arm.base_angle() + axis[i1];
    const Vec2 e1(base.x() + L1 * std::cos(th1), base.y() + L1 * std::sin(th1));
    const double v1 = link(base, e1);
    if (link.beyond_reach(e1, L2)) {  // link 2 cannot come within s of any segment
      out.col(i1).setConstant(v1);
      continue;
    }
    for (Eigen::Index i2 = 0; i2 < n; ++i2) {
      const double th2 = th1 + axis[i2];
      const Vec2 e2(e1.x() + L2 * std::cos(th2), e1.y() + L2 * std::sin(th2));
      out(i2, i1) = std::max(v1, link(e1, e2));
    }
  }
}

}  // namespace

VecX cspace_axis(int resolution) {
  check_resolution(resolution, 1);  // the maps' cell limit: 1e9 would allocate 8 GB
  const double h = 2.0 * kPi / resolution;
  VecX q(resolution);
  for (int k = 0; k < resolution; ++k) q[k] = -kPi + (k + 0.5) * h;
  return q;
}

void validate(const CSpaceObstacles& o) {
  if (o.segments.size() != 0) {
    require_shape(o.segments, -1, 4, "segments");
    require_finite(o.segments, "segments");
  }
  if (o.circles.size() != 0) {
    require_shape(o.circles, -1, 3, "circles");
    require_finite(o.circles, "circles");
    for (Eigen::Index i = 0; i < o.circles.rows(); ++i)
      if (o.circles(i, 2) < 0.0) invalid("circles", "radius of circle " + fmt(i) + " is negative");
  }
}

std::size_t CSpaceMap::count() const {
  return static_cast<std::size_t>(std::count(occupied.begin(), occupied.end(), std::uint8_t(1)));
}

bool configuration_collides(const PlanarArm& arm, const CSpaceObstacles& obstacles, double clearance,
                            const Eigen::Ref<const VecX>& q) {
  validate(obstacles);
  require_nonnegative(clearance, "clearance");
  require_size(q, arm.n(), "q");
  require_finite(q, "q");
  const LinkTester tester(obstacles, clearance);
  for (const Segment& s : arm.segments(q))
    if (tester.collides(s.a, s.b)) return true;
  return false;
}

const OptionTable<CSpaceOptions>& cspace_map_option_table() {
  static const OptionTable<CSpaceOptions> t = make_table("cspace_map", true);
  return t;
}
const OptionTable<CSpaceOptions>& cspace_potential_option_table() {
  static const OptionTable<CSpaceOptions> t = make_table("cspace_potential", false);
  return t;
}
const OptionTable<CSpaceOptions>& fitness_space_option_table() {
  static const OptionTable<CSpaceOptions> t = make_table("fitness_space", false);
  return t;
}

CSpaceMap cspace_map(const PlanarArm& arm, const CSpaceObstacles& obstacles, double clearance, int resolution) {
  if (arm.n() != 2 && arm.n() != 3)
    invalid("arm", "cspace_map needs a 2- or 3-dof arm (got " + fmt(arm.n()) + " links)");
  validate(obstacles);
  CSpaceOptions opt;
  opt.clearance = clearance;
  opt.resolution = resolution;
  cspace_map_option_table().validate(opt);
  const int dof = static_cast<int>(arm.n());
  check_resolution(resolution, dof);
  CSpaceMap map;
  map.dof = dof;
  map.resolution = resolution;
  map.axis = cspace_axis(resolution);
  std::size_t cells = 1;
  for (int i = 0; i < dof; ++i) cells *= static_cast<std::size_t>(resolution);
  map.occupied.assign(cells, 0);
  const LinkTester tester(obstacles, clearance);
  const std::size_t n = static_cast<std::size_t>(resolution);
  MapWalk w{tester, map.axis.data(), arm.lengths().data(), resolution, dof, {1, n, n * n}, {0.0, 0.0, 0.0},
            map.occupied.data()};
  for (int j = dof - 1; j >= 0; --j) w.rest[j] = arm.lengths()[j] + (j + 1 < dof ? w.rest[j + 1] : 0.0);
  w.walk(0, arm.base(), arm.base_angle(), 0);
  return map;
}

MatX cspace_potential(const PlanarArm& arm, const LineObstacleField& field, int resolution, int samples_per_link) {
  check_two_dof(arm, "cspace_potential");
  cspace_potential_option_table().validate(CSpaceOptions{CSpaceOptions().clearance, resolution, samples_per_link});
  check_resolution(resolution, 2);
  const VecX axis = cspace_axis(resolution);
  MatX out(resolution, resolution);
  potential_into(arm, field, axis, samples_per_link, out);
  return out;
}

FitnessSpace fitness_space(const PlanarArm& arm, const LineObstacleField& field, const Vec2& goal, int resolution,
                           int samples_per_link) {
  check_two_dof(arm, "fitness_space");
  require_finite(goal, "goal");
  fitness_space_option_table().validate(CSpaceOptions{CSpaceOptions().clearance, resolution, samples_per_link});
  check_resolution(resolution, 2);
  FitnessSpace fs;
  fs.q1 = cspace_axis(resolution);
  fs.q2 = fs.q1;
  fs.Po.resize(resolution, resolution);
  potential_into(arm, field, fs.q1, samples_per_link, fs.Po);
  const Eigen::Index n = resolution;
  fs.F.resize(n, n);
  const double L1 = arm.lengths()[0], L2 = arm.lengths()[1];
  const Vec2 base = arm.base();
  for (Eigen::Index i1 = 0; i1 < n; ++i1) {
    const double th1 = arm.base_angle() + fs.q1[i1];
    const Vec2 e1(base.x() + L1 * std::cos(th1), base.y() + L1 * std::sin(th1));
    for (Eigen::Index i2 = 0; i2 < n; ++i2) {
      const double th2 = th1 + fs.q2[i2];
      const Vec2 tip(e1.x() + L2 * std::cos(th2), e1.y() + L2 * std::sin(th2));
      fs.F(i2, i1) = 1.0 / (fs.Po(i2, i1) + std::exp((tip - goal).norm()));
    }
  }
  // Local maxima on the torus (joint angles wrap, so the neighbours of the
  // last cell include the first). A plain 8-neighbour test also fires on
  // grid artefacts: ridges of |fk - goal| that run obliquely to the grid (at
  // the stretched arm, q2 = 0, the error falls only along dq1 = -dq2/2) and
  // the two cells on either side of a peak between cell centres. Comparing
  // with every cell within kMaximaWindow cells suppresses them.
  const int w = kMaximaWindow;
  for (Eigen::Index i1 = 0; i1 < n; ++i1) {
    for (Eigen::Index i2 = 0; i2 < n; ++i2) {
      const double v = fs.F(i2, i1);
      const Eigen::Index me = i1 * n + i2;
      bool top = true;
      for (int d1 = -w; d1 <= w && top; ++d1) {
        for (int d2 = -w; d2 <= w && top; ++d2) {
          if (d1 == 0 && d2 == 0) continue;
          const Eigen::Index j1 = ((i1 + d1) % n + n) % n, j2 = ((i2 + d2) % n + n) % n;
          if (j1 == i1 && j2 == i2) continue;
          const double u = fs.F(j2, j1);
          top = v > u || (v == u && me < j1 * n + j2);
        }
      }
      if (top)
        fs.maxima.push_back({static_cast<int>(i1), static_cast<int>(i2), fs.q1[i1], fs.q2[i2], v});
    }
  }
  std::sort(fs.maxima.begin(), fs.maxima.end(),
            [](const FitnessMaximum& a, const FitnessMaximum& b) { return a.value > b.value; });
  return fs;
}

}  // namespace motionlab
