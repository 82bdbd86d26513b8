#include "study/runner/study_runner.hpp"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <sstream>
#include <thread>

#include "engine/fnv1a.hpp"
#include "study/aor/aor_checkpoint.hpp"
#include "study/aor/aor_output.hpp"
#include "study/aor/aor_test.hpp"
#include "study/common/atomic_file.hpp"
#include "study/common/csv.hpp"

namespace repose::study {

namespace fs = std::filesystem;

namespace {

using Clock = std::chrono::steady_clock;

std::string job_name(std::size_t run, std::size_t replicate) {
  char name[64];
  std::snprintf(name, sizeof name, "run_%04zu_rep_%02zu", run + 1, replicate + 1);
  return name;
}

std::vector<std::string> recorded_result_columns() {
  std::vector<std::string> columns;
  for (const std::string& c : result_columns()) {
    if (c != "wall_time_s") columns.push_back(c);  // scheduling-dependent: kept in timing.csv
  }
  return columns;
}

std::string read_file(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// Identifies the study: every job's effective configuration, seed and factor levels.
std::string fingerprint(const StudyDesign& d) {
  std::string text = "study " + d.name + "\narray " + d.array.name + "\n";
  for (std::size_t r = 0; r < d.array.runs(); ++r) {
    for (std::size_t q = 0; q < d.replicates; ++q) {
      text += "job " + job_name(r, q) + "\n" + to_toml(d.run_config(r, q), "");
    }
  }
  engine::Fnv1a h;
  h.mix(text);
  const std::string hex = h.hex();
  return std::string("# Identifies the design and configuration these results belong to.\n") +
         "study = " + d.name + "\njobs = " + std::to_string(d.array.runs() * d.replicates) +
         "\nfingerprint = " + hex + "\n";
}

struct JobStatus {
  std::string phase = "queued";  // queued, done, failed, stopped, or what the running job says
  Clock::time_point started{};   // when a local worker took it (unset for a remote rank's job)
};

// A Markdown table of the runs and their response, from runs.csv.
std::string runs_summary_markdown(const StudyDesign& d, const std::string& runs_csv) {
  std::istringstream in(runs_csv);
  std::string line;
  std::getline(in, line);
  const std::vector<std::string> header = split_csv(line);
  const auto column = [&header](const std::string& name) {
    return static_cast<std::size_t>(std::find(header.begin(), header.end(), name) - header.begin());
  };
  std::string out = "# Study " + d.name + "\n\n" + describe_plan(d) + "\nResponse: `" + d.response +
                    "` (objective: " + to_string(d.objective) + ")\n\n| run | replicate |";
  for (const FactorDef& f : d.factors) out += " " + f.name + " |";
  out += " " + d.response + " | status |\n|---|---|";
  for (std::size_t f = 0; f < d.factors.size(); ++f) out += "---|";
  out += "---|---|\n";
  std::size_t rows = 0;
  while (std::getline(in, line)) {
    const std::vector<std::string> v = split_csv(line);
    out += "| " + v[0] + " | " + v[1] + " |";
    for (const FactorDef& f : d.factors) out += " " + v[column(f.name)] + " |";
    const std::string status = v[column("status")];
    out += " " + v[column(d.response)] + " | " +
           (status == "ok" ? status : status + ": " + v[column("failure")]) + " |\n";
    ++rows;
  }
  out +=
      "\n" + std::to_string(rows) + " of " + std::to_string(d.array.runs() * d.replicates) +
      " jobs finished. Range analysis and ANOVA: report.md (written by repose run when every job "
      "succeeded, or by repose analyze).\n";
  return out;
}

}  // namespace

std::string runs_csv_header(const StudyDesign& d) {
  std::string header = "run,replicate,seed";
  for (const FactorDef& f : d.factors) header += "," + csv_field(f.name);
  header += ",status";
  for (const std::string& c : recorded_result_columns()) header += "," + c;
  return header + ",failure";
}

std::vector<std::size_t> shard_assignment(const StudyDesign& d, std::size_t shards) {
  const std::size_t jobs = d.array.runs() * d.replicates;
  std::vector<double> cost(d.array.runs());
  for (std::size_t r = 0; r < d.array.runs(); ++r)
    cost[r] = estimate_cost(d.run_config(r, 0)).wall_time_s;
  std::vector<std::size_t> order(jobs);
  for (std::size_t j = 0; j < jobs; ++j) order[j] = j;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return cost[a / d.replicates] > cost[b / d.replicates];
  });
  std::vector<double> load(shards, 0.0);
  std::vector<std::size_t> shard(jobs, 0);
  for (std::size_t j : order) {
    const std::size_t k =
        static_cast<std::size_t>(std::min_element(load.begin(), load.end()) - load.begin());
    shard[j] = k;
    load[k] += cost[j / d.replicates];
  }
  return shard;
}

std::string job_progress(const AorProgress& p) {
  std::string text = to_string(p.phase);
  if (std::isfinite(p.phase_eta_s) && p.phase_eta_s > 0) {
    char eta[48];
    std::snprintf(eta, sizeof eta, " %s%.0f s", p.phase == AorPhase::lift ? "~" : "<",
                  p.phase_eta_s);
    text += eta;
  }
  if (p.threads > 1) text += ", " + std::to_string(p.threads) + " threads";
  return text;
}

JobOutcome run_job(const StudyDesign& d, std::size_t run, std::size_t replicate,
                   const std::function<bool()>& cancelled,
                   const std::function<void(const std::string&)>& on_phase,
                   const std::function<int()>& threads, const JobCheckpoints& checkpoints) {
  const TestConfig config = d.run_config(run, replicate);
  AorOptions aor;
  aor.cancelled = cancelled;
  aor.threads = threads;
  aor.checkpoint = checkpoints.save;
  aor.checkpoint_every_s = checkpoints.every_s;
  aor.resume = checkpoints.resume;
  if (on_phase) aor.progress = [&on_phase](const AorProgress& p) { on_phase(job_progress(p)); };
  const auto job_start = Clock::now();
  JobOutcome outcome;
  std::string failure;
  std::vector<std::pair<std::string, std::string>> fields;
  double wall_before_s = aor.resume ? aor.resume->wall_time_s : 0.0;
  try {
    std::optional<AorResult> result;
    try {
      result = run_aor_test(config, aor);
    } catch (const CheckpointMismatch& e) {
      std::fprintf(stderr, "warning: %s: ignoring its checkpoint (%s); the run starts again\n",
                   job_name(run, replicate).c_str(), e.what());
      aor.resume = nullptr;
      wall_before_s = 0;
      result = run_aor_test(config, aor);
    }
    if (!result->heap.ok) failure = "the heap could not be measured: " + result->heap.problem;
    fields = result_fields(*result, config);
  } catch (const RunCancelled&) {
    outcome.cancelled = true;
    return outcome;
  } catch (const std::exception& e) {
    failure = e.what();
  }
  outcome.wall_time_s =
      wall_before_s + std::chrono::duration<double>(Clock::now() - job_start).count();
  std::string row = std::to_string(run + 1) + "," + std::to_string(replicate + 1) + "," +
                    std::to_string(config.solver.seed);
  const std::vector<std::size_t> levels = d.run_levels(run);
  for (std::size_t f = 0; f < d.factors.size(); ++f) {
    row += "," + csv_field(d.factors[f].levels[levels[f]].label);
  }
  row += failure.empty() ? ",ok" : ",failed";
  for (const std::string& c : recorded_result_columns()) {
    std::string value;
    if (failure.empty()) {
      for (const auto& [name, v] : fields) {
        if (name == c) value = v;
      }
    }
    row += "," + value;
  }
  outcome.row = row + "," + csv_field(failure) + "\n";
  return outcome;
}

StudyRunSummary run_study(const StudyDesign& d, const StudyRunOptions& options) {
  const auto start = Clock::now();
  StudyRunSummary summary;
  const bool sharded = options.shards > 0;
  if (sharded && (options.shard < 1 || options.shard > options.shards)) {
    throw ConfigError("--shard " + std::to_string(options.shard) + "/" +
                      std::to_string(options.shards) + ": K must be between 1 and N");
  }
  const std::string shard_tag =
      sharded ? "shard " + std::to_string(options.shard) + "/" + std::to_string(options.shards)
              : std::string();
  summary.out_dir = !options.out_dir.empty() ? options.out_dir
                    : sharded ? "results/" + d.name + "_shard_" + std::to_string(options.shard) +
                                    "_of_" + std::to_string(options.shards)
                              : "results/" + d.name;
  const fs::path dir = summary.out_dir;
  const fs::path runs_dir = dir / "runs";
  const std::string print = fingerprint(d);
  if (fs::exists(dir / "fingerprint.txt") && read_file(dir / "fingerprint.txt") != print) {
    throw ConfigError(summary.out_dir +
                      " holds the results of a different design or "
                      "configuration (fingerprint.txt differs); use another --out or remove it");
  }
  const std::string shard_text = sharded ? "shard = " + shard_tag.substr(6) + "\n" : "";
  if (fs::exists(dir / "fingerprint.txt") &&
      (fs::exists(dir / "shard.txt") != sharded ||
       (sharded && read_file(dir / "shard.txt") != shard_text))) {
    throw ConfigError(summary.out_dir + " holds " +
                      (fs::exists(dir / "shard.txt") ? "another shard of the study (shard.txt)"
                                                     : std::string("a whole study's results")) +
                      "; use another --out");
  }
  {
    std::error_code error;
    fs::create_directories(runs_dir, error);
    if (error) {
      throw std::runtime_error("cannot create the results directory " + runs_dir.string() + ": " +
                               error.message());
    }
  }
  if (sharded) write_file_atomically((dir / "shard.txt").string(), shard_text);
  // Temporary files of jobs interrupted while being written, and checkpoints of finished jobs
  // (killed between writing the result and removing the checkpoint).
  for (const auto& entry : fs::directory_iterator(runs_dir)) {
    const fs::path& path = entry.path();
    if (path.filename().string().find(".tmp") != std::string::npos) fs::remove(entry);
    if (path.extension() == ".checkpoint" && fs::exists(fs::path(path).replace_extension(".csv"))) {
      fs::remove(entry);
    }
  }
  // The study's description, written when it is new or changed (a resume writes nothing here).
  auto describe = [](const fs::path& path, const std::string& text) {
    if (!fs::exists(path) || read_file(path) != text) write_file_atomically(path.string(), text);
  };
  describe(dir / "fingerprint.txt", print);
  describe(dir / "design.toml", read_file(d.path));
  describe(dir / "base.toml", to_toml(d.base, "# The base configuration of study " + d.name + " (" +
                                                  d.base_path + "), every key resolved\n"));
  describe(dir / "plan.txt", describe_plan(d) + "\n" + dry_run_table(d));

  std::vector<JobQueue::Job> pending;
  std::vector<bool> mine(d.array.runs() * d.replicates, true);
  if (sharded) {
    const std::vector<std::size_t> shard = shard_assignment(d, options.shards);
    for (std::size_t j = 0; j < mine.size(); ++j) mine[j] = shard[j] == options.shard - 1;
  }
  summary.total = static_cast<std::size_t>(std::count(mine.begin(), mine.end(), true));
  for (std::size_t r = 0; r < d.array.runs(); ++r) {
    for (std::size_t q = 0; q < d.replicates; ++q) {
      if (mine[r * d.replicates + q] && !fs::exists(runs_dir / (job_name(r, q) + ".csv")))
        pending.push_back({0, r, q});
    }
  }
  // Longest first (by the cost estimate), so that the slowest runs do not start last.
  std::vector<double> cost(d.array.runs());
  for (std::size_t r = 0; r < d.array.runs(); ++r)
    cost[r] = estimate_cost(d.run_config(r, 0)).wall_time_s;
  std::stable_sort(pending.begin(), pending.end(),
                   [&cost](const JobQueue::Job& a, const JobQueue::Job& b) {
                     return cost[a.run] > cost[b.run];
                   });
  for (std::size_t k = 0; k < pending.size(); ++k) pending[k].index = k;
  const std::string header = runs_csv_header(d);
  const unsigned cores =
      options.jobs > 0 ? options.jobs : std::max(1u, std::thread::hardware_concurrency());
  unsigned workers =
      static_cast<unsigned>(std::min<std::size_t>(cores, std::max<std::size_t>(1, pending.size())));
  RemoteWorkers* const remote = options.remote;
  const unsigned slots = workers + (remote ? remote->slots() : 0u);

  std::atomic<std::size_t> next{0};
  std::atomic<std::size_t> done_now{0};
  std::mutex status_mutex;
  std::vector<JobStatus> status(pending.size());
  std::vector<double> job_wall(pending.size(), 0.0);  // wall seconds of the jobs finished now
  std::string write_error;
  auto interrupted = [&options] { return options.interrupt && options.interrupt->load(); };

  // Records a finished job (from a local worker or a remote one): its files, then its status.
  auto record = [&](std::size_t k, const JobOutcome& outcome, int rank) {
    const JobQueue::Job& job = pending[k];
    if (outcome.cancelled) {
      std::lock_guard<std::mutex> lock(status_mutex);
      status[k].phase = "stopped";
      return;
    }
    try {
      const std::string base = (runs_dir / job_name(job.run, job.replicate)).string();
      char text[64];
      std::snprintf(text, sizeof text, "%.3f\n", outcome.wall_time_s);
      write_file_atomically(base + ".time", text);
      write_file_atomically(base + ".csv", header + "\n" + outcome.row);  // marks it finished
      std::error_code ignored;
      fs::remove(base + ".checkpoint", ignored);  // nothing left to resume
    } catch (const std::exception& e) {
      std::lock_guard<std::mutex> lock(status_mutex);
      write_error = e.what();
      status[k].phase = "stopped";
      return;
    }
    std::lock_guard<std::mutex> lock(status_mutex);
    status[k].phase = outcome.row.find(",failed,") == std::string::npos ? "done" : "failed";
    job_wall[k] = outcome.wall_time_s;
    const std::size_t r = static_cast<std::size_t>(rank);
    if (summary.busy_s_by_rank.size() <= r) {
      summary.busy_s_by_rank.resize(r + 1, 0.0);
      summary.jobs_by_rank.resize(r + 1, 0);
    }
    summary.busy_s_by_rank[r] += outcome.wall_time_s;
    ++summary.jobs_by_rank[r];
    ++done_now;
  };
  auto take = [&]() -> std::optional<JobQueue::Job> {
    if (interrupted()) return std::nullopt;
    {
      std::lock_guard<std::mutex> lock(status_mutex);
      if (!write_error.empty()) return std::nullopt;
    }
    const std::size_t k = next++;
    if (k >= pending.size()) return std::nullopt;
    return pending[k];
  };

  // Cores for each running job: one while jobs are waiting; once the queue is empty, the cores
  // of the workers that have stopped go to the jobs still running (polled at each check), which
  // changes their speed, not their results.
  std::atomic<int> jobs_running{0};
  auto threads_per_job = [&]() -> int {
    if (next.load() < pending.size()) return 1;
    return std::max(1, static_cast<int>(cores) / std::max(1, jobs_running.load()));
  };
  // A job's checkpoint: read when the job starts (one that cannot be read is reported and the job
  // starts again), written atomically while it runs, removed once its result is written (record).
  auto checkpoint_path = [&runs_dir](const JobQueue::Job& job) {
    return (runs_dir / (job_name(job.run, job.replicate) + ".checkpoint")).string();
  };
  auto read_checkpoint = [&](const JobQueue::Job& job) -> std::optional<AorCheckpoint> {
    const std::string path = checkpoint_path(job);
    if (!fs::exists(path)) return std::nullopt;
    try {
      AorCheckpoint c = parse_checkpoint(read_file(path));
      if (!options.quiet) {
        std::fprintf(stderr,
                     "%s resumes from its checkpoint: %s phase, t = %.4g s, %.0f s of wall time "
                     "done\n",
                     job_name(job.run, job.replicate).c_str(), to_string(c.phase), c.time_s,
                     c.wall_time_s);
      }
      return c;
    } catch (const std::exception& e) {
      std::fprintf(stderr, "warning: ignoring %s (%s); the run starts again\n", path.c_str(),
                   e.what());
      return std::nullopt;
    }
  };
  auto worker = [&] {
    while (const std::optional<JobQueue::Job> job = take()) {
      const std::size_t k = job->index;
      const std::optional<AorCheckpoint> resume = read_checkpoint(*job);
      {
        std::lock_guard<std::mutex> lock(status_mutex);
        // A resumed job counts the wall time it had run before (for the time left).
        status[k].started =
            Clock::now() - std::chrono::duration_cast<Clock::duration>(
                               std::chrono::duration<double>(resume ? resume->wall_time_s : 0.0));
      }
      JobCheckpoints checkpoints;
      checkpoints.resume = resume ? &*resume : nullptr;
      if (options.checkpoint_every_s > 0) {
        checkpoints.every_s = options.checkpoint_every_s;
        checkpoints.save = [&, path = checkpoint_path(*job)](const AorCheckpoint& c) {
          try {
            write_file_atomically(path, checkpoint_bytes(c));
          } catch (const std::exception& e) {  // the run goes on; only its checkpoint is lost
            std::fprintf(stderr, "warning: %s\n", e.what());
          }
        };
      }
      ++jobs_running;
      const JobOutcome outcome = run_job(
          d, job->run, job->replicate, interrupted,
          [&, k](const std::string& phase) {
            std::lock_guard<std::mutex> lock(status_mutex);
            status[k].phase = phase;
          },
          remote ? std::function<int()>{} : threads_per_job, checkpoints);
      --jobs_running;
      record(k, outcome, 0);
      if (outcome.cancelled) return;
    }
  };

  // The queue the remote workers take jobs from, on this (the main) thread.
  struct Queue : JobQueue {
    std::function<std::optional<Job>()> take_job;
    std::function<void(std::size_t, const std::string&)> mark;
    std::function<void(std::size_t, const JobOutcome&, int)> finish_job;
    std::optional<Job> take(int rank) override {
      std::optional<Job> job = take_job();
      if (job) mark(job->index, "rank " + std::to_string(rank));
      return job;
    }
    void finish(std::size_t index, const JobOutcome& outcome, int rank) override {
      finish_job(index, outcome, rank);
    }
  } queue;
  queue.take_job = take;
  queue.mark = [&](std::size_t k, const std::string& phase) {
    std::lock_guard<std::mutex> lock(status_mutex);
    status[k].phase = phase;
  };
  queue.finish_job = record;
  if (remote) remote->start();

  std::vector<std::thread> threads;
  for (unsigned w = 0; w < workers && !pending.empty(); ++w) threads.emplace_back(worker);
  const bool terminal = ::isatty(2) != 0;
  auto last_print = Clock::now() - std::chrono::hours(1);
  std::size_t already = summary.total - pending.size();
  if (!options.quiet) {
    std::string where = std::to_string(workers) + " worker(s)";
    if (remote) where += " here and " + std::to_string(remote->slots()) + " on other ranks";
    std::fprintf(stderr, "%s%s%s: %zu jobs, %zu finished before, %zu to run on %s\n",
                 d.name.c_str(), sharded ? " " : "", shard_tag.c_str(), summary.total, already,
                 pending.size(), where.c_str());
  }
  for (;;) {
    if (remote) remote->poll(queue);
    const bool remote_done = !remote || remote->done();
    if (done_now.load() >= pending.size() && remote_done) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(remote ? 20 : 200));
    bool all_stopped = true;
    {
      std::lock_guard<std::mutex> lock(status_mutex);
      const bool failed_write = !write_error.empty();
      for (std::size_t k = 0; k < status.size(); ++k) {
        const std::string& p = status[k].phase;
        if (p != "done" && p != "failed" && p != "stopped" &&
            !((interrupted() || failed_write) && p == "queued")) {
          all_stopped = false;
        }
      }
      if (failed_write && !remote) break;
      if (failed_write && all_stopped && remote_done) break;
    }
    if (interrupted() && all_stopped && remote_done) break;
    const auto now = Clock::now();
    if (options.quiet || now - last_print < std::chrono::seconds(terminal ? 1 : 10)) continue;
    last_print = now;
    // Time left: the cost estimates of the unfinished jobs, scaled by how the finished ones
    // compared with their estimates, less what the running local jobs have already run (each
    // counted at least a tenth of its estimate, since a job may run longer than estimated).
    std::string running;
    double actual = 0, estimated_done = 0, queued_left = 0, running_left = 0;
    std::vector<std::pair<double, double>> running_jobs;  // (estimate, seconds run)
    {
      std::lock_guard<std::mutex> lock(status_mutex);
      for (std::size_t k = 0; k < status.size(); ++k) {
        const std::string& p = status[k].phase;
        const double estimate = cost[pending[k].run];
        const bool is_running = p != "queued" && p != "done" && p != "failed" && p != "stopped";
        if (p == "done" || p == "failed") {
          actual += job_wall[k];
          estimated_done += estimate;
        } else if (is_running && status[k].started != Clock::time_point{}) {
          running_jobs.emplace_back(estimate,
                                    std::chrono::duration<double>(now - status[k].started).count());
        } else {
          queued_left += estimate;
        }
        if (is_running) {
          running += " " + job_name(pending[k].run, pending[k].replicate) + "[" + p + "]";
        }
      }
    }
    const double ratio = estimated_done > 0 ? actual / estimated_done : 1.0;
    for (const auto& [estimate, run_s] : running_jobs) {
      running_left += std::max(0.1 * ratio * estimate, ratio * estimate - run_s);
    }
    char eta[64];
    std::snprintf(eta, sizeof eta, ", about %.0f s left",
                  (ratio * queued_left + running_left) / slots);
    std::fprintf(stderr, "%sjobs %zu/%zu done%s; running:%s%s", terminal ? "\r\033[K" : "",
                 already + done_now.load(), summary.total, eta, running.c_str(),
                 terminal ? "" : "\n");
    std::fflush(stderr);
  }
  for (std::thread& t : threads) t.join();
  if (terminal && !options.quiet) std::fputc('\n', stderr);
  if (!write_error.empty()) throw std::runtime_error(write_error);

  // Assemble runs.csv and timing.csv from the finished jobs, in order.
  std::string runs = header + "\n", timing = "run,replicate,wall_time_s\n";
  for (std::size_t r = 0; r < d.array.runs(); ++r) {
    for (std::size_t q = 0; q < d.replicates; ++q) {
      const fs::path file = runs_dir / (job_name(r, q) + ".csv");
      if (!mine[r * d.replicates + q] || !fs::exists(file)) continue;
      const std::string text = read_file(file);
      const std::string row = text.substr(text.find('\n') + 1);
      runs += row;
      ++summary.finished;
      if (row.find(",failed,") != std::string::npos) ++summary.failed;
      std::string wall = read_file(runs_dir / (job_name(r, q) + ".time"));
      if (!wall.empty() && wall.back() == '\n') wall.pop_back();
      timing += std::to_string(r + 1) + "," + std::to_string(q + 1) + "," + wall + "\n";
    }
  }
  write_file_atomically((dir / "runs.csv").string(), runs);
  if (!sharded)
    write_file_atomically((dir / "summary.md").string(), runs_summary_markdown(d, runs));
  write_file_atomically((dir / "timing.csv").string(), timing);
  summary.ran_now = done_now.load();
  summary.interrupted = summary.finished < summary.total;
  summary.wall_time_s = std::chrono::duration<double>(Clock::now() - start).count();
  return summary;
}

StudyRunSummary merge_shards(const StudyDesign& d, const std::vector<std::string>& shard_dirs,
                             const std::string& out_dir) {
  if (shard_dirs.empty()) throw ConfigError("merge needs the shard directories");
  const std::string print = fingerprint(d);
  std::size_t shards = 0;
  std::vector<std::string> dir_of;
  for (const std::string& s : shard_dirs) {
    const fs::path dir = s;
    if (!fs::exists(dir / "fingerprint.txt"))
      throw ConfigError(s + ": not a study directory (no fingerprint.txt)");
    if (read_file(dir / "fingerprint.txt") != print) {
      throw ConfigError(s + " holds the results of a different design or configuration than " +
                        d.path + " (fingerprint.txt differs)");
    }
    if (!fs::exists(dir / "shard.txt")) {
      throw ConfigError(s + " is not a shard (no shard.txt): it was run without --shard");
    }
    std::size_t k = 0, n = 0;
    if (std::sscanf(read_file(dir / "shard.txt").c_str(), "shard = %zu/%zu", &k, &n) != 2 ||
        k < 1 || k > n) {
      throw ConfigError(s + "/shard.txt: unreadable");
    }
    if (shards == 0) {
      shards = n;
      dir_of.assign(n, "");
    }
    if (n != shards) {
      throw ConfigError(s + " is shard " + std::to_string(k) + "/" + std::to_string(n) +
                        ", the others are of " + std::to_string(shards));
    }
    if (!dir_of[k - 1].empty())
      throw ConfigError("shard " + std::to_string(k) + "/" + std::to_string(n) +
                        " is given twice: " + dir_of[k - 1] + " and " + s);
    dir_of[k - 1] = s;
  }
  for (std::size_t k = 0; k < shards; ++k) {
    if (dir_of[k].empty()) {
      throw ConfigError("shard " + std::to_string(k + 1) + "/" + std::to_string(shards) +
                        " is missing: run repose run " + d.path + " --shard " +
                        std::to_string(k + 1) + "/" + std::to_string(shards));
    }
  }
  const std::vector<std::size_t> shard = shard_assignment(d, shards);
  const fs::path out = out_dir.empty() ? "results/" + d.name : out_dir;
  if (fs::exists(out / "fingerprint.txt") && read_file(out / "fingerprint.txt") != print) {
    throw ConfigError(out.string() + " holds the results of a different design or configuration");
  }
  // Every job of every shard must be finished before anything is copied.
  for (std::size_t r = 0; r < d.array.runs(); ++r) {
    for (std::size_t q = 0; q < d.replicates; ++q) {
      const std::size_t k = shard[r * d.replicates + q];
      if (!fs::exists(fs::path(dir_of[k]) / "runs" / (job_name(r, q) + ".csv"))) {
        throw ConfigError("shard " + std::to_string(k + 1) + "/" + std::to_string(shards) + " (" +
                          dir_of[k] + ") is unfinished: " + job_name(r, q) +
                          " is missing; run its repose run --shard again to resume it");
      }
    }
  }
  fs::create_directories(out / "runs");
  for (std::size_t r = 0; r < d.array.runs(); ++r) {
    for (std::size_t q = 0; q < d.replicates; ++q) {
      const fs::path from = fs::path(dir_of[shard[r * d.replicates + q]]) / "runs";
      for (const char* ext : {".time", ".csv"}) {  // .csv last: it marks the job finished
        const std::string name = job_name(r, q) + ext;
        if (fs::exists(from / name))
          write_file_atomically((out / "runs" / name).string(), read_file(from / name));
      }
    }
  }
  StudyRunOptions o;
  o.out_dir = out.string();
  o.quiet = true;
  return run_study(d, o);  // nothing left to run: assembles runs.csv and the summary
}

std::string dry_run_table(const StudyDesign& d) {
  std::ostringstream out;
  out << "run";
  for (const FactorDef& f : d.factors) out << " | " << f.name;
  out << " | values set | est. disks | est. steps | est. wall (one core)\n";
  double total = 0;
  for (std::size_t r = 0; r < d.array.runs(); ++r) {
    const std::vector<std::size_t> levels = d.run_levels(r);
    out << r + 1;
    std::string values;
    for (std::size_t f = 0; f < d.factors.size(); ++f) {
      const LevelDef& level = d.factors[f].levels[levels[f]];
      out << " | " << level.label;
      for (const auto& [key, value] : level.set)
        values += (values.empty() ? "" : ", ") + key + " = " + value;
    }
    const AorCostEstimate e = estimate_cost(d.run_config(r, 0));
    char cost[128];
    std::snprintf(cost, sizeof cost, " | %.0f | %.2g | %.0f s", e.particles, e.steps,
                  e.wall_time_s);
    out << " | " << values << cost << "\n";
    total += e.wall_time_s * static_cast<double>(d.replicates);
  }
  char line[160];
  std::snprintf(line, sizeof line,
                "estimated total: %.0f s of one core for %zu jobs (estimates scale the quick "
                "test's phases; see README, Cost)\n",
                total, d.array.runs() * d.replicates);
  out << line;
  return out.str();
}

}  // namespace repose::study
