// Fuzz target: the responses readers. The same bytes are read as a responses file
// (read_responses_csv, for the paper's 8-run study) and as a study's runs.csv
// (responses_from_runs_csv for the tiny study, refusing and estimating missing jobs); whatever
// is accepted is analysed. Refusals are ConfigError.
#include "fuzz/fuzz_input.hpp"
#include "study/analysis/analysis.hpp"
#include "study/runner/study_analysis.hpp"

namespace {

const repose::study::StudyDesign& design(const char* file) {
  static const repose::study::StudyDesign l8 =
      repose::study::load_design(REPOSE_SOURCE_DIR "/designs/pa3200_l8.toml");
  static const repose::study::StudyDesign tiny =
      repose::study::load_design(REPOSE_SOURCE_DIR "/tests/data/tiny_study.toml");
  return std::string(file) == "l8" ? l8 : tiny;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace repose::study;
  const std::string path = repose::fuzz::input_file(data, size, "responses.csv");
  try {
    std::string name;
    const auto y = read_responses_csv(path, 8, &name);
    (void)analyze_study(analysis_input(design("l8"), y, name));
  } catch (const ConfigError&) {
  }
  for (MissingPolicy policy : {MissingPolicy::refuse, MissingPolicy::run_mean}) {
    try {
      std::vector<MissingValue> missing;
      const auto y = responses_from_runs_csv(design("tiny"), path, policy, &missing);
      (void)analyze_study(analysis_input(design("tiny"), y, "response", missing));
    } catch (const ConfigError&) {
    }
  }
  return 0;
}
