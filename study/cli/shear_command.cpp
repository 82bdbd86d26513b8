// repose shear: one virtual direct shear test into DIR (stresses.csv, result.csv, curves.csv,
// shear_curves.svg, mohr_coulomb.svg, config.toml, log.txt). No checkpoint: an interrupted test
// starts again from the fill.
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <thread>

#include "study/cli/commands.hpp"
#include "study/cli/test_command.hpp"
#include "study/common/atomic_file.hpp"
#include "study/common/progress_line.hpp"
#include "study/shear/shear_output.hpp"
#include "study/shear/shear_settings.hpp"
#include "study/shear/shear_test.hpp"

namespace repose::cli {

using namespace repose::study;

namespace {

struct ShearRequest {
  std::string config_path;
  std::vector<std::string> sets;
  std::optional<std::int64_t> seed;
  std::string out_dir;
  unsigned threads = 0;
  bool quiet = false;
};

void print_result(const ShearResult& r, const std::string& dir) {
  std::printf("%-12s %-12s %-12s %-12s %-10s %-10s\n", "sigma_kPa", "measured", "peak_kPa",
              "residual", "peak_mm", "overlap/d");
  for (const ShearStressResult& s : r.stresses) {
    std::printf("%-12.4g %-12.4g %-12.4g %-12.4g %-10.4g %-10.3g\n", s.normal_stress_pa * 1e-3,
                s.measured_normal_stress_pa * 1e-3, s.peak_shear_stress_pa * 1e-3,
                s.residual_shear_stress_pa * 1e-3, s.peak_displacement_m * 1e3,
                s.max_overlap_over_d);
  }
  std::printf(
      "internal friction %.4f (%.2f deg, se %.4f), cohesion %.4g Pa (se %.3g), r2 %.4f\n"
      "residual friction %.4f (%.2f deg, se %.4f), cohesion %.4g Pa, r2 %.4f\n"
      "%zu particles, %.1f s wall\nwrote %s/stresses.csv, result.csv, curves.csv, "
      "shear_curves.svg, mohr_coulomb.svg\n",
      r.internal_friction, r.internal_friction_angle_deg, r.internal_friction_se, r.cohesion_pa,
      r.cohesion_se, r.fit_r2, r.residual_friction, r.residual_friction_angle_deg,
      r.residual_friction_se, r.residual_cohesion_pa, r.residual_fit_r2, r.particles, r.wall_time_s,
      dir.c_str());
  bool unconsolidated = false;
  for (const ShearStressResult& s : r.stresses) unconsolidated |= !s.consolidated;
  if (unconsolidated) {
    std::fprintf(stderr,
                 "warning: a sample did not come to rest under its stress within "
                 "shear.consolidation_time_limit (consolidated = 0 in stresses.csv)\n");
  }
  if (r.inertial_number_max > kQuasiStaticInertialNumber) {
    std::fprintf(stderr, "warning: inertial number %.3g above %.0e: not quasi-static\n",
                 r.inertial_number_max, kQuasiStaticInertialNumber);
  }
}

int run_shear(ShearRequest request) {
  const TestConfig config = command_line_config(request.config_path, request.sets, request.seed);
  if (request.out_dir.empty()) {
    request.out_dir = "results/" + std::filesystem::path(request.config_path).stem().string();
  }
  Tee tee;
  tee.echo = !request.quiet;
  std::ostream log(&tee);
  ShearOptions options;
  options.log = &log;
  const int threads = static_cast<int>(
      request.threads > 0 ? request.threads : std::max(1u, std::thread::hardware_concurrency()));
  options.threads = [threads] { return threads; };
  ProgressLine line(0.25, 5.0);
  if (!request.quiet) options.progress = [&line](const std::string& status) { line.show(status); };
  catch_interrupts();
  options.cancelled = [] { return g_interrupt.load(); };
  if (!request.quiet) {
    std::cerr << "repose shear " << request.config_path << " (seed " << config.solver.seed
              << ") -> " << request.out_dir << "\n";
  }
  try {
    const ShearResult result = run_shear_test(config, options);
    std::filesystem::create_directories(request.out_dir);
    write_file_atomically(request.out_dir + "/config.toml",
                          to_toml(config, "# Effective configuration of this shear test (" +
                                              request.config_path + " with overrides)\n"));
    write_file_atomically(request.out_dir + "/log.txt", tee.copy.str());
    write_shear_outputs(request.out_dir, result, config);
    print_result(result, request.out_dir);
    return kExitOk;
  } catch (const RunCancelled&) {
    std::cerr << "interrupted; the shear test keeps no checkpoint: nothing was written\n";
    return kExitInterrupted;
  }
}

}  // namespace

Command add_shear_command(CLI::App& app) {
  CLI::App* shear = app.add_subcommand(
      "shear", "Run one virtual direct shear test: internal friction from a 2D shear box");
  auto r = std::make_shared<ShearRequest>();
  shear
      ->add_option("config", r->config_path,
                   "test configuration (TOML, with a [shear] section), e.g. "
                   "designs/quick_shear.toml")
      ->required();
  shear->add_option("--set", r->sets, "override a key: --set shear.shear_speed=0.01 (repeatable)")
      ->allow_extra_args(false);
  shear->add_option("--seed", r->seed, "random seed (overrides solver.seed)");
  shear->add_option("--out", r->out_dir, "output directory (default results/<config name>)");
  shear->add_option("--threads", r->threads,
                    "threads for the run (default 0: all cores; at most one per 1000 disks); the "
                    "result does not depend on it");
  shear->add_flag("--quiet", r->quiet,
                  "no header or progress lines: only warnings, errors and the result");
  return {shear, [r] { return run_shear(*r); }};
}

}  // namespace repose::cli
