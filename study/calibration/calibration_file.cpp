#include "study/calibration/calibration_file.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <set>

#include "study/common/toml_file.hpp"
#include "study/stats/f_distribution.hpp"

namespace repose::study {

namespace {

double number(const toml::node& node, const std::string& where, const std::string& key) {
  if (auto v = node.value<double>(); v && std::isfinite(*v)) return *v;
  throw ConfigError(line_of(where, node) + ": " + key + " must be a number");
}

std::size_t count(const toml::node& node, const std::string& where, const std::string& key,
                  std::int64_t minimum) {
  const auto v = node.value<std::int64_t>();
  if (!v || *v < minimum || !node.is_integer()) {
    throw ConfigError(line_of(where, node) + ": " + key +
                      " must be an integer >= " + std::to_string(minimum));
  }
  return static_cast<std::size_t>(*v);
}

std::vector<double> numbers(const toml::node& node, const std::string& where,
                            const std::string& key) {
  const toml::array* a = node.as_array();
  if (!a || a->empty())
    throw ConfigError(line_of(where, node) + ": " + key + " must be a list of numbers");
  std::vector<double> out;
  for (const toml::node& v : *a) out.push_back(number(v, where, key));
  return out;
}

// A calibration file holds a [calibration] table and [[parameter]] blocks, nothing else.
void check_sections(const toml::table& root, const std::string& path) {
  for (const auto& [key, node] : root) {
    const std::string k(key.str());
    if (k != "calibration" && k != "parameter" && k != "target") {
      throw ConfigError(line_of(path, node) + ": unknown section '" + k +
                        "' (a calibration file has [calibration], [[target]] and [[parameter]] "
                        "blocks)");
    }
  }
}

// The target as the file gives it: a mean (with sd and n), or measurements; and the nodes that
// later messages point at.
struct TargetKeys {
  std::optional<double> mean, sd;
  std::optional<std::size_t> n;
  const toml::node* target_node = nullptr;  // target or target_measurements
  const toml::node* max_replicates_node = nullptr;
  bool have_base = false;
};

// A result column of the test; checked where the test is known (after its block is read).
void check_result_column(const std::string& response, TestKind test, const toml::node& node,
                         const std::string& path, const std::string& key) {
  const std::vector<std::string> columns = test_result_columns(test);
  if (std::find(columns.begin(), columns.end(), response) == columns.end()) {
    throw ConfigError(line_of(path, node) + ": " + key + " '" + response +
                      "' is not a column of the " + to_string(test) +
                      " test's result.csv (for example " + default_response(test) + ")");
  }
}

std::string result_column(const toml::node& node, const std::string& path, const std::string& key) {
  std::string response = required_string(node, path, key);
  check_result_column(response, TestKind::aor, node, path, key);
  return response;
}

double non_negative(const toml::node& node, const std::string& path, const std::string& key) {
  const double v = number(node, path, key);
  if (v < 0) throw ConfigError(line_of(path, node) + ": " + key + " must be >= 0");
  return v;
}

SweepMode sweep_mode(const toml::node& node, const std::string& path, const std::string& key) {
  const std::string m = required_string(node, path, key);
  if (m == "grid") return SweepMode::grid;
  if (m == "one_at_a_time") return SweepMode::one_at_a_time;
  throw ConfigError(line_of(path, node) + ": " + key + " must be \"grid\" or \"one_at_a_time\"");
}

// One key of [calibration].
void read_calibration_key(const std::string& k, const toml::node& node, CalibrationDef& c,
                          TargetKeys& t) {
  const std::string& path = c.path;
  const std::string key = "calibration." + k;
  if (k == "name") c.name = required_string(node, path, key);
  if (k == "base") {
    c.base_path = required_string(node, path, key);
    t.have_base = true;
  }
  if (k == "target") {
    t.mean = number(node, path, key);
    t.target_node = &node;
  }
  if (k == "target_sd") t.sd = non_negative(node, path, key);
  if (k == "target_n") t.n = count(node, path, key, 1);
  if (k == "target_measurements") {
    c.measurements = numbers(node, path, key);
    t.target_node = &node;
  }
  if (k == "response") c.response = result_column(node, path, key);
  if (k == "replicates") c.replicates = count(node, path, key, 2);
  if (k == "max_replicates") {
    c.max_replicates = count(node, path, key, 2);
    t.max_replicates_node = &node;
  }
  if (k == "seed") c.seed = static_cast<unsigned long>(count(node, path, key, 0));
  if (k == "tolerance") c.tolerance = non_negative(node, path, key);
  if (k == "max_evaluations") c.max_evaluations = count(node, path, key, 3);
  if (k == "sweep_mode") c.sweep_mode = sweep_mode(node, path, key);
  if (k == "grid") c.grid = count(node, path, key, 2);
}

// A target's statistics: of the measurements, or the mean given with its sd and n (the 95 %
// half-width of the mean from Student's t). prefix names the keys in messages ("calibration." or
// "target."), at is where the block starts.
SampleStats target_stats(const TargetKeys& t, const std::vector<double>& measurements,
                         const std::string& path, const std::string& prefix,
                         const std::string& at) {
  const std::string list = prefix == "target." ? "measurements" : "target_measurements";
  if (t.mean && !measurements.empty()) {
    throw ConfigError(line_of(path, *t.target_node) + ": give either " + prefix +
                      "target (with target_sd, target_n) or " + prefix + list + ", not both");
  }
  if (!t.mean && measurements.empty()) {
    throw ConfigError(at + ": " + (prefix == "target." ? "[[target]]" : "[calibration]") +
                      " needs " + list + " = [...] (the measured values) or target = <mean>");
  }
  if (!measurements.empty()) {
    if (t.sd || t.n) {
      throw ConfigError(at + ": " + prefix + "target_sd and target_n go with " + prefix +
                        "target; with " + list + " they are computed");
    }
    return sample_stats(measurements);
  }
  SampleStats target;
  target.mean = *t.mean;
  target.n = t.n.value_or(1);
  target.sd = t.sd.value_or(0.0);
  target.se = target.sd / std::sqrt(static_cast<double>(target.n));
  target.half_width =
      target.n > 1 ? t_critical_two_sided(0.05, static_cast<double>(target.n - 1)) * target.se
                   : 0.0;
  return target;
}

// [[target]]: name, test, response, measurements or target (with target_sd, target_n), tolerance.
CalibrationTarget read_target(const toml::node& tnode, const std::string& path) {
  const toml::table* table = tnode.as_table();
  if (!table) throw ConfigError(line_of(path, tnode) + ": each target must be a table");
  CalibrationTarget target;
  TargetKeys t;
  const toml::node* response_node = nullptr;
  for_keys(
      *table, path, "target.",
      {"name", "test", "response", "measurements", "target", "target_sd", "target_n", "tolerance"},
      [&](const std::string& k, const toml::node& node) {
        const std::string key = "target." + k;
        if (k == "name") target.name = required_string(node, path, key);
        if (k == "test") {
          const std::string name = required_string(node, path, key);
          const std::optional<TestKind> test = test_named(name);
          if (!test) {
            throw ConfigError(line_of(path, node) + ": " + key + " '" + name + "' is not a test (" +
                              test_names() + ")");
          }
          target.test = *test;
        }
        if (k == "response") {
          target.response = required_string(node, path, key);
          response_node = &node;
        }
        if (k == "measurements") {
          target.measurements = numbers(node, path, key);
          t.target_node = &node;
        }
        if (k == "target") {
          t.mean = number(node, path, key);
          t.target_node = &node;
        }
        if (k == "target_sd") t.sd = non_negative(node, path, key);
        if (k == "target_n") t.n = count(node, path, key, 1);
        if (k == "tolerance") target.tolerance = non_negative(node, path, key);
      });
  if (response_node) {
    check_result_column(target.response, target.test, *response_node, path, "target.response");
  } else {
    target.response = default_response(target.test);
  }
  if (target.name.empty()) target.name = target.response;
  target.target = target_stats(t, target.measurements, path, "target.", line_of(path, tnode));
  return target;
}

// The [[target]] blocks, when the file has them; the first one is also the calibration's target.
void read_targets(const toml::table& root, CalibrationDef& c, const TargetKeys& t,
                  bool response_given) {
  const toml::node* blocks = root.get("target");
  if (!blocks) {
    c.target = target_stats(t, c.measurements, c.path, "calibration.", c.path);
    return;
  }
  const toml::array* a = blocks->as_array();
  if (!a || a->empty()) {
    throw ConfigError(line_of(c.path, *blocks) + ": target must be [[target]] blocks");
  }
  if (t.target_node || t.sd || t.n || response_given) {
    throw ConfigError((t.target_node ? line_of(c.path, *t.target_node) : c.path) +
                      ": the targets are in [[target]] blocks: leave calibration.target, "
                      "target_sd, target_n, target_measurements and response out");
  }
  std::set<std::string> names;
  for (const toml::node& node : *a) {
    c.targets.push_back(read_target(node, c.path));
    if (!names.insert(c.targets.back().name).second) {
      throw ConfigError(line_of(c.path, node) + ": target name '" + c.targets.back().name +
                        "' is used twice (give each [[target]] a name)");
    }
  }
  const CalibrationTarget& first = c.targets.front();
  c.test = first.test;
  c.response = first.response;
  c.measurements = first.measurements;
  c.target = first.target;
  if (c.targets.size() == 1 && first.tolerance > 0) c.tolerance = first.tolerance;
}

// [calibration]: name, base configuration (loaded), target, response, replicates, seed,
// tolerance, evaluations, sweep mode.
void read_calibration_table(const toml::table& root, CalibrationDef& c) {
  bool response_given = false;
  const std::string& path = c.path;
  const toml::table* cal = root["calibration"].as_table();
  if (!cal) throw ConfigError(path + ": the file has no [calibration] table");
  TargetKeys t;
  for_keys(*cal, path, "calibration.",
           {"name", "base", "target", "target_sd", "target_n", "target_measurements", "response",
            "replicates", "max_replicates", "seed", "tolerance", "max_evaluations", "sweep_mode",
            "grid"},
           [&](const std::string& k, const toml::node& node) {
             if (k == "response") response_given = true;
             read_calibration_key(k, node, c, t);
           });
  if (c.name.empty()) c.name = std::filesystem::path(path).stem().string();
  if (c.max_replicates == 0) c.max_replicates = 4 * c.replicates;
  if (c.max_replicates < c.replicates) {
    throw ConfigError(line_of(path, *t.max_replicates_node) +
                      ": calibration.max_replicates must be at least calibration.replicates");
  }
  if (!t.have_base)
    throw ConfigError(path + ": [calibration] needs base = \"<test configuration>.toml\"");
  read_targets(root, c, t, response_given);
  const std::filesystem::path dir = std::filesystem::path(path).parent_path();
  c.base_path = (dir / c.base_path).lexically_normal().string();
  c.base = load_test_config(c.base_path);
}

// A [[parameter]]'s keys as written: name, key or keys, min, max, sweep.
struct ParameterKeys {
  bool have_min = false, have_max = false, have_sweep = false;
  const toml::node* sweep_node = nullptr;
};

ParameterKeys read_parameter_keys(const toml::table& t, const std::string& path,
                                  CalibrationParameter& p) {
  ParameterKeys got;
  for_keys(t, path, "parameter.", {"name", "key", "keys", "min", "max", "sweep"},
           [&](const std::string& k, const toml::node& node) {
             const std::string key = "parameter." + k;
             if (k == "name") p.name = required_string(node, path, key);
             if (k == "key") p.keys.push_back(required_string(node, path, key));
             if (k == "keys") {
               const toml::array* a = node.as_array();
               if (!a || a->empty())
                 throw ConfigError(line_of(path, node) + ": " + key + " must be a list of keys");
               for (const toml::node& v : *a) p.keys.push_back(required_string(v, path, key));
             }
             if (k == "min") {
               p.min = number(node, path, key);
               got.have_min = true;
             }
             if (k == "max") {
               p.max = number(node, path, key);
               got.have_max = true;
             }
             if (k == "sweep") {
               p.sweep = numbers(node, path, key);
               got.have_sweep = true;
               got.sweep_node = &node;
             }
           });
  return got;
}

// Each configuration key a parameter sets is known, not the seed, and set by no other parameter.
void check_parameter_keys(const toml::table& t, const std::string& at,
                          const CalibrationParameter& p, const TestConfig& base,
                          std::set<std::string>& used_keys) {
  if (p.keys.empty())
    throw ConfigError(at + ": a parameter needs key = \"section.key\" (or keys = [...])");
  if (t.contains("key") && t.contains("keys")) {
    throw ConfigError(at + ": give parameter.key or parameter.keys, not both");
  }
  const std::vector<std::string> known = known_keys();
  for (const std::string& k : p.keys) {
    if (std::find(known.begin(), known.end(), k) == known.end()) {
      // apply_key names the nearest known key.
      TestConfig probe = base;
      apply_key(probe, k, "0.5", at + ": parameter");
    }
    if (k == "solver.seed") throw ConfigError(at + ": solver.seed cannot be calibrated");
    if (!used_keys.insert(k).second) {
      throw ConfigError(at + ": key " + k + " belongs to two parameters");
    }
  }
}

// min < max, and the sweep (five even steps from min to max unless given) ascending within them.
void check_range_and_sweep(CalibrationParameter& p, const ParameterKeys& got,
                           const std::string& path, const std::string& at) {
  if (!got.have_min || !got.have_max)
    throw ConfigError(at + ": parameter " + p.name + " needs min and max");
  if (!(p.min < p.max)) {
    throw ConfigError(at + ": parameter " + p.name + ": min " + toml_float_text(p.min) +
                      " must be below max " + toml_float_text(p.max));
  }
  if (!got.have_sweep) {
    for (int i = 0; i < 5; ++i) p.sweep.push_back(p.min + (p.max - p.min) * i / 4.0);
  }
  for (std::size_t i = 0; i < p.sweep.size(); ++i) {
    const std::string where = got.sweep_node ? line_of(path, *got.sweep_node) : at;
    if (p.sweep[i] < p.min || p.sweep[i] > p.max) {
      throw ConfigError(where + ": parameter " + p.name + ": sweep value " +
                        toml_float_text(p.sweep[i]) + " is outside [min, max]");
    }
    if (i > 0 && !(p.sweep[i] > p.sweep[i - 1])) {
      throw ConfigError(where + ": parameter " + p.name +
                        ": sweep values must be ascending, "
                        "without repeats");
    }
  }
  if (p.sweep.size() < 2)
    throw ConfigError(at + ": parameter " + p.name + ": a sweep needs two values or more");
}

// Every value the calibration may set must give a valid configuration: min and max.
void check_range_gives_valid_configurations(const CalibrationParameter& p, const TestConfig& base,
                                            const std::string& at) {
  for (double v : {p.min, p.max}) {
    TestConfig probe = base;
    for (const std::string& k : p.keys)
      apply_key(probe, k, toml_float_text(v), at + ": parameter " + p.name);
    try {
      validate(probe);
    } catch (const ConfigError& e) {
      throw ConfigError(at + ": parameter " + p.name + " = " + toml_float_text(v) +
                        " gives an invalid configuration: " + e.what());
    }
  }
}

// One [[parameter]]: its keys, a name unique in the file, its range and sweep.
CalibrationParameter read_parameter(const toml::node& pnode, const CalibrationDef& c,
                                    std::set<std::string>& used_keys,
                                    std::set<std::string>& names) {
  const toml::table* t = pnode.as_table();
  if (!t) throw ConfigError(line_of(c.path, pnode) + ": each parameter must be a table");
  CalibrationParameter p;
  const ParameterKeys got = read_parameter_keys(*t, c.path, p);
  const std::string at = line_of(c.path, pnode);
  check_parameter_keys(*t, at, p, c.base, used_keys);
  if (p.name.empty()) p.name = p.keys[0].substr(p.keys[0].find('.') + 1);
  if (!names.insert(p.name).second)
    throw ConfigError(at + ": parameter name '" + p.name + "' is used twice");
  check_range_and_sweep(p, got, c.path, at);
  check_range_gives_valid_configurations(p, c.base, at);
  return p;
}

}  // namespace

CalibrationDef load_calibration(const std::string& path) {
  CalibrationDef c;
  c.path = path;
  const toml::table root = parse_toml_file(path);
  check_sections(root, path);
  read_calibration_table(root, c);
  const toml::array* parameters = root["parameter"].as_array();
  if (!parameters || parameters->empty()) {
    throw ConfigError(path + ": the file has no [[parameter]] blocks");
  }
  std::set<std::string> used_keys, names;
  for (const toml::node& pnode : *parameters) {
    c.parameters.push_back(read_parameter(pnode, c, used_keys, names));
  }
  if (c.joint() && c.targets.size() != c.parameters.size()) {
    throw ConfigError(path + ": " + std::to_string(c.targets.size()) + " targets and " +
                      std::to_string(c.parameters.size()) +
                      " parameters: a joint calibration needs as many [[target]] blocks as "
                      "[[parameter]] blocks");
  }
  if (c.joint() && c.parameters.size() > 3) {
    throw ConfigError(path + ": a joint calibration solves for at most three parameters");
  }
  const bool shear = c.test == TestKind::shear || std::any_of(c.targets.begin(), c.targets.end(),
                                                              [](const CalibrationTarget& t) {
                                                                return t.test == TestKind::shear;
                                                              });
  if (shear && c.base.test.dimensions == 3) {
    throw ConfigError(path +
                      ": a shear target needs a 2D base: " + c.base.where("test.dimensions") +
                      " = 3, and the shear test runs in 2D only (its box in space is not built "
                      "yet)");
  }
  return c;
}

}  // namespace repose::study
