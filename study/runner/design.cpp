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

StudyDesign load_design(const std::string& path) {
  StudyDesign d;
  d.path = path;
  const toml::table root = parse_toml_file(path);
  for (const auto& [key, node] : root) {
    const std::string k(key.str());
    if (k != "study" && k != "factor") {
      throw ConfigError(line_of(path, node) + ": unknown section '" + k +
                        "' (a design has [study] and [[factor]] blocks)");
    }
  }
  const toml::table* study = root["study"].as_table();
  if (!study) throw ConfigError(path + ": the design has no [study] table");

  bool have_base = false;
  for_keys(*study, path, "study.",
           {"name", "base", "array", "replicates", "seed", "response", "objective"},
           [&](const std::string& k, const toml::node& node) {
             if (k == "name") d.name = required_string(node, path, "study.name");
             if (k == "base") {
               d.base_path = required_string(node, path, "study.base");
               have_base = true;
             }
             if (k == "array") d.array_spec = required_string(node, path, "study.array");
             if (k == "replicates" || k == "seed") {
               const auto v = node.value<std::int64_t>();
               if (!v || *v < (k == "seed" ? 0 : 1)) {
                 throw ConfigError(line_of(path, node) + ": study." + k + " must be an integer " +
                                   (k == "seed" ? ">= 0" : ">= 1"));
               }
               if (k == "replicates") d.replicates = static_cast<std::size_t>(*v);
               if (k == "seed") d.seed = static_cast<unsigned long>(*v);
             }
             if (k == "response") {
               d.response = required_string(node, path, "study.response");
               const std::vector<std::string> columns = result_columns();
               if (std::find(columns.begin(), columns.end(), d.response) == columns.end()) {
                 throw ConfigError(line_of(path, node) + ": study.response '" + d.response +
                                   "' is not a column of result.csv (for example aor_mean_deg)");
               }
             }
             if (k == "objective") {
               const std::string o = required_string(node, path, "study.objective");
               if (o == "smaller")
                 d.objective = Objective::smaller;
               else if (o == "larger")
                 d.objective = Objective::larger;
               else if (o == "nominal")
                 d.objective = Objective::nominal;
               else
                 throw ConfigError(line_of(path, node) +
                                   ": study.objective must be smaller, larger or nominal");
             }
           });
  if (d.name.empty()) throw ConfigError(path + ": [study] needs a name");
  if (!have_base) throw ConfigError(path + ": [study] needs base = \"<test configuration>.toml\"");
  if (d.array_spec.empty()) d.array_spec = "auto";
  const std::filesystem::path dir = std::filesystem::path(path).parent_path();
  d.base_path = (dir / d.base_path).lexically_normal().string();
  d.base = load_test_config(d.base_path);

  // Factors.
  const toml::array* factors = root["factor"].as_array();
  if (!factors || factors->empty()) {
    throw ConfigError(path + ": the design has no [[factor]] blocks");
  }
  std::vector<std::optional<std::size_t>> requested_column;
  std::set<std::string> names;
  for (const toml::node& factor_node : *factors) {
    const toml::table* t = factor_node.as_table();
    if (!t) throw ConfigError(line_of(path, factor_node) + ": each factor must be a table");
    FactorDef f;
    std::optional<std::size_t> column;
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
      const toml::table* lt = level_node.as_table();
      if (!lt) {
        throw ConfigError(line_of(path, level_node) + ": factor " + f.name +
                          ": each level is a table { label = \"...\", set = { \"key\" = value } }");
      }
      LevelDef level;
      const toml::table* set = nullptr;
      for_keys(*lt, path, "level.", {"label", "set"},
               [&](const std::string& k, const toml::node& n) {
                 if (k == "label") level.label = required_string(n, path, "level.label");
                 if (k == "set") {
                   set = n.as_table();
                   if (!set)
                     throw ConfigError(line_of(path, n) + ": level.set must be a table of keys");
                 }
               });
      if (level.label.empty()) {
        throw ConfigError(line_of(path, level_node) + ": factor " + f.name +
                          ": a level needs a label");
      }
      if (!labels.insert(level.label).second) {
        throw ConfigError(line_of(path, level_node) + ": factor " + f.name + ": level label '" +
                          level.label + "' is used twice");
      }
      if (!set || set->empty()) {
        throw ConfigError(line_of(path, level_node) + ": factor " + f.name + ", level " +
                          level.label + " sets no key");
      }
      TestConfig probe = d.base;
      for (const auto& [key, value] : *set) {
        const std::string where =
            line_of(path, value) + ": factor " + f.name + ", level " + level.label;
        std::string text;
        try {
          text = toml_text(value);
        } catch (const std::invalid_argument& e) {
          throw ConfigError(where + ": " + std::string(key.str()) + " " + e.what());
        }
        apply_key(probe, std::string(key.str()), text, where);
        level.set.emplace_back(std::string(key.str()), text);
      }
      try {
        validate(probe);
      } catch (const ConfigError& e) {
        throw ConfigError(line_of(path, level_node) + ": factor " + f.name + ", level " +
                          level.label + " gives an invalid configuration: " + e.what());
      }
      f.levels.push_back(level);
    }
    d.factors.push_back(f);
    requested_column.push_back(column);
  }

  // The array.
  std::vector<int> factor_levels;
  for (const FactorDef& f : d.factors) factor_levels.push_back(static_cast<int>(f.levels.size()));
  const std::string where = path + ": study.array";
  auto fits = [&](const OrthogonalArray& a) {
    // Assign explicit columns first, then the rest to the first free column of the right levels.
    std::vector<bool> used(a.columns(), false);
    std::vector<std::size_t> assigned(d.factors.size());
    for (std::size_t f = 0; f < d.factors.size(); ++f) {
      if (!requested_column[f]) continue;
      const std::size_t c = *requested_column[f];
      if (c >= a.columns() || used[c] || a.levels[c] != factor_levels[f]) return false;
      used[c] = true;
      assigned[f] = c;
    }
    for (std::size_t f = 0; f < d.factors.size(); ++f) {
      if (requested_column[f]) continue;
      std::size_t c = 0;
      while (c < a.columns() && (used[c] || a.levels[c] != factor_levels[f])) ++c;
      if (c == a.columns()) return false;
      used[c] = true;
      assigned[f] = c;
    }
    for (std::size_t f = 0; f < d.factors.size(); ++f) d.factors[f].column = assigned[f];
    return true;
  };
  if (d.array_spec == "auto") {
    bool found = false;
    for (const std::string& n : catalogue_names()) {
      d.array = catalogue_array(n);
      if (fits(d.array)) {
        found = true;
        break;
      }
    }
    if (!found) {
      throw ConfigError(where + ": no catalogue array holds these factors (levels " +
                        level_signature(factor_levels) +
                        "); use array = \"full_factorial\" or a CSV");
    }
  } else {
    try {
      if (d.array_spec == "full_factorial") {
        d.array = full_factorial(factor_levels);
      } else if (d.array_spec.size() > 4 &&
                 d.array_spec.substr(d.array_spec.size() - 4) == ".csv") {
        d.array = read_array_csv((dir / d.array_spec).lexically_normal().string());
      } else {
        d.array = catalogue_array(d.array_spec);
      }
    } catch (const std::invalid_argument& e) {
      throw ConfigError(where + ": " + e.what());
    }
    if (!fits(d.array)) {
      // Say what does not fit.
      std::string detail;
      for (std::size_t f = 0; f < d.factors.size(); ++f) {
        if (requested_column[f]) {
          const std::size_t c = *requested_column[f];
          if (c >= d.array.columns()) {
            detail = "factor " + d.factors[f].name + " asks for column " + std::to_string(c + 1) +
                     " of an array with " + std::to_string(d.array.columns());
          } else if (d.array.levels[c] != factor_levels[f]) {
            detail = "factor " + d.factors[f].name + " has " + std::to_string(factor_levels[f]) +
                     " levels but column " + std::to_string(c + 1) + " has " +
                     std::to_string(d.array.levels[c]);
          }
          for (std::size_t g = 0; g < f && detail.empty(); ++g) {
            if (requested_column[g] == requested_column[f]) {
              detail = "factors " + d.factors[g].name + " and " + d.factors[f].name +
                       " both ask for column " + std::to_string(c + 1);
            }
          }
        }
        if (!detail.empty()) break;
      }
      if (detail.empty()) {
        detail = "its columns (" + level_signature(d.array.levels) +
                 ") cannot hold factors with levels " + level_signature(factor_levels);
      }
      throw ConfigError(where + " \"" + d.array_spec + "\": " + detail);
    }
  }
  std::vector<bool> used(d.array.columns(), false);
  for (const FactorDef& f : d.factors) used[f.column] = true;
  for (std::size_t c = 0; c < d.array.columns(); ++c) {
    if (!used[c]) d.empty_columns.push_back(c);
  }
  // Full factorial of the factors: every combination occurs exactly once.
  std::size_t combinations = 1;
  for (int l : factor_levels) combinations *= static_cast<std::size_t>(l);
  std::set<std::vector<std::size_t>> seen;
  for (std::size_t r = 0; r < d.array.runs(); ++r) seen.insert(d.run_levels(r));
  d.full_factorial = seen.size() == combinations && d.array.runs() == combinations;
  // The time step must be stable and resolve the contacts in every run (the smallest disks of
  // each run set both limits).
  for (std::size_t r = 0; r < d.array.runs(); ++r) {
    const TestConfig c = d.run_config(r, 0);
    try {
      check_time_step(c);
    } catch (const ConfigError& e) {
      throw ConfigError(std::string(e.what()) + " (run " + std::to_string(r + 1) + ")");
    }
  }
  return d;
}

std::string describe_plan(const StudyDesign& d) {
  std::string out = "study " + d.name + ": array " + d.array.name + ", " +
                    std::to_string(d.array.runs()) + " runs x " + std::to_string(d.replicates) +
                    " replicate(s) = " + std::to_string(d.array.runs() * d.replicates) + " jobs\n";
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
