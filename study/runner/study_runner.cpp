#include "study/runner/study_runner.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <sstream>
#include <thread>

#include "study/aor/aor_output.hpp"
#include "study/aor/aor_test.hpp"
#include "study/common/atomic_file.hpp"
#include "study/common/progress_line.hpp"
#include "study/runner/checkpointed_run.hpp"
#include "study/runner/study_directory.hpp"
#include "study/runner/study_jobs.hpp"
#include "study/shear/shear_test.hpp"

namespace repose::study {

namespace fs = std::filesystem;

namespace {

using Clock = std::chrono::steady_clock;

// A Markdown table of the runs and their response, from runs.csv.
std::string runs_summary_markdown(const StudyDesign& d, const RunsTable& table) {
  std::string out = "# Study " + d.name + "\n\n" + describe_plan(d) + "\nResponse: `" + d.response +
                    "` (objective: " + to_string(d.objective) + ")\n\n| run | replicate |";
  for (const FactorDef& f : d.factors) out += " " + f.name + " |";
  out += " " + d.response + " | status |\n|---|---|";
  for (std::size_t f = 0; f < d.factors.size(); ++f) out += "---|";
  out += "---|---|\n";
  const std::optional<std::size_t> response = table.result_column(d.response);
  for (const RunsRow& row : table.rows) {
    out += "| " + std::to_string(row.run + 1) + " | " + std::to_string(row.replicate + 1) + " |";
    for (const std::string& level : row.levels) out += " " + level + " |";
    const std::string status = to_string(row.status);
    out += " " + (response ? row.results[*response] : std::string()) + " | " +
           (row.status == RunStatus::ok ? status : status + ": " + row.failure) + " |\n";
  }
  out +=
      "\n" + std::to_string(table.rows.size()) + " of " +
      std::to_string(d.array.runs() * d.replicates) +
      " jobs finished. Range analysis and ANOVA: report.md (written by repose run when every job "
      "succeeded, or by repose analyze).\n";
  return out;
}

// The runs.csv row of a job: its levels, and its results or why it failed.
RunsRow job_row(const StudyDesign& d, std::size_t run, std::size_t replicate,
                const TestConfig& config, const std::string& failure,
                const std::vector<std::pair<std::string, std::string>>& fields) {
  RunsRow row;
  row.run = run;
  row.replicate = replicate;
  row.seed = config.solver.seed;
  const std::vector<std::size_t> levels = d.run_levels(run);
  for (std::size_t f = 0; f < d.factors.size(); ++f)
    row.levels.push_back(d.factors[f].levels[levels[f]].label);
  row.status = failure.empty() ? RunStatus::ok : RunStatus::failed;
  for (const std::string& c : recorded_result_columns(d.test)) {
    std::string value;
    if (failure.empty()) {
      for (const auto& [name, v] : fields) {
        if (name == c) value = v;
      }
    }
    row.results.push_back(value);
  }
  row.failure = failure;
  return row;
}

// Which jobs (index run * replicates + replicate) this session's directory holds: all, or its
// shard's.
std::vector<bool> jobs_of(const StudyDesign& d, const StudyDirectory& dir) {
  std::vector<bool> mine(d.array.runs() * d.replicates, true);
  if (dir.sharded()) {
    const std::vector<std::size_t> shard = shard_assignment(d, dir.shards);
    for (std::size_t j = 0; j < mine.size(); ++j) mine[j] = shard[j] == dir.shard - 1;
  }
  return mine;
}

// Waits on the main thread, polling the remote workers, until every job has finished or
// stopped, showing the progress line.
void wait_for_jobs(StudyJobs& jobs, RemoteWorkers* remote, const StudyRunOptions& options,
                   std::size_t already, std::size_t total, unsigned slots) {
  std::optional<ProgressLine> line;
  if (!options.quiet) line.emplace(1.0, 10.0);
  for (;;) {
    if (remote) remote->poll(jobs);
    const bool remote_done = !remote || remote->done();
    if (jobs.finished_now() >= jobs.size() && remote_done) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(remote ? 20 : 200));
    const bool all_stopped = jobs.all_stopped();
    if (!jobs.write_error().empty() && (!remote || (all_stopped && remote_done))) break;
    if (jobs.interrupted() && all_stopped && remote_done) break;
    if (line && line->due()) line->show(jobs.progress_text(already, total, slots));
  }
}

// Assembles DIR/runs.csv and timing.csv from the finished jobs, in order, and summary.md (of a
// whole study); counts the finished and failed jobs.
void assemble_results(const StudyDesign& d, const StudyDirectory& dir,
                      const std::vector<bool>& mine, StudyRunSummary& summary) {
  RunsTable runs;
  runs.factors = factor_names(d);
  runs.result_columns = recorded_result_columns(d.test);
  std::string timing = "run,replicate,wall_time_s\n";
  for (std::size_t r = 0; r < d.array.runs(); ++r) {
    for (std::size_t q = 0; q < d.replicates; ++q) {
      const fs::path file = dir.runs_dir / (job_name(r, q) + ".csv");
      if (!mine[r * d.replicates + q] || !fs::exists(file)) continue;
      const RunsTable job = read_runs_csv(file.string());
      runs.rows.insert(runs.rows.end(), job.rows.begin(), job.rows.end());
      std::string wall = read_text_file(dir.runs_dir / (job_name(r, q) + ".time"));
      if (!wall.empty() && wall.back() == '\n') wall.pop_back();
      timing += std::to_string(r + 1) + "," + std::to_string(q + 1) + "," + wall + "\n";
    }
  }
  summary.finished = runs.rows.size();
  summary.failed = static_cast<std::size_t>(
      std::count_if(runs.rows.begin(), runs.rows.end(),
                    [](const RunsRow& row) { return row.status == RunStatus::failed; }));
  write_file_atomically((dir.dir / "runs.csv").string(), runs_csv_text(runs));
  if (!dir.sharded())
    write_file_atomically((dir.dir / "summary.md").string(), runs_summary_markdown(d, runs));
  write_file_atomically((dir.dir / "timing.csv").string(), timing);
}

}  // namespace

std::vector<std::string> factor_names(const StudyDesign& d) {
  std::vector<std::string> names;
  for (const FactorDef& f : d.factors) names.push_back(f.name);
  return names;
}

std::string runs_csv_header(const StudyDesign& d) {
  return runs_csv_header(factor_names(d), d.test);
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

std::string ranks_csv_text(const StudyRunSummary& s) {
  // JOB@T for the notes of one rank, in job order.
  const auto notes_of = [](std::vector<CheckpointNote> notes, std::size_t rank) {
    std::stable_sort(notes.begin(), notes.end(),
                     [](const CheckpointNote& a, const CheckpointNote& b) {
                       return std::pair(a.run, a.replicate) < std::pair(b.run, b.replicate);
                     });
    std::string text;
    for (const CheckpointNote& n : notes) {
      if (static_cast<std::size_t>(n.rank) != rank) continue;
      char note[96];
      std::snprintf(note, sizeof note, "%s%s@%.6f", text.empty() ? "" : " ",
                    job_name(n.run, n.replicate).c_str(), n.time_s);
      text += note;
    }
    return text;
  };
  std::string csv = "rank,jobs,busy_s,resumed,checkpointed\n";
  for (std::size_t r = 0; r < s.ranks; ++r) {
    char line[64];
    std::snprintf(line, sizeof line, "%zu,%zu,%.3f,", r,
                  r < s.jobs_by_rank.size() ? s.jobs_by_rank[r] : 0,
                  r < s.busy_s_by_rank.size() ? s.busy_s_by_rank[r] : 0.0);
    csv += line + notes_of(s.resumed, r) + "," + notes_of(s.stopped, r) + "\n";
  }
  return csv;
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

namespace {

// A shear job: no checkpoints (a stopped one starts again), its phase as the test reports it.
JobOutcome run_shear_job(const StudyDesign& d, std::size_t run, std::size_t replicate,
                         const std::function<bool()>& cancelled,
                         const std::function<void(const std::string&)>& on_phase,
                         const std::function<int()>& threads) {
  const TestConfig config = d.run_config(run, replicate);
  ShearOptions shear;
  shear.cancelled = cancelled;
  shear.threads = threads;
  if (on_phase) shear.progress = on_phase;
  const auto job_start = Clock::now();
  JobOutcome outcome;
  std::string failure;
  std::vector<std::pair<std::string, std::string>> fields;
  try {
    fields = shear_result_fields(run_shear_test(config, shear), config);
  } catch (const RunCancelled&) {
    outcome.cancelled = true;
    return outcome;
  } catch (const std::exception& e) {
    failure = e.what();
  }
  outcome.wall_time_s = std::chrono::duration<double>(Clock::now() - job_start).count();
  outcome.row = job_row(d, run, replicate, config, failure, fields);
  return outcome;
}

}  // namespace

JobOutcome run_job(const StudyDesign& d, std::size_t run, std::size_t replicate,
                   const std::function<bool()>& cancelled,
                   const std::function<void(const std::string&)>& on_phase,
                   const std::function<int()>& threads, const JobCheckpoints& checkpoints) {
  if (d.test == TestKind::shear)
    return run_shear_job(d, run, replicate, cancelled, on_phase, threads);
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
  try {
    const AorResult result =
        run_aor_resuming(config, aor, job_name(run, replicate) + "'s checkpoint");
    if (!result.heap.ok) failure = "the heap could not be measured: " + result.heap.problem;
    fields = result_fields(result, config);
    outcome.pile_svg = pile_svg(result, config, failure);
  } catch (const RunCancelled&) {
    outcome.cancelled = true;
    outcome.restarted = checkpoints.resume && !aor.resume;
    return outcome;
  } catch (const AorBlowUp& e) {  // the pile as it blew up, marked FAILED
    failure = e.what();
    if (e.at_failure) outcome.pile_svg = pile_svg(*e.at_failure, config, failure);
  } catch (const std::exception& e) {
    failure = e.what();
  }
  // A run that started again after a mismatched checkpoint has no wall time before.
  const double wall_before_s = aor.resume ? aor.resume->wall_time_s : 0.0;
  outcome.wall_time_s =
      wall_before_s + std::chrono::duration<double>(Clock::now() - job_start).count();
  outcome.row = job_row(d, run, replicate, config, failure, fields);
  outcome.restarted = checkpoints.resume && !aor.resume;
  return outcome;
}

StudyRunSummary run_study(const StudyDesign& d, const StudyRunOptions& options) {
  const auto start = Clock::now();
  if (options.shards > 0 && (options.shard < 1 || options.shard > options.shards)) {
    throw ConfigError("--shard " + std::to_string(options.shard) + "/" +
                      std::to_string(options.shards) + ": K must be between 1 and N");
  }
  const StudyDirectory dir =
      prepare_study_directory(d, options.out_dir, options.shard, options.shards);
  StudyRunSummary summary;
  summary.out_dir = dir.out_dir;
  const std::vector<bool> mine = jobs_of(d, dir);
  summary.total = static_cast<std::size_t>(std::count(mine.begin(), mine.end(), true));
  StudyJobs jobs(d, dir, mine, options.interrupt, options.quiet, summary);
  const unsigned cores =
      options.jobs > 0 ? options.jobs : std::max(1u, std::thread::hardware_concurrency());
  const unsigned workers =
      static_cast<unsigned>(std::min<std::size_t>(cores, std::max<std::size_t>(1, jobs.size())));
  RemoteWorkers* const remote = options.remote;
  if (remote) remote->start();
  std::vector<std::thread> threads;
  for (unsigned w = 0; w < workers && jobs.size() > 0; ++w)
    threads.emplace_back([&] { jobs.work(options, cores, remote == nullptr); });
  const std::size_t already = summary.total - jobs.size();
  if (!options.quiet) {
    std::string where = std::to_string(workers) + " worker(s)";
    if (remote) where += " here and " + std::to_string(remote->slots()) + " on other ranks";
    std::fprintf(stderr, "%s%s%s: %zu jobs, %zu finished before, %zu to run on %s\n",
                 d.name.c_str(), dir.sharded() ? " " : "", dir.shard_tag().c_str(), summary.total,
                 already, jobs.size(), where.c_str());
  }
  wait_for_jobs(jobs, remote, options, already, summary.total,
                workers + (remote ? remote->slots() : 0u));
  for (std::thread& t : threads) t.join();
  if (!jobs.write_error().empty()) throw std::runtime_error(jobs.write_error());
  assemble_results(d, dir, mine, summary);
  summary.ran_now = jobs.finished_now();
  summary.interrupted = summary.finished < summary.total;
  summary.wall_time_s = std::chrono::duration<double>(Clock::now() - start).count();
  return summary;
}

namespace {

// The directory of each shard (index k: shard k + 1 of N), checked: each holds a shard of this
// study, of the same N, none twice, none missing.
std::vector<std::string> shard_directories(const StudyDesign& d,
                                           const std::vector<std::string>& shard_dirs,
                                           const std::string& print) {
  std::vector<std::string> dir_of;
  for (const std::string& s : shard_dirs) {
    const fs::path dir = s;
    if (!fs::exists(dir / "fingerprint.txt"))
      throw ConfigError(s + ": not a study directory (no fingerprint.txt)");
    if (read_text_file(dir / "fingerprint.txt") != print) {
      throw ConfigError(s + " holds the results of a different design or configuration than " +
                        d.path + " (fingerprint.txt differs)");
    }
    if (!fs::exists(dir / "shard.txt")) {
      throw ConfigError(s + " is not a shard (no shard.txt): it was run without --shard");
    }
    std::size_t k = 0, n = 0;
    if (std::sscanf(read_text_file(dir / "shard.txt").c_str(), "shard = %zu/%zu", &k, &n) != 2 ||
        k < 1 || k > n) {
      throw ConfigError(s + "/shard.txt: unreadable");
    }
    if (dir_of.empty()) dir_of.assign(n, "");
    if (n != dir_of.size()) {
      throw ConfigError(s + " is shard " + std::to_string(k) + "/" + std::to_string(n) +
                        ", the others are of " + std::to_string(dir_of.size()));
    }
    if (!dir_of[k - 1].empty())
      throw ConfigError("shard " + std::to_string(k) + "/" + std::to_string(n) +
                        " is given twice: " + dir_of[k - 1] + " and " + s);
    dir_of[k - 1] = s;
  }
  for (std::size_t k = 0; k < dir_of.size(); ++k) {
    if (dir_of[k].empty()) {
      throw ConfigError("shard " + std::to_string(k + 1) + "/" + std::to_string(dir_of.size()) +
                        " is missing: run repose run " + d.path + " --shard " +
                        std::to_string(k + 1) + "/" + std::to_string(dir_of.size()));
    }
  }
  return dir_of;
}

}  // namespace

StudyRunSummary merge_shards(const StudyDesign& d, const std::vector<std::string>& shard_dirs,
                             const std::string& out_dir) {
  if (shard_dirs.empty()) throw ConfigError("merge needs the shard directories");
  const std::string print = study_fingerprint(d);
  const std::vector<std::string> dir_of = shard_directories(d, shard_dirs, print);
  const std::size_t shards = dir_of.size();
  const std::vector<std::size_t> shard = shard_assignment(d, shards);
  const fs::path out = out_dir.empty() ? "results/" + d.name : out_dir;
  if (fs::exists(out / "fingerprint.txt") && read_text_file(out / "fingerprint.txt") != print) {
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
      for (const char* ext :
           {".time", ".pile.svg", ".csv"}) {  // .csv last: it marks the job finished
        const std::string name = job_name(r, q) + ext;
        if (fs::exists(from / name))
          write_file_atomically((out / "runs" / name).string(), read_text_file(from / name));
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
  out << " | values set | est. particles | est. steps | est. wall (one core)\n";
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
    if (d.test != TestKind::aor) {
      out << " | " << values << " | - | - | -\n";
      continue;
    }
    const AorCostEstimate e = estimate_cost(d.run_config(r, 0));
    char cost[128];
    std::snprintf(cost, sizeof cost, " | %.0f | %.2g | %.0f s", e.particles, e.steps,
                  e.wall_time_s);
    out << " | " << values << cost << "\n";
    total += e.wall_time_s * static_cast<double>(d.replicates);
  }
  if (d.test != TestKind::aor) {
    out << "no cost estimate for the " << to_string(d.test) << " test: time one run of it (repose "
        << to_string(d.test) << " CONFIG.toml) and multiply by the "
        << d.array.runs() * d.replicates << " jobs\n";
    return out.str();
  }
  char line[160];
  std::snprintf(line, sizeof line,
                "estimated total: %.0f s of one core for %zu jobs (phases and rate as measured on "
                "the quick test and the paper's L8; see docs/performance.md)\n",
                total, d.array.runs() * d.replicates);
  out << line;
  return out.str();
}

}  // namespace repose::study
