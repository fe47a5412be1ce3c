// Benchmark (printed, never asserted): the C-space maps of docs/models/p000.md
// at their default resolutions: the 2-dof map (256 x 256), the 3-dof voxel
// map (64^3), the C-space potential and the fitness space (256 x 256).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <vector>

#include "motionlab/cspace.hpp"
#include "bench_util.hpp"

using namespace motionlab;
using motionlab_bench::median;
using Clock = std::chrono::steady_clock;

template <class F>
static double time_ms(int repeats, F&& fn) {
  std::vector<double> t;
  for (int r = 0; r < repeats; ++r) {
    const auto t0 = Clock::now();
    fn();
    t.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
  }
  return median(t);
}

int main() {
  // The scenarios of data/p000/cspace.yaml.
  const PlanarArm arm2((VecX(2) << 1.0, 1.0).finished());
  CSpaceObstacles o2;
  o2.segments = (MatX(1, 4) << 1.2, -1.0, 1.2, -0.4).finished();
  const PlanarArm arm3(VecX::Constant(3, 0.7));
  CSpaceObstacles o3;
  o3.segments = (MatX(1, 4) << 1.5, -0.2, 1.5, 0.2).finished();
  o3.circles = (MatX(2, 3) << 0.5130302149885032, 1.4095389311788624, 0.2, 0.5130302149885032, -1.4095389311788624, 0.2).finished();
  const LineObstacleField field(o2.segments, Vec2(1.7, 0.5), LineFieldParams{0.25, 0.05, 4.0, 40.0});

  std::size_t sink = 0;
  double t = time_ms(31, [&] { sink += cspace_map(arm2, o2, 0.0, 256).count(); });
  std::printf("cspace_map 2 dof, 256 x 256, 1 segment:           median %8.3f ms (target: a few ms)\n", t);
  t = time_ms(31, [&] { sink += cspace_map(arm2, o2, 0.05, 256).count(); });
  std::printf("cspace_map 2 dof, 256 x 256, clearance 0.05:      median %8.3f ms\n", t);
  t = time_ms(15, [&] { sink += cspace_map(arm3, o3, 0.0, 64).count(); });
  std::printf("cspace_map 3 dof, 64^3, 1 segment + 2 circles:    median %8.3f ms (target: tens of ms)\n", t);
  t = time_ms(5, [&] { sink += cspace_map(arm3, o3, 0.0, 128).count(); });
  std::printf("cspace_map 3 dof, 128^3:                          median %8.3f ms\n", t);
  double psink = 0;
  t = time_ms(15, [&] { psink += cspace_potential(arm2, field, 256, 16).sum(); });
  std::printf("cspace_potential 256 x 256, 16 samples per link:  median %8.3f ms\n", t);
  t = time_ms(15, [&] { psink += cspace_potential(arm2, field, 256, 0).sum(); });
  std::printf("cspace_potential 256 x 256, exact per link:       median %8.3f ms\n", t);
  t = time_ms(15, [&] { psink += fitness_space(arm2, field, Vec2(1.7, 0.5), 256).maxima.size(); });
  std::printf("fitness_space 256 x 256 (with its maxima):        median %8.3f ms\n", t);
  std::printf("(checksum %zu %.3f)\n", sink, psink);
  return 0;
}
