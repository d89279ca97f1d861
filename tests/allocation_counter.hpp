// Counting global allocator for the no-allocation tests (STYLE.md: hot loops allocate
// nothing). Include it in exactly one translation unit of a test executable: it replaces
// malloc and operator new/delete for the whole program. AddressSanitizer owns operator new in the
// sanitizer build, so there the count is not taken (COLIBRI_COUNT_ALLOCATIONS is 0 and the
// Release suite runs those tests).
#pragma once

#include <atomic>
#include <cstdlib>
#include <new>

static std::atomic<long> g_allocations{0};
#if defined(__SANITIZE_ADDRESS__)
#define COLIBRI_COUNT_ALLOCATIONS 0
#else
#define COLIBRI_COUNT_ALLOCATIONS 1
// g++ flags free() on memory from a replaced operator new; both are replaced together here.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
// malloc itself is counted (Eigen's dynamic matrices allocate through it, not operator new):
// glibc's own allocator behind a counting wrapper.
extern "C" void* __libc_malloc(std::size_t n);
extern "C" void* malloc(std::size_t n) {
  ++g_allocations;
  return __libc_malloc(n);
}
void* operator new(std::size_t n) {
  if (void* p = std::malloc(n ? n : 1)) return p;  // counted by malloc
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
#pragma GCC diagnostic pop
#endif
