// libFuzzer harness for the map_server loader (GridMap::parse, the in-memory
// form of GridMap::load). Input: the YAML text, one NUL byte, then the PGM
// file's bytes (an input without a NUL is all YAML, with an empty PGM).
// Checked for every map that loads: its dimensions agree with its data,
// every cell has one of the three states, queries on it stay finite, and
// to_yaml/to_pgm -> parse gives back the same map bit for bit.
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "fuzz_common.hpp"
#include "motionlab/grid.hpp"

using namespace motionlab;

namespace {

void exercise(const GridMap& m) {
  FUZZ_CHECK(m.width() > 0 && m.height() > 0);
  FUZZ_CHECK(m.states().size() == static_cast<size_t>(m.width()) * static_cast<size_t>(m.height()));
  FUZZ_CHECK(m.cells() == static_cast<Eigen::Index>(m.states().size()));
  for (std::uint8_t s : m.states()) FUZZ_CHECK(s <= 2);
  FUZZ_CHECK(std::isfinite(m.resolution()) && m.resolution() > 0);
  FUZZ_CHECK(m.origin().allFinite());

  // Round trip through the two files save() writes.
  const GridMap back = GridMap::parse(m.to_yaml("map.pgm"), m.to_pgm());
  FUZZ_CHECK(back.width() == m.width() && back.height() == m.height());
  FUZZ_CHECK(back.states() == m.states());
  FUZZ_CHECK(back.resolution() == m.resolution());
  FUZZ_CHECK(back.origin() == m.origin());

  // The derived maps are O(cells): only on small maps, to keep runs fast.
  if (m.cells() > 4096) return;
  const BoolArray occ = m.occupied();
  FUZZ_CHECK(occ.rows() == m.height() && occ.cols() == m.width());
  const MatX D = m.clearance();
  FUZZ_CHECK(D.rows() == m.height() && D.cols() == m.width());
  for (int r = 0; r < m.height(); ++r)
    for (int c = 0; c < m.width(); ++c) {
      FUZZ_CHECK(D(r, c) >= 0 && !std::isnan(D(r, c)));
      FUZZ_CHECK((D(r, c) == 0) == m.blocked(r, c));
    }
  const Vec2 lo = m.lower(), hi = m.upper();
  if (lo.allFinite() && hi.allFinite()) {
    const Vec2 mid = 0.5 * (lo + hi);
    FUZZ_CHECK(!std::isnan(m.clearance_at(mid)));
    (void)m.segment_collides(lo, hi);
    const GridMap inflated = m.inflate(m.resolution());
    for (size_t i = 0; i < m.states().size(); ++i)
      if (m.states()[i] != 0) FUZZ_CHECK(inflated.states()[i] != 0);  // inflation only adds obstacles
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, size_t size) {
  const std::string input(reinterpret_cast<const char*>(data), size);
  const size_t split = input.find('\0');
  const std::string yaml = input.substr(0, split);
  const std::string pgm = split == std::string::npos ? std::string() : input.substr(split + 1);
  GridMap m;
  try {
    m = GridMap::parse(yaml, pgm);
  } catch (const std::invalid_argument&) {
    return 0;  // the documented error for malformed files
  }
  exercise(m);
  return 0;
}
