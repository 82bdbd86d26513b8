// Fuzz target: a study design file (load_design: TOML, the array by name, full factorial, auto or
// a CSV file, factors and levels applied to the base, the time-step checks), then the plan and
// the dry-run table. The scratch directory holds tiny_base.toml and array.csv to refer to.
#include "fuzz/fuzz_input.hpp"
#include "study/runner/design.hpp"
#include "study/runner/study_runner.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = repose::fuzz::input_file(data, size, "design.toml");
  try {
    const repose::study::StudyDesign d = repose::study::load_design(path);
    (void)repose::study::describe_plan(d);
    (void)repose::study::dry_run_table(d);
  } catch (const repose::study::ConfigError&) {
  }
  return 0;
}
