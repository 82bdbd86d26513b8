// The jobs of one study session: the queue (longest first by the cost estimate, so that the
// slowest jobs do not start last), each job's status, and the recording of each finished one.
// Shared by the local worker threads, the remote workers (as their JobQueue, on the main thread)
// and the progress line; every member may be called from any of them.
#pragma once

#include <atomic>
#include <chrono>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "study/runner/study_directory.hpp"
#include "study/runner/study_runner.hpp"

namespace repose::study {

class StudyJobs : public JobQueue {
 public:
  using Clock = std::chrono::steady_clock;

  // The session's jobs: those of `mine` (by index run * replicates + replicate) not finished in
  // DIR/runs. `summary` receives the busy time and job count of each rank, and the jobs resumed
  // and stopped with a checkpoint; quiet: no messages on stderr about them.
  StudyJobs(const StudyDesign& design, const StudyDirectory& dir, const std::vector<bool>& mine,
            const std::atomic<bool>* interrupt, bool quiet, StudyRunSummary& summary);

  std::size_t size() const { return pending_.size(); }
  std::size_t finished_now() const { return done_now_.load(); }
  bool interrupted() const { return interrupt_ && interrupt_->load(); }

  // JobQueue: a remote rank's job is shown as "rank N" while it runs ("rank N, from t = T s"
  // when it resumed from a checkpoint). Any thread may call resume_point and checkpointed; a job
  // that resumes is reported on stderr and in summary.resumed, one that the interrupt stops with
  // a checkpoint on stderr and in summary.stopped.
  std::optional<Job> take(int rank) override;
  std::optional<AorCheckpoint> resume_point(std::size_t index, int rank) override;
  void checkpointed(std::size_t index, const AorCheckpoint& checkpoint) override;
  void finish(std::size_t index, const JobOutcome& outcome, int rank) override;

  // Runs jobs on this thread until none is left, the study is interrupted or a write failed.
  // cores: the cores of this process, shared out among the last running jobs (share_cores).
  void work(const StudyRunOptions& options, unsigned cores, bool share_cores);

  // Whether every job has stopped: finished, stopped, or queued and never to start (interrupted
  // or a write failed).
  bool all_stopped() const;
  // The first write that failed (the session stops taking jobs), or empty.
  std::string write_error() const;

  // "jobs 3/8 done, about 40 s left; running: run_0001_rep_01[lift ~25 s] ..."
  std::string progress_text(std::size_t already, std::size_t total, unsigned slots) const;

 private:
  struct Status {
    std::string phase = "queued";  // queued, done, failed, stopped, or what the running job says
    Clock::time_point started{};   // when a local worker took it (unset for a remote rank's job)
  };
  static bool is_running(const std::string& phase);
  std::optional<Job> next_job();
  void set_phase(std::size_t k, const std::string& phase);
  std::string time_left(Clock::time_point now, unsigned slots) const;  // under mutex_
  void record_files(const Job& job, const JobOutcome& outcome) const;
  std::string checkpoint_path(std::size_t k) const;

  const StudyDesign& design_;
  const StudyDirectory& dir_;
  const std::atomic<bool>* interrupt_;
  bool quiet_;
  StudyRunSummary& summary_;
  std::vector<double> cost_;  // estimated wall seconds of each run
  std::vector<Job> pending_;
  std::atomic<std::size_t> next_{0}, done_now_{0};
  std::atomic<int> jobs_running_{0};
  mutable std::mutex mutex_;  // guards what follows
  std::vector<Status> status_;
  std::vector<double> job_wall_;      // wall seconds of the jobs finished now
  std::vector<double> checkpoint_t_;  // simulated time of each job's checkpoint now (NaN: none)
  std::string write_error_;
};

}  // namespace repose::study
