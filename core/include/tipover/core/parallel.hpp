// Running many independent items (the cells of a map, the scenarios of a batch) on every core:
// std::thread workers, each with its own index so that it can own its workspace.
#pragma once

#include <atomic>
#include <chrono>
#include <functional>

namespace tipover {

// Hooks for a long run: another thread may set `cancelRequested`; `progress` is called on the
// calling thread with the items done and the items in all, every `progressPeriod` and once at
// the end. Either may be left alone.
struct RunControl {
  std::atomic<bool> cancelRequested{false};
  std::chrono::milliseconds progressPeriod{100};
  std::function<void(long done, long total)> progress;
};

// The number of workers for `requested` (0: one per hardware thread), never more than items.
[[nodiscard]] int workerCount(int requested, long items);

// Calls body(worker, item) once for every item in [0, count), on `workers` threads (worker in
// [0, workers)); items are handed out in increasing order in small chunks. Returns false when
// cancelled. The first exception a body throws stops the run and is rethrown here.
bool parallelFor(long count, int workers, const std::function<void(int worker, long item)>& body,
                 RunControl* control = nullptr);

}  // namespace tipover
