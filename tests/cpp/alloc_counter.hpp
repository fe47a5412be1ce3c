// Counts heap allocations inside a window, so a test can show that a hot loop
// allocates nothing once its buffers exist. The count is taken at malloc
// (glibc: forwarded to __libc_malloc), which operator new and Eigen both
// reach. Include this in one file per test executable only: it replaces
// malloc for the whole program. Elsewhere (no glibc) the tests that need it
// are compiled out via MOTIONLAB_COUNTS_ALLOCATIONS.
#pragma once

#include <atomic>
#include <cstddef>

// Under AddressSanitizer the allocator belongs to the sanitizer: a malloc
// forwarded to glibc would hand it blocks it never made, so the count (and
// the tests that need it) is off in that build.
#if defined(__has_feature)
#if __has_feature(address_sanitizer)
#define MOTIONLAB_MALLOC_IS_SANITIZED 1
#endif
#endif
#if defined(__SANITIZE_ADDRESS__)
#define MOTIONLAB_MALLOC_IS_SANITIZED 1
#endif

#if defined(__GLIBC__) && !defined(MOTIONLAB_MALLOC_IS_SANITIZED)
extern "C" void* __libc_malloc(std::size_t);

namespace motionlab_test {
inline std::atomic<long> g_malloc_calls{0};
}  // namespace motionlab_test

extern "C" void* malloc(std::size_t n) {
  motionlab_test::g_malloc_calls.fetch_add(1, std::memory_order_relaxed);
  return __libc_malloc(n);
}

#define MOTIONLAB_COUNTS_ALLOCATIONS 1

namespace motionlab_test {
// Number of malloc calls made while fn runs.
template <class F>
long allocations_in(F&& fn) {
  const long before = g_malloc_calls.load();
  fn();
  return g_malloc_calls.load() - before;
}
}  // namespace motionlab_test
#endif
