// repose run (a study, here or over MPI ranks, whole or one shard), merge (its shards), analyze
// (range analysis and ANOVA of its results) and calibrate.
#include <algorithm>
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>

#include "study/aor/plausibility.hpp"
#include "study/calibration/calibration.hpp"
#include "study/calibration/joint_calibration.hpp"
#include "study/cli/commands.hpp"
#include "study/common/atomic_file.hpp"
#include "study/common/number_text.hpp"
#include "study/runner/design.hpp"
#include "study/runner/study_analysis.hpp"
#include "study/runner/study_directory.hpp"
#include "study/runner/study_runner.hpp"
#ifdef REPOSE_WITH_MPI
#include "study/runner/mpi_study.hpp"
#endif

namespace repose::cli {

using namespace repose::study;

namespace {

// Analyses responses and writes range.csv, anova.csv, report.md and main_effects.svg to dir.
// The report's notes come from runs_csv (empty: responses from elsewhere, no notes).
void analyze_and_report(const StudyDesign& design, std::vector<std::vector<double>> y,
                        const std::string& response, const PoolRequest& pool,
                        const std::string& dir, const std::vector<MissingValue>& missing = {},
                        const std::string& runs_csv = "") {
  const StudyAnalysis a =
      analyze_study(analysis_input(design, std::move(y), response, missing), pool);
  if (!missing.empty()) {
    std::cout << missing.size()
              << " missing value(s) replaced by the mean of their run's other replicates "
                 "(--missing run-mean); the error has "
              << missing.size() << " degree(s) of freedom less (report.md lists them)\n";
  }
  write_analysis(
      a,
      runs_csv.empty() ? report_heading(design) : report_heading(design, read_runs_csv(runs_csv)),
      dir);
  std::cout << console_summary(a) << "wrote " << dir
            << "/report.md, range.csv, anova.csv, main_effects.svg\n";
}

// The analysis of a finished study's DIR/runs.csv, every job needed.
void analyze_study_dir(const StudyDesign& design, const std::string& dir) {
  analyze_and_report(design, responses_from_runs_csv(design, dir + "/runs.csv"), design.response,
                     {}, dir, {}, dir + "/runs.csv");
}

struct AnalyzeRequest {
  std::string design, responses, out_dir;
  std::vector<std::string> pool;
  bool pool_below_one = false;
  std::string missing_policy = "refuse";
  double alpha = 0.05;
  std::size_t confirmation_runs = 1;
};

// --pool naming every factor leaves none to test.
void refuse_pooling_every_factor(const StudyDesign& design, const std::vector<std::string>& pool) {
  for (const FactorDef& f : design.factors) {
    if (std::find(pool.begin(), pool.end(), f.name) == pool.end()) return;
  }
  throw ConfigError("--pool names every factor of " + design.name +
                    ": none would be left to test against the error; pool only the small ones");
}

int run_analyze(const AnalyzeRequest& r) {
  const MissingPolicy policy = parse_missing_policy(r.missing_policy);
  const StudyDesign design = load_design(r.design);
  refuse_pooling_every_factor(design, r.pool);
  const std::string out_dir = r.out_dir.empty() ? "results/" + design.name : r.out_dir;
  std::vector<std::vector<double>> y;
  std::vector<MissingValue> missing;
  std::string response = design.response;
  std::string runs_csv;
  if (!r.responses.empty()) {
    y = read_responses_csv(r.responses, design.array.runs(), &response);
  } else {
    runs_csv = out_dir + "/runs.csv";
    y = responses_from_runs_csv(design, runs_csv, policy, &missing);
  }
  analyze_and_report(design, std::move(y), response,
                     {r.pool, r.pool_below_one, r.alpha, r.confirmation_runs}, out_dir, missing,
                     runs_csv);
  return kExitOk;
}

// "K/N" of --shard.
std::pair<std::size_t, std::size_t> parse_shard(const std::string& text) {
  std::size_t k = 0, n = 0;
  char rest = 0;
  if (std::sscanf(text.c_str(), "%zu/%zu%c", &k, &n, &rest) != 2 || k < 1 || k > n) {
    throw ConfigError("--shard takes K/N with 1 <= K <= N, e.g. --shard 2/8; got '" + text + "'");
  }
  return {k, n};
}

struct MergeRequest {
  std::string design, out_dir;
  std::vector<std::string> dirs;
};

int run_merge(const MergeRequest& r) {
  const StudyDesign design = load_design(r.design);
  const StudyRunSummary s = merge_shards(design, r.dirs, r.out_dir);
  std::printf("%s: merged %zu shard(s), %zu of %zu jobs (%zu failed); results in %s/runs.csv\n",
              design.name.c_str(), r.dirs.size(), s.finished, s.total, s.failed, s.out_dir.c_str());
  if (s.failed == 0) {
    analyze_study_dir(design, s.out_dir);
    return kExitOk;
  }
  std::fprintf(stderr, "%zu job(s) failed (see runs.csv): no analysis\n", s.failed);
  return kExitRunFailed;
}

struct RunRequest {
  std::string path;
  unsigned jobs = 0;
  std::optional<std::size_t> replicates;
  std::string out_dir;
  bool dry_run = false, quiet = false;
  std::string shard;
  double checkpoint_every_s = kDefaultCheckpointEvery_s;
};

using StudyRunner = std::function<StudyRunSummary(const StudyDesign&, const StudyRunOptions&)>;

// The busy time of each MPI rank, printed and written to DIR/ranks.csv.
void report_ranks(const StudyRunSummary& s) {
  if (s.ranks == 0) return;  // not under mpirun
  std::printf("busy time by MPI rank (wall seconds in jobs run now):");
  for (std::size_t r = 0; r < s.busy_s_by_rank.size(); ++r) {
    std::printf(" rank %zu %.1f s (%zu jobs)%s", r, s.busy_s_by_rank[r], s.jobs_by_rank[r],
                r + 1 < s.busy_s_by_rank.size() ? "," : "\n");
  }
  write_file_atomically(s.out_dir + "/ranks.csv", ranks_csv_text(s));
}

// What follows a session: resume when interrupted, merge when a shard, else the analysis when
// every job succeeded.
int conclude_run(const StudyDesign& design, const RunRequest& request, const StudyRunSummary& s,
                 std::size_t shard_k, std::size_t shard_n) {
  if (s.interrupted) {
    std::fprintf(stderr,
                 "interrupted: every finished job is kept; run the same command again "
                 "to resume\n");
    return kExitInterrupted;
  }
  if (shard_n > 0) {
    std::printf("shard %zu/%zu done; when every shard is, run: repose merge %s DIR...\n", shard_k,
                shard_n, request.path.c_str());
  } else if (s.failed == 0) {
    analyze_study_dir(design, s.out_dir);
  } else {
    std::fprintf(stderr,
                 "%zu job(s) failed (see runs.csv and summary.md): no analysis; fix and "
                 "re-run, or analyse the others with repose analyze %s --missing run-mean\n",
                 s.failed, request.path.c_str());
  }
  return s.failed > 0 ? kExitRunFailed : kExitOk;
}

// The plausibility warnings of the design's runs, each once with the runs it concerns.
void print_plausibility_warnings(const StudyDesign& design) {
  std::vector<std::pair<std::string, std::string>> warnings;  // warning, its runs
  for (std::size_t r = 0; r < design.array.runs(); ++r) {
    for (const std::string& w : plausibility_warnings(design.run_config(r, 0))) {
      auto it = std::find_if(warnings.begin(), warnings.end(),
                             [&w](const auto& entry) { return entry.first == w; });
      if (it == warnings.end()) it = warnings.insert(warnings.end(), {w, ""});
      // Appended piece by piece: GCC 12 warns -Wstringop-overflow at the LTO link on
      // const char* + std::string (a known false positive).
      if (!it->second.empty()) it->second += ", ";
      it->second += std::to_string(r + 1);
    }
  }
  for (const auto& [w, runs] : warnings) {
    std::cerr << "warning (run" << (runs.find(',') == std::string::npos ? " " : "s ") << runs
              << "): " << w << "\n";
  }
}

// repose run, once the design is loaded; `runner` runs the jobs (here, or over MPI ranks).
int run_loaded_design(StudyDesign design, const RunRequest& request, const StudyRunner& runner) {
  const auto [shard_k, shard_n] = request.shard.empty() ? std::pair<std::size_t, std::size_t>{0, 0}
                                                        : parse_shard(request.shard);
  if (request.replicates) design.replicates = *request.replicates;
  print_plausibility_warnings(design);
  if (request.dry_run) {
    std::cout << describe_plan(design) << "\n" << dry_run_table(design);
    if (const auto problem = study_directory_conflict(design, request.out_dir, shard_k, shard_n)) {
      std::cerr << "warning: " << *problem << " (repose run would refuse it)\n";
    }
    return kExitOk;
  }
  if (!request.quiet) std::cerr << describe_plan(design);
  StudyRunOptions options;
  options.out_dir = request.out_dir;
  options.jobs = request.jobs;
  options.quiet = request.quiet;
  options.checkpoint_every_s = request.checkpoint_every_s;
  options.interrupt = &g_interrupt;
  options.shard = shard_k;
  options.shards = shard_n;
  const StudyRunSummary s = runner(design, options);
  std::printf(
      "%s: %zu of %zu jobs finished (%zu failed), %zu of them in this session, in %.1f s; results "
      "in "
      "%s/runs.csv\n",
      design.name.c_str(), s.finished, s.total, s.failed, s.ran_now, s.wall_time_s,
      s.out_dir.c_str());
  report_ranks(s);
  return conclude_run(design, request, s, shard_k, shard_n);
}

#ifdef REPOSE_WITH_MPI
// repose run started by mpirun: every rank reads the design; rank 0 runs the study and reports,
// the others run the jobs it hands them and print nothing.
int run_design_mpi(const RunRequest& request) {
  mpi::Session session;
  std::optional<StudyDesign> design;
  std::string error;
  int code = kExitOk;
  try {
    design = load_design(request.path);
    if (!request.shard.empty()) parse_shard(request.shard);
  } catch (const ConfigError& e) {
    error = e.what();
    code = kExitBadInput;
  } catch (const std::exception& e) {
    error = e.what();
    code = kExitRunFailed;
  }
  if (!session.all(code == kExitOk)) {
    if (session.rank() == 0) {
      std::cerr << "error: "
                << (code != kExitOk ? error : "another MPI rank could not read " + request.path)
                << "\n";
    }
    return code != kExitOk ? code : kExitBadInput;
  }
  const StudyRunner runner = [&session](const StudyDesign& d, const StudyRunOptions& o) {
    return mpi::run_study(session, d, o);
  };
  if (session.rank() == 0) return run_loaded_design(*design, request, runner);
  if (request.dry_run) return kExitOk;
  StudyRunOptions options;
  options.jobs = request.jobs;
  options.quiet = true;
  options.interrupt = &g_interrupt;
  if (request.replicates) design->replicates = *request.replicates;
  return mpi::run_study(session, *design, options).interrupted ? kExitInterrupted : kExitOk;
}
#endif

int run_design(const RunRequest& request) {
  catch_interrupts();
#ifdef REPOSE_WITH_MPI
  if (mpi::launched_by_mpi()) return run_design_mpi(request);
#endif
  return run_loaded_design(
      load_design(request.path), request,
      [](const StudyDesign& d, const StudyRunOptions& o) { return run_study(d, o); });
}

Command add_run_command(CLI::App& app) {
  CLI::App* run =
      app.add_subcommand("run", "Run a study: every run of a design's array, replicated");
  auto r = std::make_shared<RunRequest>();
  run->add_option("design", r->path, "study design (TOML), e.g. designs/quickstart.toml")
      ->required();
  run->add_option("--jobs", r->jobs,
                  "cores: parallel jobs, and threads for the last jobs once fewer are left "
                  "(default 0: all cores)");
  run->add_option("--replicates", r->replicates, "replicates per run (overrides study.replicates)")
      ->check(at_least(1));
  run->add_option("--out", r->out_dir, "output directory (default results/<study name>)");
  run->add_flag("--dry-run", r->dry_run, "print the run table and the estimated cost, run nothing");
  run->add_option("--shard", r->shard,
                  "K/N: run only shard K of N (jobs balanced by estimated cost) into its own "
                  "directory (default results/<name>_shard_K_of_N); combine with repose merge");
  add_checkpoint_option(run, r->checkpoint_every_s,
                        "DIR/runs/<job>.checkpoint, one per running job");
  run->add_flag("--quiet", r->quiet, "no progress lines");
  return {run, [r] { return run_design(*r); }};
}

Command add_merge_command(CLI::App& app) {
  CLI::App* merge = app.add_subcommand(
      "merge", "Assemble the shards of a study (repose run --shard K/N) and analyse it");
  auto r = std::make_shared<MergeRequest>();
  merge->add_option("design", r->design, "the study design the shards ran")->required();
  merge->add_option("shards", r->dirs, "the shard directories, every one of 1/N .. N/N")
      ->required();
  merge->add_option("--out", r->out_dir, "output directory (default results/<study name>)");
  return {merge, [r] { return run_merge(*r); }};
}

Command add_analyze_command(CLI::App& app) {
  CLI::App* analyze =
      app.add_subcommand("analyze", "Range analysis and ANOVA of a study's results");
  auto r = std::make_shared<AnalyzeRequest>();
  analyze->add_option("design", r->design, "study design (TOML)")->required();
  analyze->add_option("--responses", r->responses,
                      "responses CSV: a header, a 'run' column (1-based, array order) and one "
                      "column per replicate (default: DIR/runs.csv of the study)");
  analyze
      ->add_option("--pool", r->pool,
                   "factors or interactions to pool into the error, e.g. --pool B or "
                   "--pool \"A x B\"")
      ->delimiter(',');
  analyze->add_flag("--pool-below-one", r->pool_below_one,
                    "pool every factor and interaction whose F < 1");
  analyze->add_option("--alpha", r->alpha,
                      "significance level of the factors the prediction uses, and 1 - the "
                      "confidence of its intervals (default 0.05)");
  analyze->add_option("--confirmation-runs", r->confirmation_runs,
                      "r of CI_2, the prediction interval of the mean of r confirmation runs "
                      "(default 1)");
  analyze
      ->add_option("--missing", r->missing_policy,
                   "failed or missing jobs: refuse (default: no analysis) or run-mean (each "
                   "replaced by the mean of its run's other replicates, one error degree of "
                   "freedom less each; listed in report.md)")
      ->check(CLI::IsMember({"refuse", "run-mean"}));
  analyze->add_option("--out", r->out_dir, "directory (default results/<study name>)");
  return {analyze, [r] { return run_analyze(*r); }};
}

struct CalibrateRequest {
  std::string path, out_dir;
  bool sweep = false, dry_run = false, quiet = false;
  unsigned jobs = 0;
};

// The options of a calibration run; from here on Ctrl-C stops it between simulations.
CalibrationRunOptions calibration_run_options(const CalibrateRequest& r) {
  catch_interrupts();
  CalibrationRunOptions o;
  o.out_dir = r.out_dir;
  o.jobs = r.jobs;
  o.quiet = r.quiet;
  o.interrupt = &g_interrupt;
  return o;
}

int calibration_interrupted() {
  std::fprintf(stderr,
               "interrupted: every finished simulation is kept; run the same command again "
               "to resume\n");
  return kExitInterrupted;
}

int run_sweep(const CalibrationDef& c, const CalibrationRunOptions& o) {
  const SweepOutcome s = run_calibration_sweep(c, o);
  if (s.interrupted) return calibration_interrupted();
  std::printf("%s: %zu simulations, %.1f s\n%s", c.name.c_str(), s.simulations, s.wall_time_s,
              s.conclusion.c_str());
  std::printf("wrote %s/calibration.md, sweep.csv, sweep.svg%s\n", s.out_dir.c_str(),
              s.calibrated_written ? ", calibrated.toml" : "");
  // One parameter: the sweep is a calibration, and a set rather than a point is no answer.
  if (c.parameters.size() == 1 && !s.sets.empty() && !s.sets[0].is_point()) {
    std::fprintf(stderr, "error: no single value of %s: %s\n%s\nno calibrated.toml was written\n",
                 c.parameters[0].name.c_str(), s.sets[0].description.c_str(),
                 s.sets[0].advice.c_str());
    return kExitRunFailed;
  }
  return kExitOk;
}

int run_automatic(const CalibrationDef& c, const CalibrationRunOptions& o) {
  const AutoOutcome a = run_automatic_calibration(c, o);
  if (a.interrupted) return calibration_interrupted();
  const NoisyRootResult& r = a.root;
  if (r.status == NoisyRootStatus::out_of_range) {
    std::fprintf(stderr, "error: %s\nno calibrated.toml was written; the evaluations are in %s\n",
                 r.message.c_str(), (a.out_dir + "/calibration.md").c_str());
    return kExitRunFailed;
  }
  if (!r.set.is_point()) {
    std::fprintf(stderr,
                 "error: no single value of %s (%s; search %s): %s\n%s\n%zu evaluations, %zu "
                 "simulations, %.1f s\nno calibrated.toml was written; the evaluations are in %s\n",
                 c.parameters[0].name.c_str(), to_string(r.set.shape), to_string(r.status),
                 r.set.description.c_str(), r.set.advice.c_str(), r.evaluations.size(),
                 r.simulations, a.wall_time_s, (a.out_dir + "/calibration.md").c_str());
    return kExitRunFailed;
  }
  std::printf(
      "%s = %s +- %.2g (standard uncertainty; %s); consistent with the target at 95 %% "
      "over %s\n",
      c.parameters[0].name.c_str(), toml_float_text(r.x).c_str(), r.x_se, to_string(r.status),
      intervals_text(r.set.intervals).c_str());
  if (r.at_answer) {
    std::printf("simulated %s there %.4g +- %.3g (95 %%, n = %zu); target %.4g\n",
                c.response.c_str(), r.at_answer->response.mean, r.at_answer->response.half_width,
                r.at_answer->response.n, c.target.mean);
  }
  std::printf(
      "%zu evaluations, %zu simulations, %.1f s\nwrote %s/calibrated.toml, "
      "calibration.md, evaluations.csv, calibration.svg\n",
      r.evaluations.size(), r.simulations, a.wall_time_s, a.out_dir.c_str());
  return kExitOk;
}

int run_joint(const CalibrationDef& c, const CalibrationRunOptions& o) {
  const JointOutcome j = run_joint_calibration(c, o);
  if (j.interrupted) return calibration_interrupted();
  std::printf("%s: %s after %zu steps, %zu simulations, %.1f s\n%s", c.name.c_str(),
              to_string(j.status), j.steps.size(), j.simulations, j.wall_time_s,
              j.conclusion.c_str());
  std::printf("wrote %s/calibration.md, evaluations.csv, solution_set.csv%s%s\n", j.out_dir.c_str(),
              c.parameters.size() == 2 ? ", joint.svg" : "",
              j.calibrated_written ? ", calibrated.toml" : "");
  if (!j.calibrated_written) {
    std::fprintf(stderr, "error: no calibrated point (%s); no calibrated.toml was written\n",
                 to_string(j.status));
    return kExitRunFailed;
  }
  return kExitOk;
}

int run_calibrate(const CalibrateRequest& r) {
  const CalibrationDef c = load_calibration(r.path);
  if (c.joint() && r.sweep) {
    throw ConfigError(r.path + ": " + std::to_string(c.targets.size()) +
                      " targets: a joint calibration runs its own design; --sweep is for one "
                      "target");
  }
  if (c.joint()) {
    if (r.dry_run) {
      std::cout << joint_calibration_plan(c);
      return kExitOk;
    }
    const CalibrationRunOptions o = calibration_run_options(r);
    if (!r.quiet) std::cerr << joint_calibration_plan(c);
    return run_joint(c, o);
  }
  if (r.dry_run) {
    std::cout << calibration_plan(c, r.sweep);
    return kExitOk;
  }
  const CalibrationRunOptions o = calibration_run_options(r);
  if (!r.quiet && (r.sweep || c.parameters.size() == 1)) std::cerr << calibration_plan(c, r.sweep);
  return r.sweep ? run_sweep(c, o) : run_automatic(c, o);
}

}  // namespace

std::vector<Command> add_study_commands(CLI::App& app) {
  return {add_run_command(app), add_merge_command(app), add_analyze_command(app)};
}

Command add_calibrate_command(CLI::App& app) {
  CLI::App* calibrate = app.add_subcommand(
      "calibrate",
      "Calibrate contact parameters against measured responses: automatic (one parameter), "
      "--sweep, or joint (several [[target]] blocks, as many as parameters)");
  auto r = std::make_shared<CalibrateRequest>();
  calibrate
      ->add_option("file", r->path,
                   "calibration file (TOML), e.g. "
                   "designs/pa3200_calibration.toml")
      ->required();
  calibrate->add_flag("--sweep", r->sweep,
                      "run every sweep value (grid, or one parameter at a time) instead of the "
                      "automatic root finder");
  calibrate->add_option("--jobs", r->jobs, "parallel simulations (default 0: all cores)");
  calibrate->add_option("--out", r->out_dir, "output directory (default results/<name>)");
  calibrate->add_flag("--dry-run", r->dry_run, "print the plan and the estimated cost only");
  calibrate->add_flag("--quiet", r->quiet, "no progress lines");
  return {calibrate, [r] { return run_calibrate(*r); }};
}

}  // namespace repose::cli
