// Renderer tests, run once per GL backend: pixels are checked against the
// geometry that was asked for (positions computed by hand from the axes
// mapping), not against stored images.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <memory>
#include <string>
#include <thread>
#include <vector>
#include <unistd.h>

#include "motionlab/render.hpp"
#include "support.hpp"

using namespace motionlab;
using namespace motionlab::render;
using motionlab_test::expect_invalid;

namespace {

bool available(const std::string& b) {
  const auto v = available_backends();
  return std::find(v.begin(), v.end(), b) != v.end();
}

struct Px {
  int r, g, b;
};
Px px(const Image& im, int row, int col) {
  const std::uint8_t* p = im.at(row, col);
  return {p[0], p[1], p[2]};
}
bool near(const Px& p, int r, int g, int b, int tol = 1) {
  return std::abs(p.r - r) <= tol && std::abs(p.g - g) <= tol && std::abs(p.b - b) <= tol;
}
int to8(double v) { return static_cast<int>(std::lround(v * 255.0)); }

Axes2DOptions placed(const Rect& r, double xmin, double xmax, double ymin, double ymax) {
  Axes2DOptions o;
  o.rect = r;
  o.xmin = xmin;
  o.xmax = xmax;
  o.ymin = ymin;
  o.ymax = ymax;
  return o;
}

// An axes filling the whole figure with data units equal to pixels
// (y measured upwards from the bottom edge).
Axes2D& pixel_axes(Figure& fig) { return fig.axes(placed({0, 0, 1, 1}, 0, fig.width(), 0, fig.height())); }

// 3-D axes looking straight down (x right, y up on screen, larger z nearer).
Axes3D& top_view(Figure& fig, bool labels = true) {
  Axes3DOptions o;
  o.elev = 90;
  o.azim = -90;
  if (!labels) o.xlabel = o.ylabel = o.zlabel = "";
  return fig.axes3d(o);
}

class Backend : public ::testing::TestWithParam<std::string> {
 protected:
  void SetUp() override {
    if (!available(GetParam())) GTEST_SKIP() << GetParam() << " is not usable here";
  }
};

}  // namespace

TEST(RenderBackends, BothBackendsWorkOnThisMachine) {
  // The test machine has Mesa with both OSMesa and surfaceless EGL.
  EXPECT_TRUE(available("osmesa"));
  EXPECT_TRUE(available("egl"));
}

TEST_P(Backend, FilledPolygonCoversExpectedPixels) {
  Figure fig(200, 100, {1, 1, 1, 1}, 4, GetParam());
  fig.set_layout(Layout::none);  // rects as given: pixel-exact checks
  EXPECT_EQ(fig.backend(), GetParam());
  Axes2D& ax = pixel_axes(fig);
  MatX sq(4, 2);
  sq << 50, 20, 150, 20, 150, 80, 50, 80;  // rows 20..80, cols 50..150
  ax.polygon(sq, Color{1, 0, 0, 1}, std::nullopt);
  const Image im = fig.render();
  ASSERT_EQ(im.width, 200);
  ASSERT_EQ(im.height, 100);
  EXPECT_TRUE(near(px(im, 50, 100), 255, 0, 0, 0));   // centre, exact
  EXPECT_TRUE(near(px(im, 21, 51), 255, 0, 0, 0));    // just inside a corner
  EXPECT_TRUE(near(px(im, 50, 20), 255, 255, 255, 0));  // far away: background
  EXPECT_TRUE(near(px(im, 10, 100), 255, 255, 255, 0));
  int red = 0;
  for (int r = 0; r < 100; ++r)
    for (int c = 0; c < 200; ++c) red += near(px(im, r, c), 255, 0, 0, 60);
  EXPECT_NEAR(red, 100 * 60, 200);
}

TEST_P(Backend, ConcavePolygonLeavesItsNotchEmpty) {
  Figure fig(200, 200, {1, 1, 1, 1}, 4, GetParam());
  fig.set_layout(Layout::none);  // rects as given: pixel-exact checks
  Axes2D& ax = pixel_axes(fig);
  // An L: the square 20..180 minus its top-right quarter 100..180 x 100..180.
  MatX L(6, 2);
  L << 20, 20, 180, 20, 180, 100, 100, 100, 100, 180, 20, 180;
  ax.polygon(L, Color{0, 0, 1, 1}, std::nullopt);
  const Image im = fig.render();
  // data (x, y) -> pixel (row = 200 - y, col = x)
  EXPECT_TRUE(near(px(im, 200 - 60, 60), 0, 0, 255, 0));
  EXPECT_TRUE(near(px(im, 200 - 60, 140), 0, 0, 255, 0));
  EXPECT_TRUE(near(px(im, 200 - 140, 60), 0, 0, 255, 0));
  EXPECT_TRUE(near(px(im, 200 - 140, 140), 255, 255, 255, 0));  // the notch
}

TEST_P(Backend, HorizontalLineAtExpectedRow) {
  Figure fig(200, 100, {1, 1, 1, 1}, 4, GetParam());
  fig.set_layout(Layout::none);  // rects as given: pixel-exact checks
  Axes2D& ax = pixel_axes(fig);
  MatX P(2, 2);
  P << 20, 29.5, 180, 29.5;  // y = 29.5 -> pixel y = 70.5, the centre of row 70
  ax.line(P, Color{0, 0, 0, 1}, 3.0);
  const Image im = fig.render();
  std::vector<int> dark;
  for (int r = 5; r < 95; ++r)  // (rows 0 and 99 hold the axes frame)
    if (px(im, r, 100).r < 128) dark.push_back(r);
  // Width 3 spans pixel y 69..72: rows 69, 70, 71 completely, nothing else.
  ASSERT_EQ(dark.size(), 3u);
  EXPECT_EQ(dark[0], 69);
  EXPECT_EQ(dark[2], 71);
  EXPECT_TRUE(near(px(im, 70, 100), 0, 0, 0, 0));
  EXPECT_TRUE(near(px(im, 70, 10), 255, 255, 255, 0));  // beyond the end
}

TEST_P(Backend, DashedLineHasGaps) {
  Figure fig(200, 60, {1, 1, 1, 1}, 4, GetParam());
  fig.set_layout(Layout::none);  // rects as given: pixel-exact checks
  Axes2D& ax = pixel_axes(fig);
  MatX P(2, 2);
  P << 10, 30, 190, 30;
  ax.line(P, Color{0, 0, 0, 1}, 2.0, LineStyle::dashed);
  const Image im = fig.render();
  int dark = 0, runs = 0;
  bool prev = false;
  for (int c = 10; c < 190; ++c) {
    const bool d = px(im, 30, c).r < 128;
    dark += d;
    runs += d && !prev;
    prev = d;
  }
  // Dashes of 7.4 px and gaps of 3.2 px: about 17 dashes, 70 % ink.
  EXPECT_GE(runs, 14);
  EXPECT_LE(runs, 19);
  EXPECT_NEAR(dark / 180.0, 7.4 / 10.6, 0.08);
}

TEST_P(Backend, TextDrawsDarkPixelsInsideItsBox) {
  for (const char* font : {"", "builtin"}) {
    SCOPED_TRACE(font);
    if (*font) setenv("MOTIONLAB_FONT", font, 1);
    Figure fig(240, 100, {1, 1, 1, 1}, 4, GetParam());
    fig.set_layout(Layout::none);  // rects as given: pixel-exact checks
    unsetenv("MOTIONLAB_FONT");
    fig.text(20, 50, "Hello 123", 20, Color{0, 0, 0, 1});
    const Image im = fig.render();
    int inside = 0, outside = 0;
    for (int r = 0; r < 100; ++r)
      for (int c = 0; c < 240; ++c) {
        const bool dark = px(im, r, c).r < 100;
        // Vertically centred on y = 50; 9 glyphs of at most 20 px each.
        const bool in_box = r >= 35 && r <= 66 && c >= 19 && c <= 20 + 9 * 20;
        (in_box ? inside : outside) += dark;
      }
    EXPECT_GT(inside, 100);
    EXPECT_EQ(outside, 0);
  }
}

TEST_P(Backend, MarkersAreCentredAndSized) {
  Figure fig(100, 100, {1, 1, 1, 1}, 4, GetParam());
  fig.set_layout(Layout::none);  // rects as given: pixel-exact checks
  Axes2D& ax = pixel_axes(fig);
  MatX P(1, 2);
  P << 50, 50;
  ax.markers(P, Color{0, 0.5, 0, 1}, 20.0, MarkerShape::circle);
  const Image im = fig.render();
  EXPECT_TRUE(near(px(im, 50, 50), 0, 128, 0));
  EXPECT_TRUE(near(px(im, 50, 58), 0, 128, 0));          // inside radius 10
  EXPECT_TRUE(near(px(im, 50, 62), 255, 255, 255, 0));   // outside
  EXPECT_TRUE(near(px(im, 43, 43), 0, 128, 0));          // distance 9.9 - 0.7
}

TEST_P(Backend, HeatmapCellsUseColormap) {
  Figure fig(100, 100, {1, 1, 1, 1}, 1, GetParam());
  fig.set_layout(Layout::none);  // rects as given: pixel-exact checks
  const Axes2DOptions o = placed({0, 0, 1, 1}, -0.5, 1.5, -0.5, 1.5);
  Axes2D& ax = fig.axes(o);
  VecX c(2);
  c << 0, 1;
  MatX Z(2, 2);
  Z << 0.0, 1.0, 0.25, std::nan("");
  ax.heatmap(c, c, Z, Colormap::gray, 0.0, 1.0);
  const Image im = fig.render();
  // Cell (i, j) covers x in [j - 0.5, j + 0.5]: 50 x 50 pixels each; row 0 of Z is at the bottom.
  EXPECT_TRUE(near(px(im, 75, 25), 0, 0, 0));
  EXPECT_TRUE(near(px(im, 75, 75), 255, 255, 255));
  EXPECT_TRUE(near(px(im, 25, 25), 64, 64, 64));
  // The NaN cell is left empty: background shows (draw on grey to see it).
  Figure fig2(100, 100, {0.5, 0.5, 0.5, 1}, 1, GetParam());
  fig2.set_layout(Layout::none);  // rects as given: pixel-exact checks
  fig2.axes(o).heatmap(c, c, Z, Colormap::gray, 0.0, 1.0);
  EXPECT_TRUE(near(px(fig2.render(), 25, 75), 128, 128, 128));
}

TEST_P(Backend, DepthTestNearerQuadOccludesFartherOne) {
  for (bool near_first : {true, false}) {
    SCOPED_TRACE(near_first ? "near drawn first" : "far drawn first");
    Figure fig(160, 160, {1, 1, 1, 1}, 4, GetParam());
    fig.set_layout(Layout::none);  // rects as given: pixel-exact checks
    Axes3D& ax = top_view(fig, false);
    VecX big(2), small(2);
    big << 0.0, 1.0;
    small << 0.3, 0.7;
    const MatX zfar = MatX::Constant(2, 2, 0.2), znear = MatX::Constant(2, 2, 0.8);
    auto draw_far = [&] { ax.surface(big, big, zfar, Colormap::jet, 0.0, 1.0, false); };
    auto draw_near = [&] { ax.surface(small, small, znear, Colormap::jet, 0.0, 1.0, false); };
    if (near_first) {
      draw_near();
      draw_far();
    } else {
      draw_far();
      draw_near();
    }
    const Image im = fig.render();
    const Eigen::Vector3d c = ax.project(0.5, 0.5, 0.8), f = ax.project(0.1, 0.1, 0.2);
    EXPECT_LT(c.z(), f.z());  // projection agrees: nearer has smaller depth
    const Color cn = colormap_color(Colormap::jet, 0.8), cf = colormap_color(Colormap::jet, 0.2);
    EXPECT_TRUE(near(px(im, int(c.y()), int(c.x())), to8(cn.r), to8(cn.g), to8(cn.b)));
    EXPECT_TRUE(near(px(im, int(f.y()), int(f.x())), to8(cf.r), to8(cf.g), to8(cf.b)));
  }
}

TEST_P(Backend, ShadedSurfaceDarkensTiltedFaces) {
  // A roof seen from above: both slopes tilt away from the view direction,
  // so Lambert shading makes them darker than the flat colour.
  Figure fig(160, 160, {1, 1, 1, 1}, 4, GetParam());
  fig.set_layout(Layout::none);  // rects as given: pixel-exact checks
  Axes3D& ax = top_view(fig);
  VecX xs(3), ys(2);
  xs << 0, 0.5, 1;
  ys << 0, 1;
  MatX Z(2, 3);
  Z << 0, 1, 0, 0, 1, 0;
  ax.surface(xs, ys, Z, Colormap::gray, -3.0, -2.0, true);  // all values clamp to white
  const Image im = fig.render();
  const Eigen::Vector3d l = ax.project(0.25, 0.5, 0.5);
  const Px p = px(im, int(l.y()), int(l.x()));
  EXPECT_LT(p.r, 250);
  EXPECT_GT(p.r, 40);
}

TEST_P(Backend, VoxelsDrawOnlyOccupiedCells) {
  Figure fig(160, 160, {1, 1, 1, 1}, 4, GetParam());
  fig.set_layout(Layout::none);  // rects as given: pixel-exact checks
  Axes3D& ax = top_view(fig);
  VecX c(2);
  c << 0.25, 0.75;
  std::vector<std::uint8_t> occ(8, 0);
  occ[0 + 2 * (0 + 2 * 1)] = 1;  // cell (x 0.25, y 0.25, z 0.75) only
  ax.voxels(c, c, c, occ, Color{1, 0, 0, 1});
  const Image im = fig.render();
  const Eigen::Vector3d in = ax.project(0.25, 0.25, 1.0), out = ax.project(0.75, 0.75, 1.0);
  const Px pin = px(im, int(in.y()), int(in.x())), pout = px(im, int(out.y()), int(out.x()));
  EXPECT_GT(pin.r, 100);
  EXPECT_LT(pin.g, 10);
  EXPECT_GT(pout.g, 200);  // empty cell: the grey pane shows
}

TEST_P(Backend, PngRoundTripKeepsPixels) {
  Figure fig(120, 80, {0.9, 0.95, 1.0, 1}, 4, GetParam());
  fig.set_layout(Layout::none);  // rects as given: pixel-exact checks
  Axes2DOptions o;
  o.title = "round trip";
  Axes2D& ax = fig.axes(o);
  MatX P(3, 2);
  P << 0.1, 0.1, 0.5, 0.9, 0.9, 0.3;
  ax.line(P, parse_color("C1"), 2.0);
  const Image im = fig.render();
  char path[] = "/tmp/motionlab_png_XXXXXX";
  const int fd = mkstemp(path);
  ASSERT_GE(fd, 0);
  close(fd);
  write_png(im, path);
  const Image back = read_png(path);
  std::remove(path);
  EXPECT_EQ(back.width, im.width);
  EXPECT_EQ(back.height, im.height);
  EXPECT_TRUE(back.pixels == im.pixels);
  const auto bytes = encode_png(im);
  ASSERT_GT(bytes.size(), 8u);
  EXPECT_EQ(bytes[1], 'P');
  EXPECT_EQ(bytes[2], 'N');
  EXPECT_EQ(bytes[3], 'G');
}

TEST_P(Backend, EnvironmentVariableForcesBackend) {
  setenv("MOTIONLAB_GL_BACKEND", GetParam().c_str(), 1);
  Figure fig(16, 16);
  fig.set_layout(Layout::none);  // rects as given: pixel-exact checks
  unsetenv("MOTIONLAB_GL_BACKEND");
  EXPECT_EQ(fig.backend(), GetParam());
}

TEST_P(Backend, SingleSampleAndRepeatedRendersAgree) {
  Figure fig(64, 64, {1, 1, 1, 1}, 1, GetParam());
  fig.set_layout(Layout::none);  // rects as given: pixel-exact checks
  EXPECT_EQ(fig.samples(), 1);
  Axes2D& ax = pixel_axes(fig);
  MatX sq(4, 2);
  sq << 10, 10, 30, 10, 30, 30, 10, 30;
  ax.polygon(sq, Color{0, 1, 0, 1}, std::nullopt);
  const Image a = fig.render(), b = fig.render();
  EXPECT_TRUE(a.pixels == b.pixels);
  EXPECT_TRUE(near(px(a, 64 - 20, 20), 0, 255, 0, 0));
}

INSTANTIATE_TEST_SUITE_P(Render, Backend, ::testing::Values("osmesa", "egl"),
                         [](const auto& info) { return info.param; });

namespace {
std::unique_ptr<Figure> build_sample(const std::string& backend) {
  auto owned = std::make_unique<Figure>(320, 240, Color{1, 1, 1, 1}, 4, backend);
  Figure& fig = *owned;
  Axes2DOptions o = placed({0.15, 0.1, 0.5, 0.8}, -1, 1, -1, 1);
  o.title = "field";
  o.xlabel = "x";
  o.ylabel = "y";
  Axes2D& ax = fig.axes(o);
  const VecX xs = VecX::LinSpaced(40, -1, 1);
  MatX Z(40, 40);
  for (int i = 0; i < 40; ++i)
    for (int j = 0; j < 40; ++j) Z(i, j) = std::exp(-2 * (xs[i] * xs[i] + xs[j] * xs[j]));
  ax.contour(xs, xs, Z, 6);
  MatX P(3, 2);
  P << -0.8, -0.8, 0.0, 0.5, 0.8, 0.1;
  ax.line(P, parse_color("r"), 2.0, LineStyle::solid, "path");
  ax.markers(P, parse_color("k"), 6.0, MarkerShape::square, "nodes");
  ax.legend();
  Axes3DOptions o3;
  o3.left = 0.65;
  o3.width = 0.35;
  o3.xmin = o3.ymin = -1;
  Axes3D& a3 = fig.axes3d(o3);
  a3.surface(xs, xs, Z);
  return owned;
}

Image sample_figure(const std::string& backend) { return build_sample(backend)->render(); }

// A figure of another size, with text at a size no other figure uses (new
// glyphs grow the thread's atlas) and no multisampling.
Image text_figure(const std::string& backend) {
  Figure fig(200, 90, {0.9, 0.9, 1.0, 1.0}, 1, backend);
  fig.set_layout(Layout::none);  // rects as given: pixel-exact checks
  fig.text(10, 45, "Qwjz 0.25 \xe2\x88\x92" "7", 23, Color{0.5, 0, 0, 1});
  Axes2D& ax = pixel_axes(fig);
  MatX P(2, 2);
  P << 5, 5, 195, 85;
  ax.line(P, Color{0, 0, 1, 1}, 2.0);
  return fig.render();
}

// Runs f on a new thread, whose GL context and font cache start empty and
// are destroyed when it ends.
template <class F>
auto on_new_thread(F f) -> decltype(f()) {
  decltype(f()) result;
  std::exception_ptr error;
  std::thread t([&] {
    try {
      result = f();
    } catch (...) {
      error = std::current_exception();
    }
  });
  t.join();
  if (error) std::rethrow_exception(error);
  return result;
}

// The sample figure is not a blank or black frame: its white background
// shows in the corner and a good share of pixels carry ink.
void expect_drawn(const Image& im) {
  ASSERT_EQ(im.width, 320);
  EXPECT_TRUE(near(px(im, 0, 0), 255, 255, 255));
  int ink = 0, black = 0;
  for (int r = 0; r < im.height; ++r)
    for (int c = 0; c < im.width; ++c) {
      const Px p = px(im, r, c);
      ink += p.r + p.g + p.b < 3 * 230;
      black += p.r + p.g + p.b < 30;
    }
  EXPECT_GT(ink, 2000);
  EXPECT_LT(black, im.width * im.height / 10);
}
}  // namespace

class Cache : public ::testing::TestWithParam<std::string> {
 protected:
  void SetUp() override {
    if (!available(GetParam())) GTEST_SKIP() << GetParam() << " not usable here";
  }
};

TEST_P(Cache, SuccessiveNewFiguresMatchAFigureRenderedOnAFreshThread) {
  const std::string b = GetParam();
  const Image ref = on_new_thread([&] { return sample_figure(b); });
  const Image ref_text = on_new_thread([&] { return text_figure(b); });
  expect_drawn(ref);
  // Same thread, new figures each time, with a figure of another size,
  // sample count and font size in between.
  const Image first = sample_figure(b);
  const Image text = text_figure(b);
  const Image second = sample_figure(b);
  EXPECT_TRUE(first.pixels == ref.pixels);
  EXPECT_TRUE(second.pixels == ref.pixels);
  EXPECT_TRUE(text.pixels == ref_text.pixels);
  // Text is there: dark red glyph pixels left of x = 180 on the text row.
  int glyph = 0;
  for (int c = 0; c < 180; ++c) glyph += px(text, 45, c).r < 200 && px(text, 45, c).b < 100;
  EXPECT_GT(glyph, 3);
}

TEST_P(Cache, FiguresStillRenderAfterAThreadWithAContextExits) {
  const std::string b = GetParam();
  const Image ref = sample_figure(b);
  expect_drawn(ref);
  // This thread's context is created, used and destroyed at its exit.
  EXPECT_TRUE(on_new_thread([&] { return sample_figure(b); }).pixels == ref.pixels);
  // A figure made on a thread that has exited renders on this one.
  std::unique_ptr<Figure> orphan = on_new_thread([&] { return build_sample(b); });
  EXPECT_TRUE(orphan->render().pixels == ref.pixels);
  // Two threads rendering concurrently, each with several new figures.
  std::vector<Image> out(4);
  std::vector<std::thread> ts;
  for (int k = 0; k < 2; ++k)
    ts.emplace_back([&, k] {
      out[2 * k] = sample_figure(b);
      out[2 * k + 1] = sample_figure(b);
    });
  for (auto& t : ts) t.join();
  for (const Image& im : out) EXPECT_TRUE(im.pixels == ref.pixels);
  EXPECT_TRUE(sample_figure(b).pixels == ref.pixels);
}

INSTANTIATE_TEST_SUITE_P(Render, Cache, ::testing::Values("osmesa", "egl"),
                         [](const auto& info) { return info.param; });

TEST(RenderBackends, AlternatingBackendsInOneThreadStayCorrect) {
  if (!available("osmesa") || !available("egl")) GTEST_SKIP() << "needs both backends";
  const Image ref_o = on_new_thread([] { return sample_figure("osmesa"); });
  const Image ref_e = on_new_thread([] { return sample_figure("egl"); });
  expect_drawn(ref_o);
  expect_drawn(ref_e);
  for (int k = 0; k < 3; ++k) {
    SCOPED_TRACE(k);
    EXPECT_TRUE(sample_figure("osmesa").pixels == ref_o.pixels);
    EXPECT_TRUE(sample_figure("egl").pixels == ref_e.pixels);
    // Interleaved lifetimes, and the backend picked by the environment.
    setenv("MOTIONLAB_GL_BACKEND", "egl", 1);
    auto fe = build_sample("");
    setenv("MOTIONLAB_GL_BACKEND", "osmesa", 1);
    auto fo = build_sample("");
    unsetenv("MOTIONLAB_GL_BACKEND");
    EXPECT_EQ(fe->backend(), "egl");
    EXPECT_EQ(fo->backend(), "osmesa");
    EXPECT_TRUE(fo->render().pixels == ref_o.pixels);
    EXPECT_TRUE(fe->render().pixels == ref_e.pixels);
  }
  double sum = 0;
  for (size_t k = 0; k < ref_o.pixels.size(); ++k) sum += std::abs(int(ref_o.pixels[k]) - int(ref_e.pixels[k]));
  EXPECT_LT(sum / ref_o.pixels.size(), 0.5);
}

TEST(RenderBackends, OsmesaAndEglProduceNearlyIdenticalImages) {
  if (!available("osmesa") || !available("egl")) GTEST_SKIP() << "needs both backends";
  const Image a = sample_figure("osmesa"), b = sample_figure("egl");
  ASSERT_EQ(a.pixels.size(), b.pixels.size());
  double sum = 0;
  for (size_t k = 0; k < a.pixels.size(); ++k) sum += std::abs(int(a.pixels[k]) - int(b.pixels[k]));
  EXPECT_LT(sum / a.pixels.size(), 0.5);  // mean absolute difference, 0..255 scale
}

TEST(RenderColors, ParsingAndColormaps) {
  const Color k = parse_color("k"), hex = parse_color("#ff8000"), c1 = parse_color("C1");
  EXPECT_EQ(k.r + k.g + k.b, 0.0);
  EXPECT_DOUBLE_EQ(hex.r, 1.0);
  EXPECT_NEAR(hex.g, 128 / 255.0, 1e-12);
  EXPECT_NEAR(c1.r, 1.0, 1e-12);  // tab10 orange #ff7f0e
  EXPECT_NEAR(c1.g, 127 / 255.0, 1e-12);
  EXPECT_NEAR(parse_color("#00000080").a, 128 / 255.0, 1e-12);
  // Published end points of viridis: #440154 and #fde725.
  const Color v0 = colormap_color(Colormap::viridis, 0.0), v1 = colormap_color(Colormap::viridis, 1.0);
  EXPECT_EQ(to8(v0.r), 0x44);
  EXPECT_EQ(to8(v0.g), 0x01);
  EXPECT_EQ(to8(v0.b), 0x54);
  EXPECT_EQ(to8(v1.r), 0xfd);
  EXPECT_EQ(to8(v1.g), 0xe7);
  EXPECT_EQ(to8(v1.b), 0x25);
  EXPECT_DOUBLE_EQ(colormap_color(Colormap::gray, 0.25).g, 0.25);
  EXPECT_DOUBLE_EQ(colormap_color(Colormap::gray, 7.0).r, 1.0);  // clamped
  const Color jm = colormap_color(Colormap::jet, 0.5);  // jet's middle is green
  EXPECT_DOUBLE_EQ(jm.g, 1.0);
  EXPECT_NEAR(jm.r, jm.b, 1e-12);
  expect_invalid([] { parse_color("nope"); }, "color");
  expect_invalid([] { parse_color("#12345", "edge"); }, "edge");
  expect_invalid([] { parse_colormap("rainbow"); }, "colormap");
  expect_invalid([] { make_color(1.2, 0, 0); }, "color");
}

TEST_P(Backend, LegendBestTakesTheLeastCoveredCorner) {
  // A two-point line crosses both upper corners (no vertex inside either
  // box) and two markers sit in the lower left: only the lower right is free.
  auto draw = [&](LegendLoc loc) {
    Figure fig(300, 240, {1, 1, 1, 1}, 4, GetParam());
    fig.set_layout(Layout::none);  // rects as given: pixel-exact checks
    Axes2D& ax = pixel_axes(fig);
    MatX line(2, 2), dots(2, 2);
    line << 0, 200, 300, 200;
    dots << 30, 30, 40, 30;
    ax.line(line, parse_color("C1"), 1.5, LineStyle::solid, "line");
    ax.markers(dots, parse_color("C0"), 8.0, MarkerShape::circle, "dots");
    ax.legend(loc);
    return fig.render().pixels;
  };
  const auto best = draw(LegendLoc::best);
  EXPECT_EQ(best, draw(LegendLoc::lower_right));
  for (LegendLoc other : {LegendLoc::upper_right, LegendLoc::upper_left, LegendLoc::lower_left})
    EXPECT_NE(best, draw(other));
  EXPECT_EQ(parse_legend_loc("best"), LegendLoc::best);
  expect_invalid([] { parse_legend_loc("centre"); }, "loc");
}

TEST_P(Backend, AutomaticRectKeepsTextInsideTheFigure) {
  Figure fig(480, 400, {1, 1, 1, 1}, 4, GetParam());
  fig.set_layout(Layout::none);  // rects as given: pixel-exact checks
  Axes2DOptions o;
  o.title = "title";
  o.xlabel = "x label";
  o.ylabel = "y label";
  const Rect r = fig.axes(o).rect();
  // Room for numbers, labels and title on every side, yet most of the figure for data.
  EXPECT_GT(r.left * 480, 40.0);
  EXPECT_GT(r.bottom * 400, 40.0);
  EXPECT_GT((1 - r.bottom - r.height) * 400, 20.0);
  EXPECT_GT(r.width, 0.6);
  EXPECT_GT(r.height, 0.6);
  EXPECT_LT(r.left + r.width, 1.0);
  o.rect = Rect{0.2, 0.25, 0.5, 0.6};  // given: used exactly
  const Rect g = fig.axes(o).rect();
  EXPECT_DOUBLE_EQ(g.left, 0.2);
  EXPECT_DOUBLE_EQ(g.bottom, 0.25);
  EXPECT_DOUBLE_EQ(g.width, 0.5);
  EXPECT_DOUBLE_EQ(g.height, 0.6);
}

TEST(RenderValidation, RejectsBadArguments) {
  if (available_backends().empty()) GTEST_SKIP();
  expect_invalid([] { Figure f(0, 10); }, "width");
  expect_invalid([] { Figure f(10, 10, {1, 1, 1, 1}, 0); }, "samples");
  expect_invalid([] { Figure f(10, 10, {1, 1, 1, 1}, 4, "vulkan"); }, "backend");
  Figure fig(50, 50);
  fig.set_layout(Layout::none);  // rects as given: pixel-exact checks
  Axes2DOptions bad;
  bad.xmin = 1;
  bad.xmax = 0;
  expect_invalid([&] { fig.axes(bad); }, "xlim");
  Axes2D& ax = fig.axes();
  MatX P(2, 2);
  P << 0, 0, std::nan(""), 1;
  expect_invalid([&] { ax.line(P, {}); }, "P");
  expect_invalid([&] { ax.line(MatX::Zero(3, 3), {}); }, "P");
  expect_invalid([&] { ax.line(MatX::Zero(3, 2), {}, -1.0); }, "width");
  expect_invalid([&] { ax.polygon(MatX::Zero(2, 2), Color{}, std::nullopt); }, "P");
  expect_invalid([&] { ax.circle(Vec2(0, 0), 0.0, std::nullopt, Color{}); }, "radius");
  expect_invalid([&] { ax.quiver(MatX::Zero(2, 2), MatX::Zero(3, 2), {}); }, "V");
  expect_invalid([&] { ax.quiver(MatX::Zero(2, 2), MatX::Zero(2, 2), {}, 1.0, 1.0, 2.0); }, "head");
  const VecX xs = VecX::LinSpaced(3, 0, 1);
  expect_invalid([&] { ax.contour(xs, xs, MatX::Zero(2, 3), 5); }, "Z");
  expect_invalid([&] { ax.contour(xs, xs, MatX::Zero(3, 3), 0); }, "levels");
  expect_invalid([&] { ax.contour(xs, xs, MatX::Zero(3, 3), 3, Colormap::viridis, 1.0, 1.0, 0.0); }, "vmax");
  expect_invalid([&] { ax.colorbar(Colormap::viridis, 1.0, 1.0); }, "vmax");
  expect_invalid([&] { ax.text(std::nan(""), 0, "a"); }, "x");
  Axes3D& a3 = fig.axes3d();
  std::vector<std::uint8_t> occ(5);
  expect_invalid([&] { a3.voxels(xs, xs, xs, occ, {}); }, "occupied");
  expect_invalid([&] { a3.line(MatX::Zero(3, 2), {}); }, "P");
  expect_invalid([&] { a3.surface(xs, xs, MatX::Zero(3, 2)); }, "Z");
}

// ---- vector output -------------------------------------------------------------
namespace {
int count(const std::string& s, const std::string& what) {
  int n = 0;
  for (size_t at = s.find(what); at != std::string::npos; at = s.find(what, at + what.size())) ++n;
  return n;
}
}  // namespace

TEST_P(Backend, SvgHoldsThePrimitivesAndEscapedText) {
  Figure fig(200, 100, {1, 1, 1, 1}, 4, GetParam());
  fig.set_layout(Layout::none);  // rects as given: pixel-exact checks
  Axes2D& ax = pixel_axes(fig);
  MatX P(2, 2);
  P << 20, 29.5, 180, 29.5;
  ax.line(P, {1, 0, 0, 1}, 3.0, LineStyle::dashed, "red line");
  MatX Q(3, 2);
  Q << 10, 10, 40, 10, 25, 40;
  ax.polygon(Q, Color{0, 0, 1, 0.5}, std::nullopt);
  ax.markers(Q, {0, 1, 0, 1}, 8.0, MarkerShape::circle);
  fig.text(100, 10, "a<b & \"c\"", 12.0);
  const std::string svg = fig.svg();
  EXPECT_EQ(svg.rfind("<?xml", 0), 0u);
  EXPECT_NE(svg.find("width=\"200\" height=\"100\""), std::string::npos);
  // The line: one path with its exact end points (y flipped: 100 - 29.5),
  // width, colour and dashes.
  EXPECT_NE(svg.find("d=\"M20 70.5 L180 70.5\""), std::string::npos) << svg;
  EXPECT_NE(svg.find("stroke=\"#ff0000\" stroke-width=\"3\""), std::string::npos);
  EXPECT_NE(svg.find("stroke-dasharray"), std::string::npos);
  // Translucent fill keeps its opacity; three markers are three paths.
  EXPECT_NE(svg.find("fill=\"#0000ff\" fill-opacity=\"0.5\""), std::string::npos);
  EXPECT_EQ(count(svg, "fill=\"#00ff00\""), 3);
  EXPECT_NE(svg.find(">a&lt;b &amp; &quot;c&quot;</text>"), std::string::npos);
  EXPECT_EQ(svg.find("a<b"), std::string::npos);
  // Drawing the SVG does not disturb the raster: the line is still at its row.
  const Image im = fig.render();
  EXPECT_LT(px(im, 70, 30).g, 100);
}

TEST_P(Backend, SvgClipsAxesContentToTheAxes) {
  Figure fig(200, 100, {1, 1, 1, 1}, 4, GetParam());
  fig.set_layout(Layout::none);  // rects as given: pixel-exact checks
  Axes2DOptions o = placed({0.25, 0.25, 0.5, 0.5}, 0, 1, 0, 1);
  Axes2D& ax = fig.axes(o);
  MatX P(2, 2);
  P << -1, 0.5, 2, 0.5;  // runs far outside the axes
  ax.line(P, {0, 0, 0, 1});
  const std::string svg = fig.svg();
  EXPECT_NE(svg.find("<clipPath id=\"clip0\"><rect x=\"50\" y=\"25\" width=\"100\" height=\"50\"/>"),
            std::string::npos)
      << svg;
  EXPECT_NE(svg.find("<g clip-path=\"url(#clip0)\">"), std::string::npos);
}

TEST_P(Backend, ScaledRenderIsTheSamePictureLarger) {
  Figure fig(120, 80, {1, 1, 1, 1}, 4, GetParam());
  fig.set_layout(Layout::none);  // rects as given: pixel-exact checks
  Axes2D& ax = pixel_axes(fig);
  MatX Q(4, 2);
  Q << 30, 20, 90, 20, 90, 60, 30, 60;
  ax.polygon(Q, Color{1, 0, 0, 1}, std::nullopt);
  const Image a = fig.render(), b = fig.render(2.5);
  ASSERT_EQ(b.width, 300);
  ASSERT_EQ(b.height, 200);
  // Inside and outside the square at matching places.
  EXPECT_TRUE(near(px(a, 40, 60), 255, 0, 0));
  EXPECT_TRUE(near(px(b, 100, 150), 255, 0, 0));
  EXPECT_TRUE(near(px(b, 10, 10), 255, 255, 255));
  // The square's left edge moves from x = 30 to x = 75.
  EXPECT_TRUE(near(px(b, 100, 73), 255, 255, 255, 2));
  EXPECT_TRUE(near(px(b, 100, 77), 255, 0, 0, 2));
  expect_invalid([&] { fig.render(0.0); }, "scale");
  expect_invalid([&] { fig.render(std::nan("")); }, "scale");
}
