// Regressions found by the sanitizer build and the loader fuzzers
// (tools/sanitize.sh, tools/fuzz.sh, fuzz/README.md), plus the in-memory map
// reader the map fuzzer drives. Each fuzzer input is kept verbatim here and
// in fuzz/corpus/<harness>/; each must give a valid result or
// std::invalid_argument.
#include <gtest/gtest.h>

#include <cstdlib>
#include <string>

#if defined(__linux__)
#include <sys/resource.h>
#endif

#include "motionlab/fuzzy.hpp"
#include "motionlab/grid.hpp"
#include "support.hpp"

using namespace motionlab;
using motionlab_test::error_of;
using motionlab_test::starts_with;

// Address-space limits cannot be combined with AddressSanitizer's shadow
// memory, so the checks that use one are off in the sanitizer build.
#if defined(__has_feature)
#if __has_feature(address_sanitizer)
#define MOTIONLAB_TEST_ASAN 1
#endif
#endif
#if defined(__SANITIZE_ADDRESS__)
#define MOTIONLAB_TEST_ASAN 1
#endif

namespace {

const std::string kYaml = "image: m.pgm\nresolution: 0.1\norigin: [0, 0, 0]\n";

#if defined(__linux__) && !defined(MOTIONLAB_TEST_ASAN)
// Exit code 0: std::invalid_argument; 2: another exception (std::bad_alloc
// when the reader allocates for cells the data does not have); 1: no error.
[[noreturn]] void parse_huge_header_in_1gb() {
  const rlimit lim{1L << 30, 1L << 30};
  setrlimit(RLIMIT_AS, &lim);
  try {
    GridMap::parse(kYaml, "P5\n20000 20000\n255\n0 0 0");
  } catch (const std::invalid_argument&) {
    std::_Exit(0);
  } catch (...) {
    std::_Exit(2);
  }
  std::_Exit(1);
}
#endif

}  // namespace

TEST(MapParse, ReadsTheSameMapAsTheFiles) {
  // 3 x 2 image, top row occupied / unknown / free, bottom row free; image
  // row 0 is map row 1 (the highest y).
  const std::string pgm = std::string("P5\n3 2\n255\n") + std::string("\0\xcd\xfe", 3) + "\xfe\xfe\xfe";
  const GridMap m = GridMap::parse(kYaml, pgm);
  ASSERT_EQ(m.width(), 3);
  ASSERT_EQ(m.height(), 2);
  EXPECT_EQ(m.state(1, 0), CellState::occupied);
  EXPECT_EQ(m.state(1, 1), CellState::unknown);
  EXPECT_EQ(m.state(1, 2), CellState::free);
  for (int c = 0; c < 3; ++c) EXPECT_EQ(m.state(0, c), CellState::free);
  // save() writes exactly to_pgm() and to_yaml(): the PGM bytes are the input's
  // raster (map_saver's grey levels) behind save's header.
  EXPECT_EQ(m.to_pgm(), std::string("P5\n# motionlab GridMap\n3 2\n255\n") + pgm.substr(11));
}

TEST(MapParse, ErrorsNameTheYamlOrThePgm) {
  const std::string ok = "P5\n1 1\n255\n\xfe";
  EXPECT_TRUE(starts_with(error_of([&] { GridMap::parse("resolution: 0.1\norigin: [0, 0]\n", ok); }), "yaml"));
  EXPECT_TRUE(starts_with(error_of([&] { GridMap::parse(kYaml + "colour: red\n", ok); }), "yaml"));
  EXPECT_TRUE(starts_with(error_of([&] { GridMap::parse(kYaml + "negate: 7\n", ok); }), "negate"));
  EXPECT_TRUE(starts_with(error_of([&] { GridMap::parse(kYaml, "P6\n1 1\n255\n\0"); }), "pgm"));
  EXPECT_TRUE(starts_with(error_of([&] { GridMap::parse(kYaml, ""); }), "pgm"));
}

// Found by the Octave hostile-input test: a directory opened as a file threw
// ios_base::failure (motionlab:runtimeError) from the first read.
TEST(MapParse, ADirectoryIsAnInvalidPath) {
  const std::string dir = ::testing::TempDir();
  const std::string msg = error_of([&] { GridMap::load(dir); });
  EXPECT_TRUE(starts_with(msg, "path: ")) << msg;
  EXPECT_NE(msg.find("directory"), std::string::npos) << msg;
}

TEST(MapParse, SaveNumbersReadBackBitForBit) {
  // Found while writing the map fuzzer's round trip: save() printed 15
  // significant digits, so a resolution or origin needing 16-17 came back
  // different. It now prints the shortest text that reads back exactly.
  const double res = 0.1 + 0.2;  // 0.30000000000000004
  const Vec2 origin(1.0 / 3.0, -2.0 / 7.0);
  GridMap m(4, 3, res, origin);
  m.set_state(1, 2, CellState::occupied);
  const GridMap back = GridMap::parse(m.to_yaml("m.pgm"), m.to_pgm());
  EXPECT_EQ(back.resolution(), res);
  EXPECT_EQ(back.origin().x(), origin.x());
  EXPECT_EQ(back.origin().y(), origin.y());
  EXPECT_EQ(back.states(), m.states());
  // Round values stay short.
  EXPECT_NE(GridMap(2, 2, 0.05, Vec2(-6.5, 0)).to_yaml("x.pgm").find("resolution: 0.05\norigin: [-6.5, 0, 0.0]"),
            std::string::npos);
}

TEST(MapParse, HugeHeaderWithoutDataIsRejectedBeforeAllocating) {
  // Found while writing the map fuzzer: a PGM whose header claims 20000 x
  // 20000 cells over a 6-byte raster made the reader allocate 1.6 GB of
  // pixels before noticing the truncation (a memory blow-up any student file
  // could trigger). The size is now checked against the data first.
  for (const char* magic : {"P5", "P2"}) {
    const std::string e = error_of([&] { GridMap::parse(kYaml, std::string(magic) + "\n20000 20000\n255\n0 0 0"); });
    EXPECT_TRUE(starts_with(e, "pgm")) << e;
    EXPECT_NE(e.find("truncated"), std::string::npos) << e;
  }
#if defined(__linux__) && !defined(MOTIONLAB_TEST_ASAN)
  // The same in a child limited to 1 GB of address space: allocating for the
  // claimed cells (1.6 GB) would fail there with std::bad_alloc.
  EXPECT_EXIT(parse_huge_header_in_1gb(), ::testing::ExitedWithCode(0), "");
#endif
}

TEST(FuzzyRegression, HugeUniversesAreRejectedInsteadOfGivingNaN) {
  // Found with a hand-made seed for fuzz_fll: universes and terms near
  // +-1e308 made hi - lo and the centroid's integrals overflow, and finite
  // inputs gave a NaN output. Values are now bounded by 1e150.
  const std::string huge =
      "Engine: e\nInputVariable: a\n  range: -1e308 1e308\n  term: t Triangle -1e308 1e308 1e308\n"
      "OutputVariable: o\n  range: -1e308 1e308\n  defuzzifier: Centroid\n  term: p Triangle -1e308 0 1e308\n"
      "RuleBlock: rules\n  rule: if a is t then o is p\n";
  const std::string e = error_of([&] { FuzzySystem::from_fll(huge); });
  EXPECT_TRUE(starts_with(e, "fll: line 3:")) << e;
  FuzzySystem f;
  EXPECT_TRUE(starts_with(error_of([&] { f.add_input("a", -1e151, 0); }), "lo"));
  EXPECT_TRUE(starts_with(error_of([&] { f.add_output("o", 0, 2e150); }), "hi"));
  f.add_input("a", -1e150, 1e150);
  EXPECT_TRUE(starts_with(error_of([&] { f.add_term("a", "t", TermKind::triangle, {-1e200, 0, 1}); }), "params"));

  // At the bound everything stays finite. The input term rises linearly over
  // the whole universe, so its degree is (x + 1e150) / 2e150; the output is
  // one triangle symmetric about 0, so both defuzzifiers give 0 (the centroid
  // up to rounding at this scale) for any clip level.
  f.add_term("a", "t", TermKind::triangle, {-1e150, 1e150, 1e150});
  f.add_output("o", -1e150, 1e150);
  f.add_term("o", "p", TermKind::triangle, {-1e150, 0, 1e150});
  f.add_rules("if a is t then o is p");
  for (double x : {-0.5e150, 0.0, 0.5e150, 1e150}) {
    double y = 1.0;
    ASSERT_TRUE(f.evaluate(&x, &y, Defuzzifier::centroid)) << x;
    EXPECT_NEAR(y, 0.0, 1e135) << x;
    EXPECT_NEAR(f.activations()[0], (x + 1e150) / 2e150, 1e-15) << x;
    ASSERT_TRUE(f.evaluate(&x, &y, Defuzzifier::centre_of_sets)) << x;
    EXPECT_EQ(y, 0.0) << x;
  }
}
