// repose export lammps: the AOR test of a configuration as a LAMMPS deck (in.aor, aor.data) in
// DIR, with the effective configuration (config.toml) that `repose measure aor --dump` reads back.
#include <filesystem>
#include <iostream>
#include <memory>

#include "study/cli/commands.hpp"
#include "study/cli/test_command.hpp"
#include "study/common/atomic_file.hpp"
#include "study/export/lammps_deck.hpp"

namespace repose::cli {

using namespace repose::study;

namespace {

struct ExportRequest {
  std::string config_path;
  std::vector<std::string> sets;
  std::optional<std::int64_t> seed;
  std::string out_dir;
};

int run_export_lammps(ExportRequest request) {
  const TestConfig config = command_line_config(request.config_path, request.sets, request.seed);
  const LammpsDeck deck = lammps_aor_deck(config);  // refuses before anything is written
  if (request.out_dir.empty()) {
    request.out_dir = "results/" + std::filesystem::path(request.config_path).stem().string() +
                      "_lammps_seed" + std::to_string(config.solver.seed);
  }
  const std::string& dir = request.out_dir;
  std::filesystem::create_directories(dir);
  write_file_atomically(dir + "/" + kLammpsDataFile, deck.data);
  write_file_atomically(dir + "/" + kLammpsInputFile, deck.input);
  write_file_atomically(dir + "/config.toml",
                        to_toml(config, "# Effective configuration of this export (" +
                                            request.config_path + " with overrides)\n"));
  for (const std::string& w : deck.warnings) std::cerr << "warning: " << w << "\n";
  std::printf(
      "wrote %s/%s and %s (%zu %s, seed %lu, time step %.4g s) and config.toml\n"
      "run:     (cd %s && lmp -in %s)\nmeasure: repose measure aor --dump %s/%s --config "
      "%s/config.toml\n",
      dir.c_str(), kLammpsInputFile, kLammpsDataFile, deck.particles,
      config.test.dimensions == 3 ? "spheres" : "disks", config.solver.seed, deck.time_step_s,
      dir.c_str(), kLammpsInputFile, dir.c_str(), kLammpsDumpFile, dir.c_str());
  return kExitOk;
}

}  // namespace

Command add_export_command(CLI::App& app) {
  CLI::App* exp = app.add_subcommand("export", "Write a test for another DEM code");
  exp->require_subcommand(1);
  CLI::App* lammps = exp->add_subcommand(
      "lammps",
      "Write the AOR test (the same disks for the seed, the walls, the lift, the rest criterion, "
      "the contact law) as a LAMMPS input deck and data file; refuses what LAMMPS cannot run "
      "(van der Waals: material.hamaker must be 0; Hertz-Mindlin's cdt rolling model); in 3D the "
      "spheres in the tube on the round plate");
  auto r = std::make_shared<ExportRequest>();
  lammps->add_option("config", r->config_path, "test configuration (TOML), e.g. designs/quick.toml")
      ->required();
  lammps->add_option("--set", r->sets, "override a key: --set material.hamaker=0 (repeatable)")
      ->allow_extra_args(false);
  lammps->add_option("--seed", r->seed, "random seed (overrides solver.seed)");
  lammps->add_option("--out", r->out_dir,
                     "output directory (default results/<config name>_lammps_seed<N>)");
  return {lammps, [r] { return run_export_lammps(*r); }};
}

}  // namespace repose::cli
