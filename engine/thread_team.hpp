// A fixed team of threads for the parallel phases of one time step (fork-join).
//
// run(task) calls task(member) once on every member, member 0 being the calling thread, and
// returns when all are done. The helpers spin briefly between phases (a step's phases are tens of
// microseconds apart) and then sleep on the atomic, so an idle team costs nothing. A team of one
// has no helper threads: run() is a plain call.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <thread>
#include <vector>

namespace repose::engine {

class ThreadTeam {
 public:
  explicit ThreadTeam(int size);
  ~ThreadTeam();
  ThreadTeam(const ThreadTeam&) = delete;
  ThreadTeam& operator=(const ThreadTeam&) = delete;

  int size() const { return static_cast<int>(helpers_.size()) + 1; }
  void run(const std::function<void(int)>& task);

 private:
  void help(int member);

  std::vector<std::thread> helpers_;
  const std::function<void(int)>* task_ = nullptr;
  std::atomic<std::uint64_t> generation_{0};  // bumped once per run()
  std::atomic<int> pending_{0};               // helpers still working on this run
  std::atomic<bool> stop_{false};
};

// The half-open range [begin, end) of count items that member m of a team of `members` takes:
// contiguous, in order, sizes differing by at most one.
inline std::pair<std::size_t, std::size_t> share(std::size_t count, int member, int members) {
  const auto m = static_cast<std::size_t>(member), k = static_cast<std::size_t>(members);
  return {count * m / k, count * (m + 1) / k};
}

}  // namespace repose::engine
