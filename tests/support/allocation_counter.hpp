// Counting heap allocations, to show a hot path makes none. The counter interposes glibc's
// malloc family, so Eigen's buffers (std::malloc) and operator new (which calls malloc) are
// both seen; under AddressSanitizer, which owns malloc and operator new, it counts through the
// sanitizer's malloc hook instead (scripts/test --sanitize), so the same tests run there.
#pragma once

namespace tipover::test_support {

// False where counting is not possible (neither glibc nor AddressSanitizer);
// tests then skip, saying why.
[[nodiscard]] bool allocationCountingAvailable();

// Counts the allocations this thread makes while it is alive.
class AllocationCount {
 public:
  AllocationCount();
  ~AllocationCount();
  AllocationCount(const AllocationCount&) = delete;
  AllocationCount& operator=(const AllocationCount&) = delete;

  [[nodiscard]] long count() const;

 private:
  long start_;
  bool wasCounting_;
};

}  // namespace tipover::test_support
