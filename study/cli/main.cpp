// The repose command line: the application, its subcommands (commands.hpp) and the exit codes.
#include <csignal>
#include <iostream>

#include "study/cli/commands.hpp"
#include "study/common/build_fingerprint.hpp"
#include "study/common/config_error.hpp"
#include "study/common/number_text.hpp"

namespace repose::cli {

std::atomic<bool> g_interrupt{false};

namespace {
extern "C" void on_interrupt(int) {
  g_interrupt.store(true);
}
}  // namespace

void catch_interrupts() {
  std::signal(SIGINT, on_interrupt);
  std::signal(SIGTERM, on_interrupt);
  std::signal(SIGUSR1, on_interrupt);  // a batch scheduler's warning (Slurm --signal=B:USR1@300)
}

CLI::Validator at_least(double minimum) {
  const std::string bound = study::significant_digits_text(minimum, 6);
  return CLI::Validator(
      [minimum, bound](const std::string& text) {
        double value = 0;
        if (!CLI::detail::lexical_cast(text, value) || !(value >= minimum)) {
          return "must be at least " + bound + ", got " + text;
        }
        return std::string();
      },
      ">= " + bound);
}

void add_checkpoint_option(CLI::App* command, double& seconds, const std::string& where) {
  command
      ->add_option(
          "--checkpoint-every", seconds,
          "seconds of wall time between checkpoints (" + where +
              ", also written on Ctrl-C, SIGTERM or SIGUSR1; the same command again resumes "
              "from it); 0: none")
      ->check(at_least(0))
      ->capture_default_str();
}

namespace {

void describe_app(CLI::App& app) {
  app.footer(
      "Exit codes: 0 success, 1 a run failed (nothing that looks like a result is written) or "
      "results could not be written, "
      "2 bad input (file, key or option), 130 interrupted by Ctrl-C, SIGTERM or SIGUSR1 and "
      "resumable: finished jobs are kept, running ones checkpointed (under mpirun, on every "
      "rank); the same command again resumes.");
  // The build fingerprint says which checkpoints this binary continues
  // (study/common/build_fingerprint.hpp).
  app.set_version_flag("--version", "repose " + std::string(study::repose_version()) + " (build " +
                                        std::string(study::build_fingerprint()) + ")");
  app.require_subcommand(1);
}

// Every subcommand, in the order --help lists them.
std::vector<Command> add_commands(CLI::App& app) {
  std::vector<Command> commands = {add_aor_command(app), add_shear_command(app)};
  for (Command& c : add_study_commands(app)) commands.push_back(std::move(c));
  commands.push_back(add_calibrate_command(app));
  for (Command& c : add_measure_commands(app)) commands.push_back(std::move(c));
  commands.push_back(add_export_command(app));
  for (Command& c : add_design_commands(app)) commands.push_back(std::move(c));
  return commands;
}

int run_parsed(const std::vector<Command>& commands) {
  try {
    for (const Command& c : commands) {
      if (c.app->parsed()) return c.run();
    }
  } catch (const study::ConfigError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return kExitRunFailed;
  }
  return kExitOk;
}

}  // namespace

}  // namespace repose::cli

int main(int argc, char** argv) {
  using namespace repose::cli;
  CLI::App app{"Repose: virtual angle-of-repose tests on a 2D DEM engine"};
  describe_app(app);
  const std::vector<Command> commands = add_commands(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? kExitOk : kExitBadInput;
  }
  return run_parsed(commands);
}
