// Running a study: one job per (run, replicate) on a thread pool, each finished job written
// atomically under DIR/runs/, DIR/runs.csv assembled from them in (run, replicate) order.
//
// A job's seed comes from (study seed, run, replicate) and runs.csv leaves out wall times, so
// runs.csv does not depend on scheduling or on the number of workers. Running again resumes:
// finished jobs are kept; a directory holding another design's or configuration's results is
// refused (DIR/fingerprint.txt). An interrupt stops the running jobs, checkpointing them, and
// keeps every finished one; a job whose simulation fails is recorded as failed with its reason and
// the study goes on.
#pragma once

#include <atomic>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "study/aor/aor_checkpoint.hpp"
#include "study/aor/aor_test.hpp"
#include "study/runner/design.hpp"
#include "study/runner/runs_table.hpp"

namespace repose::study {

// One job's outcome: its runs.csv row and wall time (including the wall time before the
// checkpoint it resumed from).
struct JobOutcome {
  RunsRow row;
  std::string pile_svg;  // an AOR job's final pile (aor_output.hpp), empty for a shear job
  double wall_time_s = 0;
  bool cancelled = false;  // stopped by the interrupt: nothing to record
  bool restarted = false;  // its checkpoint did not fit (another build): it started again
};

// A job's checkpoints (aor_checkpoint.hpp): the one it resumes from (null: none), where new ones
// go (empty: nowhere) and how often (wall seconds; 0: only when the job is cancelled).
struct JobCheckpoints {
  const AorCheckpoint* resume = nullptr;
  std::function<void(const AorCheckpoint&)> save;
  double every_s = 0;
};

// Runs job (run, replicate) of the design. A simulation that fails gives a row with status
// "failed" and the reason; on_phase (may be empty) hears the AOR test's phases; threads (may be
// empty: one) says how many threads the run may use now (AorOptions::threads). A checkpoint that
// does not fit the job is ignored (with a warning on stderr) and the job starts again.
JobOutcome run_job(const StudyDesign& design, std::size_t run, std::size_t replicate,
                   const std::function<bool()>& cancelled,
                   const std::function<void(const std::string& phase)>& on_phase,
                   const std::function<int()>& threads = {},
                   const JobCheckpoints& checkpoints = {});

// A running job's status in the progress line: its phase, the wall time left in the phase (~ for
// the lift, < an upper bound for settle and rest) and its threads when more than one, e.g.
// "lift ~25 s, 2 threads".
std::string job_progress(const AorProgress& progress);

// The runner's queue as remote workers see it; used on the runner's main thread only.
class JobQueue {
 public:
  struct Job {
    std::size_t index, run, replicate;  // index: position in the runner's queue
  };
  // The next job for the given MPI rank, or none (all taken, interrupted or a write failed).
  virtual std::optional<Job> take(int rank) = 0;
  // The checkpoint the job (just taken by `rank`) resumes from, DIR/runs/<job>.checkpoint, or
  // none: it starts from the beginning.
  virtual std::optional<AorCheckpoint> resume_point(std::size_t index, int rank) = 0;
  // A running job's new checkpoint: written atomically to DIR/runs/<job>.checkpoint.
  virtual void checkpointed(std::size_t index, const AorCheckpoint& checkpoint) = 0;
  // Writes the job's files (the one place that writes) and marks it finished or stopped.
  virtual void finish(std::size_t index, const JobOutcome& outcome, int rank) = 0;

 protected:
  ~JobQueue() = default;
};

// Workers in other processes (the MPI ranks, study/mpi_study.hpp). The runner calls start() once
// its directory is ready, then poll() on its main thread many times a second until done().
class RemoteWorkers {
 public:
  virtual ~RemoteWorkers() = default;
  virtual unsigned slots() const = 0;  // jobs they run at once
  virtual void start() = 0;
  virtual void poll(JobQueue& queue) = 0;
  virtual bool done() const = 0;  // every remote worker has stopped asking for jobs
};

inline constexpr double kDefaultCheckpointEvery_s = 600;

struct StudyRunOptions {
  std::string out_dir;  // default results/<study name>
  unsigned jobs = 0;    // cores to use: parallel jobs, and threads for the last ones; 0: all
  bool quiet = false;   // no progress lines
  const std::atomic<bool>* interrupt = nullptr;  // set by a signal handler
  // --shard K/N: run only shard K (1-based) of N, into its own directory (shard.txt says which).
  std::size_t shard = 0, shards = 0;  // 0: the whole study
  RemoteWorkers* remote = nullptr;    // MPI ranks sharing the jobs; null: this process only
  // A running job's checkpoint, DIR/runs/<job>.checkpoint, is written every this many seconds of
  // wall time and when the study is interrupted (0: never); a job that has one resumes from it,
  // whichever rank runs it (the MPI ranks send theirs to rank 0, mpi_study.hpp).
  double checkpoint_every_s = kDefaultCheckpointEvery_s;
};

// A job that continued from a checkpoint in this session, or that the interrupt stopped with one:
// the simulated time of the checkpoint and the MPI rank that ran the job (0: this process).
struct CheckpointNote {
  std::size_t run = 0, replicate = 0;
  int rank = 0;
  double time_s = 0;
};

struct StudyRunSummary {
  std::string out_dir;
  std::size_t total = 0;     // jobs in the study
  std::size_t finished = 0;  // jobs with a result (ok or failed), including earlier sessions
  std::size_t failed = 0;
  std::size_t ran_now = 0;
  bool interrupted = false;
  double wall_time_s = 0;
  // Wall seconds spent in jobs finished now, and their number, by MPI rank (0: this process).
  std::vector<double> busy_s_by_rank;
  std::vector<std::size_t> jobs_by_rank;
  std::size_t ranks = 0;                // MPI ranks of the session (0: not started by mpirun)
  std::vector<CheckpointNote> resumed;  // jobs resumed from a checkpoint now
  std::vector<CheckpointNote> stopped;  // jobs stopped by the interrupt, with their checkpoint
};

// DIR/ranks.csv of an MPI session: "rank,jobs,busy_s,resumed,checkpointed", one line per rank:
// the jobs it finished now and their wall seconds; `resumed` lists JOB@T for each job it
// continued from a checkpoint at simulated time T s, `checkpointed` JOB@T for each job the
// interrupt stopped, checkpointed at T s (space-separated, in job order; T as %.6f).
std::string ranks_csv_text(const StudyRunSummary& summary);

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

// The factor names of the design, the factor columns of runs.csv.
std::vector<std::string> factor_names(const StudyDesign& design);
// The header of runs.csv.
std::string runs_csv_header(const StudyDesign& design);

}  // namespace repose::study
