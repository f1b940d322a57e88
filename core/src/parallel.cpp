#include "tipover/core/parallel.hpp"

#include <algorithm>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace tipover {
namespace {

constexpr long kChunk = 16;  // items a worker takes at once

// What the workers share: the next item to hand out, what is done, the first failure.
struct Shared {
  std::atomic<long> next{0};
  std::atomic<long> done{0};
  std::atomic<bool> stop{false};
  std::mutex mutex;
  std::condition_variable finished;
  int running = 0;
  std::exception_ptr failure;
};

void work(Shared& shared, long count, int worker, const std::function<void(int, long)>& body) {
  try {
    while (!shared.stop.load(std::memory_order_relaxed)) {
      const long first = shared.next.fetch_add(kChunk, std::memory_order_relaxed);
      if (first >= count) break;
      const long last = std::min(count, first + kChunk);
      for (long item = first; item < last; ++item) body(worker, item);
      shared.done.fetch_add(last - first, std::memory_order_relaxed);
    }
  } catch (...) {
    const std::lock_guard lock(shared.mutex);
    if (!shared.failure) shared.failure = std::current_exception();
    shared.stop = true;
  }
  const std::lock_guard lock(shared.mutex);
  --shared.running;
  shared.finished.notify_all();
}

}  // namespace

int workerCount(int requested, long items) {
  const int available = std::max(1u, std::thread::hardware_concurrency());
  const long wanted = requested > 0 ? requested : available;
  return static_cast<int>(std::max(1L, std::min(wanted, items)));
}

bool parallelFor(long count, int workers, const std::function<void(int, long)>& body,
                 RunControl* control) {
  Shared shared;
  shared.running = workers;
  std::vector<std::thread> threads;
  threads.reserve(static_cast<std::size_t>(workers));
  for (int w = 0; w < workers; ++w)
    threads.emplace_back(work, std::ref(shared), count, w, std::cref(body));
  {
    std::unique_lock lock(shared.mutex);
    const auto period = control != nullptr ? control->progressPeriod : std::chrono::hours(1);
    while (!shared.finished.wait_for(lock, period, [&] { return shared.running == 0; })) {
      if (control == nullptr) continue;
      if (control->cancelRequested.load()) shared.stop = true;
      if (control->progress) {
        lock.unlock();
        control->progress(shared.done.load(), count);
        lock.lock();
      }
    }
  }
  for (std::thread& thread : threads) thread.join();
  if (shared.failure) std::rethrow_exception(shared.failure);
  const bool cancelled = control != nullptr && control->cancelRequested.load();
  if (!cancelled && control != nullptr && control->progress) control->progress(count, count);
  return !cancelled;
}

}  // namespace tipover
