// repose aor: one cylinder-lift angle-of-repose test into DIR (result.csv, profile.csv,
// pile.svg, config.toml, log.txt, the VTK frames), resuming from DIR/checkpoint.
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <thread>

#include "study/aor/aor_output.hpp"
#include "study/aor/plausibility.hpp"
#include "study/aor/progress.hpp"
#include "study/cli/commands.hpp"
#include "study/cli/test_command.hpp"
#include "study/common/atomic_file.hpp"
#include "study/runner/aor_directory.hpp"
#include "study/runner/checkpointed_run.hpp"
#include "study/runner/study_runner.hpp"

namespace repose::cli {

using namespace repose::study;

namespace {

struct AorRequest {
  std::string config_path;
  std::vector<std::string> sets;
  std::optional<std::int64_t> seed;
  std::string out_dir;
  std::int64_t vtk_every = 0;
  unsigned threads = 0;
  double checkpoint_every_s = kDefaultCheckpointEvery_s;
  bool quiet = false, defaults = false, force = false, dry_run = false;
};

// --dry-run: the run's estimated cost (estimate_cost, aor_test.hpp), nothing run or written.
int print_estimate(const TestConfig& config) {
  const AorCostEstimate e = estimate_cost(config);
  std::printf(
      "estimated cost of one run (%s, test.dimensions = %d; a rough estimate, "
      "docs/performance.md):\n"
      "  particles: %.0f in the fill, %.0f left on the plate\n"
      "  time step %.4g s (stability limit %.4g s)\n"
      "  simulated: settle %.3g s, lift %.3g s, rest %.3g s = %.3g s, %.3g steps\n"
      "  %.3g particle-steps: about %.0f s of one core at %.3g particle-steps/s\n",
      config.source.c_str(), config.test.dimensions, e.particles, e.particles_retained,
      e.time_step_s, e.stability_limit_s, e.settle_time_s, e.lift_time_s, e.rest_time_s,
      e.simulated_time_s, e.steps, e.particle_steps, e.wall_time_s, e.particle_steps_per_second);
  return kExitOk;
}

// The test's options: threads, progress, checkpoints to DIR/checkpoint, the interrupt.
AorOptions aor_options(const AorRequest& request, const std::string& checkpoint_path,
                       ProgressPrinter& printer) {
  AorOptions options;
  const int run_threads = static_cast<int>(
      request.threads > 0 ? request.threads : std::max(1u, std::thread::hardware_concurrency()));
  options.threads = [run_threads] { return run_threads; };
  if (!request.quiet) options.progress = [&printer](const AorProgress& p) { printer(p); };
  if (request.checkpoint_every_s > 0) {
    std::filesystem::create_directories(request.out_dir);
    options.checkpoint_every_s = request.checkpoint_every_s;
    options.checkpoint = checkpoint_writer(checkpoint_path);
  }
  catch_interrupts();
  options.cancelled = [] { return g_interrupt.load(); };
  return options;
}

void print_result(const AorResult& result) {
  std::printf(
      "AOR %.2f deg (left %.2f, right %.2f; fit r2 %.3f / %.3f); heap height %.3f mm; "
      "fixed-base atan(2h/L) %.2f deg\n%zu particles generated, %zu retained; %lld steps, "
      "%.4f s simulated, %.1f s wall\n",
      result.heap.aor_mean_deg, result.heap.left.angle_deg, result.heap.right.angle_deg,
      result.heap.left.r2, result.heap.right.r2, result.heap.heap_height_m * 1e3,
      result.heap.fixed_base_angle_deg, result.particles_generated, result.particles_retained,
      static_cast<long long>(result.steps), result.simulated_time_s, result.wall_time_s);
  if (result.dimensions == 3) print_directions_and_cone(result.directions, result.cone);
  if (result.heap.shape == HeapShape::flat) {
    std::printf(
        "the heap is flat: its flanks hold too few contour points between the fit bounds, "
        "so each is fitted to all its columns (heap = flat in result.csv)\n");
  }
  if (result.wall_mass_end_of_lift_kg > 0 || result.wall_mass_kg > 0) {
    std::printf(
        "on the cylinder's walls: %.4g kg at the end of the lift, %.4g kg (%zu particles) "
        "at the end; the heap was measured without them\n",
        result.wall_mass_end_of_lift_kg, result.wall_mass_kg, result.wall_particles);
  }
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
}

// A failed run's pile.svg and profile.csv, marked as failed (that is when a user needs to see the
// pile), and no result.csv: an earlier run's result in DIR would be mistaken for this one's.
void write_failed_outputs(const std::string& dir, const TestConfig& config, const AorResult& result,
                          const std::string& failure) {
  std::filesystem::create_directories(dir);
  std::filesystem::remove(dir + "/result.csv");
  write_file_atomically(dir + "/profile.csv", profile_csv(result, failure));
  write_file_atomically(dir + "/pile.svg", pile_svg(result, config, failure));
  std::cerr << "no result.csv was written; " << dir
            << "/pile.svg and profile.csv show the failed run.\n";
}

// DIR's files once the run has ended; a heap that could not be measured leaves no result.
int write_outputs(const AorRequest& request, const TestConfig& config, const AorResult& result,
                  const std::string& log) {
  const std::string& dir = request.out_dir;
  std::filesystem::create_directories(dir);
  write_file_atomically(dir + "/config.toml",
                        to_toml(config, "# Effective configuration of this run (" +
                                            request.config_path + " with overrides)\n"));
  write_file_atomically(dir + "/log.txt", log);
  if (!result.heap.ok) {
    const std::string failure = "the heap could not be measured: " + result.heap.problem;
    std::cerr << "error: " << failure << "\n";
    write_failed_outputs(dir, config, result, failure);
    std::filesystem::remove(dir + "/checkpoint");  // the run has ended
    return kExitRunFailed;
  }
  write_file_atomically(dir + "/profile.csv", profile_csv(result));
  write_file_atomically(dir + "/pile.svg", pile_svg(result, config));
  write_file_atomically(dir + "/result.csv", result_csv(result, config));
  print_result(result);
  std::filesystem::remove(dir + "/checkpoint");  // the result is written: nothing to resume
  std::printf("wrote %s/result.csv, profile.csv, pile.svg\n", dir.c_str());
  return kExitOk;
}

// The configuration of the command line: the file, --set, then --seed.
TestConfig aor_config(const AorRequest& request) {
  return command_line_config(request.config_path, request.sets, request.seed);
}

// Refuses DIR when it is a study's, or holds another configuration's results (unless --force);
// then prints the plausibility warnings.
void check_before_running(const AorRequest& request, const TestConfig& config) {
  if (const auto conflict = aor_directory_conflict(request.out_dir, config)) {
    if (conflict->study || !request.force) {
      throw ConfigError(conflict->message +
                        (conflict->study ? "" : "; use another --out, or --force to replace them"));
    }
    std::cerr << "warning: --force: " << conflict->message << "; replacing them\n";
  }
  for (const std::string& w : plausibility_warnings(config)) std::cerr << "warning: " << w << "\n";
}

int run_aor(AorRequest request) {
  const TestConfig config = aor_config(request);
  if (request.out_dir.empty()) {
    request.out_dir = "results/" + std::filesystem::path(request.config_path).stem().string();
  }
  check_before_running(request, config);
  // Nothing in DIR is touched before the run has finished (a refused configuration leaves an
  // earlier result as it was), except the VTK frames and the checkpoint, written as the run goes.
  // DIR/checkpoint: a run interrupted before resumes from it.
  const std::string checkpoint_path = request.out_dir + "/checkpoint";
  const std::optional<AorCheckpoint> resume = read_checkpoint_file(checkpoint_path);
  Tee tee;
  tee.echo = !request.quiet;
  std::ostream log(&tee);
  ProgressPrinter printer;
  AorOptions options = aor_options(request, checkpoint_path, printer);
  options.log = &log;
  std::optional<VtkSeries> vtk;
  if (request.vtk_every > 0) {
    vtk.emplace(request.out_dir + "/vtk", resume ? resume->step : -1);
    options.frame_every = request.vtk_every;
    options.frame = [&vtk](const repose::engine::World& w) { vtk->write_frame(w); };
    options.frame3 = [&vtk](const repose::engine::World3& w) { vtk->write_frame(w); };
  }
  if (!request.quiet) {
    std::cerr << "repose aor " << request.config_path << " (seed " << config.solver.seed << ") -> "
              << request.out_dir << "\n";
  }
  options.resume = resume ? &*resume : nullptr;
  if (resume) {
    std::cerr << "resuming from " << checkpoint_path << ": " << to_string(resume->phase)
              << " phase, t = " << resume->time_s << " s (step " << resume->step << "), "
              << resume->wall_time_s << " s of wall time done\n";
  }
  try {
    const AorResult result = run_aor_resuming(config, options, checkpoint_path);
    return write_outputs(request, config, result, tee.copy.str());
  } catch (const AorBlowUp& e) {
    std::cerr << "error: " << e.what() << "\n";
    write_failed_outputs(request.out_dir, config, *e.at_failure, e.what());
    return kExitRunFailed;
  } catch (const RunCancelled&) {
    std::cerr << "interrupted"
              << (options.checkpoint ? "; the same command continues from " + checkpoint_path
                                     : std::string(" (no checkpoint: --checkpoint-every 0)"))
              << "\n";
    return kExitInterrupted;
  }
}

}  // namespace

void print_directions_and_cone(const std::vector<DirectionProfile>& directions,
                               const ConeFit& cone) {
  for (const DirectionProfile& d : directions) {
    std::printf("  direction %5.1f deg: AOR %.2f deg (left %.2f, right %.2f)\n", d.azimuth_deg,
                d.heap.aor_mean_deg, d.heap.left.angle_deg, d.heap.right.angle_deg);
  }
  if (cone.ok) {
    std::printf("  cone fitted to the surface: %.2f deg (r2 %.3f, %zu cells)\n", cone.angle_deg,
                cone.r2, cone.points);
  } else {
    std::printf("  no cone could be fitted to the surface (%zu cells in the band)\n", cone.points);
  }
}

Command add_aor_command(CLI::App& app) {
  CLI::App* aor = app.add_subcommand("aor", "Run one cylinder-lift angle-of-repose test");
  auto r = std::make_shared<AorRequest>();
  aor->add_option("config", r->config_path, "test configuration (TOML), e.g. designs/quick.toml");
  aor->add_option("--set", r->sets, "override a key: --set material.friction=0.4 (repeatable)")
      ->allow_extra_args(false);
  aor->add_option("--seed", r->seed, "random seed (overrides solver.seed)");
  aor->add_option("--out", r->out_dir, "output directory (default results/<config name>)");
  aor->add_option("--vtk-every", r->vtk_every,
                  "write a VTK frame every N steps (ParaView: "
                  "DIR/vtk/series.pvd)")
      ->check(at_least(0));
  aor->add_option("--threads", r->threads,
                  "threads for the run (default 0: all cores; at most one per 1000 disks); the "
                  "result does not depend on it");
  add_checkpoint_option(aor, r->checkpoint_every_s, "DIR/checkpoint");
  aor->add_flag("--force", r->force,
                "write into DIR even when it holds another configuration's results (never a "
                "study's directory)");
  aor->add_flag("--quiet", r->quiet,
                "no header or progress lines: only warnings, errors and the result");
  aor->add_flag("--dry-run", r->dry_run,
                "print the run's estimated particles, steps and cost, and run nothing");
  aor->add_flag("--defaults", r->defaults,
                "print every configuration key with its default and exit");
  return {aor, [r] {
            if (r->defaults) {
              std::cout << documented_defaults();
              return kExitOk;
            }
            if (r->config_path.empty()) {
              std::cerr << "error: give a test configuration, e.g. repose aor designs/quick.toml\n";
              return kExitBadInput;
            }
            if (r->dry_run) return print_estimate(aor_config(*r));
            return run_aor(*r);
          }};
}

}  // namespace repose::cli
