#include "study/runner/study_jobs.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "study/common/atomic_file.hpp"
#include "study/runner/checkpointed_run.hpp"

namespace repose::study {

namespace fs = std::filesystem;

StudyJobs::StudyJobs(const StudyDesign& d, const StudyDirectory& dir, const std::vector<bool>& mine,
                     const std::atomic<bool>* interrupt, bool quiet, StudyRunSummary& summary)
    : design_(d),
      dir_(dir),
      interrupt_(interrupt),
      quiet_(quiet),
      summary_(summary),
      cost_(d.array.runs()) {
  for (std::size_t r = 0; r < d.array.runs(); ++r) {
    for (std::size_t q = 0; q < d.replicates; ++q) {
      if (mine[r * d.replicates + q] && !fs::exists(dir.runs_dir / (job_name(r, q) + ".csv")))
        pending_.push_back({0, r, q});
    }
  }
  for (std::size_t r = 0; r < d.array.runs(); ++r)
    cost_[r] = estimate_cost(d.run_config(r, 0)).wall_time_s;
  std::stable_sort(pending_.begin(), pending_.end(),
                   [this](const Job& a, const Job& b) { return cost_[a.run] > cost_[b.run]; });
  for (std::size_t k = 0; k < pending_.size(); ++k) pending_[k].index = k;
  status_.resize(pending_.size());
  job_wall_.assign(pending_.size(), 0.0);
  checkpoint_t_.assign(pending_.size(), std::nan(""));
}

bool StudyJobs::is_running(const std::string& p) {
  return p != "queued" && p != "done" && p != "failed" && p != "stopped";
}

std::optional<JobQueue::Job> StudyJobs::next_job() {
  if (interrupted()) return std::nullopt;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!write_error_.empty()) return std::nullopt;
  }
  const std::size_t k = next_++;
  if (k >= pending_.size()) return std::nullopt;
  return pending_[k];
}

std::optional<JobQueue::Job> StudyJobs::take(int rank) {
  std::optional<Job> job = next_job();
  if (job) set_phase(job->index, "rank " + std::to_string(rank));
  return job;
}

std::string StudyJobs::checkpoint_path(std::size_t k) const {
  return (dir_.runs_dir / (job_name(pending_[k].run, pending_[k].replicate) + ".checkpoint"))
      .string();
}

// A job's checkpoint: read when the job starts (here or on another rank), written atomically while
// it runs (checkpointed), removed once its result is written (record_files).
std::optional<AorCheckpoint> StudyJobs::resume_point(std::size_t k, int rank) {
  std::optional<AorCheckpoint> resume = read_checkpoint_file(checkpoint_path(k));
  if (!resume) return resume;
  const Job& job = pending_[k];
  if (!quiet_) {
    const std::string where = rank > 0 ? " on rank " + std::to_string(rank) : "";
    std::fprintf(stderr,
                 "%s resumes from its checkpoint%s: %s phase, t = %.6f s, %.0f s of wall time "
                 "done\n",
                 job_name(job.run, job.replicate).c_str(), where.c_str(), to_string(resume->phase),
                 resume->time_s, resume->wall_time_s);
  }
  std::lock_guard<std::mutex> lock(mutex_);
  summary_.resumed.push_back({job.run, job.replicate, rank, resume->time_s});
  if (rank > 0) {
    char phase[80];
    std::snprintf(phase, sizeof phase, "rank %d, from t = %.4g s", rank, resume->time_s);
    status_[k].phase = phase;
  }
  return resume;
}

void StudyJobs::checkpointed(std::size_t k, const AorCheckpoint& c) {
  try {
    write_file_atomically(checkpoint_path(k), checkpoint_bytes(c));
  } catch (const std::exception& e) {  // the job goes on; only its checkpoint is lost
    std::fprintf(stderr, "warning: %s\n", e.what());
    return;
  }
  std::lock_guard<std::mutex> lock(mutex_);
  checkpoint_t_[k] = c.time_s;
}

void StudyJobs::set_phase(std::size_t k, const std::string& phase) {
  std::lock_guard<std::mutex> lock(mutex_);
  status_[k].phase = phase;
}

void StudyJobs::record_files(const Job& job, const JobOutcome& outcome) const {
  const std::string base = (dir_.runs_dir / job_name(job.run, job.replicate)).string();
  char text[64];
  std::snprintf(text, sizeof text, "%.3f\n", outcome.wall_time_s);
  write_file_atomically(base + ".time", text);
  if (!outcome.pile_svg.empty()) {
    // The picture is not a result: a failed write (a full disk) warns, and the job is recorded.
    try {
      write_file_atomically(base + ".pile.svg", outcome.pile_svg);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "warning: %s; the job's result is kept without its picture\n", e.what());
    }
  }
  RunsTable one;
  for (const FactorDef& f : design_.factors) one.factors.push_back(f.name);
  one.result_columns = recorded_result_columns(design_.test);
  one.rows.push_back(outcome.row);
  write_file_atomically(base + ".csv", runs_csv_text(one));  // marks it finished
  std::error_code ignored;
  fs::remove(base + ".checkpoint", ignored);  // nothing left to resume
}

// Records a finished job (from a local worker or a remote one): its files, then its status.
void StudyJobs::finish(std::size_t k, const JobOutcome& outcome, int rank) {
  if (outcome.restarted) {  // it did not resume after all (run_job warned why)
    std::lock_guard<std::mutex> lock(mutex_);
    std::erase_if(summary_.resumed, [this, k](const CheckpointNote& n) {
      return n.run == pending_[k].run && n.replicate == pending_[k].replicate;
    });
  }
  if (outcome.cancelled) {
    std::lock_guard<std::mutex> lock(mutex_);
    status_[k].phase = "stopped";
    if (std::isnan(checkpoint_t_[k])) return;  // stopped before its first checkpoint (the fill)
    const Job& job = pending_[k];
    summary_.stopped.push_back({job.run, job.replicate, rank, checkpoint_t_[k]});
    if (!quiet_) {
      std::fprintf(stderr, "%s stopped%s, checkpointed at t = %.6f s\n",
                   job_name(job.run, job.replicate).c_str(),
                   rank > 0 ? (" on rank " + std::to_string(rank)).c_str() : "", checkpoint_t_[k]);
    }
    return;
  }
  try {
    record_files(pending_[k], outcome);
  } catch (const std::exception& e) {
    std::lock_guard<std::mutex> lock(mutex_);
    write_error_ = e.what();
    status_[k].phase = "stopped";
    return;
  }
  std::lock_guard<std::mutex> lock(mutex_);
  status_[k].phase = outcome.row.status == RunStatus::failed ? "failed" : "done";
  job_wall_[k] = outcome.wall_time_s;
  const auto r = static_cast<std::size_t>(rank);
  if (summary_.busy_s_by_rank.size() <= r) {
    summary_.busy_s_by_rank.resize(r + 1, 0.0);
    summary_.jobs_by_rank.resize(r + 1, 0);
  }
  summary_.busy_s_by_rank[r] += outcome.wall_time_s;
  ++summary_.jobs_by_rank[r];
  ++done_now_;
}

void StudyJobs::work(const StudyRunOptions& options, unsigned cores, bool share_cores) {
  // Cores for each running job: one while jobs are waiting; once the queue is empty, the cores
  // of the workers that have stopped go to the jobs still running (polled at each check), which
  // changes their speed, not their results.
  const auto threads_per_job = [this, cores]() -> int {
    if (next_.load() < pending_.size()) return 1;
    return std::max(1, static_cast<int>(cores) / std::max(1, jobs_running_.load()));
  };
  while (const std::optional<Job> job = next_job()) {
    const std::size_t k = job->index;
    const std::optional<AorCheckpoint> resume = resume_point(k, 0);
    {
      std::lock_guard<std::mutex> lock(mutex_);
      // A resumed job counts the wall time it had run before (for the time left).
      status_[k].started =
          Clock::now() - std::chrono::duration_cast<Clock::duration>(
                             std::chrono::duration<double>(resume ? resume->wall_time_s : 0.0));
    }
    JobCheckpoints checkpoints;
    checkpoints.resume = resume ? &*resume : nullptr;
    if (options.checkpoint_every_s > 0) {
      checkpoints.every_s = options.checkpoint_every_s;
      checkpoints.save = [this, k](const AorCheckpoint& c) { checkpointed(k, c); };
    }
    ++jobs_running_;
    const JobOutcome outcome = run_job(
        design_, job->run, job->replicate, [this] { return interrupted(); },
        [this, k](const std::string& phase) { set_phase(k, phase); },
        share_cores ? std::function<int()>(threads_per_job) : std::function<int()>{}, checkpoints);
    --jobs_running_;
    finish(k, outcome, 0);
    if (outcome.cancelled) return;
  }
}

bool StudyJobs::all_stopped() const {
  std::lock_guard<std::mutex> lock(mutex_);
  const bool never_to_start = interrupted() || !write_error_.empty();
  return std::all_of(status_.begin(), status_.end(), [never_to_start](const Status& s) {
    return !is_running(s.phase) && (s.phase != "queued" || never_to_start);
  });
}

std::string StudyJobs::write_error() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return write_error_;
}

// Time left: the cost estimates of the unfinished jobs, scaled by how the finished ones compared
// with their estimates, less what the running local jobs have already run (each counted at least
// a tenth of its estimate, since a job may run longer than estimated), over the slots.
std::string StudyJobs::time_left(Clock::time_point now, unsigned slots) const {
  double actual = 0, estimated_done = 0, queued_left = 0, running_left = 0;
  std::vector<std::pair<double, double>> running_jobs;  // (estimate, seconds run)
  for (std::size_t k = 0; k < status_.size(); ++k) {
    const std::string& p = status_[k].phase;
    const double estimate = cost_[pending_[k].run];
    if (p == "done" || p == "failed") {
      actual += job_wall_[k];
      estimated_done += estimate;
    } else if (is_running(p) && status_[k].started != Clock::time_point{}) {
      running_jobs.emplace_back(estimate,
                                std::chrono::duration<double>(now - status_[k].started).count());
    } else {
      queued_left += estimate;
    }
  }
  const double ratio = estimated_done > 0 ? actual / estimated_done : 1.0;
  for (const auto& [estimate, run_s] : running_jobs) {
    running_left += std::max(0.1 * ratio * estimate, ratio * estimate - run_s);
  }
  char eta[64];
  std::snprintf(eta, sizeof eta, ", about %.0f s left",
                (ratio * queued_left + running_left) / slots);
  return eta;
}

std::string StudyJobs::progress_text(std::size_t already, std::size_t total, unsigned slots) const {
  std::lock_guard<std::mutex> lock(mutex_);
  std::string running;
  for (std::size_t k = 0; k < status_.size(); ++k) {
    if (is_running(status_[k].phase)) {
      running +=
          " " + job_name(pending_[k].run, pending_[k].replicate) + "[" + status_[k].phase + "]";
    }
  }
  return "jobs " + std::to_string(already + done_now_.load()) + "/" + std::to_string(total) +
         " done" + time_left(Clock::now(), slots) + "; running:" + running;
}

}  // namespace repose::study
