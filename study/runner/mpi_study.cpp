#include "study/runner/mpi_study.hpp"

#include <mpi.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <stdexcept>
#include <thread>

namespace repose::study::mpi {

namespace {

// Message tags. A worker sends kRequest (one int: its rank) and waits for kAssign (three longs:
// queue index, run, replicate; index -1: no job); sends kResult (text "index wall cancelled\n"
// then the row) when a job ends, and kBye when it will ask for nothing more.
constexpr int kRequest = 1, kAssign = 2, kResult = 3, kBye = 4;

void check(int code, const char* what) {
  if (code != MPI_SUCCESS) throw std::runtime_error(std::string("MPI: ") + what + " failed");
}

unsigned threads_for(const StudyRunOptions& options, const Session& session) {
  if (options.jobs > 0) return options.jobs;
  const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
  return std::max(1u, cores / static_cast<unsigned>(std::max(1, session.node_size())));
}

// Rank 0's view of the other ranks.
class Ranks final : public RemoteWorkers {
 public:
  Ranks(int size, unsigned slots) : size_(size), slots_(slots) {}
  unsigned slots() const override { return slots_; }
  void start() override {
    int go = 1;
    check(MPI_Bcast(&go, 1, MPI_INT, 0, MPI_COMM_WORLD), "MPI_Bcast");
    started_ = true;
  }
  bool started() const { return started_; }
  bool done() const override { return byes_ == size_ - 1; }
  void poll(JobQueue& queue) override {
    for (;;) {
      int flag = 0;
      MPI_Status st;
      check(MPI_Iprobe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &st), "MPI_Iprobe");
      if (!flag) return;
      if (st.MPI_TAG == kRequest) {
        int who = 0;
        check(
            MPI_Recv(&who, 1, MPI_INT, st.MPI_SOURCE, kRequest, MPI_COMM_WORLD, MPI_STATUS_IGNORE),
            "MPI_Recv");
        long job[3] = {-1, 0, 0};
        if (const std::optional<JobQueue::Job> j = queue.take(st.MPI_SOURCE)) {
          job[0] = static_cast<long>(j->index);
          job[1] = static_cast<long>(j->run);
          job[2] = static_cast<long>(j->replicate);
        }
        check(MPI_Send(job, 3, MPI_LONG, st.MPI_SOURCE, kAssign, MPI_COMM_WORLD), "MPI_Send");
      } else if (st.MPI_TAG == kResult) {
        int count = 0;
        check(MPI_Get_count(&st, MPI_CHAR, &count), "MPI_Get_count");
        std::string text(static_cast<std::size_t>(count), '\0');
        check(MPI_Recv(text.data(), count, MPI_CHAR, st.MPI_SOURCE, kResult, MPI_COMM_WORLD,
                       MPI_STATUS_IGNORE),
              "MPI_Recv");
        std::size_t index = 0;
        int cancelled = 0;
        JobOutcome outcome;
        const std::size_t eol = text.find('\n');
        if (eol == std::string::npos || std::sscanf(text.c_str(), "%zu %lf %d", &index,
                                                    &outcome.wall_time_s, &cancelled) != 3) {
          throw std::runtime_error("MPI: a malformed result from rank " +
                                   std::to_string(st.MPI_SOURCE));
        }
        outcome.cancelled = cancelled != 0;
        if (!outcome.cancelled) {
          outcome.row = parse_runs_row(
              text.substr(eol + 1), "MPI: the result from rank " + std::to_string(st.MPI_SOURCE));
        }
        queue.finish(index, outcome, st.MPI_SOURCE);
      } else if (st.MPI_TAG == kBye) {
        int who = 0;
        check(MPI_Recv(&who, 1, MPI_INT, st.MPI_SOURCE, kBye, MPI_COMM_WORLD, MPI_STATUS_IGNORE),
              "MPI_Recv");
        ++byes_;
      } else {
        throw std::runtime_error("MPI: unexpected message tag " + std::to_string(st.MPI_TAG));
      }
    }
  }

 private:
  int size_;
  unsigned slots_;
  int byes_ = 0;
  bool started_ = false;
};

// A worker rank: `threads` jobs at a time, each on its own thread; MPI on the main thread only.
void serve(const Session& session, const StudyDesign& design, unsigned threads,
           const std::atomic<bool>* interrupt) {
  struct Slot {
    std::thread thread;
    std::atomic<bool> finished{false};
    bool busy = false;
    long index = 0;
    JobOutcome outcome;
  };
  std::vector<std::unique_ptr<Slot>> slots;
  for (unsigned t = 0; t < threads; ++t) slots.push_back(std::make_unique<Slot>());
  auto interrupted = [interrupt] { return interrupt && interrupt->load(); };
  int me = session.rank();
  bool no_more = false;
  for (;;) {
    for (auto& slot : slots) {
      if (slot->busy || no_more || interrupted()) continue;
      check(MPI_Send(&me, 1, MPI_INT, 0, kRequest, MPI_COMM_WORLD), "MPI_Send");
      long job[3];
      check(MPI_Recv(job, 3, MPI_LONG, 0, kAssign, MPI_COMM_WORLD, MPI_STATUS_IGNORE), "MPI_Recv");
      if (job[0] < 0) {
        no_more = true;
        continue;
      }
      slot->busy = true;
      slot->index = job[0];
      slot->finished = false;
      Slot* s = slot.get();
      const auto run = static_cast<std::size_t>(job[1]);
      const auto replicate = static_cast<std::size_t>(job[2]);
      s->thread = std::thread([s, &design, run, replicate, interrupted] {
        s->outcome = run_job(design, run, replicate, interrupted, {});
        s->finished = true;
      });
    }
    bool any_busy = false;
    for (auto& slot : slots) {
      if (slot->busy && slot->finished) {
        slot->thread.join();
        char head[96];
        std::snprintf(head, sizeof head, "%ld %.6f %d\n", slot->index, slot->outcome.wall_time_s,
                      slot->outcome.cancelled ? 1 : 0);
        std::string text =
            head + (slot->outcome.cancelled ? std::string() : runs_csv_row(slot->outcome.row));
        check(MPI_Send(text.data(), static_cast<int>(text.size()), MPI_CHAR, 0, kResult,
                       MPI_COMM_WORLD),
              "MPI_Send");
        slot->busy = false;
      }
      any_busy = any_busy || slot->busy;
    }
    if ((no_more || interrupted()) && !any_busy) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  check(MPI_Send(&me, 1, MPI_INT, 0, kBye, MPI_COMM_WORLD), "MPI_Send");
}

}  // namespace

bool launched_by_mpi() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_RANK", "MPI_LOCALNRANKS"}) {
    if (std::getenv(v)) return true;
  }
  return false;
}

Session::Session() {
  int provided = 0;
  check(MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided), "MPI_Init_thread");
  if (provided < MPI_THREAD_FUNNELED) {
    MPI_Finalize();
    throw std::runtime_error("MPI: the library does not support MPI_THREAD_FUNNELED");
  }
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
  MPI_Comm node;
  MPI_Comm_split_type(MPI_COMM_WORLD, MPI_COMM_TYPE_SHARED, rank_, MPI_INFO_NULL, &node);
  MPI_Comm_size(node, &node_size_);
  MPI_Comm_free(&node);
}

Session::~Session() {
  MPI_Finalize();
}

bool Session::all(bool ok) const {
  int mine = ok ? 1 : 0, every = 0;
  check(MPI_Allreduce(&mine, &every, 1, MPI_INT, MPI_LAND, MPI_COMM_WORLD), "MPI_Allreduce");
  return every != 0;
}

StudyRunSummary run_study(const Session& session, const StudyDesign& design,
                          StudyRunOptions options) {
  const unsigned threads = threads_for(options, session);
  std::vector<unsigned> all(static_cast<std::size_t>(session.size()), 0);
  check(MPI_Gather(&threads, 1, MPI_UNSIGNED, all.data(), 1, MPI_UNSIGNED, 0, MPI_COMM_WORLD),
        "MPI_Gather");
  if (session.rank() != 0) {
    int go = 0;
    check(MPI_Bcast(&go, 1, MPI_INT, 0, MPI_COMM_WORLD), "MPI_Bcast");
    if (go) serve(session, design, threads, options.interrupt);
    return {};
  }
  unsigned others = 0;
  for (std::size_t r = 1; r < all.size(); ++r) others += all[r];
  Ranks ranks(session.size(), others);
  options.jobs = threads;
  options.remote = session.size() > 1 ? &ranks : nullptr;
  try {
    return repose::study::run_study(design, options);
  } catch (const std::exception& e) {
    if (session.size() > 1 && !ranks.started()) {
      int go = 0;  // the others wait to start: tell them there is nothing to do
      MPI_Bcast(&go, 1, MPI_INT, 0, MPI_COMM_WORLD);
    } else if (session.size() > 1 && !ranks.done()) {
      // Workers still running or waiting for a reply: stop them all (their finished jobs are
      // on disk already).
      std::fprintf(stderr, "error: %s\n", e.what());
      MPI_Abort(MPI_COMM_WORLD, 1);
    }
    throw;
  }
}

}  // namespace repose::study::mpi
