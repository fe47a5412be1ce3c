// Benchmark (printed, never asserted): seconds per trajectory segment of the
// fuzzy-GA two-arm planner for every case of paper 000 (median over seeds),
// beside the paper's MATLAB numbers (ca. 2006: 0.14-0.28 s per segment).
// Issue target: <= 0.2 ms per segment (median) for the 7-dof cases.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "motionlab/fugatp.hpp"

using namespace motionlab;
using Clock = std::chrono::steady_clock;

namespace {

double median(std::vector<double> v) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

struct Row {
  int dof;
  const char* mode;
  const char* name;
  std::vector<double> sa, ga, sb, gb;
  int paper_segments;
  double paper_seconds, paper_per_segment;
};

VecX rad(const std::vector<double>& d) {
  VecX q(static_cast<Eigen::Index>(d.size()));
  for (std::size_t i = 0; i < d.size(); ++i) q[static_cast<Eigen::Index>(i)] = d[i] * 3.14159265358979323846 / 180;
  return q;
}

}  // namespace

int main(int argc, char** argv) {
  const int seeds = argc > 1 ? std::atoi(argv[1]) : 10;
  const std::vector<double> z3(3, 0.0), z7(7, 0.0);
  std::vector<double> up = z7, down = z7, tilt = z7;
  up[0] = 90;
  down[0] = -90;
  tilt[0] = -15;
  tilt[1] = 15;
  const std::vector<Row> rows = {
      {3, "static", "I", {90, 0, 0}, {0, -2}, z3, {1.5, 0}, 63, 9, 0.14},
      {3, "static", "II", {90, 0, 0}, {1.9, -0.5}, z3, {1.5, 0}, 61, 17, 0.28},
      {3, "static", "III", {-35, 20, 15}, {1.95, 0.5}, z3, {1.5, 0}, 50, 7, 0.14},
      {7, "static", "I", up, {0, -4}, z7, {1.75, 0}, 182, 36, 0.20},
      {7, "static", "II", up, {2.75, -1.705}, z7, {1.75, 0}, 177, 34, 0.19},
      {7, "static", "III", up, {3.5, -1.1}, z7, {1.75, 0}, 165, 31, 0.19},
      {7, "static", "IV", up, {3.95, -0.45}, z7, {1.75, 0}, 199, 40, 0.20},
      {7, "static", "V", {85, -25, -25, -35, 0, 0, 0}, {2.75, -1.705}, z7, {1.75, 0}, 170, 35, 0.20},
      {7, "dynamic", "I", tilt, {3.8, 1}, tilt, {1.95, -1}, 71, 14, 0.20},
      {7, "dynamic", "II", down, {0.5, 3.5}, down, {5.25, -3.5}, 128, 26, 0.20},
      {7, "dynamic", "III", up, {3.8, -0.5}, up, {2, 0.5}, 138, 27, 0.20},
  };
  std::printf("fuzzy-GA planner, %d seeds per case (median); paper = MATLAB ca. 2006 (0.14-0.28 s per segment)\n",
              seeds);
  for (const FugatpVariant variant : {FugatpVariant::enhanced, FugatpVariant::paper}) {
    const FugatpOptions opts = fugatp_options(variant);
    std::printf("variant %s\n", to_string(variant));
    std::printf("%-18s %9s %9s %12s %12s %10s %10s %12s\n", "case", "reached", "segments", "ms/segment",
                "total s", "paper seg", "paper s", "paper s/seg");
    std::vector<double> per7, per_static, per_dynamic;
    for (const Row& r : rows) {
      const TwoArmCell cell = two_arm_cell_paper(r.dof);
      FugatpCase c;
      c.start_a = rad(r.sa);
      c.start_b = rad(r.sb);
      c.goal_a = Vec2(r.ga[0], r.ga[1]);
      c.goal_b = Vec2(r.gb[0], r.gb[1]);
      c.dynamic = std::string(r.mode) == "dynamic";
      std::vector<double> per, segs, total;
      int ok = 0;
      for (int s = 0; s < seeds; ++s) {
        const auto t0 = Clock::now();
        const FugatpResult res = plan_fugatp(cell, c, opts, static_cast<std::uint64_t>(s));
        const double t = std::chrono::duration<double>(Clock::now() - t0).count();
        if (res.segments > 0) per.push_back(t / res.segments);
        if (res.status == PlanStatus::reached) {
          ++ok;
          segs.push_back(res.segments);
          total.push_back(t);
        }
      }
      const double ms = 1e3 * median(per);
      if (r.dof == 7) per7.insert(per7.end(), per.begin(), per.end());
      if (r.dof == 7) (c.dynamic ? per_dynamic : per_static).insert((c.dynamic ? per_dynamic : per_static).end(),
                                                                   per.begin(), per.end());
      char name[32];
      std::snprintf(name, sizeof name, "%ddof %s %s", r.dof, r.mode, r.name);
      std::printf("%-18s %5d/%-3d %9.0f %12.3f %12.4f %10d %10.0f %12.2f\n", name, ok, seeds, median(segs), ms,
                  median(total), r.paper_segments, r.paper_seconds, r.paper_per_segment);
    }
    const double m7 = median(per7);
    std::printf("7-dof median: %.3f ms per segment (target <= 0.2 ms; paper ~0.2 s per segment: %.0fx faster)\n",
                1e3 * m7, 0.2 / m7);
    // The paper reports the same time per segment for static and dynamic
    // cases; here a dynamic segment plans two arms.
    std::printf("7-dof static %.3f ms, dynamic %.3f ms per segment (paper 0.19-0.20 s both)\n",
                1e3 * median(per_static), 1e3 * median(per_dynamic));
  }
  return 0;
}
