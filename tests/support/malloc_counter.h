#pragma once
// Counting heap allocations in a test binary (glibc): this malloc shadows libc's and forwards to
// it. Include it in exactly one translation unit of a test executable; count with
//   test::MallocCounter c;  ...code...;  c.count()
#include <cstddef>

#if !defined(__SANITIZE_ADDRESS__)
extern "C" void* __libc_malloc(size_t);
#endif

namespace gimbal::test {
inline long g_mallocs = 0;
inline bool g_counting = false;

struct MallocCounter {
  MallocCounter() { g_mallocs = 0, g_counting = true; }
  ~MallocCounter() { g_counting = false; }
  long count() const { return g_mallocs; }
};
}  // namespace gimbal::test

#if defined(__SANITIZE_ADDRESS__)
// Under AddressSanitizer malloc is the sanitizer's own, and shadowing it would hand the sanitizer's
// free memory it did not allocate: count through the sanitizer's allocation hook instead (it sees
// every allocation, calloc and realloc too).
extern "C" int __sanitizer_install_malloc_and_free_hooks(void (*on_malloc)(const volatile void*, size_t),
                                                         void (*on_free)(const volatile void*));
namespace gimbal::test {
inline void count_malloc(const volatile void*, size_t) {
  if (g_counting) ++g_mallocs;
}
inline void ignore_free(const volatile void*) {}
inline const int g_hooks_installed = __sanitizer_install_malloc_and_free_hooks(count_malloc, ignore_free);
}  // namespace gimbal::test
#else
extern "C" void* malloc(size_t n) {
  if (gimbal::test::g_counting) ++gimbal::test::g_mallocs;
  return __libc_malloc(n);
}
#endif
