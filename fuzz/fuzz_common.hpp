// Helpers shared by the libFuzzer harnesses. A harness accepts any input;
// the code under test must either give a valid result or throw
// std::invalid_argument. Everything else - another exception type, a crash,
// a sanitizer report, a leak, a hang, or a broken property checked here -
// is a finding, reported by aborting so libFuzzer saves the input.
#pragma once

#include <cstdio>
#include <cstdlib>

namespace motionlab_fuzz {

[[noreturn]] inline void finding(const char* what, const char* file, int line) {
  std::fprintf(stderr, "motionlab fuzz finding at %s:%d: %s\n", file, line, what);
  std::abort();
}

}  // namespace motionlab_fuzz

// A property that must hold for every valid result (kept on in every build,
// unlike assert).
#define FUZZ_CHECK(cond)                                                      \
  do {                                                                        \
    if (!(cond)) ::motionlab_fuzz::finding(#cond, __FILE__, __LINE__);        \
  } while (0)
