#include "study/runner/design.hpp"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <set>

#include "study/aor/aor_output.hpp"
#include "study/aor/aor_test.hpp"
#include "study/common/toml_file.hpp"
#include "study/doe/column_assignment.hpp"

namespace repose::study {

unsigned long job_seed(unsigned long study_seed, std::size_t run, std::size_t replicate) {
  // splitmix64 steps over (seed, run, replicate); 32 bits, what GSL's mt19937 uses.
  auto mix = [](std::uint64_t z) {
    z += 0x9E3779B97F4A7C15ull;
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  };
  const std::uint64_t h = mix(mix(mix(study_seed) ^ run) ^ (replicate + 0x51ull));
  return static_cast<unsigned long>(h & 0xffffffffull);
}

TestConfig StudyDesign::run_config(std::size_t run, std::size_t replicate) const {
  TestConfig config = base;
  const std::vector<std::size_t> levels = run_levels(run);
  for (std::size_t f = 0; f < factors.size(); ++f) {
    for (const auto& [key, value] : factors[f].levels[levels[f]].set) {
      apply_key(config, key, value, path + ": factor " + factors[f].name);
    }
  }
  config.solver.seed = job_seed(seed, common_seeds ? 0 : run, first_replicate + replicate);
  return config;
}

std::vector<std::size_t> StudyDesign::run_levels(std::size_t run) const {
  std::vector<std::size_t> levels;
  for (const FactorDef& f : factors) {
    levels.push_back(static_cast<std::size_t>(array.rows[run][f.column] - 1));
  }
  return levels;
}

namespace {

// A design file holds a [study] table and [[factor]] blocks, nothing else.
void check_sections(const toml::table& root, const std::string& path) {
  for (const auto& [key, node] : root) {
    const std::string k(key.str());
    if (k != "study" && k != "factor") {
      throw ConfigError(line_of(path, node) + ": unknown section '" + k +
                        "' (a design has [study] and [[factor]] blocks)");
    }
  }
}

std::size_t study_count(const toml::node& node, const std::string& path, const std::string& k,
                        std::int64_t minimum) {
  const auto v = node.value<std::int64_t>();
  if (!v || *v < minimum) {
    throw ConfigError(line_of(path, node) + ": study." + k + " must be an integer " +
                      (minimum == 0 ? ">= 0" : ">= 1"));
  }
  return static_cast<std::size_t>(*v);
}

// study.response must be a result column of the design's test.
void check_response(const StudyDesign& d, const toml::node* node) {
  const std::vector<std::string> columns = test_result_columns(d.test);
  if (std::find(columns.begin(), columns.end(), d.response) == columns.end()) {
    throw ConfigError((node ? line_of(d.path, *node) : d.path) + ": study.response '" + d.response +
                      "' is not a column of the " + to_string(d.test) +
                      " test's result.csv (for example " + default_response(d.test) + ")");
  }
}

TestKind study_test(const toml::node& node, const std::string& path) {
  const std::string name = required_string(node, path, "study.test");
  const std::optional<TestKind> test = test_named(name);
  if (!test) {
    throw ConfigError(line_of(path, node) + ": study.test '" + name + "' is not a test (" +
                      test_names() + ")");
  }
  return *test;
}

Objective study_objective(const toml::node& node, const std::string& path) {
  const std::string o = required_string(node, path, "study.objective");
  if (o == "smaller") return Objective::smaller;
  if (o == "larger") return Objective::larger;
  if (o == "nominal") return Objective::nominal;
  throw ConfigError(line_of(path, node) + ": study.objective must be smaller, larger or nominal");
}

// [study]: name, base configuration (loaded), array, replicates, seed, response, objective.
void read_study_table(const toml::table& root, StudyDesign& d) {
  const std::string& path = d.path;
  const toml::table* study = root["study"].as_table();
  if (!study) throw ConfigError(path + ": the design has no [study] table");
  bool have_base = false;
  const toml::node* response = nullptr;
  for_keys(*study, path, "study.",
           {"name", "base", "array", "replicates", "seed", "test", "response", "objective"},
           [&](const std::string& k, const toml::node& node) {
             if (k == "name") d.name = required_string(node, path, "study.name");
             if (k == "base") {
               d.base_path = required_string(node, path, "study.base");
               have_base = true;
             }
             if (k == "array") d.array_spec = required_string(node, path, "study.array");
             if (k == "replicates") d.replicates = study_count(node, path, k, 1);
             if (k == "seed") d.seed = static_cast<unsigned long>(study_count(node, path, k, 0));
             if (k == "test") d.test = study_test(node, path);
             if (k == "response") {
               d.response = required_string(node, path, "study.response");
               response = &node;
             }
             if (k == "objective") d.objective = study_objective(node, path);
           });
  if (d.name.empty()) throw ConfigError(path + ": [study] needs a name");
  if (!response) d.response = default_response(d.test);
  check_response(d, response);
  if (!have_base) throw ConfigError(path + ": [study] needs base = \"<test configuration>.toml\"");
  if (d.array_spec.empty()) d.array_spec = "auto";
  const std::filesystem::path dir = std::filesystem::path(path).parent_path();
  d.base_path = (dir / d.base_path).lexically_normal().string();
  d.base = load_test_config(d.base_path);
}

// The keys a level sets, as TOML text, each applied to `probe` (which refuses unknown keys and
// bad values, naming the level).
void read_level_keys(const toml::table& set, const std::string& path, const std::string& level_at,
                     LevelDef& level, TestConfig& probe) {
  for (const auto& [key, value] : set) {
    const std::string where = line_of(path, value) + level_at;
    std::string text;
    try {
      text = toml_text(value);
    } catch (const std::invalid_argument& e) {
      throw ConfigError(where + ": " + std::string(key.str()) + " " + e.what());
    }
    apply_key(probe, std::string(key.str()), text, where);
    level.set.emplace_back(std::string(key.str()), text);
  }
}

// One level { label = "...", set = { "key" = value } }: its label unique within the factor, and
// the base configuration with its keys set must be valid.
LevelDef read_level(const toml::node& level_node, const std::string& path, const FactorDef& f,
                    const TestConfig& base, std::set<std::string>& labels) {
  const toml::table* lt = level_node.as_table();
  const std::string at = line_of(path, level_node);
  if (!lt) {
    throw ConfigError(at + ": factor " + f.name +
                      ": each level is a table { label = \"...\", set = { \"key\" = value } }");
  }
  LevelDef level;
  const toml::table* set = nullptr;
  for_keys(*lt, path, "level.", {"label", "set"}, [&](const std::string& k, const toml::node& n) {
    if (k == "label") level.label = required_string(n, path, "level.label");
    if (k == "set") {
      set = n.as_table();
      if (!set) throw ConfigError(line_of(path, n) + ": level.set must be a table of keys");
    }
  });
  if (level.label.empty()) throw ConfigError(at + ": factor " + f.name + ": a level needs a label");
  if (!labels.insert(level.label).second) {
    throw ConfigError(at + ": factor " + f.name + ": level label '" + level.label +
                      "' is used twice");
  }
  if (!set || set->empty()) {
    throw ConfigError(at + ": factor " + f.name + ", level " + level.label + " sets no key");
  }
  TestConfig probe = base;
  read_level_keys(*set, path, ": factor " + f.name + ", level " + level.label, level, probe);
  try {
    validate(probe);
  } catch (const ConfigError& e) {
    throw ConfigError(at + ": factor " + f.name + ", level " + level.label +
                      " gives an invalid configuration: " + e.what());
  }
  return level;
}

// One [[factor]]: name (unique), label, column (1-based in the file, returned 0-based in
// `column`), at least two levels.
FactorDef read_factor(const toml::node& factor_node, const StudyDesign& d,
                      std::set<std::string>& names, std::optional<std::size_t>& column) {
  const std::string& path = d.path;
  const toml::table* t = factor_node.as_table();
  if (!t) throw ConfigError(line_of(path, factor_node) + ": each factor must be a table");
  FactorDef f;
  const toml::array* levels = nullptr;
  for_keys(*t, path, "factor.", {"name", "label", "column", "levels"},
           [&](const std::string& k, const toml::node& node) {
             if (k == "name") f.name = required_string(node, path, "factor.name");
             if (k == "label") f.label = required_string(node, path, "factor.label");
             if (k == "column") {
               const auto v = node.value<std::int64_t>();
               if (!v || *v < 1) {
                 throw ConfigError(line_of(path, node) +
                                   ": factor.column must be a column number from 1");
               }
               column = static_cast<std::size_t>(*v - 1);
             }
             if (k == "levels") {
               levels = node.as_array();
               if (!levels)
                 throw ConfigError(line_of(path, node) + ": factor.levels must be an array");
             }
           });
  const std::string at = line_of(path, factor_node);
  if (f.name.empty()) throw ConfigError(at + ": a factor needs a name");
  if (!names.insert(f.name).second) {
    throw ConfigError(at + ": factor name '" + f.name + "' is used twice");
  }
  if (f.label.empty()) f.label = f.name;
  if (!levels || levels->size() < 2) {
    throw ConfigError(at + ": factor " + f.name + " needs at least two levels");
  }
  std::set<std::string> labels;
  for (const toml::node& level_node : *levels) {
    f.levels.push_back(read_level(level_node, path, f, d.base, labels));
  }
  return f;
}

// Every [[factor]] block, with the column each one requests (if any), in the file's order.
std::vector<ColumnRequest> read_factors(const toml::table& root, StudyDesign& d) {
  const toml::array* factors = root["factor"].as_array();
  if (!factors || factors->empty()) {
    throw ConfigError(d.path + ": the design has no [[factor]] blocks");
  }
  std::vector<ColumnRequest> requests;
  std::set<std::string> names;
  for (const toml::node& factor_node : *factors) {
    std::optional<std::size_t> column;
    d.factors.push_back(read_factor(factor_node, d, names, column));
    requests.push_back(
        {d.factors.back().name, static_cast<int>(d.factors.back().levels.size()), column});
  }
  return requests;
}

std::vector<int> factor_levels(const std::vector<ColumnRequest>& requests) {
  std::vector<int> levels;
  for (const ColumnRequest& r : requests) levels.push_back(r.levels);
  return levels;
}

void set_columns(StudyDesign& d, const ColumnAssignment& assignment) {
  for (std::size_t f = 0; f < d.factors.size(); ++f) d.factors[f].column = assignment.columns[f];
}

// study.array: "auto" (the full factorial when it is no larger than the smallest catalogue array
// that holds the factors, else that array: doe/column_assignment.hpp), "full_factorial", a
// CSV file (relative to the design) or a catalogue name; then the factors' columns in it.
void choose_array(StudyDesign& d, const std::vector<ColumnRequest>& requests) {
  const std::string where = d.path + ": study.array";
  if (d.array_spec == "auto") {
    if (std::optional<AutoArray> chosen = choose_auto_array(requests)) {
      d.array = std::move(chosen->array);
      d.array_choice = chosen->choice;
      set_columns(d, chosen->assignment);
      return;
    }
    throw ConfigError(where + ": no catalogue array holds these factors (levels " +
                      level_signature(factor_levels(requests)) +
                      "); use array = \"full_factorial\" or a CSV");
  }
  try {
    if (d.array_spec == "full_factorial") {
      d.array = full_factorial(factor_levels(requests));
    } else if (d.array_spec.size() > 4 && d.array_spec.substr(d.array_spec.size() - 4) == ".csv") {
      const std::filesystem::path dir = std::filesystem::path(d.path).parent_path();
      d.array = read_array_csv((dir / d.array_spec).lexically_normal().string());
    } else {
      d.array = catalogue_array(d.array_spec);
    }
  } catch (const std::invalid_argument& e) {
    throw ConfigError(where + ": " + e.what());
  }
  const ColumnAssignment assignment = assign_columns(d.array, requests);
  if (!assignment.fits()) {
    throw ConfigError(where + " \"" + d.array_spec + "\": " + assignment.problem);
  }
  set_columns(d, assignment);
}

// The columns no factor takes, and whether the factors' columns hold every combination of their
// levels exactly once (then the empty columns carry interactions, not error).
void find_empty_columns(StudyDesign& d, const std::vector<ColumnRequest>& requests) {
  std::vector<bool> used(d.array.columns(), false);
  for (const FactorDef& f : d.factors) used[f.column] = true;
  for (std::size_t c = 0; c < d.array.columns(); ++c) {
    if (!used[c]) d.empty_columns.push_back(c);
  }
  std::size_t combinations = 1;
  for (int l : factor_levels(requests)) combinations *= static_cast<std::size_t>(l);
  std::set<std::vector<std::size_t>> seen;
  for (std::size_t r = 0; r < d.array.runs(); ++r) seen.insert(d.run_levels(r));
  d.full_factorial = seen.size() == combinations && d.array.runs() == combinations;
}

// The time step must be stable and resolve the contacts in every run (the smallest disks of each
// run set both limits), and a shear study's runs must be 2D.
void check_time_step_of_every_run(const StudyDesign& d) {
  for (std::size_t r = 0; r < d.array.runs(); ++r) {
    const TestConfig c = d.run_config(r, 0);
    try {
      check_time_step(c);
      if (d.test == TestKind::shear && c.test.dimensions == 3) {
        throw ConfigError(c.where("test.dimensions") +
                          " = 3: the shear test runs in 2D only (its box in space is not built "
                          "yet)");
      }
    } catch (const ConfigError& e) {
      throw ConfigError(std::string(e.what()) + " (run " + std::to_string(r + 1) + ")");
    }
  }
}

}  // namespace

StudyDesign load_design(const std::string& path) {
  StudyDesign d;
  d.path = path;
  const toml::table root = parse_toml_file(path);
  check_sections(root, path);
  read_study_table(root, d);
  const std::vector<ColumnRequest> requests = read_factors(root, d);
  choose_array(d, requests);
  find_empty_columns(d, requests);
  check_time_step_of_every_run(d);
  return d;
}

std::string describe_plan(const StudyDesign& d) {
  std::string out = "study " + d.name + ": array " + d.array.name + ", " +
                    std::to_string(d.array.runs()) + " runs x " + std::to_string(d.replicates) +
                    " replicate(s) = " + std::to_string(d.array.runs() * d.replicates) + " jobs\n";
  if (!d.array_choice.empty()) out += "  " + d.array_choice + "\n";
  for (const FactorDef& f : d.factors) {
    out += "  column " + std::to_string(f.column + 1) + ": factor " + f.name + " (" + f.label +
           "), levels";
    for (const LevelDef& l : f.levels) out += " " + l.label + ";";
    out += "\n";
  }
  if (!d.empty_columns.empty()) {
    out += "  empty columns:";
    for (std::size_t c : d.empty_columns) out += " " + std::to_string(c + 1);
    out += d.full_factorial
               ? " -- the factors form a full factorial, so the empty columns carry their "
                 "interactions, not pure error\n"
               : " (their variation estimates the error)\n";
  } else if (d.full_factorial) {
    out += "  the factors form a full factorial\n";
  }
  return out;
}

}  // namespace repose::study
