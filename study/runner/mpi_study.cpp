#include "study/runner/mpi_study.hpp"

#include <mpi.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <thread>

namespace repose::study::mpi {

namespace {

// Message tags. A worker sends kRequest (one int: its rank) and waits for kAssign (three longs:
// queue index, run, replicate; index -1: no job), then for a job kResume (the bytes of the
// checkpoint it resumes from; none: it starts from the beginning); sends kCheckpoint ("index\n"
// then a checkpoint's bytes) for rank 0 to write, kResult (text "index wall cancelled restarted\n"
// then the row) when a job ends, and kBye when it will ask for nothing more. kStop (one int) goes
// from a worker that was interrupted to rank 0, and from rank 0 exactly once to every worker:
// "stop now" when the study is interrupted, else in answer to its kBye.
constexpr int kRequest = 1, kAssign = 2, kResult = 3, kBye = 4, kResume = 5, kCheckpoint = 6,
              kStop = 7;

void check(int code, const char* what) {
  if (code != MPI_SUCCESS) throw std::runtime_error(std::string("MPI: ") + what + " failed");
}

unsigned threads_for(const StudyRunOptions& options, const Session& session) {
  if (options.jobs > 0) return options.jobs;
  const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
  return std::max(1u, cores / static_cast<unsigned>(std::max(1, session.node_size())));
}

// The text or bytes of the message that `status` probed.
std::string receive_bytes(const MPI_Status& status) {
  int count = 0;
  check(MPI_Get_count(&status, MPI_CHAR, &count), "MPI_Get_count");
  std::string bytes(static_cast<std::size_t>(count), '\0');
  check(MPI_Recv(bytes.data(), count, MPI_CHAR, status.MPI_SOURCE, status.MPI_TAG, MPI_COMM_WORLD,
                 MPI_STATUS_IGNORE),
        "MPI_Recv");
  return bytes;
}

void send_bytes(const std::string& bytes, int to, int tag) {
  check(MPI_Send(bytes.data(), static_cast<int>(bytes.size()), MPI_CHAR, to, tag, MPI_COMM_WORLD),
        "MPI_Send");
}

void send_int(int value, int to, int tag) {
  check(MPI_Send(&value, 1, MPI_INT, to, tag, MPI_COMM_WORLD), "MPI_Send");
}

int receive_int(int from, int tag) {
  int value = 0;
  check(MPI_Recv(&value, 1, MPI_INT, from, tag, MPI_COMM_WORLD, MPI_STATUS_IGNORE), "MPI_Recv");
  return value;
}

// What rank 0 broadcasts before the jobs start: whether they do, and the checkpoint interval.
struct Start {
  double go = 0, checkpoint_every_s = 0;
};

Start broadcast_start(Start start) {
  double values[2] = {start.go, start.checkpoint_every_s};
  check(MPI_Bcast(values, 2, MPI_DOUBLE, 0, MPI_COMM_WORLD), "MPI_Bcast");
  return {values[0], values[1]};
}

// Rank 0's view of the other ranks. The study's interrupt, as rank 0's runner sees it, is stop():
// set by this process's signal or by a worker's, and then sent to every worker.
class Ranks final : public RemoteWorkers {
 public:
  Ranks(int size, unsigned slots, const std::atomic<bool>* interrupt, double checkpoint_every_s,
        TestKind test)
      : size_(size),
        test_(test),
        slots_(slots),
        interrupt_(interrupt),
        checkpoint_every_s_(checkpoint_every_s),
        stop_sent_(static_cast<std::size_t>(size), false) {}
  unsigned slots() const override { return slots_; }
  const std::atomic<bool>* stop() const { return &stop_; }
  void start() override {
    broadcast_start({1, checkpoint_every_s_});
    started_ = true;
  }
  bool started() const { return started_; }
  bool done() const override { return byes_ == size_ - 1; }
  void poll(JobQueue& queue) override {
    if (!stop_ && interrupt_ && interrupt_->load()) stop_all();
    for (;;) {
      int flag = 0;
      MPI_Status st;
      check(MPI_Iprobe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &st), "MPI_Iprobe");
      if (!flag) return;
      if (st.MPI_TAG == kRequest) {
        receive_int(st.MPI_SOURCE, kRequest);
        assign(queue, st.MPI_SOURCE);
      } else if (st.MPI_TAG == kCheckpoint) {
        receive_checkpoint(queue, st);
      } else if (st.MPI_TAG == kResult) {
        receive_result(queue, st);
      } else if (st.MPI_TAG == kStop) {
        receive_int(st.MPI_SOURCE, kStop);
        stop_all();
      } else if (st.MPI_TAG == kBye) {
        receive_int(st.MPI_SOURCE, kBye);
        ++byes_;
        send_stop(st.MPI_SOURCE);  // its farewell, unless it was told to stop already
      } else {
        throw std::runtime_error("MPI: unexpected message tag " + std::to_string(st.MPI_TAG));
      }
    }
  }

 private:
  // The next job, or index -1, and for a job the checkpoint it resumes from.
  void assign(JobQueue& queue, int worker) {
    long job[3] = {-1, 0, 0};
    const std::optional<JobQueue::Job> j = queue.take(worker);
    if (j) {
      job[0] = static_cast<long>(j->index);
      job[1] = static_cast<long>(j->run);
      job[2] = static_cast<long>(j->replicate);
    }
    check(MPI_Send(job, 3, MPI_LONG, worker, kAssign, MPI_COMM_WORLD), "MPI_Send");
    if (!j) return;
    const std::optional<AorCheckpoint> resume = queue.resume_point(j->index, worker);
    send_bytes(resume ? checkpoint_bytes(*resume) : std::string(), worker, kResume);
  }

  void receive_checkpoint(JobQueue& queue, const MPI_Status& st) {
    const std::string text = receive_bytes(st);
    const std::size_t eol = text.find('\n');
    std::size_t index = 0;
    if (eol == std::string::npos || std::sscanf(text.c_str(), "%zu", &index) != 1) {
      throw std::runtime_error("MPI: a malformed checkpoint from rank " +
                               std::to_string(st.MPI_SOURCE));
    }
    try {
      queue.checkpointed(index, parse_checkpoint(std::string_view(text).substr(eol + 1)));
    } catch (const std::runtime_error& e) {  // the job goes on; only this checkpoint is lost
      std::fprintf(stderr, "warning: a checkpoint from rank %d: %s\n", st.MPI_SOURCE, e.what());
    }
  }

  void receive_result(JobQueue& queue, const MPI_Status& st) {
    const std::string text = receive_bytes(st);
    std::size_t index = 0;
    int cancelled = 0, restarted = 0;
    JobOutcome outcome;
    std::size_t pile_bytes = 0;
    const std::size_t eol = text.find('\n');
    const std::string head = eol == std::string::npos ? std::string() : text.substr(0, eol);
    int used = 0;  // the head line must be read whole: five fields and nothing after them
    if (eol == std::string::npos ||
        std::sscanf(head.c_str(), "%zu %lf %d %d %zu%n", &index, &outcome.wall_time_s, &cancelled,
                    &restarted, &pile_bytes, &used) != 5 ||
        static_cast<std::size_t>(used) != head.size() || pile_bytes > text.size() - eol - 1) {
      throw std::runtime_error("MPI: a malformed result from rank " +
                               std::to_string(st.MPI_SOURCE));
    }
    outcome.cancelled = cancelled != 0;
    outcome.restarted = restarted != 0;
    if (!outcome.cancelled) {
      // The head line, the runs.csv row, then the pile's bytes.
      const std::size_t row_bytes = text.size() - eol - 1 - pile_bytes;
      outcome.row =
          parse_runs_row(text.substr(eol + 1, row_bytes),
                         "MPI: the result from rank " + std::to_string(st.MPI_SOURCE), test_);
      outcome.pile_svg = text.substr(eol + 1 + row_bytes);
    }
    queue.finish(index, outcome, st.MPI_SOURCE);
  }

  void stop_all() {
    stop_ = true;
    for (int w = 1; w < size_; ++w) send_stop(w);
  }
  void send_stop(int worker) {
    if (stop_sent_[static_cast<std::size_t>(worker)]) return;
    stop_sent_[static_cast<std::size_t>(worker)] = true;
    send_int(0, worker, kStop);
  }

  int size_;
  TestKind test_;  // the design's: the result columns of the rows the ranks send
  unsigned slots_;
  const std::atomic<bool>* interrupt_;
  double checkpoint_every_s_;
  std::atomic<bool> stop_{false};
  std::vector<bool> stop_sent_;  // by rank: kStop sent
  int byes_ = 0;
  bool started_ = false;
};

// A worker rank: `threads` jobs at a time, each on its own thread; MPI on the main thread only.
// Each job's checkpoints go to rank 0, which writes them; a job resumes from the checkpoint rank 0
// sends with it.
class Worker {
 public:
  Worker(const Session& session, const StudyDesign& design, unsigned threads,
         double checkpoint_every_s, const std::atomic<bool>* interrupt)
      : me_(session.rank()),
        design_(design),
        checkpoint_every_s_(checkpoint_every_s),
        interrupt_(interrupt) {
    for (unsigned t = 0; t < threads; ++t) slots_.push_back(std::make_unique<Slot>());
  }

  // Serves jobs until rank 0 has none left or the study is interrupted; returns whether it was.
  bool serve() {
    bool no_more = false;
    for (;;) {
      heed_stop();
      for (auto& slot : slots_) {
        if (!slot->busy && !no_more && !stop_) no_more = !request(*slot);
      }
      bool any_busy = false;
      for (auto& slot : slots_) {
        if (slot->busy && slot->finished) {
          slot->thread.join();
          send_checkpoint(*slot);  // the one the interrupt took, before the result
          send_result(*slot);
          slot->busy = false;
        } else if (slot->busy) {
          send_checkpoint(*slot);
        }
        any_busy = any_busy || slot->busy;
      }
      if ((no_more || stop_) && !any_busy) break;
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    send_int(me_, 0, kBye);
    if (!stop_received_) receive_int(0, kStop);  // rank 0's farewell
    return interrupted_;
  }

 private:
  struct Slot {
    std::thread thread;
    std::atomic<bool> finished{false};
    bool busy = false;
    long index = 0;
    std::optional<AorCheckpoint> resume;
    JobOutcome outcome;
    std::mutex mutex;        // guards checkpoint
    std::string checkpoint;  // the latest checkpoint's bytes, not yet sent (empty: none)
  };

  bool stopping() const { return stop_ || (interrupt_ && interrupt_->load()); }

  // This rank's signal: stop, and tell rank 0 (which stops the others); rank 0's kStop: stop.
  void heed_stop() {
    if (interrupt_ && interrupt_->load() && !told_) {
      told_ = interrupted_ = true;
      stop_ = true;
      send_int(me_, 0, kStop);
    }
    int flag = 0;
    if (!stop_received_) {
      check(MPI_Iprobe(0, kStop, MPI_COMM_WORLD, &flag, MPI_STATUS_IGNORE), "MPI_Iprobe");
    }
    if (flag) {
      receive_int(0, kStop);
      stop_received_ = interrupted_ = true;
      stop_ = true;
    }
  }

  // Asks rank 0 for a job and starts it on the slot; false: there is none left.
  bool request(Slot& slot) {
    send_int(me_, 0, kRequest);
    long job[3];
    check(MPI_Recv(job, 3, MPI_LONG, 0, kAssign, MPI_COMM_WORLD, MPI_STATUS_IGNORE), "MPI_Recv");
    if (job[0] < 0) return false;
    MPI_Status st;
    check(MPI_Probe(0, kResume, MPI_COMM_WORLD, &st), "MPI_Probe");
    const std::string resume = receive_bytes(st);
    slot.resume.reset();
    try {
      if (!resume.empty()) slot.resume = parse_checkpoint(resume);
    } catch (const std::runtime_error& e) {  // cannot happen unless the bytes were damaged
      std::fprintf(stderr, "warning: rank %d: ignoring a checkpoint from rank 0 (%s)\n", me_,
                   e.what());
    }
    slot.busy = true;
    slot.index = job[0];
    slot.finished = false;
    Slot* s = &slot;
    const auto run = static_cast<std::size_t>(job[1]);
    const auto replicate = static_cast<std::size_t>(job[2]);
    s->thread = std::thread([this, s, run, replicate] {
      JobCheckpoints checkpoints;
      checkpoints.resume = s->resume ? &*s->resume : nullptr;
      if (checkpoint_every_s_ > 0) {
        checkpoints.every_s = checkpoint_every_s_;
        checkpoints.save = [s](const AorCheckpoint& c) {
          std::string bytes = checkpoint_bytes(c);
          std::lock_guard<std::mutex> lock(s->mutex);
          s->checkpoint = std::move(bytes);
        };
      }
      s->outcome = run_job(
          design_, run, replicate, [this] { return stopping(); }, {}, {}, checkpoints);
      s->finished = true;
    });
    return true;
  }

  void send_checkpoint(Slot& slot) {
    std::string bytes;
    {
      std::lock_guard<std::mutex> lock(slot.mutex);
      bytes.swap(slot.checkpoint);
    }
    if (!bytes.empty()) send_bytes(std::to_string(slot.index) + "\n" + bytes, 0, kCheckpoint);
  }

  void send_result(const Slot& slot) {
    // The head line (index, wall time, flags, the pile's size), the runs.csv row, the pile.
    const bool cancelled = slot.outcome.cancelled;
    const std::size_t pile_bytes = cancelled ? 0 : slot.outcome.pile_svg.size();
    char head[128];
    std::snprintf(head, sizeof head, "%ld %.6f %d %d %zu\n", slot.index, slot.outcome.wall_time_s,
                  cancelled ? 1 : 0, slot.outcome.restarted ? 1 : 0, pile_bytes);
    send_bytes(
        head + (cancelled ? std::string() : runs_csv_row(slot.outcome.row) + slot.outcome.pile_svg),
        0, kResult);
  }

  int me_;
  const StudyDesign& design_;
  double checkpoint_every_s_;
  const std::atomic<bool>* interrupt_;
  std::vector<std::unique_ptr<Slot>> slots_;
  std::atomic<bool> stop_{false};
  bool told_ = false;           // rank 0 knows of this rank's interrupt
  bool stop_received_ = false;  // rank 0's kStop received
  bool interrupted_ = false;
};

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
    const Start start = broadcast_start({});
    StudyRunSummary summary;
    if (start.go != 0) {
      summary.interrupted =
          Worker(session, design, threads, start.checkpoint_every_s, options.interrupt).serve();
    }
    return summary;
  }
  unsigned others = 0;
  for (std::size_t r = 1; r < all.size(); ++r) others += all[r];
  Ranks ranks(session.size(), others, options.interrupt, options.checkpoint_every_s, design.test);
  options.jobs = threads;
  if (session.size() > 1) {
    options.remote = &ranks;
    options.interrupt = ranks.stop();
  }
  try {
    StudyRunSummary summary = repose::study::run_study(design, options);
    summary.ranks = static_cast<std::size_t>(session.size());
    summary.busy_s_by_rank.resize(summary.ranks, 0.0);
    summary.jobs_by_rank.resize(summary.ranks, 0);
    return summary;
  } catch (const std::exception& e) {
    if (session.size() > 1 && !ranks.started()) {
      broadcast_start({});  // the others wait to start: tell them there is nothing to do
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
