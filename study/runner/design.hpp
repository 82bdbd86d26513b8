// Study designs: a TOML file naming a base test configuration, an array and the factors, each
// level setting one or more configuration keys (see designs/pa3200_l8.toml).
//
// Loading resolves everything a run needs and refuses, with file, line and key, anything that
// would make a study fail half way: unknown keys, a factor key the configuration does not have, a
// level value it refuses, level counts that do not match the array's column, duplicate columns.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "study/analysis/objective.hpp"
#include "study/aor/test_config.hpp"
#include "study/doe/orthogonal_array.hpp"
#include "study/runner/test_kind.hpp"

namespace repose::study {

struct LevelDef {
  std::string label;
  std::vector<std::pair<std::string, std::string>> set;  // configuration key, TOML value text
};

struct FactorDef {
  std::string name;   // "A"
  std::string label;  // "Particle size range (um)"
  std::vector<LevelDef> levels;
  std::size_t column = 0;  // 0-based column of the array
};

struct StudyDesign {
  std::string path;  // the design file
  std::string name;
  std::string base_path;  // resolved relative to the design file
  std::string array_spec;
  std::string array_choice;  // with array = "auto": which array it chose and why, in a sentence
  std::size_t replicates = 1;
  unsigned long seed = 1;
  TestKind test = TestKind::aor;          // [study] test: what every job runs
  std::string response = "aor_mean_deg";  // a result column of the test (default its main one)
  Objective objective = Objective::smaller;
  std::vector<FactorDef> factors;

  TestConfig base;
  OrthogonalArray array;
  std::vector<std::size_t> empty_columns;  // 0-based
  bool full_factorial = false;  // the assigned columns hold every combination of the factors once
  // Replicate q of every run gets the same seed (common random numbers: calibration sweeps, where
  // differences between runs should not carry packing noise that differs from run to run).
  bool common_seeds = false;
  // Seeds of replicate q are those of replicate first_replicate + q (more replicates of a
  // calibration point, added later in their own directory).
  std::size_t first_replicate = 0;

  // The test configuration of a run (0-based), seeded for one replicate (0-based).
  TestConfig run_config(std::size_t run, std::size_t replicate) const;
  // The level (0-based) of each factor in a run.
  std::vector<std::size_t> run_levels(std::size_t run) const;
};

// Seed of one job: mixes the study seed, the run and the replicate (never the scheduling).
unsigned long job_seed(unsigned long study_seed, std::size_t run, std::size_t replicate);

// Throws ConfigError naming file, line and key.
StudyDesign load_design(const std::string& path);

// The plan in words: array, assignment, empty columns, interactions.
std::string describe_plan(const StudyDesign& design);

}  // namespace repose::study
