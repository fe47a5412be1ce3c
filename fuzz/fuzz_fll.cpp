// libFuzzer harness for the fuzzylite FLL reader (FuzzySystem::from_fll).
// Any text either gives a FuzzySystem or throws std::invalid_argument
// starting with "fll:"; a system that reads is evaluated and sent through
// to_fll -> from_fll (fuzz_fuzzy.hpp).
#include <cstdint>
#include <stdexcept>
#include <string>

#include "fuzz_fuzzy.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  motionlab::FuzzySystem f;
  try {
    f = motionlab::FuzzySystem::from_fll(text);
  } catch (const std::invalid_argument& e) {
    FUZZ_CHECK(std::string(e.what()).rfind("fll: line ", 0) == 0);
    return 0;
  }
  motionlab_fuzz::exercise(f);
  return 0;
}
