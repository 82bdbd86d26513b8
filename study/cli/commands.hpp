// The subcommands of the repose command line: each adds itself (its options and help) to the
// application, and says how it runs once the command line is parsed.
#pragma once

#include <CLI/CLI.hpp>
#include <atomic>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "study/aor/cone_measure.hpp"
#include "study/aor/test_config.hpp"

namespace repose::cli {

// Exit codes (documented in --help and README.md).
inline constexpr int kExitOk = 0;
inline constexpr int kExitRunFailed = 1;
inline constexpr int kExitBadInput = 2;
inline constexpr int kExitInterrupted = 130;  // interrupted, resumable

// Set by SIGINT, SIGTERM and SIGUSR1 once catch_interrupts() has run.
extern std::atomic<bool> g_interrupt;
void catch_interrupts();

// A parsed subcommand runs: its exit code; input errors throw study::ConfigError (exit 2),
// others std::exception (exit 1).
struct Command {
  CLI::App* app;
  std::function<int()> run;
};

// repose aor (aor_command.cpp).
Command add_aor_command(CLI::App& app);
// repose shear (shear_command.cpp).
Command add_shear_command(CLI::App& app);
// repose export lammps (export_command.cpp).
Command add_export_command(CLI::App& app);
// repose run, merge and analyze (study_commands.cpp).
std::vector<Command> add_study_commands(CLI::App& app);
// repose calibrate (study_commands.cpp).
Command add_calibrate_command(CLI::App& app);
// repose measure aor|shear and design list|show (data_commands.cpp).
std::vector<Command> add_measure_commands(CLI::App& app);
std::vector<Command> add_design_commands(CLI::App& app);

// A number option of at least `minimum`: "--jobs: must be at least 1, got 0" (CLI11's
// PositiveNumber and NonNegativeNumber print the range of a double in full, ~300 digits).
CLI::Validator at_least(double minimum);

// A heap in 3D as repose aor and repose measure aor print it: each direction's angle of repose,
// then the cone fitted to the whole surface, or that none could be (aor_command.cpp).
void print_directions_and_cone(const std::vector<study::DirectionProfile>& directions,
                               const study::ConeFit& cone);

// --checkpoint-every of repose aor and repose run (study/aor/aor_checkpoint.hpp).
void add_checkpoint_option(CLI::App* command, double& seconds, const std::string& where);

}  // namespace repose::cli
