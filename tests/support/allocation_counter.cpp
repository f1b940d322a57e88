#include "support/allocation_counter.hpp"

#include <cstddef>
#include <cstdlib>

// Three ways to see an allocation, one chosen at compile time: under AddressSanitizer (which
// owns malloc) its malloc hook; with glibc, malloc, calloc and realloc interposed over
// __libc_malloc; anywhere else, none (the tests skip, saying so).
#if defined(__SANITIZE_ADDRESS__)
#define TIPOVER_SANITIZER_HOOKS 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define TIPOVER_SANITIZER_HOOKS 1
#endif
#endif
#if !defined(TIPOVER_SANITIZER_HOOKS)
#define TIPOVER_SANITIZER_HOOKS 0
#endif
#if !TIPOVER_SANITIZER_HOOKS && defined(__GLIBC__)
#define TIPOVER_INTERPOSE_MALLOC 1
#else
#define TIPOVER_INTERPOSE_MALLOC 0
#endif

namespace {
thread_local bool counting = false;
thread_local long allocations = 0;

void countAllocation() {
  if (counting) ++allocations;
}
}  // namespace

#if TIPOVER_SANITIZER_HOOKS
extern "C" int __sanitizer_install_malloc_and_free_hooks(void (*malloc_hook)(const volatile void*,
                                                                             std::size_t),
                                                         void (*free_hook)(const volatile void*));

namespace {
void mallocHook(const volatile void*, std::size_t) { countAllocation(); }
void freeHook(const volatile void*) {}  // the sanitizer installs a pair or nothing

// Installed before main, so every allocation of the test is seen.
const bool hooksInstalled = __sanitizer_install_malloc_and_free_hooks(mallocHook, freeHook) != 0;
}  // namespace
#elif TIPOVER_INTERPOSE_MALLOC
extern "C" {
void* __libc_malloc(std::size_t size);
void* __libc_calloc(std::size_t count, std::size_t size);
void* __libc_realloc(void* pointer, std::size_t size);

void* malloc(std::size_t size) {
  countAllocation();
  return __libc_malloc(size);
}
void* calloc(std::size_t count, std::size_t size) {
  countAllocation();
  return __libc_calloc(count, size);
}
void* realloc(void* pointer, std::size_t size) {
  countAllocation();
  return __libc_realloc(pointer, size);
}
}
#endif

namespace tipover::test_support {

bool allocationCountingAvailable() {
#if TIPOVER_SANITIZER_HOOKS
  return hooksInstalled;
#else
  return TIPOVER_INTERPOSE_MALLOC;
#endif
}

AllocationCount::AllocationCount() : start_(allocations), wasCounting_(counting) {
  counting = true;
}

AllocationCount::~AllocationCount() { counting = wasCounting_; }

long AllocationCount::count() const { return allocations - start_; }

}  // namespace tipover::test_support
