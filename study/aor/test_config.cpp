// Reading and writing test configurations (see test_config.hpp): files, --set overrides, the
// TOML text. The keys are config_keys.cpp, the checks of their values config_validation.cpp.
#include "study/aor/test_config.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <sstream>

#include "study/aor/config_keys.hpp"
#include "study/common/nearest_name.hpp"
#include "study/common/number_text.hpp"
#include "study/common/toml_file.hpp"

namespace repose::study {

namespace {

using config_keys::find_key;
using config_keys::key_table;
using config_keys::KeySpec;

std::string unknown_key_message(const std::string& key) {
  std::string message = "unknown key '" + key + "'";
  if (const std::optional<std::string> best = nearest_name(key, known_keys())) {
    message += " (did you mean '" + *best + "'?)";
  }
  return message;
}

void set_key(TestConfig& config, const std::string& key, const toml::node& node,
             const std::string& origin) {
  const KeySpec* spec = find_key(key);
  if (!spec) throw ConfigError(origin + ": " + unknown_key_message(key));
  try {
    spec->set(config, node);
  } catch (const std::invalid_argument& e) {
    throw ConfigError(origin + ": " + key + " " + e.what());
  }
  config.origin[key] = origin;
}

}  // namespace

std::string TestConfig::where(const std::string& key) const {
  const auto it = origin.find(key);
  if (it == origin.end()) return key + " (default)";
  return it->second + ": " + key;
}

std::vector<std::string> known_keys() {
  std::vector<std::string> keys;
  for (const KeySpec& spec : key_table()) keys.push_back(spec.key);
  return keys;
}

Override parse_override(const std::string& text) {
  const auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0) {
    throw ConfigError("--set " + text + ": expected key=value, for example psd.kind=gaussian");
  }
  return {text.substr(0, eq), text.substr(eq + 1)};
}

void apply_key(TestConfig& config, const std::string& key, const std::string& toml_value,
               const std::string& origin) {
  toml::table parsed;
  try {
    parsed = toml::parse("value = " + toml_value);
  } catch (const toml::parse_error&) {
    // A bare word (psd.kind=gaussian) is a string.
    toml::table t;
    t.insert("value", toml_value);
    parsed = std::move(t);
  }
  set_key(config, key, *parsed.get("value"), origin);
}

namespace {

void apply_overrides(TestConfig& config, const std::vector<Override>& overrides) {
  for (const Override& o : overrides) apply_key(config, o.key, o.value, "--set " + o.key);
}

void read_table(TestConfig& config, const toml::table& root, const std::string& path) {
  for (const auto& [section_key, section_node] : root) {
    const std::string section(section_key.str());
    const std::string at = path + ":" + std::to_string(section_node.source().begin.line);
    const toml::table* section_table = section_node.as_table();
    if (!section_table) {
      throw ConfigError(
          at + ": " + unknown_key_message(section) +
          "; keys belong to [material], [psd], [test], [solver], [measure] or [shear]");
    }
    for (const auto& [key, node] : *section_table) {
      const std::string full = section + "." + std::string(key.str());
      set_key(config, full, node, path + ":" + std::to_string(node.source().begin.line));
    }
  }
}

}  // namespace

TestConfig default_test_config(const std::vector<Override>& overrides) {
  TestConfig config;
  apply_overrides(config, overrides);
  validate(config);
  return config;
}

TestConfig load_test_config(const std::string& path, const std::vector<Override>& overrides) {
  TestConfig config;
  config.source = path;
  const toml::table root = parse_toml_file(path);
  read_table(config, root, path);
  apply_overrides(config, overrides);
  validate(config);
  return config;
}

namespace {

// The keys as TOML, one line each with its unit and meaning; a key of the form not in use is left
// out, or written as a comment when `comment_unwritten` (the documented defaults).
std::string toml_lines(const TestConfig& config, const std::string& heading,
                       bool comment_unwritten) {
  std::ostringstream out;
  out << heading;
  std::string section;
  for (const KeySpec& spec : key_table()) {
    const bool written = !spec.written || spec.written(config);
    if (!written && !comment_unwritten) continue;
    const std::string this_section = spec.key.substr(0, spec.key.find('.'));
    if (this_section != section) {
      section = this_section;
      out << "\n[" << section << "]\n";
    }
    const std::string line = std::string(written ? "" : "# ") +
                             spec.key.substr(spec.key.find('.') + 1) + " = " + spec.get(config);
    out << line << std::string(line.size() < 36 ? 36 - line.size() : 1, ' ') << "# "
        << (spec.unit == "-" ? "" : "[" + spec.unit + "] ") << spec.doc << "\n";
  }
  return out.str();
}

}  // namespace

std::string documented_defaults() {
  return toml_lines(
      TestConfig{},
      "# Repose test configuration: every key with its default value and unit.\n"
      "# Copy what you change into your own file; keys left out take these values.\n"
      "# The stiffness is given either as effective_modulus and stiffness_ratio or\n"
      "# as normal_stiffness and shear_stiffness (commented out here), not both.\n"
      "# The Hertz-Mindlin keys (contact_law = \"hertz_mindlin\" and those after it,\n"
      "# up to cohesion_energy_density) are commented out too: they apply to that law only\n"
      "# (docs/contact_laws.md).\n",
      true);
}

std::string to_toml(const TestConfig& config, const std::string& heading) {
  return toml_lines(config, heading, false);
}

}  // namespace repose::study
