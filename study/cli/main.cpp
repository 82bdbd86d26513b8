// The repose command line.
#include <CLI/CLI.hpp>
#include <atomic>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <sstream>
#include <thread>

#include "study/analysis/analysis.hpp"
#include "study/aor/aor_checkpoint.hpp"
#include "study/aor/aor_output.hpp"
#include "study/aor/aor_test.hpp"
#include "study/common/atomic_file.hpp"
#include "study/common/build_fingerprint.hpp"
#include "study/calibration/calibration.hpp"
#include "study/runner/design.hpp"
#include "study/stats/measurements.hpp"
#ifdef REPOSE_WITH_MPI
#include "study/runner/mpi_study.hpp"
#endif
#include "study/doe/orthogonal_array.hpp"
#include "study/aor/progress.hpp"
#include "study/runner/study_runner.hpp"
#include "study/aor/test_config.hpp"

namespace {

using namespace repose::study;

// Exit codes (documented in --help and README.md).
constexpr int kExitOk = 0;
constexpr int kExitRunFailed = 1;
constexpr int kExitBadInput = 2;
constexpr int kExitInterrupted = 130;

std::atomic<bool> g_interrupt{false};
extern "C" void on_interrupt(int) {
  g_interrupt.store(true);
}

PoolRequest pool_request(const std::vector<std::string>& names, bool below_one) {
  PoolRequest p;
  p.factors = names;
  p.f_below_one = below_one;
  return p;
}

// Analyses responses and writes range.csv, anova.csv, report.md and main_effects.svg to dir.
void analyze_and_report(const StudyDesign& design, const std::vector<std::vector<double>>& y,
                        const std::string& response, const PoolRequest& pool,
                        const std::string& dir, const std::vector<MissingValue>& missing = {}) {
  const Analysis a = analyze(design, y, response, pool, missing);
  if (!missing.empty()) {
    std::cout << missing.size()
              << " missing value(s) replaced by the mean of their run's other replicates "
                 "(--missing run-mean); the error has "
              << missing.size() << " degree(s) of freedom less (report.md lists them)\n";
  }
  write_analysis(design, y, a, dir);
  std::cout << console_summary(design, a) << "wrote " << dir
            << "/report.md, range.csv, anova.csv, main_effects.svg\n";
}

int run_analyze(const std::string& path, const std::string& responses,
                const std::vector<std::string>& pool, bool pool_below_one, std::string out_dir,
                const std::string& missing_policy) {
  const MissingPolicy policy = parse_missing_policy(missing_policy);
  const StudyDesign design = load_design(path);
  if (out_dir.empty()) out_dir = "results/" + design.name;
  std::vector<std::vector<double>> y;
  std::vector<MissingValue> missing;
  std::string response = design.response;
  if (!responses.empty()) {
    y = read_responses_csv(responses, design.array.runs(), &response);
  } else {
    y = responses_from_runs_csv(design, out_dir + "/runs.csv", policy, &missing);
  }
  analyze_and_report(design, y, response, pool_request(pool, pool_below_one), out_dir, missing);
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

int run_merge(const std::string& path, const std::vector<std::string>& dirs,
              const std::string& out_dir) {
  const StudyDesign design = load_design(path);
  const StudyRunSummary s = merge_shards(design, dirs, out_dir);
  std::printf("%s: merged %zu shard(s), %zu of %zu jobs (%zu failed); results in %s/runs.csv\n",
              design.name.c_str(), dirs.size(), s.finished, s.total, s.failed, s.out_dir.c_str());
  if (s.failed == 0) {
    analyze_and_report(design, responses_from_runs_csv(design, s.out_dir + "/runs.csv"),
                       design.response, {}, s.out_dir);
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

// repose run, once the design is loaded; `runner` runs the jobs (here, or over MPI ranks).
int run_loaded_design(StudyDesign design, const RunRequest& request, const StudyRunner& runner) {
  const auto [shard_k, shard_n] = request.shard.empty() ? std::pair<std::size_t, std::size_t>{0, 0}
                                                        : parse_shard(request.shard);
  if (request.replicates) design.replicates = *request.replicates;
  if (request.dry_run) {
    std::cout << describe_plan(design) << "\n" << dry_run_table(design);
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
      "%s: %zu of %zu jobs finished (%zu failed), %zu run now in %.1f s; results in "
      "%s/runs.csv\n",
      design.name.c_str(), s.finished, s.total, s.failed, s.ran_now, s.wall_time_s,
      s.out_dir.c_str());
  if (s.busy_s_by_rank.size() > 1) {
    std::string csv = "rank,jobs,busy_s\n";
    std::printf("busy time by MPI rank (wall seconds in jobs run now):");
    for (std::size_t r = 0; r < s.busy_s_by_rank.size(); ++r) {
      char line[96];
      std::snprintf(line, sizeof line, "%zu,%zu,%.3f\n", r, s.jobs_by_rank[r], s.busy_s_by_rank[r]);
      csv += line;
      std::printf(" rank %zu %.1f s (%zu jobs)%s", r, s.busy_s_by_rank[r], s.jobs_by_rank[r],
                  r + 1 < s.busy_s_by_rank.size() ? "," : "\n");
    }
    write_file_atomically(s.out_dir + "/ranks.csv", csv);
  }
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
    analyze_and_report(design, responses_from_runs_csv(design, s.out_dir + "/runs.csv"),
                       design.response, {}, s.out_dir);
  } else {
    std::fprintf(stderr,
                 "%zu job(s) failed (see runs.csv and summary.md): no analysis; fix and "
                 "re-run, or analyse the others with repose analyze %s --missing run-mean\n",
                 s.failed, request.path.c_str());
  }
  return s.failed > 0 ? kExitRunFailed : kExitOk;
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
  mpi::run_study(session, *design, options);
  return kExitOk;
}
#endif

int run_design(const RunRequest& request) {
  std::signal(SIGINT, on_interrupt);
  std::signal(SIGTERM, on_interrupt);
#ifdef REPOSE_WITH_MPI
  if (mpi::launched_by_mpi()) return run_design_mpi(request);
#endif
  return run_loaded_design(
      load_design(request.path), request,
      [](const StudyDesign& d, const StudyRunOptions& o) { return run_study(d, o); });
}

int run_calibrate(const std::string& path, bool sweep, unsigned jobs, const std::string& out_dir,
                  bool dry_run, bool quiet) {
  const CalibrationDef c = load_calibration(path);
  if (dry_run) {
    std::cout << calibration_plan(c, sweep);
    return kExitOk;
  }
  std::signal(SIGINT, on_interrupt);
  std::signal(SIGTERM, on_interrupt);
  CalibrationRunOptions o;
  o.out_dir = out_dir;
  o.jobs = jobs;
  o.quiet = quiet;
  o.interrupt = &g_interrupt;
  if (!quiet && (sweep || c.parameters.size() == 1)) std::cerr << calibration_plan(c, sweep);
  auto interrupted = [] {
    std::fprintf(stderr,
                 "interrupted: every finished simulation is kept; run the same command again "
                 "to resume\n");
    return kExitInterrupted;
  };
  if (sweep) {
    const SweepOutcome s = run_calibration_sweep(c, o);
    if (s.interrupted) return interrupted();
    std::printf("%s: %zu simulations, %.1f s\n%s", c.name.c_str(), s.simulations, s.wall_time_s,
                s.conclusion.c_str());
    std::printf("wrote %s/calibration.md, sweep.csv, sweep.svg%s\n", s.out_dir.c_str(),
                s.calibrated_written ? ", calibrated.toml" : "");
    return kExitOk;
  }
  const AutoOutcome a = run_automatic_calibration(c, o);
  if (a.interrupted) return interrupted();
  const NoisyRootResult& r = a.root;
  if (r.status == NoisyRootStatus::out_of_range) {
    std::fprintf(stderr, "error: %s\nno calibrated.toml was written; the evaluations are in %s\n",
                 r.message.c_str(), (a.out_dir + "/calibration.md").c_str());
    return kExitRunFailed;
  }
  std::printf(
      "%s = %s +- %.2g (standard uncertainty; %s)\nsimulated %s there %.4g +- %.3g (95 %%, n = "
      "%zu); target %.4g\n%zu evaluations, %zu simulations, %.1f s\nwrote %s/calibrated.toml, "
      "calibration.md, evaluations.csv, calibration.svg\n",
      c.parameters[0].name.c_str(), value_text(r.x).c_str(), r.x_se, to_string(r.status),
      c.response.c_str(), r.at_answer->response.mean, r.at_answer->response.half_width,
      r.at_answer->response.n, c.target.mean, r.evaluations.size(), r.simulations, a.wall_time_s,
      a.out_dir.c_str());
  return kExitOk;
}

int run_measure_aor(const std::vector<double>& values, const std::string& file) {
  std::vector<double> v = values;
  if (!file.empty()) {
    for (const std::vector<double>& row : read_number_rows(file))
      v.insert(v.end(), row.begin(), row.end());
  }
  if (v.size() < 2) {
    std::cerr << "error: give two or more readings: repose measure aor 36.1 35.3 35.3 ... or "
                 "--file FILE\n";
    return kExitBadInput;
  }
  const SampleStats s = sample_stats(v);
  std::printf(
      "n = %zu readings\nmean = %.4f deg\nsd = %.4f deg (n - 1)\nstandard error = %.4f deg\n95 %% "
      "interval of the mean = [%.4f, %.4f] deg (+- %.4f, t with %zu df)\n",
      s.n, s.mean, s.sd, s.se, s.mean - s.half_width, s.mean + s.half_width, s.half_width, s.n - 1);
  return kExitOk;
}

int run_measure_shear(const std::vector<std::string>& pairs, const std::string& file) {
  std::vector<std::pair<double, double>> data;
  for (const std::string& p : pairs) {
    const auto comma = p.find(',');
    char* end1 = nullptr;
    char* end2 = nullptr;
    const std::string a = p.substr(0, comma),
                      b = comma == std::string::npos ? "" : p.substr(comma + 1);
    const double s = std::strtod(a.c_str(), &end1), t = std::strtod(b.c_str(), &end2);
    if (comma == std::string::npos || end1 == a.c_str() || *end1 || end2 == b.c_str() || *end2) {
      std::cerr << "error: --pair takes NORMAL,SHEAR (two numbers), got '" << p << "'\n";
      return kExitBadInput;
    }
    data.emplace_back(s, t);
  }
  if (!file.empty()) {
    for (const std::vector<double>& row : read_number_rows(file)) {
      if (row.size() != 2) {
        std::cerr << "error: " << file
                  << ": each line needs two numbers (normal stress, shear "
                     "stress)\n";
        return kExitBadInput;
      }
      data.emplace_back(row[0], row[1]);
    }
  }
  const ShearFit f = fit_shear(data);
  std::printf(
      "n = %zu (normal, shear) pairs; least-squares line tau = mu sigma + c (paper eq. 2)\nmu "
      "(internal friction coefficient) = %.4f +- %.4f (standard error)\nangle of internal "
      "friction = atan(mu) = %.2f +- %.2f deg\nc (intercept, the unit of the stresses) = %.4g +- "
      "%.3g\nr2 = %.5f\n",
      f.n, f.mu, f.mu_se, f.angle_deg, f.angle_se_deg, f.cohesion, f.cohesion_se, f.r2);
  return kExitOk;
}

void print_array(const OrthogonalArray& a) {
  std::printf("%s: %zu runs, %zu columns\nrun", a.name.c_str(), a.runs(), a.columns());
  for (std::size_t c = 0; c < a.columns(); ++c) std::printf(" %3zu", c + 1);
  std::printf("\n");
  for (std::size_t r = 0; r < a.runs(); ++r) {
    std::printf("%3zu", r + 1);
    for (int v : a.rows[r]) std::printf(" %3d", v);
    std::printf("\n");
  }
}

int run_aor(const std::string& config_path, const std::vector<std::string>& sets,
            std::optional<unsigned long> seed, std::string out_dir, std::int64_t vtk_every,
            unsigned threads, double checkpoint_every_s, bool quiet) {
  std::vector<Override> overrides;
  for (const std::string& s : sets) overrides.push_back(parse_override(s));
  if (seed) overrides.push_back({"solver.seed", std::to_string(*seed)});
  const TestConfig config = load_test_config(config_path, overrides);
  if (out_dir.empty()) {
    out_dir = "results/" + std::filesystem::path(config_path).stem().string();
  }
  // Nothing in DIR is touched before the run has finished (a refused configuration leaves an
  // earlier result as it was), except the VTK frames and the checkpoint, written as the run goes.

  // DIR/checkpoint: a run interrupted before resumes from it (one of another configuration is
  // reported and the run starts again).
  const std::string checkpoint_path = out_dir + "/checkpoint";
  std::optional<AorCheckpoint> resume;
  if (std::filesystem::exists(checkpoint_path)) {
    try {
      std::ifstream in(checkpoint_path, std::ios::binary);
      resume = parse_checkpoint(std::string(std::istreambuf_iterator<char>(in), {}));
    } catch (const std::exception& e) {
      std::cerr << "warning: ignoring " << checkpoint_path << " (" << e.what()
                << "); the run starts again\n";
    }
  }

  // The run's header (mass model, Bond numbers, PSD, time step) goes to stderr as soon as the
  // world is built, and into DIR/log.txt.
  struct Tee : std::streambuf {
    std::ostringstream copy;
    int overflow(int c) override {
      if (c != EOF) {
        std::cerr.put(static_cast<char>(c));
        copy.put(static_cast<char>(c));
      }
      return c;
    }
  } tee;
  std::ostream log(&tee);
  AorOptions options;
  options.log = &log;
  const int run_threads =
      static_cast<int>(threads > 0 ? threads : std::max(1u, std::thread::hardware_concurrency()));
  options.threads = [run_threads] { return run_threads; };
  ProgressPrinter printer;
  if (!quiet) options.progress = [&printer](const AorProgress& p) { printer(p); };
  if (checkpoint_every_s > 0) {
    std::filesystem::create_directories(out_dir);
    options.checkpoint_every_s = checkpoint_every_s;
    options.checkpoint = [&checkpoint_path](const AorCheckpoint& c) {
      try {
        write_file_atomically(checkpoint_path, checkpoint_bytes(c));
      } catch (const std::exception& e) {  // the run goes on; only its checkpoint is lost
        std::cerr << "warning: " << e.what() << "\n";
      }
    };
  }
  std::signal(SIGINT, on_interrupt);
  std::signal(SIGTERM, on_interrupt);
  options.cancelled = [] { return g_interrupt.load(); };
  std::optional<VtkSeries> vtk;
  if (vtk_every > 0) {
    vtk.emplace(out_dir + "/vtk", resume ? resume->step : -1);
    options.frame_every = vtk_every;
    options.frame = [&vtk](const repose::engine::World& w) { vtk->write_frame(w); };
  }
  std::cerr << "repose aor " << config_path << " (seed " << config.solver.seed << ") -> " << out_dir
            << "\n";

  AorResult result;
  try {
    try {
      options.resume = resume ? &*resume : nullptr;
      if (resume) {
        std::cerr << "resuming from " << checkpoint_path << ": " << to_string(resume->phase)
                  << " phase, t = " << resume->time_s << " s (step " << resume->step << "), "
                  << resume->wall_time_s << " s of wall time done\n";
      }
      result = run_aor_test(config, options);
    } catch (const CheckpointMismatch& e) {
      std::cerr << "warning: ignoring " << checkpoint_path << " (" << e.what()
                << "); the run starts again\n";
      options.resume = nullptr;
      result = run_aor_test(config, options);
    }
  } catch (const RunCancelled&) {
    std::cerr << "interrupted"
              << (options.checkpoint ? "; the same command continues from " + checkpoint_path
                                     : std::string(" (no checkpoint: --checkpoint-every 0)"))
              << "\n";
    return kExitInterrupted;
  }
  std::filesystem::create_directories(out_dir);

  write_file_atomically(out_dir + "/config.toml",
                        to_toml(config, "# Effective configuration of this run (" + config_path +
                                            " with overrides)\n"));
  write_file_atomically(out_dir + "/log.txt", tee.copy.str());
  if (!result.heap.ok) {
    // An earlier run's result in DIR would now be mistaken for this one's.
    std::filesystem::remove(out_dir + "/result.csv");
    std::filesystem::remove(out_dir + "/pile.svg");
    std::cerr << "error: the heap could not be measured: " << result.heap.problem << "\n"
              << "no result.csv was written.\n";
    write_file_atomically(out_dir + "/profile.csv", profile_csv(result.heap));
    std::filesystem::remove(checkpoint_path);  // the run has ended
    return kExitRunFailed;
  }
  write_file_atomically(out_dir + "/profile.csv", profile_csv(result.heap));
  write_file_atomically(out_dir + "/pile.svg", pile_svg(result, config));
  write_file_atomically(out_dir + "/result.csv", result_csv(result, config));

  std::printf(
      "AOR %.2f deg (left %.2f, right %.2f; fit r2 %.3f / %.3f); heap height %.3f mm; "
      "fixed-base atan(2h/L) %.2f deg\n%zu particles generated, %zu retained; %lld steps, "
      "%.4f s simulated, %.1f s wall\n",
      result.heap.aor_mean_deg, result.heap.left.angle_deg, result.heap.right.angle_deg,
      result.heap.left.r2, result.heap.right.r2, result.heap.heap_height_m * 1e3,
      result.heap.fixed_base_angle_deg, result.particles_generated, result.particles_retained,
      static_cast<long long>(result.steps), result.simulated_time_s, result.wall_time_s);
  if (!result.settled || !result.lifted || !result.at_rest) {
    std::cerr << "warning:"
              << (result.settled ? ""
                                 : " the fill did not settle within "
                                   "solver.settle_time_limit;")
              << (result.lifted ? ""
                                : " the walls did not clear the powder within "
                                  "solver.lift_time_limit;")
              << (result.at_rest ? "" : " the heap was not at rest at solver.rest_time_limit;")
              << " see the settled/lifted/at_rest columns of result.csv\n";
  }
  std::filesystem::remove(checkpoint_path);  // the result is written: nothing to resume
  std::printf("wrote %s/result.csv, profile.csv, pile.svg\n", out_dir.c_str());
  return kExitOk;
}

// --checkpoint-every of repose aor and repose run (study/aor_checkpoint.hpp).
void add_checkpoint_option(CLI::App* command, double& seconds, const std::string& where) {
  command
      ->add_option("--checkpoint-every", seconds,
                   "seconds of wall time between checkpoints (" + where +
                       ", also written on Ctrl-C; the same command again resumes from it); "
                       "0: none")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Repose: virtual angle-of-repose tests on a 2D DEM engine"};
  app.footer(
      "Exit codes: 0 success, 1 a run failed (nothing that looks like a result is written) or "
      "results could not be written, "
      "2 bad input (file, key or option), 130 interrupted (finished jobs are kept, running ones "
      "checkpointed).");
  // The build fingerprint says which checkpoints this binary continues
  // (study/build_fingerprint.hpp).
  app.set_version_flag("--version", "repose " + std::string(repose::study::repose_version()) +
                                        " (build " +
                                        std::string(repose::study::build_fingerprint()) + ")");
  app.require_subcommand(1);

  CLI::App* aor = app.add_subcommand("aor", "Run one cylinder-lift angle-of-repose test");
  std::string config_path;
  std::vector<std::string> sets;
  std::optional<unsigned long> seed;
  std::string out_dir;
  std::int64_t vtk_every = 0;
  unsigned aor_threads = 0;
  bool quiet = false, defaults = false;
  aor->add_option("config", config_path, "test configuration (TOML), e.g. designs/quick.toml");
  aor->add_option("--set", sets, "override a key: --set material.friction=0.4 (repeatable)")
      ->allow_extra_args(false);
  aor->add_option("--seed", seed, "random seed (overrides solver.seed)");
  aor->add_option("--out", out_dir, "output directory (default results/<config name>)");
  aor->add_option("--vtk-every", vtk_every,
                  "write a VTK frame every N steps (ParaView: "
                  "DIR/vtk/series.pvd)")
      ->check(CLI::NonNegativeNumber);
  aor->add_option("--threads", aor_threads,
                  "threads for the run (default: all cores; at most one per 1000 disks); the "
                  "result does not depend on it");
  double aor_checkpoint_every = kDefaultCheckpointEvery_s;
  add_checkpoint_option(aor, aor_checkpoint_every, "DIR/checkpoint");
  aor->add_flag("--quiet", quiet, "no progress lines");
  aor->add_flag("--defaults", defaults, "print every configuration key with its default and exit");

  CLI::App* run =
      app.add_subcommand("run", "Run a study: every run of a design's array, replicated");
  std::string design_path;
  unsigned jobs = 0;
  std::optional<std::size_t> replicates;
  std::string study_out;
  bool dry_run = false, study_quiet = false;
  run->add_option("design", design_path, "study design (TOML), e.g. designs/quickstart.toml")
      ->required();
  run->add_option("--jobs", jobs,
                  "cores: parallel jobs, and threads for the last jobs once fewer are left "
                  "(default: all cores)");
  run->add_option("--replicates", replicates, "replicates per run (overrides study.replicates)")
      ->check(CLI::PositiveNumber);
  run->add_option("--out", study_out, "output directory (default results/<study name>)");
  run->add_flag("--dry-run", dry_run, "print the run table and the estimated cost, run nothing");
  std::string shard;
  run->add_option("--shard", shard,
                  "K/N: run only shard K of N (jobs balanced by estimated cost) into its own "
                  "directory (default results/<name>_shard_K_of_N); combine with repose merge");
  double checkpoint_every = kDefaultCheckpointEvery_s;
  add_checkpoint_option(run, checkpoint_every, "DIR/runs/<job>.checkpoint, one per running job");

  CLI::App* merge = app.add_subcommand(
      "merge", "Assemble the shards of a study (repose run --shard K/N) and analyse it");
  std::string merge_design, merge_out;
  std::vector<std::string> merge_dirs;
  merge->add_option("design", merge_design, "the study design the shards ran")->required();
  merge->add_option("shards", merge_dirs, "the shard directories, every one of 1/N .. N/N")
      ->required();
  merge->add_option("--out", merge_out, "output directory (default results/<study name>)");
  run->add_flag("--quiet", study_quiet, "no progress lines");

  CLI::App* analyze_cmd =
      app.add_subcommand("analyze", "Range analysis and ANOVA of a study's results");
  std::string analyze_design, responses, analyze_out;
  std::vector<std::string> pool;
  bool pool_below_one = false;
  analyze_cmd->add_option("design", analyze_design, "study design (TOML)")->required();
  analyze_cmd->add_option("--responses", responses,
                          "responses CSV: a header, a 'run' column (1-based, array order) and one "
                          "column per replicate (default: DIR/runs.csv of the study)");
  analyze_cmd->add_option("--pool", pool, "factors to pool into the error, e.g. --pool B")
      ->delimiter(',');
  analyze_cmd->add_flag("--pool-below-one", pool_below_one, "pool every factor whose F < 1");
  std::string missing_policy = "refuse";
  analyze_cmd
      ->add_option("--missing", missing_policy,
                   "failed or missing jobs: refuse (default: no analysis) or run-mean (each "
                   "replaced by the mean of its run's other replicates, one error degree of "
                   "freedom less each; listed in report.md)")
      ->check(CLI::IsMember({"refuse", "run-mean"}));
  analyze_cmd->add_option("--out", analyze_out, "directory (default results/<study name>)");

  CLI::App* calibrate = app.add_subcommand(
      "calibrate",
      "Calibrate contact parameters against a measured AOR: automatic (one parameter) or --sweep");
  std::string calibration_path, calibrate_out;
  bool sweep = false, calibrate_dry = false, calibrate_quiet = false;
  unsigned calibrate_jobs = 0;
  calibrate
      ->add_option("file", calibration_path,
                   "calibration file (TOML), e.g. "
                   "designs/pa3200_calibration.toml")
      ->required();
  calibrate->add_flag("--sweep", sweep,
                      "run every sweep value (grid, or one parameter at a time) instead of the "
                      "automatic root finder");
  calibrate->add_option("--jobs", calibrate_jobs, "parallel simulations (default: all cores)");
  calibrate->add_option("--out", calibrate_out, "output directory (default results/<name>)");
  calibrate->add_flag("--dry-run", calibrate_dry, "print the plan and the estimated cost only");
  calibrate->add_flag("--quiet", calibrate_quiet, "no progress lines");

  CLI::App* measure = app.add_subcommand("measure", "Statistics of measured data");
  measure->require_subcommand(1);
  CLI::App* measure_aor =
      measure->add_subcommand("aor", "Mean, sd and 95 % interval of repeated AOR readings (deg)");
  std::vector<double> readings;
  std::string readings_file;
  measure_aor->add_option("readings", readings, "readings in degrees, e.g. 36.1 35.3 35.3");
  measure_aor->add_option("--file", readings_file,
                          "a file of readings (spaces, commas or lines; # comments)");
  CLI::App* measure_shear = measure->add_subcommand(
      "shear", "Fit tau = mu sigma + c to direct shear data: internal friction and its angle");
  std::vector<std::string> shear_pairs;
  std::string shear_file;
  measure_shear->add_option("--pair", shear_pairs,
                            "NORMAL,SHEAR stresses of one test in one unit, e.g. --pair 100,52 "
                            "(repeatable)");
  measure_shear->add_option("--file", shear_file,
                            "a file with two numbers per line: normal stress, shear stress");

  CLI::App* design_cmd = app.add_subcommand("design", "The orthogonal-array catalogue");
  design_cmd->require_subcommand(1);
  design_cmd->add_subcommand("list", "List the catalogue");
  CLI::App* show = design_cmd->add_subcommand("show", "Print an array");
  std::string array_name;
  show->add_option("name", array_name, "a catalogue name, e.g. \"L8(4^1 2^4)\"")->required();

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? kExitOk : kExitBadInput;
  }
  try {
    if (aor->parsed()) {
      if (defaults) {
        std::cout << documented_defaults();
        return kExitOk;
      }
      if (config_path.empty()) {
        std::cerr << "error: give a test configuration, e.g. repose aor designs/quick.toml\n";
        return kExitBadInput;
      }
      return run_aor(config_path, sets, seed, out_dir, vtk_every, aor_threads, aor_checkpoint_every,
                     quiet);
    }
    if (run->parsed()) {
      return run_design({design_path, jobs, replicates, study_out, dry_run, study_quiet, shard,
                         checkpoint_every});
    }
    if (merge->parsed()) {
      return run_merge(merge_design, merge_dirs, merge_out);
    }
    if (analyze_cmd->parsed()) {
      return run_analyze(analyze_design, responses, pool, pool_below_one, analyze_out,
                         missing_policy);
    }
    if (calibrate->parsed()) {
      return run_calibrate(calibration_path, sweep, calibrate_jobs, calibrate_out, calibrate_dry,
                           calibrate_quiet);
    }
    if (measure_aor->parsed()) {
      try {
        return run_measure_aor(readings, readings_file);
      } catch (const std::invalid_argument& e) {
        std::cerr << "error: " << e.what() << "\n";
        return kExitBadInput;
      }
    }
    if (measure_shear->parsed()) {
      try {
        return run_measure_shear(shear_pairs, shear_file);
      } catch (const std::invalid_argument& e) {
        std::cerr << "error: " << e.what() << "\n";
        return kExitBadInput;
      }
    }
    if (design_cmd->parsed()) {
      if (show->parsed()) {
        try {
          print_array(catalogue_array(array_name));
        } catch (const std::invalid_argument& e) {
          std::cerr << "error: " << e.what() << "\n";
          return kExitBadInput;
        }
        return kExitOk;
      }
      for (const std::string& name : catalogue_names()) {
        const OrthogonalArray a = catalogue_array(name);
        std::printf("%-16s %3zu runs, %2zu columns\n", name.c_str(), a.runs(), a.columns());
      }
      std::printf(
          "also: \"full_factorial\" (any level counts), \"auto\" (the smallest array "
          "that holds the factors), or a CSV file of levels\n");
      return kExitOk;
    }
  } catch (const ConfigError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return kExitRunFailed;
  }
  return kExitOk;
}
