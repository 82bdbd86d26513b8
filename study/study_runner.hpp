// Running a study: one job per (run, replicate) on a thread pool, each finished job written
// atomically under DIR/runs/, DIR/runs.csv assembled from them in (run, replicate) order.
//
// A job's seed comes from (study seed, run, replicate) and runs.csv leaves out wall times, so
// runs.csv does not depend on scheduling or on the number of workers. Running again resumes:
// finished jobs are kept; a directory holding another design's or configuration's results is
// refused (DIR/fingerprint.txt). An interrupt stops the running jobs and keeps every finished
// one; a job whose simulation fails is recorded as failed with its reason and the study goes on.
#pragma once

#include <atomic>
#include <optional>
#include <string>

#include "study/design.hpp"

namespace repose::study {

struct StudyRunOptions {
  std::string out_dir;                           // default results/<study name>
  unsigned jobs = 0;                             // workers; 0: all cores
  bool quiet = false;                            // no progress lines
  const std::atomic<bool>* interrupt = nullptr;  // set by a signal handler
  // --shard K/N: run only shard K (1-based) of N, into its own directory (shard.txt says which).
  std::size_t shard = 0, shards = 0;  // 0: the whole study
};

struct StudyRunSummary {
  std::string out_dir;
  std::size_t total = 0;     // jobs in the study
  std::size_t finished = 0;  // jobs with a result (ok or failed), including earlier sessions
  std::size_t failed = 0;
  std::size_t ran_now = 0;
  bool interrupted = false;
  double wall_time_s = 0;
};

// Throws ConfigError when the directory holds a different study, std::runtime_error when it
// cannot be written.
StudyRunSummary run_study(const StudyDesign& design, const StudyRunOptions& options);

// The run table of --dry-run: factor levels, the values they set, and the estimated cost.
std::string dry_run_table(const StudyDesign& design);

// The shard (0-based) of every job (index run * replicates + replicate) when the study is split
// into `shards`: longest estimated job first to the least-loaded shard (ties: the lower shard),
// so the assignment is deterministic and balanced by cost.
std::vector<std::size_t> shard_assignment(const StudyDesign& design, std::size_t shards);

// Assembles shard directories of one study into out_dir (refusing shards of another design or
// configuration, a missing, repeated or unfinished shard), then writes runs.csv and the summary
// as a local run would. Throws ConfigError with the reason.
StudyRunSummary merge_shards(const StudyDesign& design, const std::vector<std::string>& shard_dirs,
                             const std::string& out_dir);

// The header of runs.csv.
std::string runs_csv_header(const StudyDesign& design);

}  // namespace repose::study
