// Planar segment geometry shared by the line-obstacle field, the C-space
// maps, the two-arm planner, the grid maps and the contact model: distances
// with witness points and the direction pointing away from the obstacle, and
// segment intersection.
//
// These are header-only and do no validation: they sit in hot loops (every
// GA fitness evaluation checks link-link distances). Public entry points that
// take user data validate it before calling them.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>

#include "motionlab/common.hpp"

namespace motionlab {

// A straight segment from a to b (a == b is allowed: a point).
struct Segment {
  Vec2 a = Vec2::Zero();
  Vec2 b = Vec2::Zero();
  Segment() = default;
  Segment(const Vec2& a_, const Vec2& b_) : a(a_), b(b_) {}
  double length() const { return (b - a).norm(); }
  Vec2 point(double t) const { return a + t * (b - a); }
};

// Unit left normal of a -> b; (0, 1) for a degenerate segment so callers
// always get a usable direction.
inline Vec2 left_normal(const Vec2& a, const Vec2& b) {
  const Vec2 d = b - a;
  const double n = d.norm();
  if (n == 0.0) return Vec2(0.0, 1.0);
  return Vec2(-d.y() / n, d.x() / n);
}

struct PointSegmentDistance {
  double distance = 0.0;
  Vec2 closest = Vec2::Zero();    // nearest point of the segment
  double t = 0.0;                 // closest = a + t (b - a), t in [0, 1]
  Vec2 direction = Vec2::Zero();  // unit vector from `closest` to the point (away from the segment)
};

// Distance from p to segment [a, b]. When p lies on the segment the
// direction is the segment's left normal (the away-direction is undefined
// there; any unit normal keeps a repulsive field finite and NaN-free).
inline PointSegmentDistance point_segment_distance(const Vec2& p, const Vec2& a, const Vec2& b) {
  PointSegmentDistance r;
  const Vec2 d = b - a;
  const double dd = d.squaredNorm();
  r.t = dd > 0.0 ? std::clamp((p - a).dot(d) / dd, 0.0, 1.0) : 0.0;
  r.closest = a + r.t * d;
  const Vec2 away = p - r.closest;
  r.distance = away.norm();
  r.direction = r.distance > 0.0 ? Vec2(away / r.distance) : left_normal(a, b);
  return r;
}

// Squared distance only: the cheapest form for "is anything closer than c".
inline double point_segment_distance2(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 d = b - a;
  const double dd = d.squaredNorm();
  const double t = dd > 0.0 ? std::clamp((p - a).dot(d) / dd, 0.0, 1.0) : 0.0;
  return (p - (a + t * d)).squaredNorm();
}

// Twice the signed area of (a, b, c): > 0 when c is left of a -> b.
inline double orient2d(const Vec2& a, const Vec2& b, const Vec2& c) {
  return (b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x());
}

namespace detail {
inline bool on_segment_if_collinear(const Vec2& a, const Vec2& b, const Vec2& p) {
  return std::min(a.x(), b.x()) <= p.x() && p.x() <= std::max(a.x(), b.x()) &&
         std::min(a.y(), b.y()) <= p.y() && p.y() <= std::max(a.y(), b.y());
}
}  // namespace detail

// True when the closed segments [p0, p1] and [q0, q1] share a point
// (touching and collinear overlap included).
inline bool segments_intersect(const Vec2& p0, const Vec2& p1, const Vec2& q0, const Vec2& q1) {
  const double o1 = orient2d(p0, p1, q0), o2 = orient2d(p0, p1, q1);
  const double o3 = orient2d(q0, q1, p0), o4 = orient2d(q0, q1, p1);
  if (((o1 > 0 && o2 < 0) || (o1 < 0 && o2 > 0)) && ((o3 > 0 && o4 < 0) || (o3 < 0 && o4 > 0)))
    return true;
  using detail::on_segment_if_collinear;
  if (o1 == 0 && on_segment_if_collinear(p0, p1, q0)) return true;
  if (o2 == 0 && on_segment_if_collinear(p0, p1, q1)) return true;
  if (o3 == 0 && on_segment_if_collinear(q0, q1, p0)) return true;
  if (o4 == 0 && on_segment_if_collinear(q0, q1, p1)) return true;
  return false;
}

struct SegmentSegmentDistance {
  double distance = 0.0;
  Vec2 p = Vec2::Zero();          // witness on the first segment
  Vec2 q = Vec2::Zero();          // witness on the second segment (the obstacle)
  double s = 0.0, t = 0.0;        // p = p0 + s (p1 - p0), q = q0 + t (q1 - q0)
  Vec2 direction = Vec2::Zero();  // unit vector from q to p: away from the second segment
};

// Distance between segments [p0, p1] and [q0, q1]. In the plane the minimum
// of two non-crossing segments is always attained at an endpoint of one of
// them, so four point-segment distances decide it exactly. Crossing segments
// give distance 0 with both witnesses at the crossing point (for a collinear
// overlap, at an endpoint inside the overlap) and the second segment's
// normal on the side of the first segment's midpoint as direction.
inline SegmentSegmentDistance segment_segment_distance(const Vec2& p0, const Vec2& p1,
                                                       const Vec2& q0, const Vec2& q1) {
  SegmentSegmentDistance r;
  if (segments_intersect(p0, p1, q0, q1)) {
    const Vec2 dp = p1 - p0, dq = q1 - q0;
    const double den = dp.x() * dq.y() - dp.y() * dq.x();
    if (den != 0.0) {
      const Vec2 w = q0 - p0;
      r.s = std::clamp((w.x() * dq.y() - w.y() * dq.x()) / den, 0.0, 1.0);
      r.p = p0 + r.s * dp;
      const double qq = dq.squaredNorm();
      r.t = qq > 0.0 ? std::clamp((r.p - q0).dot(dq) / qq, 0.0, 1.0) : 0.0;
      r.q = q0 + r.t * dq;
    } else {  // collinear overlap or a degenerate segment: pick a shared endpoint
      const PointSegmentDistance c[4] = {point_segment_distance(p0, q0, q1), point_segment_distance(p1, q0, q1),
                                         point_segment_distance(q0, p0, p1), point_segment_distance(q1, p0, p1)};
      int k = 0;
      for (int i = 1; i < 4; ++i)
        if (c[i].distance < c[k].distance) k = i;
      if (k < 2) {
        r.s = k == 0 ? 0.0 : 1.0;
        r.p = k == 0 ? p0 : p1;
        r.t = c[k].t;
        r.q = c[k].closest;
      } else {
        r.t = k == 2 ? 0.0 : 1.0;
        r.q = k == 2 ? q0 : q1;
        r.s = c[k].t;
        r.p = c[k].closest;
      }
    }
    Vec2 n = left_normal(q0, q1);
    if (orient2d(q0, q1, 0.5 * (p0 + p1)) < 0) n = -n;
    r.direction = n;
    r.distance = 0.0;
    return r;
  }
  const PointSegmentDistance a = point_segment_distance(p0, q0, q1);
  const PointSegmentDistance b = point_segment_distance(p1, q0, q1);
  const PointSegmentDistance c = point_segment_distance(q0, p0, p1);
  const PointSegmentDistance d = point_segment_distance(q1, p0, p1);
  r.distance = a.distance;
  r.p = p0; r.s = 0.0; r.q = a.closest; r.t = a.t;
  if (b.distance < r.distance) { r.distance = b.distance; r.p = p1; r.s = 1.0; r.q = b.closest; r.t = b.t; }
  if (c.distance < r.distance) { r.distance = c.distance; r.q = q0; r.t = 0.0; r.p = c.closest; r.s = c.t; }
  if (d.distance < r.distance) { r.distance = d.distance; r.q = q1; r.t = 1.0; r.p = d.closest; r.s = d.t; }
  // They do not touch, but for tiny coordinates (|x| < 1e-154) the distance
  // can underflow to 0: normalise with hypot, which does not underflow.
  const Vec2 w = r.p - r.q;
  const double wn = std::hypot(w.x(), w.y());
  r.direction = wn > 0.0 ? Vec2(w / wn) : left_normal(q0, q1);
  return r;
}

// The crossing point of two segments, if they cross at exactly one point.
// Returns false (and leaves `out` alone) for disjoint, parallel or collinear
// segments.
inline bool segment_intersection(const Vec2& p0, const Vec2& p1, const Vec2& q0, const Vec2& q1, Vec2& out) {
  const Vec2 dp = p1 - p0, dq = q1 - q0;
  const double den = dp.x() * dq.y() - dp.y() * dq.x();
  if (den == 0.0 || !segments_intersect(p0, p1, q0, q1)) return false;
  const Vec2 w = q0 - p0;
  const double s = std::clamp((w.x() * dq.y() - w.y() * dq.x()) / den, 0.0, 1.0);
  out = p0 + s * dp;
  return true;
}

struct SegmentCircleDistance {
  double distance = 0.0;          // signed: negative when the segment enters the disc
  Vec2 p = Vec2::Zero();          // point of the segment nearest the centre
  double s = 0.0;                 // p = a + s (b - a)
  Vec2 direction = Vec2::Zero();  // unit vector from the centre toward p (away from the circle)
};

// Signed distance between segment [a, b] and the disc (centre, radius).
inline SegmentCircleDistance segment_circle_distance(const Vec2& a, const Vec2& b, const Vec2& centre,
                                                     double radius) {
  const PointSegmentDistance d = point_segment_distance(centre, a, b);
  SegmentCircleDistance r;
  r.p = d.closest;
  r.s = d.t;
  r.distance = d.distance - radius;
  r.direction = -d.direction;  // point_segment_distance points from the segment to the centre
  return r;
}

}  // namespace motionlab
