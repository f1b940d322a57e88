#include "support/allocation_counter.hpp"

#include <cstddef>
#include <cstdlib>

#if defined(__SANITIZE_ADDRESS__)
#define TIPOVER_COUNT_ALLOCATIONS 0
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define TIPOVER_COUNT_ALLOCATIONS 0
#endif
#endif
#if !defined(TIPOVER_COUNT_ALLOCATIONS) && defined(__GLIBC__)
#define TIPOVER_COUNT_ALLOCATIONS 1
#elif !defined(TIPOVER_COUNT_ALLOCATIONS)
#define TIPOVER_COUNT_ALLOCATIONS 0
#endif

namespace {
thread_local bool counting = false;
thread_local long allocations = 0;
}  // namespace

#if TIPOVER_COUNT_ALLOCATIONS
extern "C" {
void* __libc_malloc(std::size_t size);
void* __libc_calloc(std::size_t count, std::size_t size);
void* __libc_realloc(void* pointer, std::size_t size);

void* malloc(std::size_t size) {
  if (counting) ++allocations;
  return __libc_malloc(size);
}
void* calloc(std::size_t count, std::size_t size) {
  if (counting) ++allocations;
  return __libc_calloc(count, size);
}
void* realloc(void* pointer, std::size_t size) {
  if (counting) ++allocations;
  return __libc_realloc(pointer, size);
}
}
#endif

namespace tipover::test_support {

bool allocationCountingAvailable() { return TIPOVER_COUNT_ALLOCATIONS; }

AllocationCount::AllocationCount() : start_(allocations), wasCounting_(counting) {
  counting = true;
}

AllocationCount::~AllocationCount() { counting = wasCounting_; }

long AllocationCount::count() const { return allocations - start_; }

}  // namespace tipover::test_support
