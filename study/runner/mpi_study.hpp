// Running a study over MPI ranks (the -DREPOSE_MPI=ON build): `mpirun -n N repose run DESIGN`.
//
// Rank 0 runs the study as a local run does (study_runner.hpp: its directory, resume, progress,
// every file written by it, atomically) and hands jobs to the other ranks on request, longest
// estimated job first, so a rank that finishes early takes the next job (dynamic load balancing).
// Every rank runs as many jobs at once as it has threads (--jobs, default the cores of its node
// divided by the ranks on that node). A job's row does not depend on where it ran, so runs.csv is
// byte-identical to a local run's.
//
// Checkpoints: every rank's running jobs take them (--checkpoint-every, and when interrupted); a
// worker sends each to rank 0, which writes it atomically to DIR/runs/<job>.checkpoint, and sends
// a job's checkpoint along with the job, so a resumed study (any number of ranks, or a local run)
// continues every job from its latest checkpoint, bit for bit, and only rank 0 needs to reach DIR.
//
// Interrupts: a signal on any rank (SIGINT, SIGTERM, SIGUSR1: the interrupt flag) stops the whole
// study: a worker tells rank 0, rank 0 tells every worker; each rank checkpoints its running jobs
// (within a fraction of a second: AorOptions::cancelled is polled every 1024 steps), sends them
// to rank 0 and ends; rank 0 records them (StudyRunSummary::stopped) and returns.
//
// Only rank 0's main thread and the workers' main threads call MPI (MPI_THREAD_FUNNELED).
#pragma once

#include <atomic>

#include "study/runner/study_runner.hpp"

namespace repose::study::mpi {

// True when an MPI launcher (mpirun, mpiexec, srun) started this process.
bool launched_by_mpi();

// MPI_Init_thread .. MPI_Finalize.
class Session {
 public:
  Session();
  ~Session();
  Session(const Session&) = delete;
  Session& operator=(const Session&) = delete;
  int rank() const { return rank_; }
  int size() const { return size_; }
  int node_size() const { return node_size_; }  // ranks on this rank's node
  bool all(bool ok) const;                      // true on every rank when ok on every rank

 private:
  int rank_ = 0, size_ = 1, node_size_ = 1;
};

// Called on every rank. Rank 0 returns the summary of run_study (and throws as it does), with
// `ranks` set; the other ranks serve jobs until rank 0 has none left or the study is interrupted,
// and return a summary with an empty out_dir and `interrupted` set when it was. When rank 0 fails
// before the jobs start, the others return at once.
StudyRunSummary run_study(const Session& session, const StudyDesign& design,
                          StudyRunOptions options);

}  // namespace repose::study::mpi
