// Fork-join team (see thread_team.hpp).
#include "engine/thread_team.hpp"

#if defined(__x86_64__) || defined(__i386__)
#include <immintrin.h>
#endif

namespace repose::engine {

namespace {

// Busy waiting before sleeping: a pause is 15-50 ns on current x86 server cores (18 ns on this
// project's AMD EPYC), so 0.3-1 ms, longer than the gap between the phases of one step (waking a
// sleeping thread costs more than the phase). Every kYieldEvery spins (15-50 us) the thread
// yields, so that a team larger than the free cores hands the core to the thread that has work;
// not more often, since a yield is a system call: every 64 spins made the 20-40 um lift's
// two-thread step 4 % slower in a virtual machine (docs/performance.md). Then it sleeps on the
// atomic (a futex).
constexpr int kSpins = 20000;
constexpr int kYieldEvery = 1024;

inline void relax() {
#if defined(__x86_64__) || defined(__i386__)
  _mm_pause();
#else
  std::this_thread::yield();
#endif
}

// Waits until value != old; returns the new value.
template <class T>
T wait_for_change(const std::atomic<T>& value, T old) {
  for (int s = 0; s < kSpins; ++s) {
    const T now = value.load(std::memory_order_acquire);
    if (now != old) return now;
    if (s % kYieldEvery == kYieldEvery - 1) {
      std::this_thread::yield();
    } else {
      relax();
    }
  }
  for (;;) {
    value.wait(old, std::memory_order_acquire);
    const T now = value.load(std::memory_order_acquire);
    if (now != old) return now;
  }
}

}  // namespace

ThreadTeam::ThreadTeam(int size) {
  for (int m = 1; m < size; ++m) helpers_.emplace_back([this, m] { help(m); });
}

ThreadTeam::~ThreadTeam() {
  stop_.store(true, std::memory_order_relaxed);
  generation_.fetch_add(1, std::memory_order_release);
  generation_.notify_all();
  for (std::thread& t : helpers_) t.join();
}

void ThreadTeam::run(const std::function<void(int)>& task) {
  if (helpers_.empty()) {
    task(0);
    return;
  }
  task_ = &task;
  pending_.store(static_cast<int>(helpers_.size()), std::memory_order_relaxed);
  generation_.fetch_add(1, std::memory_order_release);
  generation_.notify_all();
  task(0);
  for (int left = pending_.load(std::memory_order_acquire); left != 0;
       left = pending_.load(std::memory_order_acquire)) {
    wait_for_change(pending_, left);
  }
}

void ThreadTeam::help(int member) {
  std::uint64_t seen = 0;
  for (;;) {
    seen = wait_for_change(generation_, seen);
    if (stop_.load(std::memory_order_relaxed)) return;
    (*task_)(member);
    if (pending_.fetch_sub(1, std::memory_order_acq_rel) == 1) pending_.notify_one();
  }
}

}  // namespace repose::engine
